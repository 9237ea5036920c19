// table_io.cpp: see table_io.h.
#include "table_io.h"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <system_error>

#include "input_check.h"

namespace bn {

int table::col(const std::string &name) const
{
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i] == name) return static_cast<int>(i);
  return -1;
}

static void trim(const char *&b, const char *&e)
{
  while (b < e && (*b == ' ' || *b == '\t')) ++b;
  while (e > b && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r' || e[-1] == '\n')) --e;
}

bool parse_double(const char *b, const char *e, double &v)
{
  trim(b, e);
  if (b == e) return false;
  if (*b == '+') ++b;  // from_chars does not take a leading '+'
  auto r = std::from_chars(b, e, v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != e) return false;
  return std::isfinite(v);
}

bool parse_csv_numbers(const char *line, std::size_t len, long ncols,
                       std::vector<double> &out, std::string &reason)
{
  out.clear();
  const char *p = line, *end = line + len;
  while (true) {
    const char *c = static_cast<const char *>(std::memchr(p, ',', static_cast<std::size_t>(end - p)));
    const char *ce = c ? c : end;
    double v;
    if (!parse_double(p, ce, v)) {
      const char *b = p, *e = ce;
      trim(b, e);
      std::string cell(b, e);
      if (cell.size() > 40) cell = cell.substr(0, 37) + "...";
      // tell NaN/Inf (a number, not finite) from text
      bool nonfinite = false;
      if (b < e) {
        const char *q = (*b == '+') ? b + 1 : b;
        double x;
        auto r = std::from_chars(q, e, x, std::chars_format::general);
        nonfinite = r.ec == std::errc() && r.ptr == e && !std::isfinite(x);
      }
      reason = "column " + std::to_string(out.size() + 1) + ": '" + cell + "' " +
               (b == e ? "is empty, not a number"
                : nonfinite ? "is not finite (NaN or Inf)"
                            : "is not a finite number");
      return false;
    }
    out.push_back(v);
    if (!c) break;
    p = c + 1;
  }
  if (ncols >= 0 && static_cast<long>(out.size()) != ncols) {
    reason = std::to_string(out.size()) + " columns, the header has " + std::to_string(ncols);
    return false;
  }
  return true;
}

static bool skip_line(const std::string &s)
{
  for (char ch : s) {
    if (ch == '#') return true;
    if (ch != ' ' && ch != '\t' && ch != '\r') return false;
  }
  return true;  // blank
}

bool read_table(const std::string &path, table &t, std::string &err)
{
  t = table();
  t.path = path;
  std::FILE *f = (path == "-") ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) {
    err = path + ":0: cannot open: " + std::strerror(errno);
    return false;
  }
  std::string line;
  long ln = 0;
  bool have_header = false, ok = true;
  std::vector<double> vals;
  int ch;
  bool eof = false;
  while (ok && !eof) {
    line.clear();
    bool too_long = false;
    while ((ch = std::fgetc(f)) != EOF && ch != '\n') {
      if (line.size() == kMaxLineBytes) {
        too_long = true;
        break;
      }
      line.push_back(static_cast<char>(ch));
    }
    if (ch == EOF) {
      eof = true;
      if (line.empty()) break;
    }
    ++ln;
    if (too_long) {
      err = path + ":" + std::to_string(ln) + ": line longer than " +
            std::to_string(kMaxLineBytes) + " bytes (the limit; not cut, not read)";
      ok = false;
      break;
    }
    if (const char *c = find_control(line.data(), line.data() + line.size())) {
      err = path + ":" + std::to_string(ln) + ": " + control_reason(line.data(), c);
      ok = false;
      break;
    }
    if (skip_line(line)) continue;
    if (!have_header) {
      const char *p = line.data(), *end = p + line.size();
      while (true) {
        const char *c = static_cast<const char *>(std::memchr(p, ',', static_cast<std::size_t>(end - p)));
        const char *b = p, *e = c ? c : end;
        trim(b, e);
        if (b == e) {
          err = path + ":" + std::to_string(ln) + ": empty column name in the header";
          ok = false;
          break;
        }
        std::string name(b, e);
        for (const std::string &prev : t.cols)
          if (prev == name) {
            err = path + ":" + std::to_string(ln) + ": column '" + name + "' appears twice in the header";
            ok = false;
          }
        if (!ok) break;
        t.cols.push_back(name);
        if (!c) break;
        p = c + 1;
      }
      have_header = true;
      t.header_line = ln;
      continue;
    }
    std::string reason;
    if (!parse_csv_numbers(line.data(), line.size(), static_cast<long>(t.cols.size()), vals, reason)) {
      err = path + ":" + std::to_string(ln) + ": " + reason;
      ok = false;
      break;
    }
    t.rows.push_back(vals);
    t.line_no.push_back(ln);
  }
  const bool read_err = std::ferror(f) != 0;
  if (f != stdin) std::fclose(f);
  if (ok && read_err) {
    err = path + ":" + std::to_string(ln + 1) + ": read error";
    ok = false;
  }
  if (ok && !have_header) {
    err = path + ":" + std::to_string(ln) + ": no header line (empty file)";
    ok = false;
  }
  return ok;
}

std::string row_where(const table &t, std::size_t r)
{
  const long ln = r < t.line_no.size() ? t.line_no[r] : t.header_line;
  return t.path + ":" + std::to_string(ln) + ": ";
}

static std::string shortest(double v)
{
  char tmp[64];
  auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
  return std::string(tmp, r.ptr);
}

bool column_in_range(const table &t, int c, double lo, double hi, const char *unit,
                     std::string &err)
{
  const std::size_t k = static_cast<std::size_t>(c);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double v = t.rows[r][k];
    if (v >= lo && v <= hi) continue;
    err = row_where(t, r) + t.cols[k] + " = " + shortest(v) + " is outside the valid range [" +
          shortest(lo) + ", " + shortest(hi) + "] " + unit;
    return false;
  }
  return true;
}

bool column_increases(const table &t, int c, std::string &err)
{
  const std::size_t k = static_cast<std::size_t>(c);
  for (std::size_t r = 1; r < t.rows.size(); ++r) {
    const double a = t.rows[r - 1][k], b = t.rows[r][k];
    if (b > a) continue;
    err = row_where(t, r) + t.cols[k] + " = " + shortest(b) + " does not increase (" +
          (a == b ? "repeats line " + std::to_string(t.line_no[r - 1])
                  : "line " + std::to_string(t.line_no[r - 1]) + " has " + shortest(a)) +
          ")";
    return false;
  }
  return true;
}

table_writer::table_writer(std::FILE *f, std::vector<column> cols) : f_(f), cols_(std::move(cols)) {}

void table_writer::header()
{
  for (std::size_t i = 0; i < cols_.size(); ++i) {
    if (i) std::fputc(',', f_);
    std::fputs(cols_[i].name.c_str(), f_);
  }
  std::fputc('\n', f_);
}

void table_writer::row(const double *v)
{
  buf_.clear();
  char tmp[64];
  for (std::size_t i = 0; i < cols_.size(); ++i) {
    if (i) buf_.push_back(',');
    double x = v[i];
    if (x == 0.0) x = 0.0;  // no "-0.000"
    auto r = std::to_chars(tmp, tmp + sizeof tmp, x, std::chars_format::fixed, cols_[i].decimals);
    if (r.ec != std::errc()) {
      std::snprintf(tmp, sizeof tmp, "%.*f", cols_[i].decimals, x);
      buf_ += tmp;
    } else {
      // a value that rounds to zero at this precision prints as 0, not -0
      std::string s(tmp, r.ptr);
      if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
      buf_ += s;
    }
  }
  buf_.push_back('\n');
  std::fwrite(buf_.data(), 1, buf_.size(), f_);
}

}  // namespace bn
