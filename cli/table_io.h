// table_io.h: the one CSV table format of borenav (docs/formats.md):
// a header line of column names (units in the names: t_s, md_m, inc_deg),
// comma-separated numeric rows, '#' comment lines and blank lines skipped,
// CRLF accepted.  Every cell is parsed exactly (std::from_chars) and must be a
// finite number; a bad cell stops the read with "file:line: reason", and so
// do a line longer than kMaxLineBytes, a control character and a column name
// given twice (docs/formats.md, "What the readers accept and refuse").  Each
// user checks its own columns' order and ranges and refuses a table without
// rows (aiding.cpp, stations, plot, survey).
#ifndef BN_CLI_TABLE_IO_H
#define BN_CLI_TABLE_IO_H

#include <cstdio>
#include <string>
#include <vector>

namespace bn {

struct table {
  std::string path;                     // as given ("-" for stdin)
  std::vector<std::string> cols;        // header names, in file order
  std::vector<std::vector<double>> rows;
  std::vector<long> line_no;            // source line of each row (1-based)
  long header_line = 0;                 // source line of the header (1-based)
  int col(const std::string &name) const;  // index of a column, -1 when absent
};

// Read a whole table ("-" = stdin).  On failure returns false with err set to
// "file:line: reason" (line 0 when the file cannot be opened).
bool read_table(const std::string &path, table &t, std::string &err);

// Checks of one column of a read table, for its users.  Each is false with
// err = "file:line: reason" naming the first bad row.
// Every value of column c lies in [lo, hi] (unit for the message).
bool column_in_range(const table &t, int c, double lo, double hi, const char *unit,
                     std::string &err);
// Column c strictly increases from row to row ("repeats line N" or
// "goes back: line N has X" otherwise).
bool column_increases(const table &t, int c, std::string &err);
// Where a table's row r is, "file:line: " ("stdin" for "-").
std::string row_where(const table &t, std::size_t r);

// Parse one CSV line into numbers; false with a reason when a cell is not a
// finite number or the count differs from ncols (ncols < 0: any count).
bool parse_csv_numbers(const char *line, std::size_t len, long ncols,
                       std::vector<double> &out, std::string &reason);

// Exact parse of one number (the whole of [b, e)); false if it is not a
// finite number.
bool parse_double(const char *b, const char *e, double &v);

struct column {
  std::string name;  // with its unit suffix
  int decimals;      // fixed decimals written
};

// Writes a table with a fixed number of decimals per column.
class table_writer {
 public:
  table_writer(std::FILE *f, std::vector<column> cols);
  void header();
  void row(const double *values);  // cols().size() values
  const std::vector<column> &cols() const { return cols_; }

 private:
  std::FILE *f_;
  std::vector<column> cols_;
  std::string buf_;
};

}  // namespace bn
#endif
