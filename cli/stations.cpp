// stations.cpp: see stations.h.
#include "stations.h"

#include <cmath>
#include <cstring>

#include "borenav/bn_math.h"
#include "table_io.h"

namespace bn {

namespace {
const double kR2D = 180.0 / 3.14159265358979323846, kD2R = 3.14159265358979323846 / 180.0;
}

station_builder::station_builder(const bn_survey_tool &tool, const tie_on &tie, double lat0_rad,
                                 double h0_m)
    : tool_(tool), tie_(tie), lat0_(lat0_rad)
{
  (void)h0_m;  // part of the interface; the stations do not need the start height
  std::memset(&snap_, 0, sizeof snap_);
}

void station_builder::take_oldest()
{
  const sums &o = recent_.front();
  for (int i = 0; i < 3; ++i) {
    fs_[i] += o.f[i];
    ws_[i] += o.w[i];
    ins_last_[i] = o.ins[i];
  }
  ts_ += o.dt;
  t_last_ = o.t;
  snap_ = o.nav;
  recent_.pop_front();
}

void station_builder::epoch(double t, bool stationary, const bn_nav &nav, double md,
                            double ins[3], const double fsum[3], const double wsum[3], double dt)
{
  if (stationary) {
    if (!in_) {
      in_ = true;
      n_in_ = 0;
      ts_ = 0;
      for (int i = 0; i < 3; ++i) fs_[i] = ws_[i] = 0;
      recent_.clear();
      md_last_ = md;  // the station's depth: where the pipe stopped
    }
    ++n_in_;
    recent_.emplace_back();  // in place: a bn_nav is 27 kB, copied once
    sums &e = recent_.back();
    for (int i = 0; i < 3; ++i) {
      e.f[i] = fsum[i];
      e.w[i] = wsum[i];
      e.ins[i] = ins[i];
    }
    e.dt = dt;
    e.t = t;
    e.nav = nav;
    while (recent_.size() > 1 && recent_.front().t < t - lag_s) take_oldest();  // surely stationary
  } else if (in_) {
    in_ = false;
    if (ts_ == 0.0 && !recent_.empty()) take_oldest();  // shorter than lag_s
    if (n_in_ >= min_epochs && ts_ > 0.0) close(snap_);
  }
}

void station_builder::station_now(double t, const bn_nav &nav, double md, double ins[3],
                                  const double f_mean[3], const double w_mean[3])
{
  t_last_ = t;
  md_last_ = md;
  for (int i = 0; i < 3; ++i) {
    ins_last_[i] = ins[i];
    fs_[i] = f_mean[i];
    ws_[i] = w_mean[i];
  }
  ts_ = 1.0;
  close(nav);
}

static void angles_of(const bn_survey_tool &tool, const double C[3][3], double &inc, double &azi,
                      double &gtf)
{
  bn_real Cr[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Cr[i][j] = static_cast<bn_real>(C[i][j]);
  bn_survey_angles a;
  bn_survey_angles_from_dcm(&tool, Cr, &a);
  inc = static_cast<double>(a.inc_rad);
  azi = static_cast<double>(a.azi_rad);
  gtf = static_cast<double>(a.gtf_rad);
}

// The heading error's second order in the horizontal covariance (stations.h,
// "The ellipse and a large heading error").  sig2 = P_UU (rad^2), J =
// P_(EN),U / sig2 (m/rad) the position's linear response to the heading
// error, d = |J| the horizontal distance from the point the error turns the
// solution about, j = J / |J|, e its perpendicular.  A heading error psi ~
// N(0, sig2) moves that point by (cos psi - 1) d e + sin psi d j, whose
// second moments are d^2 E[(1 - cos psi)^2] = d^2 (b / 2 - 2 a) along e and
// d^2 E[sin^2 psi] = -d^2 b / 2 along j, with a = expm1(-sig2 / 2), b =
// expm1(-2 sig2); the filter's linear P holds d^2 sig2 along j, so
//   P_EN += d^2 ((b / 2 - 2 a) e e^T - (b / 2 + sig2) j j^T).
// The subtraction stays below what P holds along j (d^2 sig2, by
// Cauchy-Schwarz on P), so P_EN stays positive definite.
static void heading_second_order(const bn_nav &nav, double &pEE, double &pNN, double &pEN)
{
  const double sig2 = static_cast<double>(nav.ekf.P[BN_EKF_ATT + 2][BN_EKF_ATT + 2]);
  if (!(sig2 > 0.0)) return;
  const double jE = static_cast<double>(nav.ekf.P[BN_EKF_POS][BN_EKF_ATT + 2]) / sig2,
               jN = static_cast<double>(nav.ekf.P[BN_EKF_POS + 1][BN_EKF_ATT + 2]) / sig2;
  const double d2 = jE * jE + jN * jN;
  if (!(d2 > 0.0)) return;
  const double a = std::expm1(-0.5 * sig2), b = std::expm1(-2.0 * sig2);
  const double m_e = d2 * (0.5 * b - 2.0 * a), m_j = -d2 * (0.5 * b + sig2);  // m_j <= 0
  const double uE = jE * jE / d2, uN = jN * jN / d2, uEN = jE * jN / d2;  // j j^T; e e^T = I - j j^T
  pEE += m_e * (1.0 - uE) + m_j * uE;
  pNN += m_e * (1.0 - uN) + m_j * uN;
  pEN += -m_e * uEN + m_j * uEN;
}

void station_builder::close(const bn_nav &nav)
{
  survey_station s;
  std::memset(&s, 0, sizeof s);
  bn_real q[4], Cr[3][3];
  bn_nav_state_attitude(&nav.mech.x, q);
  bn_q_to_dcm(q, Cr);
  double C[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[i][j] = static_cast<double>(Cr[i][j]);
  double inc, azi, gtf;
  angles_of(tool_, C, inc, azi, gtf);
  s.t_s = t_last_;
  s.md_m = md_last_;
  s.inc_deg = inc * kR2D;
  s.azi_deg = azi * kR2D;
  s.gtf_deg = gtf * kR2D;
  // 1-sigma of inclination and azimuth: J P_phi J^T with C_true = (I +
  // [phi x]) C_est.  The tool axis in l is t = C z_t (bn_survey.c), inc =
  // atan2(h, -t_U) with h = |t_EN|, azi = atan2(t_E, t_N); phi moves t by
  // phi x t = -[t x] phi, so J = g^T (-[t x]) with the gradients
  //   g_inc = (-t_U t_E / h, -t_U t_N / h, h) / (h^2 + t_U^2)
  //   g_azi = (t_N, -t_E, 0) / h^2
  // in double (a finite difference through the float angles lost 3 % of
  // the float build's sigma: tests/unit/test_station_sigma.cpp).
  {
    double t[3];
    for (int a = 0; a < 3; ++a) {
      t[a] = 0.0;
      for (int b = 0; b < 3; ++b) t[a] += C[a][b] * static_cast<double>(tool_.C_t2b[b][2]);
    }
    const double h = std::hypot(t[0], t[1]), n2 = h * h + t[2] * t[2];
    double g[2][3] = {{0, 0, 0}, {0, 0, 0}};
    if (h > 0.0) {
      g[0][0] = -t[2] * t[0] / h / n2;
      g[0][1] = -t[2] * t[1] / h / n2;
      g[1][0] = t[1] / (h * h);
      g[1][1] = -t[0] / (h * h);
    }
    g[0][2] = h / n2;
    // -[t x] = [[0, t_U, -t_N], [-t_U, 0, t_E], [t_N, -t_E, 0]]
    const double mt[3][3] = {{0, t[2], -t[1]}, {-t[2], 0, t[0]}, {t[1], -t[0], 0}};
    double J[2][3];
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 3; ++j) J[r][j] = g[r][0] * mt[0][j] + g[r][1] * mt[1][j] + g[r][2] * mt[2][j];
    double v[2] = {0, 0};
    for (int r = 0; r < 2; ++r)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          v[r] += J[r][a] * static_cast<double>(nav.ekf.P[BN_EKF_ATT + a][BN_EKF_ATT + b]) * J[r][b];
    // exactly vertical (h = 0) the gradient is undefined: inc is then |phi_EN|
    // itself, whose mean square is P_EE + P_NN
    if (!(h > 0.0))
      v[0] = static_cast<double>(nav.ekf.P[BN_EKF_ATT][BN_EKF_ATT]) +
             static_cast<double>(nav.ekf.P[BN_EKF_ATT + 1][BN_EKF_ATT + 1]);
    s.s_inc_deg = std::sqrt(std::fmax(v[0], 0.0)) * kR2D;
    s.s_azi_deg = std::sqrt(std::fmax(v[1], 0.0)) * kR2D;
  }
  double pEE = static_cast<double>(nav.ekf.P[BN_EKF_POS][BN_EKF_POS]);
  double pNN = static_cast<double>(nav.ekf.P[BN_EKF_POS + 1][BN_EKF_POS + 1]);
  double pEN = static_cast<double>(nav.ekf.P[BN_EKF_POS][BN_EKF_POS + 1]);
  heading_second_order(nav, pEE, pNN, pEN);
  s.s_east_m = std::sqrt(std::fmax(pEE, 0.0));
  s.s_north_m = std::sqrt(std::fmax(pNN, 0.0));
  s.s_tvd_m = std::sqrt(std::fmax(static_cast<double>(nav.ekf.P[BN_EKF_POS + 2][BN_EKF_POS + 2]), 0.0));
  {
    // eigen of [[pNN, pEN], [pEN, pEE]] in (north, east): the major axis'
    // azimuth from north
    double tr = pNN + pEE, det = pNN * pEE - pEN * pEN;
    double disc = std::sqrt(std::fmax(0.25 * tr * tr - det, 0.0));
    double l1 = 0.5 * tr + disc, l2 = 0.5 * tr - disc;
    s.ell_major_m = std::sqrt(std::fmax(l1, 0.0));
    s.ell_minor_m = std::sqrt(std::fmax(l2, 0.0));
    double th = 0.5 * std::atan2(2.0 * pEN, pNN - pEE);  // from north toward east
    double az = th * kR2D;
    if (az < 0) az += 180.0;
    s.ell_azi_deg = az;
  }
  {
    bn_real f[3], w[3];
    for (int i = 0; i < 3; ++i) {
      f[i] = static_cast<bn_real>(fs_[i] / ts_);
      w[i] = static_cast<bn_real>(ws_[i] / ts_);
    }
    bn_survey_qc qc;
    bn_survey_qc_check(nullptr, bn_earth_wgs84(), static_cast<bn_real>(lat0_),
                       static_cast<bn_real>(nav.mech.x.h_m), f, w, &qc);
    s.g_meas_mps2 = static_cast<double>(qc.g_meas_mps2);
    s.dg_mps2 = static_cast<double>(qc.dg_mps2);
    s.w_meas_dph = static_cast<double>(qc.w_meas_rps) * kR2D * 3600.0;
    s.dw_dph = static_cast<double>(qc.dw_rps) * kR2D * 3600.0;
    s.qc_fail = static_cast<double>(qc.fail);
  }
  s.ins_east_m = ins_last_[0];
  s.ins_north_m = ins_last_[1];
  s.ins_tvd_m = -ins_last_[2];
  // the second position of an indexed station replaces the first (the
  // filter has used both by now)
  if (!st_.empty() && std::fabs(s.md_m - st_.back().md_m) < merge_md_m) st_.pop_back();
  // minimum curvature from the previous station, or the tie-on, or (neither)
  // this station at the origin
  bn_survey_station_d prev, cur;
  if (!st_.empty()) {
    const survey_station &p = st_.back();
    prev = {p.md_m, p.inc_deg * kD2R, p.azi_deg * kD2R, p.tvd_m, p.north_m, p.east_m};
  } else if (tie_.given) {
    prev = {tie_.md_m, tie_.inc_deg * kD2R, tie_.azi_deg * kD2R, tie_.tvd_m, tie_.north_m, tie_.east_m};
  } else {
    prev = {s.md_m, inc, azi, 0.0, 0.0, 0.0};
  }
  cur.md_m = s.md_m;
  cur.inc_rad = inc;
  cur.azi_rad = azi;
  bn_survey_course_d c;
  if (cur.md_m < prev.md_m) cur.md_m = prev.md_m;  // a depth that went back: no course
  bn_survey_next_d(&prev, &cur, &c);
  s.tvd_m = cur.tvd_m;
  s.north_m = cur.north_m;
  s.east_m = cur.east_m;
  s.dls_deg30m = c.dls_deg30m;
  st_.push_back(s);
}

void station_builder::finish(double bit_offset_m)
{
  if (st_.empty() || !(bit_offset_m > 0.0)) return;
  // straight projection to the bit along the last station's direction
  survey_station b = st_.back();
  bn_survey_station_d p, c;
  p.md_m = b.md_m;
  p.inc_rad = b.inc_deg * kD2R;
  p.azi_rad = b.azi_deg * kD2R;
  p.tvd_m = b.tvd_m;
  p.north_m = b.north_m;
  p.east_m = b.east_m;
  c.md_m = b.md_m + bit_offset_m;
  c.inc_rad = p.inc_rad;
  c.azi_rad = p.azi_rad;
  bn_survey_course_d crs;
  bn_survey_next_d(&p, &c, &crs);
  b.md_m = c.md_m;
  b.tvd_m = c.tvd_m;
  b.north_m = c.north_m;
  b.east_m = c.east_m;
  b.dls_deg30m = 0.0;
  b.bit = 1.0;
  st_.push_back(b);
}

void write_station_listing(std::FILE *f, const std::vector<survey_station> &st)
{
  table_writer w(f, {{"md_m", 3},          {"inc_deg", 4},       {"azi_deg", 4},
                     {"tvd_m", 3},         {"north_m", 3},       {"east_m", 3},
                     {"dls_deg30m", 3},    {"gtf_deg", 2},       {"t_s", 3},
                     {"g_total_mps2", 5},  {"dg_mps2", 5},       {"w_total_dph", 4},
                     {"dw_dph", 4},        {"qc_fail", 0},       {"sigma_inc_deg", 4},
                     {"sigma_azi_deg", 4}, {"sigma_tvd_m", 3},   {"sigma_north_m", 3},
                     {"sigma_east_m", 3},  {"ellipse_major_m", 3}, {"ellipse_minor_m", 3},
                     {"ellipse_azi_deg", 2}, {"ins_tvd_m", 3},   {"ins_north_m", 3},
                     {"ins_east_m", 3},    {"bit", 0}});
  w.header();
  for (const survey_station &s : st) {
    double v[26] = {s.md_m,        s.inc_deg,     s.azi_deg,   s.tvd_m,      s.north_m,
                    s.east_m,      s.dls_deg30m,  s.gtf_deg,   s.t_s,        s.g_meas_mps2,
                    s.dg_mps2,     s.w_meas_dph,  s.dw_dph,    s.qc_fail,    s.s_inc_deg,
                    s.s_azi_deg,   s.s_tvd_m,     s.s_north_m, s.s_east_m,   s.ell_major_m,
                    s.ell_minor_m, s.ell_azi_deg, s.ins_tvd_m, s.ins_north_m, s.ins_east_m,
                    s.bit};
    w.row(v);
  }
}

static std::string xml_escape(const std::string &s)
{
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

void write_witsml(std::FILE *f, const std::vector<survey_station> &st, const tie_on &tie,
                  const std::string &name)
{
  std::string nm = xml_escape(name);
  std::fprintf(f,
               "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<trajectorys xmlns=\"http://www.witsml.org/schemas/1series\" version=\"1.4.1.1\">\n"
               "  <trajectory uidWell=\"W-1\" uidWellbore=\"B-1\" uid=\"T-1\">\n"
               "    <nameWell>%s</nameWell>\n    <nameWellbore>%s</nameWellbore>\n"
               "    <name>borenav inertial survey</name>\n"
               "    <aziRef>true north</aziRef>\n",
               nm.c_str(), nm.c_str());
  int k = 0;
  auto station = [&](const char *type, double md, double tvd, double inc, double azi, double gtf,
                     double ns, double ew, double dls, bool has_gtf) {
    std::fprintf(f, "    <trajectoryStation uid=\"S-%d\">\n", k++);
    std::fprintf(f, "      <typeTrajStation>%s</typeTrajStation>\n", type);
    std::fprintf(f, "      <md uom=\"m\">%.3f</md>\n      <tvd uom=\"m\">%.3f</tvd>\n", md, tvd);
    std::fprintf(f, "      <incl uom=\"dega\">%.4f</incl>\n      <azi uom=\"dega\">%.4f</azi>\n", inc, azi);
    if (has_gtf) std::fprintf(f, "      <gtf uom=\"dega\">%.2f</gtf>\n", gtf);
    std::fprintf(f, "      <dispNs uom=\"m\">%.3f</dispNs>\n      <dispEw uom=\"m\">%.3f</dispEw>\n", ns, ew);
    std::fprintf(f, "      <dls uom=\"dega/30m\">%.3f</dls>\n    </trajectoryStation>\n", dls);
  };
  if (tie.given)
    station("tie in point", tie.md_m, tie.tvd_m, tie.inc_deg, tie.azi_deg, 0, tie.north_m, tie.east_m, 0, false);
  for (const survey_station &s : st)
    station(s.bit > 0 ? "unknown" : "gyro inertial", s.md_m, s.tvd_m, s.inc_deg, s.azi_deg,
            s.gtf_deg, s.north_m, s.east_m, s.dls_deg30m, s.bit == 0);
  std::fprintf(f, "  </trajectory>\n</trajectorys>\n");
}

}  // namespace bn
