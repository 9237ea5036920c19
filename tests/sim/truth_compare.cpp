// truth_compare: compares a navigated trajectory CSV (borenav replay) with
// the simulator's truth CSV (borenav simulate --truth) on the columns given,
// found by name in both (the truth has more columns than the trajectory).
//
//   truth_compare NAV TRUTH COL=TOL [COL=TOL ...]
//
// Rows are matched by t_s (equal to 1e-6 s, the printed resolution); every
// NAV row must have a TRUTH row.  Prints each column's largest
// difference and where; exits 0 only when all are within tolerance.
// (Angles named *azi*, *roll* or *gtf* wrap at 360 deg.)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "table_io.h"

int main(int argc, char **argv)
{
  if (argc < 4) {
    std::fprintf(stderr, "usage: truth_compare NAV TRUTH COL=TOL [COL=TOL ...]\n");
    return 2;
  }
  bn::table nav, tru;
  std::string err;
  if (!bn::read_table(argv[1], nav, err) || !bn::read_table(argv[2], tru, err)) {
    std::fprintf(stderr, "truth_compare: %s\n", err.c_str());
    return 2;
  }
  int tn = nav.col("t_s"), tt = tru.col("t_s");
  if (tn < 0 || tt < 0 || nav.rows.empty()) {
    std::fprintf(stderr, "truth_compare: both tables need t_s and rows\n");
    return 2;
  }
  int bad = 0;
  std::printf("%-14s %14s %14s %12s\n", "column", "max |diff|", "tolerance", "at t_s");
  for (int i = 3; i < argc; ++i) {
    std::string a = argv[i];
    std::size_t eq = a.find('=');
    if (eq == std::string::npos) {
      std::fprintf(stderr, "truth_compare: '%s' is not COL=TOL\n", a.c_str());
      return 2;
    }
    std::string name = a.substr(0, eq);
    double tol = std::atof(a.c_str() + eq + 1);
    int cn = nav.col(name), ct = tru.col(name);
    if (cn < 0 || ct < 0) {
      std::fprintf(stderr, "truth_compare: column %s missing\n", name.c_str());
      return 2;
    }
    const bool wrap = name.find("azi") != std::string::npos ||
                      name.find("roll") != std::string::npos ||
                      name.find("gtf") != std::string::npos;
    double worst = 0, at = 0;
    std::size_t j = 0;
    for (const std::vector<double> &r : nav.rows) {
      while (j < tru.rows.size() && tru.rows[j][tt] < r[tn] - 1e-6) ++j;
      if (j == tru.rows.size() || std::fabs(tru.rows[j][tt] - r[tn]) > 1e-6) {
        std::fprintf(stderr, "truth_compare: no truth row at t_s = %.6f\n", r[tn]);
        return 1;
      }
      double d = r[cn] - tru.rows[j][ct];
      if (wrap) d = std::remainder(d, 360.0);
      d = std::fabs(d);
      if (!(d <= worst)) worst = d, at = r[tn];
    }
    bool ok = worst <= tol;
    bad += !ok;
    std::printf("%-14s %14.6g %14.6g %12.3f %s\n", name.c_str(), worst, tol, at,
                ok ? "ok" : "FAIL");
  }
  std::printf("%s vs %s: %zu rows, %d columns out of tolerance\n", argv[1], argv[2],
              nav.rows.size(), bad);
  return bad ? 1 : 0;
}
