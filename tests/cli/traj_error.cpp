// traj_error: horizontal, vertical and azimuth errors of a trajectory CSV
// against a truth CSV with the same rows (matched by t_s), and bounds on
// them.  Prints the errors; exit 1 when a bound is broken.
//   traj_error TRAJ TRUTH MAX_H_M END_H_M [MIN_END_H_M]
//   traj_error TRAJ TRUTH [NAME<=V|NAME>=V ...]
// MIN_END_H_M: the end error must be at least this (a scenario-is-hard check).
// Named bounds (the sensor-stream tests): NAME is max_h, end_h (horizontal,
// m), max_up, end_up (m), max_az (deg) or max_az_z (the largest |azimuth
// error| / sigma_azimuth_deg over the rows: the 1-sigma's honesty, for a
// trajectory with that column); in that form at least half of the rows must
// match the truth's times, and the sigma check is reported, not asserted.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "table_io.h"

int main(int argc, char **argv)
{
  const bool named = argc == 3 || (argc > 3 && std::string(argv[3]).find_first_of("<>") != std::string::npos);
  if (argc < (named ? 3 : 5)) {
    std::fprintf(stderr, "usage: traj_error TRAJ TRUTH MAX_H_M END_H_M [MIN_END_H_M]\n"
                         "       traj_error TRAJ TRUTH [NAME<=V|NAME>=V ...]\n");
    return 2;
  }
  bn::table a, t;
  std::string err;
  if (!bn::read_table(argv[1], a, err) || !bn::read_table(argv[2], t, err)) {
    std::fprintf(stderr, "traj_error: %s\n", err.c_str());
    return 2;
  }
  int ae = a.col("east_m"), an = a.col("north_m"), au = a.col("up_m"), aa = a.col("azimuth_deg");
  int te = t.col("east_m"), tn = t.col("north_m"), tu = t.col("up_m"), ta = t.col("azimuth_deg");
  int at = a.col("t_s"), tt = t.col("t_s"), asz = a.col("sigma_azimuth_deg");
  if (ae < 0 || an < 0 || te < 0 || tn < 0 || at < 0 || tt < 0 || a.rows.empty()) {
    std::fprintf(stderr, "traj_error: missing columns or rows\n");
    return 2;
  }
  double mh = 0, mn = 0, me = 0, mu = 0, maz = 0, eh = 0, en = 0, ee = 0, eu = 0, mz = 0;
  std::size_t j = 0, matched = 0;
  for (const auto &r : a.rows) {
    double ts = r[static_cast<std::size_t>(at)];
    while (j + 1 < t.rows.size() && t.rows[j][static_cast<std::size_t>(tt)] < ts - 1e-6) ++j;
    const auto &w = t.rows[j];
    if (std::fabs(w[static_cast<std::size_t>(tt)] - ts) > 1e-6) continue;
    ++matched;
    double dn = r[static_cast<std::size_t>(an)] - w[static_cast<std::size_t>(tn)];
    double de = r[static_cast<std::size_t>(ae)] - w[static_cast<std::size_t>(te)];
    double du = r[static_cast<std::size_t>(au)] - w[static_cast<std::size_t>(tu)];
    double da = std::remainder(r[static_cast<std::size_t>(aa)] - w[static_cast<std::size_t>(ta)], 360.0);
    mh = std::fmax(mh, std::hypot(dn, de));
    mn = std::fmax(mn, std::fabs(dn));
    me = std::fmax(me, std::fabs(de));
    mu = std::fmax(mu, std::fabs(du));
    maz = std::fmax(maz, std::fabs(da));
    if (asz >= 0) {
      const double sz = r[static_cast<std::size_t>(asz)];
      mz = (sz > 0.0) ? std::fmax(mz, std::fabs(da) / sz) : HUGE_VAL;
    }
    eh = std::hypot(dn, de);
    en = dn;
    ee = de;
    eu = std::fabs(du);
  }
  // every 1-sigma column (when the filter ran) finite and positive: the
  // covariance neither collapsed nor blew up
  long bad_sigma = 0, n_sigma = 0;
  for (std::size_t c = 0; c < a.cols.size(); ++c) {
    if (a.cols[c].rfind("sigma_", 0) != 0) continue;
    for (const auto &r : a.rows) {
      ++n_sigma;
      if (!(std::isfinite(r[c]) && r[c] > 0.0)) ++bad_sigma;
    }
  }
  if (n_sigma) std::printf("sigma cells: %ld, not finite or not positive: %ld\n", n_sigma, bad_sigma);
  std::printf("max |north| %.2f m, |east| %.2f m, horizontal %.2f m, |up| %.3f m, |azimuth| %.3f deg; "
              "end north %.2f m, east %.2f m, horizontal %.2f m\n", mn, me, mh, mu, maz, en, ee, eh);
  if (named) {
    std::printf("rows matched %zu of %zu: max_h %.3f m, end_h %.3f m, max_up %.3f m, end_up %.3f m, "
                "max_az %.4f deg", matched, a.rows.size(), mh, eh, mu, eu, maz);
    if (asz >= 0) std::printf(", max_az_z %.3f", mz);
    std::printf("\n");
    if (matched * 2 < a.rows.size()) {
      std::fprintf(stderr, "traj_error: fewer than half of the rows matched the truth's times\n");
      return 2;
    }
    std::map<std::string, double> e = {
        {"max_h", mh}, {"end_h", eh}, {"max_up", mu}, {"end_up", eu}, {"max_az", maz}};
    if (asz >= 0) e["max_az_z"] = mz;
    // the sigma count is printed above; these bounds are on the errors only
    // (the tests also bound runs with a guard action off)
    int bad = 0;
    for (int i = 3; i < argc; ++i) {
      const std::string b = argv[i];
      const std::size_t p = b.find_first_of("<>");
      if (p == std::string::npos || p + 2 > b.size() || b[p + 1] != '=' || !e.count(b.substr(0, p))) {
        std::fprintf(stderr, "traj_error: bad bound '%s'\n", b.c_str());
        return 2;
      }
      const double v = std::strtod(b.c_str() + p + 2, nullptr), got = e.at(b.substr(0, p));
      const bool ok = b[p] == '<' ? got <= v : got >= v;
      std::printf("%s %s (got %.4g)\n", ok ? "ok  " : "FAIL", b.c_str(), got);
      bad += !ok;
    }
    return bad ? 1 : 0;
  }
  const double max_h = std::atof(argv[3]), end_h = std::atof(argv[4]);
  const double min_end = argc > 5 ? std::atof(argv[5]) : 0.0;
  bool ok = mh <= max_h && eh <= end_h && eh >= min_end && bad_sigma == 0;
  std::printf("bounds: max horizontal <= %g m, end horizontal in [%g, %g] m: %s\n", max_h, min_end,
              end_h, ok ? "ok" : "FAIL");
  return ok ? 0 : 1;
}
