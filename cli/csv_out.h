// csv_out.h: a fast writer of fixed-decimal CSV rows, byte-identical to
// table_writer (table_io.h) but without std::to_chars' general fixed-
// precision path, which cost about 640 instructions per value (replay
// --output-rate 400 spent two thirds of its time there; docs/benchmarks.md).
//
// Each value x with d decimals is written as the integer N = round(|x| 10^d)
// with the decimal point placed d digits from the right.  N comes from
// y = fl(|x| 10^d) (10^d is exact for d <= 22): y differs from the exact
// product by at most half an ulp, so unless y's fraction lies within two
// ulps of one half, rounding y gives the correctly rounded N that
// std::to_chars would print.  Near a tie, for |x| 10^d >= 2^53, for d > 17
// and for NaN or infinity the value goes to std::to_chars, as table_writer
// does.  A value that rounds to zero prints without a sign, as there.
#ifndef BN_CLI_CSV_OUT_H
#define BN_CLI_CSV_OUT_H

#include <cstdio>
#include <vector>

#include "table_io.h"

namespace bn {

// Appends x with `decimals` fixed decimals at p (room for 64 characters);
// returns the end.  The exact output of table_writer for one value.
char *format_fixed(char *p, double x, int decimals);

// table_writer's interface: header() from it, row() fast.
class csv_writer {
 public:
  csv_writer(std::FILE *f, std::vector<column> cols);
  void header() { tw_.header(); }
  void row(const double *values);  // tw_.cols().size() values

 private:
  std::FILE *f_;
  table_writer tw_;
  std::vector<char> buf_;
};

}  // namespace bn
#endif
