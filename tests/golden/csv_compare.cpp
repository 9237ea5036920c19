// csv_compare: compares two tables (cli/table_io format) column by column
// with a tolerance per column, prints each column's largest difference and
// where it is, and exits 0 only when every column is within its tolerance.
//
//   csv_compare GOT WANT COL=TOL [COL=TOL ...] [--every N]
//
// Every column of WANT needs a tolerance (no silent default); GOT must have
// the same columns in the same order and the same number of rows, or with
// --every N, GOT's rows are compared with every N-th row of WANT.  Angle
// columns whose name contains "azimuth" or "roll" are compared modulo 360
// deg (359.9999 and 0.0001 are 0.0002 apart).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "table_io.h"

int main(int argc, char **argv)
{
  if (argc < 4) {
    std::fprintf(stderr, "usage: csv_compare GOT WANT COL=TOL [COL=TOL ...] [--every N] "
                         "[--extra-ok]\n(--extra-ok: GOT may carry more columns than WANT)\n");
    return 2;
  }
  std::map<std::string, double> tol;
  long every = 1;
  bool extra_ok = false;
  for (int i = 3; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--extra-ok") {
      extra_ok = true;
      continue;
    }
    if (a == "--every" && i + 1 < argc) {
      every = std::atol(argv[++i]);
      continue;
    }
    std::size_t eq = a.find('=');
    if (eq == std::string::npos) {
      std::fprintf(stderr, "csv_compare: '%s' is not COL=TOL\n", a.c_str());
      return 2;
    }
    tol[a.substr(0, eq)] = std::atof(a.c_str() + eq + 1);
  }
  bn::table got, want;
  std::string err;
  if (!bn::read_table(argv[1], got, err) || !bn::read_table(argv[2], want, err)) {
    std::fprintf(stderr, "csv_compare: %s\n", err.c_str());
    return 2;
  }
  // each WANT column's index in GOT (the same order unless --extra-ok)
  std::vector<int> gi;
  for (const std::string &c : want.cols) gi.push_back(got.col(c));
  bool same = got.cols == want.cols;
  bool subset = extra_ok;
  for (int g : gi) subset = subset && g >= 0;
  if (!same && !subset) {
    std::fprintf(stderr, "csv_compare: %s and %s have different columns\n", argv[1], argv[2]);
    return 1;
  }
  const std::size_t n = got.rows.size();
  if (every < 1 || want.rows.size() != (n - 1) * static_cast<std::size_t>(every) + 1) {
    std::fprintf(stderr, "csv_compare: %zu rows in %s, %zu in %s (every %ld)\n", n, argv[1],
                 want.rows.size(), argv[2], every);
    return 1;
  }
  int bad = 0;
  std::printf("%-14s %14s %14s %12s %s\n", "column", "max |diff|", "tolerance", "at t_s", "");
  for (std::size_t c = 0; c < want.cols.size(); ++c) {
    const std::string &name = want.cols[c];
    auto it = tol.find(name);
    if (it == tol.end()) {
      std::fprintf(stderr, "csv_compare: no tolerance given for column %s\n", name.c_str());
      return 2;
    }
    const bool wrap = name.find("azimuth") != std::string::npos || name.find("roll") != std::string::npos;
    double worst = 0.0, at = 0.0;
    for (std::size_t r = 0; r < n; ++r) {
      const std::vector<double> &w = want.rows[r * static_cast<std::size_t>(every)];
      double d = got.rows[r][static_cast<std::size_t>(gi[c])] - w[c];
      if (wrap) d = std::remainder(d, 360.0);
      d = std::fabs(d);
      if (!(d <= worst)) {  // NaN counts as worst
        worst = d;
        at = got.rows[r][0];
      }
    }
    const bool ok = worst <= it->second;
    bad += !ok;
    std::printf("%-14s %14.6g %14.6g %12.3f %s\n", name.c_str(), worst, it->second, at,
                ok ? "ok" : "FAIL");
  }
  std::printf("%s vs %s: %zu rows, %d columns out of tolerance\n", argv[1], argv[2], n, bad);
  return bad ? 1 : 0;
}
