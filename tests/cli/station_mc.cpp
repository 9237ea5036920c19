// station_mc: the survey stations' consistency over Monte Carlo runs (the
// same scenario simulated with different seeds and replayed alike).  For
// each station and each quantity q, the normalised estimation error squared
//   inc: (dinc / sigma_inc)^2          1 dof (every station)
//   azi: (dazi / sigma_azi)^2          1 dof (the inclined stations)
//   hor: the horizontal NEES with the 1-sigma ellipse, 2 dof
//   tvd: (dtvd / sigma_tvd)^2          1 dof, the INS TVD
// (station_errors.h), averaged over the N runs: the ANEES of that station.
// A consistent filter's ANEES times N is chi-square with N dof (its NEES
// dof each), so at 95 % it lies in [chi2(N dof, 0.025), chi2(N dof, 0.975)]
// / N (tests/common/chi2.h) on 95 % of the stations: the Monte Carlo test
// of Bar-Shalom, Li and Kirubarajan (2001), sec. 5.4.2.  The stations of
// one run are correlated (an azimuth error persists from station to
// station), which is why the band is taken per station across the runs and
// not over one run's stations.  Printed: per station the four ANEES, and
// per quantity the mean ANEES over the stations, the share of stations in
// the band, below it and above it (pessimistic / optimistic), and the
// largest ANEES.
//   station_mc LISTING1 TRUTH1 [LISTING2 TRUTH2 ...] [BOUND=VALUE ...]
// Stations are matched across runs by order; the runs must list the same
// number and their true measured depths agree within md_tol_m (default 1).
// Bounds (optional; exit 1 when one fails), for q in inc, azi, hor, tvd:
//   q_anees_max, q_anees_min   the mean ANEES over the stations
//   q_in_band_min              the share of stations in the band (%)
//   q_above_max, q_below_max   the share above / below it (%)
//   min_inc_deg (default 1), md_tol_m, min_runs
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bounds.h"
#include "chi2.h"
#include "station_errors.h"

namespace {

struct quantity {
  const char *name;
  double dof;
  std::vector<double> sum;  // per station, over the runs
  std::vector<int> runs;    // per station: runs that had it (azi: inclined)
};

double station_nees(const bn_test::station_error &e, int q)
{
  switch (q) {
    case 0: return bn_test::nees1(e.dinc_deg, e.sig_inc_deg);
    case 1: return bn_test::nees1(e.dazi_deg, e.sig_azi_deg);
    case 2: return e.nees_h;
    default: return bn_test::nees1(e.dtvd_m, e.sig_tvd_m);
  }
}

}  // namespace

int main(int argc, char **argv)
{
  std::vector<std::string> files;
  bn_test::bounds bound("station_mc");
  for (int i = 1; i < argc; ++i) {
    bool ok = true;
    if (!bound.parse(argv[i], ok)) files.push_back(argv[i]);
    if (!ok) return 2;
  }
  if (files.size() < 2 || files.size() % 2) {
    std::fprintf(stderr, "usage: station_mc LISTING TRUTH [LISTING TRUTH ...] [BOUND=VALUE ...]\n");
    return 2;
  }
  quantity qs[4] = {{"inc", 1.0, {}, {}}, {"azi", 1.0, {}, {}}, {"hor", 2.0, {}, {}},
                    {"tvd", 1.0, {}, {}}};
  std::vector<std::string> names = {"min_inc_deg", "md_tol_m", "min_runs"};
  for (const quantity &q : qs)
    for (const char *s : {"_anees_max", "_anees_min", "_in_band_min", "_above_max", "_below_max"})
      names.push_back(std::string(q.name) + s);
  if (!bound.known(names)) return 2;
  const double min_inc = bound.get("min_inc_deg", 1.0), md_tol = bound.get("md_tol_m", 1.0);
  const int runs = static_cast<int>(files.size() / 2);

  std::vector<double> md0;  // the first run's true MD per station
  for (int r = 0; r < runs; ++r) {
    std::vector<bn_test::station_error> st;
    std::string err;
    const std::string &lf = files[2 * static_cast<std::size_t>(r)];
    if (!bn_test::read_station_errors(lf, files[2 * static_cast<std::size_t>(r) + 1], min_inc, st,
                                      err)) {
      std::fprintf(stderr, "station_mc: %s\n", err.c_str());
      return 2;
    }
    if (r == 0) {
      for (const auto &e : st) md0.push_back(e.truth_md_m);
      for (quantity &q : qs) {
        q.sum.assign(st.size(), 0.0);
        q.runs.assign(st.size(), 0);
      }
    }
    if (st.size() != md0.size()) {
      std::fprintf(stderr, "station_mc: %s: %zu stations, the first run has %zu\n", lf.c_str(),
                   st.size(), md0.size());
      return 2;
    }
    for (std::size_t k = 0; k < st.size(); ++k) {
      if (std::fabs(st[k].truth_md_m - md0[k]) > md_tol) {
        std::fprintf(stderr, "station_mc: %s: station %zu is at MD %.2f m, the first run's at %.2f m\n",
                     lf.c_str(), k + 1, st[k].truth_md_m, md0[k]);
        return 2;
      }
      for (int q = 0; q < 4; ++q) {
        if (q == 1 && !st[k].inclined) continue;
        qs[q].sum[k] += station_nees(st[k], q);
        ++qs[q].runs[k];
      }
    }
  }

  std::printf("station_mc: %d runs, %zu stations; per station the ANEES (mean over the runs) of "
              "inc, azi (inclined in every run), hor (2 dof), tvd\n",
              runs, md0.size());
  for (std::size_t k = 0; k < md0.size(); ++k) {
    std::printf("station %3zu md %8.2f:", k + 1, md0[k]);
    for (const quantity &q : qs) {
      if (q.runs[k] == runs)
        std::printf(" %s %7.3f", q.name, q.sum[k] / runs);
      else
        std::printf(" %s       -", q.name);
    }
    std::printf("\n");
  }
  auto check = [&](const std::string &name, double v, bool is_max) { bound.check(name, v, is_max); };
  for (const quantity &q : qs) {
    const double lo = chi2_quantile(runs * q.dof, 0.025) / runs,
                 hi = chi2_quantile(runs * q.dof, 0.975) / runs;
    int n = 0, in = 0, above = 0, below = 0;
    double sum = 0.0, mx = 0.0, md_mx = 0.0;
    for (std::size_t k = 0; k < md0.size(); ++k) {
      if (q.runs[k] != runs) continue;
      const double a = q.sum[k] / runs;
      ++n;
      sum += a;
      if (a > hi)
        ++above;
      else if (a < lo)
        ++below;
      else
        ++in;
      if (a > mx) {
        mx = a;
        md_mx = md0[k];
      }
    }
    const double pct = n ? 100.0 / n : 0.0;
    std::printf("%s: stations=%d dof=%g band=[%.3f,%.3f] anees=%.3f in_band=%.1f%% above=%.1f%% "
                "below=%.1f%% max=%.3f at md %.2f\n",
                q.name, n, q.dof, lo, hi, n ? sum / n : 0.0, in * pct, above * pct, below * pct,
                mx, md_mx);
    const std::string p = q.name;
    check(p + "_anees_max", n ? sum / n : 0.0, true);
    check(p + "_anees_min", n ? sum / n : 0.0, false);
    check(p + "_in_band_min", in * pct, false);
    check(p + "_above_max", above * pct, true);
    check(p + "_below_max", below * pct, true);
  }
  check("min_runs", runs, false);
  std::printf("%s\n", bound.failed() ? "station_mc: FAIL" : "station_mc: ok");
  return bound.failed() ? 1 : 0;
}
