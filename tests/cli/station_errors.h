// station_errors.h: a replay's survey listing (docs/formats.md, "Survey
// listing from a replay") against the simulator's truth at each station's
// time: the errors of inclination, azimuth, the horizontal INS position and
// the INS TVD, with the filter's 1-sigma of each.  Shared by azimuth_check
// (one run) and station_mc (Monte Carlo runs).  Header-only; the bit
// projection rows of the listing are left out.
//
// Frames: the listing's ins_north/east/tvd are the start's tangent plane
// (TVD = -up), the truth's north_m/east_m/up_m the same plane, so the errors
// need no conversion.  The horizontal NEES uses the 1-sigma ellipse
// (semi-axes and orientation), i.e. the full east-north covariance:
//   nees_h = along^2 / a^2 + across^2 / b^2  (2 dof), along the major axis
// at ellipse_azi_deg clockwise from north.
#ifndef BN_TESTS_STATION_ERRORS_H
#define BN_TESTS_STATION_ERRORS_H

#include <cmath>
#include <string>
#include <vector>

#include "table_io.h"

namespace bn_test {

struct station_error {
  double md_m = 0.0, t_s = 0.0;   // the listing's measured depth and time
  double truth_md_m = 0.0;        // the truth's measured depth at that time
  bool inclined = false;          // the true inclination above min_inc_deg
  double dinc_deg = 0.0, sig_inc_deg = 0.0;
  double dazi_deg = 0.0, sig_azi_deg = 0.0;  // zero on a vertical station
  double dn_m = 0.0, de_m = 0.0;             // INS minus truth
  double major_m = 0.0, minor_m = 0.0, ell_azi_deg = 0.0, nees_h = 0.0;
  double dtvd_m = 0.0, sig_tvd_m = 0.0;
};

// (error / sigma)^2, infinite when the sigma is not positive
inline double nees1(double e, double s) { return s > 0.0 ? (e / s) * (e / s) : HUGE_VAL; }

// Reads LISTING and TRUTH and fills out, one entry per station in time
// order.  False with err set ("file:line: reason" or the missing column).
inline bool read_station_errors(const std::string &listing, const std::string &truth,
                                double min_inc_deg, std::vector<station_error> &out,
                                std::string &err)
{
  bn::table L, T;
  if (!bn::read_table(listing, L, err) || !bn::read_table(truth, T, err)) return false;
  const int lt = L.col("t_s"), la = L.col("azi_deg"), lsa = L.col("sigma_azi_deg"),
            lb = L.col("bit"), lin = L.col("ins_north_m"), lie = L.col("ins_east_m"),
            lma = L.col("ellipse_major_m"), lmi = L.col("ellipse_minor_m"),
            lea = L.col("ellipse_azi_deg"), lmd = L.col("md_m"), linc = L.col("inc_deg"),
            lsi = L.col("sigma_inc_deg"), ltv = L.col("ins_tvd_m"), lst = L.col("sigma_tvd_m");
  const int tt = T.col("t_s"), tinc = T.col("inc_deg"), taz = T.col("azi_deg"),
            tn = T.col("north_m"), te = T.col("east_m"), tu = T.col("up_m"), tmd = T.col("md_m");
  if (lt < 0 || la < 0 || lsa < 0 || lin < 0 || lie < 0 || lma < 0 || lmi < 0 || lea < 0 ||
      lmd < 0 || linc < 0 || lsi < 0 || ltv < 0 || lst < 0) {
    err = listing + ": not a survey listing with sigmas and the INS position";
    return false;
  }
  if (tt < 0 || tinc < 0 || taz < 0 || tn < 0 || te < 0 || tu < 0 || tmd < 0 || T.rows.empty()) {
    err = truth + ": not a simulator truth with the well's angles (or no rows)";
    return false;
  }
  auto at = [](const std::vector<double> &v, int c) { return v[static_cast<std::size_t>(c)]; };
  const double d2r = 3.14159265358979323846 / 180.0;
  out.clear();
  std::size_t k = 0;  // truth rows and stations are both in time order
  for (const std::vector<double> &s : L.rows) {
    if (lb >= 0 && at(s, lb) > 0) continue;  // the bit projection
    station_error e;
    e.t_s = at(s, lt);
    while (k + 1 < T.rows.size() &&
           std::fabs(at(T.rows[k + 1], tt) - e.t_s) <= std::fabs(at(T.rows[k], tt) - e.t_s))
      ++k;
    const std::vector<double> &w = T.rows[k];
    e.md_m = at(s, lmd);
    e.truth_md_m = at(w, tmd);
    e.dn_m = at(s, lin) - at(w, tn);
    e.de_m = at(s, lie) - at(w, te);
    e.major_m = at(s, lma);
    e.minor_m = at(s, lmi);
    e.ell_azi_deg = at(s, lea);
    const double ea = e.ell_azi_deg * d2r;
    const double along = e.dn_m * std::cos(ea) + e.de_m * std::sin(ea);
    const double across = -e.dn_m * std::sin(ea) + e.de_m * std::cos(ea);
    e.nees_h = nees1(along, e.major_m) + nees1(across, e.minor_m);
    e.dinc_deg = at(s, linc) - at(w, tinc);
    e.sig_inc_deg = at(s, lsi);
    e.inclined = at(w, tinc) > min_inc_deg;
    if (e.inclined) {
      e.dazi_deg = std::remainder(at(s, la) - at(w, taz), 360.0);
      e.sig_azi_deg = at(s, lsa);
    }
    e.dtvd_m = at(s, ltv) + at(w, tu);  // INS TVD minus the true -up
    e.sig_tvd_m = at(s, lst);
    out.push_back(e);
  }
  return true;
}

}  // namespace bn_test
#endif  // BN_TESTS_STATION_ERRORS_H
