// azimuth_check: the azimuth and the horizontal position of a replay's
// survey listing (formats.md, "Survey listing from a replay") against the
// simulator's truth at each station's time, and the filter's 1-sigma
// against those errors.  Prints one line per station and a summary of
// `name=value` figures; bounds given as `name=value` arguments make it exit
// 1 when a figure is outside them.
//   azimuth_check LISTING TRUTH [BOUND=VALUE ...]
// Bounds (all optional):
//   min_inc_deg      stations below this inclination are left out of the
//                    azimuth figures (azimuth is undefined near vertical); 1
//   azi_rms_max / azi_rms_min  rms azimuth error over the inclined
//                    stations (deg); the minimum checks a physical limit
//                    (what single-position gyrocompassing cannot remove)
//   azi_max_max      largest |azimuth error| (deg)
//   azi_nees_max / azi_nees_min  mean of (error / sigma)^2 (1 dof)
//   td_err_max       horizontal INS position error at the last station (m)
//   major_max        the last station's 1-sigma ellipse semi-major axis (m)
//   minor_max        its semi-minor axis (m)
//   pos_nees_max / pos_nees_min  mean over the stations of the horizontal
//                    NEES with the ellipse (2 dof: expected 2)
//   min_stations     at least this many stations
//   inc_drift_max    |inclination error at the last inclined station minus
//                    that at the first| (deg): a drift of the tilt along the
//                    well (the station inclination's error is printed too)
//   inc_nees_max     mean of (inclination error / sigma)^2 (1 dof)
// The errors are station_errors.h's (the horizontal NEES with the ellipse,
// i.e. the full east-north covariance, not only the two sigmas).  Over
// Monte Carlo runs: station_mc.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bounds.h"
#include "station_errors.h"

int main(int argc, char **argv)
{
  if (argc < 3) {
    std::fprintf(stderr, "usage: azimuth_check LISTING TRUTH [BOUND=VALUE ...]\n");
    return 2;
  }
  bn_test::bounds bound("azimuth_check");
  for (int i = 3; i < argc; ++i) {
    bool ok = true;
    if (!bound.parse(argv[i], ok) || !ok) {
      if (ok) std::fprintf(stderr, "azimuth_check: '%s' is not NAME=NUMBER\n", argv[i]);
      return 2;
    }
  }
  if (!bound.known({"min_inc_deg", "azi_rms_max", "azi_rms_min", "azi_max_max", "azi_nees_max",
                    "azi_nees_min", "td_err_max", "major_max", "minor_max", "pos_nees_max",
                    "pos_nees_min", "min_stations", "inc_drift_max", "inc_nees_max"}))
    return 2;
  const double min_inc = bound.get("min_inc_deg", 1.0);

  std::vector<bn_test::station_error> st;
  std::string err;
  if (!bn_test::read_station_errors(argv[1], argv[2], min_inc, st, err)) {
    std::fprintf(stderr, "azimuth_check: %s\n", err.c_str());
    return 2;
  }
  long n = 0, na = 0;
  double sa2 = 0.0, amax = 0.0, anees = 0.0, pnees = 0.0, ssig = 0.0, inees = 0.0;
  double di_first = 0.0, di_last = 0.0;
  double td_err = 0.0, td_n = 0.0, td_e = 0.0, td_maj = 0.0, td_min = 0.0, td_eazi = 0.0,
         td_nees = 0.0, td_md = 0.0, td_azi_err = 0.0, td_azi_sig = 0.0;
  for (const bn_test::station_error &e : st) {
    ++n;
    pnees += e.nees_h;
    if (e.inclined) {
      if (na == 0) di_first = e.dinc_deg;
      di_last = e.dinc_deg;
      inees += bn_test::nees1(e.dinc_deg, e.sig_inc_deg);
      ++na;
      sa2 += e.dazi_deg * e.dazi_deg;
      amax = std::fmax(amax, std::fabs(e.dazi_deg));
      anees += bn_test::nees1(e.dazi_deg, e.sig_azi_deg);
      ssig += e.sig_azi_deg;
    }
    std::printf("station md %9.2f t %9.1f: dinc %+7.4f sigma %.4f, dazi %+8.4f sigma %.4f deg%s, "
                "horiz err N %+7.3f E %+7.3f m, ellipse %.3f x %.3f m at %5.1f deg, NEES2 %.2f\n",
                e.md_m, e.t_s, e.dinc_deg, e.sig_inc_deg, e.dazi_deg, e.sig_azi_deg,
                e.inclined ? "" : " (vertical)", e.dn_m, e.de_m, e.major_m, e.minor_m,
                e.ell_azi_deg, e.nees_h);
    td_err = std::hypot(e.dn_m, e.de_m);
    td_n = e.dn_m;
    td_e = e.de_m;
    td_maj = e.major_m;
    td_min = e.minor_m;
    td_eazi = e.ell_azi_deg;
    td_nees = e.nees_h;
    td_md = e.md_m;
    td_azi_err = e.dazi_deg;
    td_azi_sig = e.sig_azi_deg;
  }
  if (n == 0) {
    std::fprintf(stderr, "azimuth_check: no stations\n");
    return 1;
  }
  const double azi_rms = na ? std::sqrt(sa2 / na) : 0.0, azi_nees = na ? anees / na : 0.0,
               pos_nees = pnees / n, inc_nees = na ? inees / na : 0.0,
               inc_drift = std::fabs(di_last - di_first);
  std::printf("stations=%ld inclined=%ld azi_rms=%.4f azi_max=%.4f azi_sigma_mean=%.4f "
              "azi_nees=%.3f pos_nees=%.3f\n",
              n, na, azi_rms, amax, na ? ssig / na : 0.0, azi_nees, pos_nees);
  std::printf("td_md=%.2f td_err=%.3f td_err_n=%+.3f td_err_e=%+.3f major=%.3f minor=%.3f "
              "ellipse_azi=%.1f td_nees=%.3f td_azi_err=%+.4f td_azi_sigma=%.4f\n",
              td_md, td_err, td_n, td_e, td_maj, td_min, td_eazi, td_nees, td_azi_err,
              td_azi_sig);
  std::printf("inc_first=%+.4f inc_last=%+.4f inc_drift=%.4f inc_nees=%.3f\n", di_first, di_last,
              inc_drift, inc_nees);
  auto check = [&](const char *name, double v, bool is_max) { bound.check(name, v, is_max); };
  check("azi_rms_max", azi_rms, true);
  check("azi_rms_min", azi_rms, false);
  check("azi_max_max", amax, true);
  check("azi_nees_max", azi_nees, true);
  check("azi_nees_min", azi_nees, false);
  check("td_err_max", td_err, true);
  check("major_max", td_maj, true);
  check("minor_max", td_min, true);
  check("pos_nees_max", pos_nees, true);
  check("pos_nees_min", pos_nees, false);
  check("min_stations", static_cast<double>(n), false);
  check("inc_drift_max", inc_drift, true);
  check("inc_nees_max", inc_nees, true);
  std::printf("%s\n", bound.failed() ? "azimuth_check: FAIL" : "azimuth_check: ok");
  return bound.failed() ? 1 : 0;
}
