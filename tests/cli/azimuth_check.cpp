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
// The horizontal NEES uses the ellipse (semi-axes and orientation), i.e.
// the full east-north covariance, not only the two sigmas.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "table_io.h"

int main(int argc, char **argv)
{
  if (argc < 3) {
    std::fprintf(stderr, "usage: azimuth_check LISTING TRUTH [BOUND=VALUE ...]\n");
    return 2;
  }
  std::map<std::string, double> bound;
  for (int i = 3; i < argc; ++i) {
    std::string a = argv[i];
    std::size_t eq = a.find('=');
    char *end = nullptr;
    double v = eq == std::string::npos ? 0.0 : std::strtod(a.c_str() + eq + 1, &end);
    if (eq == std::string::npos || !end || *end != '\0' || !std::isfinite(v)) {
      std::fprintf(stderr, "azimuth_check: '%s' is not NAME=NUMBER\n", argv[i]);
      return 2;
    }
    bound[a.substr(0, eq)] = v;
  }
  static const char *known[] = {"min_inc_deg", "azi_rms_max", "azi_rms_min", "azi_max_max", "azi_nees_max",
                                "azi_nees_min", "td_err_max", "major_max", "minor_max",
                                "pos_nees_max", "pos_nees_min", "min_stations",
                                "inc_drift_max", "inc_nees_max"};
  for (const auto &b : bound) {
    bool ok = false;
    for (const char *k : known) ok = ok || b.first == k;
    if (!ok) {
      std::fprintf(stderr, "azimuth_check: unknown bound '%s'\n", b.first.c_str());
      return 2;
    }
  }
  const double min_inc = bound.count("min_inc_deg") ? bound["min_inc_deg"] : 1.0;

  bn::table L, T;
  std::string err;
  if (!bn::read_table(argv[1], L, err) || !bn::read_table(argv[2], T, err)) {
    std::fprintf(stderr, "azimuth_check: %s\n", err.c_str());
    return 2;
  }
  const int lt = L.col("t_s"), la = L.col("azi_deg"), lsa = L.col("sigma_azi_deg"),
            lb = L.col("bit"), lin = L.col("ins_north_m"), lie = L.col("ins_east_m"),
            lma = L.col("ellipse_major_m"), lmi = L.col("ellipse_minor_m"),
            lea = L.col("ellipse_azi_deg"), lmd = L.col("md_m"), linc = L.col("inc_deg"),
            lsi = L.col("sigma_inc_deg");
  const int tt = T.col("t_s"), tinc = T.col("inc_deg"), taz = T.col("azi_deg"),
            tn = T.col("north_m"), te = T.col("east_m");
  if (lt < 0 || la < 0 || lsa < 0 || lin < 0 || lie < 0 || lma < 0 || lmi < 0 || lea < 0 ||
      lmd < 0 || linc < 0 || lsi < 0 || tt < 0 || tinc < 0 || taz < 0 || tn < 0 || te < 0 || T.rows.empty()) {
    std::fprintf(stderr, "azimuth_check: missing columns or rows\n");
    return 2;
  }
  auto at = [](const std::vector<double> &v, int c) { return v[static_cast<std::size_t>(c)]; };
  const double d2r = 3.14159265358979323846 / 180.0;
  long n = 0, na = 0;
  double sa2 = 0.0, amax = 0.0, anees = 0.0, pnees = 0.0, ssig = 0.0, inees = 0.0;
  double di_first = 0.0, di_last = 0.0;
  double td_err = 0.0, td_n = 0.0, td_e = 0.0, td_maj = 0.0, td_min = 0.0, td_eazi = 0.0,
         td_nees = 0.0, td_md = 0.0, td_azi_err = 0.0, td_azi_sig = 0.0;
  std::size_t k = 0;  // truth rows and stations are both in time order
  for (std::size_t r = 0; r < L.rows.size(); ++r) {
    const std::vector<double> &s = L.rows[r];
    if (lb >= 0 && at(s, lb) > 0) continue;  // the bit projection
    const double t = at(s, lt);
    while (k + 1 < T.rows.size() &&
           std::fabs(at(T.rows[k + 1], tt) - t) <= std::fabs(at(T.rows[k], tt) - t))
      ++k;
    const std::vector<double> &w = T.rows[k];
    ++n;
    // horizontal INS error against the truth, and its NEES with the ellipse
    const double dn = at(s, lin) - at(w, tn), de = at(s, lie) - at(w, te);
    const double ea = at(s, lea) * d2r, a = at(s, lma), b = at(s, lmi);
    const double along = dn * std::cos(ea) + de * std::sin(ea);   // major axis
    const double across = -dn * std::sin(ea) + de * std::cos(ea);
    const double nees2 = (a > 0.0 && b > 0.0) ? along * along / (a * a) + across * across / (b * b)
                                              : HUGE_VAL;
    pnees += nees2;
    double da = 0.0, sg = at(s, lsa), si = at(s, lsi);
    const double di = at(s, linc) - at(w, tinc);
    const bool inclined = at(w, tinc) > min_inc;
    if (inclined) {
      if (na == 0) di_first = di;
      di_last = di;
      inees += si > 0.0 ? (di / si) * (di / si) : HUGE_VAL;
      da = std::remainder(at(s, la) - at(w, taz), 360.0);
      ++na;
      sa2 += da * da;
      amax = std::fmax(amax, std::fabs(da));
      anees += sg > 0.0 ? (da / sg) * (da / sg) : HUGE_VAL;
      ssig += sg;
    }
    std::printf("station md %9.2f t %9.1f: dinc %+7.4f sigma %.4f, dazi %+8.4f sigma %.4f deg%s, "
                "horiz err N %+7.3f E %+7.3f m, ellipse %.3f x %.3f m at %5.1f deg, NEES2 %.2f\n",
                at(s, lmd), t, di, si, da, sg, inclined ? "" : " (vertical)", dn, de, a, b,
                at(s, lea), nees2);
    td_err = std::hypot(dn, de);
    td_n = dn;
    td_e = de;
    td_maj = a;
    td_min = b;
    td_eazi = at(s, lea);
    td_nees = nees2;
    td_md = at(s, lmd);
    td_azi_err = da;
    td_azi_sig = sg;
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
  int bad = 0;
  auto check = [&](const char *name, double v, bool is_max) {
    if (!bound.count(name)) return;
    const double lim = bound[name];
    const bool ok = is_max ? v <= lim : v >= lim;
    if (!ok) {
      std::printf("FAIL %s: %.4g %s %.4g\n", name, v, is_max ? ">" : "<", lim);
      ++bad;
    }
  };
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
  std::printf("%s\n", bad ? "azimuth_check: FAIL" : "azimuth_check: ok");
  return bad ? 1 : 0;
}
