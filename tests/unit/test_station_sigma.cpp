// test_station_sigma: the survey listing's 1-sigma (cli/stations.h, "The
// ellipse and a large heading error"), through station_builder::station_now
// on a bn_nav whose P is set by hand.  Oracles, closed forms:
//  - an exactly vertical tool: the inclination is the tilt error's length
//    |phi_EN|, whose mean square is P_EE + P_NN (the gradient is undefined
//    there; it gave 0);
//  - a tool at 30 deg with a 1e-4 rad attitude sigma (correlated): the
//    linear J P J^T of inclination and azimuth, J by a central difference
//    here of the test's own formulas inc = atan2(|t_EN|, -t_U), azi =
//    atan2(t_E, t_N) of the tool axis t, in double (to 1e-6: a difference
//    through the float build's angles was 3 % off);
//  - a heading error psi ~ N(0, S^2) and a point d = 50 m east of the point
//    it turns the solution about (a turn psi about up moves it d psi north:
//    P_N,U = d S^2, P_NN = d^2 S^2), plus s = 0.3 m of independent position
//    error: the ellipse's semi-axes are the Gaussian moments
//      across (north, along J): sqrt(s^2 + d^2 E[sin^2 psi]) = sqrt(s^2 + d^2 (1 - e^-2S^2) / 2)
//      along d (east):          sqrt(s^2 + d^2 E[(1 - cos psi)^2])
//                             = sqrt(s^2 + d^2 (3/2 - 2 e^-S^2/2 + e^-2S^2 / 2))
//    for S = 5 deg (the single-position gyrocompass: the along axis 0.445 m,
//    where the linear covariance gives 0.3 m) and S = 0.4 deg.
#include <cmath>
#include <cstdio>
#include <cstring>

#include "borenav/bn_math.h"
#include "borenav/bn_nav.h"
#include "check.h"
#include "stations.h"

namespace {

const double kPi = 3.14159265358979323846, kD2R = kPi / 180.0;

struct fixture {
  bn_nav nav;
  bn_survey_tool tool;
  double C[3][3];
  explicit fixture(double inc_rad)
  {
    bn_nav_cfg cfg = bn_nav_cfg_default(BN_R(10.0));
    cfg.filter = 1;
    bn_nav_state x0;
    bn_real v0[3] = {0, 0, 0};
    bn_nav_state_set(&x0, BN_R(0.9), BN_R(-2.0), BN_R(100.0), v0, static_cast<bn_real>(inc_rad),
                     BN_R(0.0), static_cast<bn_real>(60.0 * kD2R));
    bn_nav_state_set_position(&x0, 0.9, -2.0, 100.0);
    std::memset(&nav, 0, sizeof nav);
    bn_nav_init(&nav, &cfg, &x0);
    bn_survey_tool_cfg tc = bn_survey_tool_cfg_default();
    bn_survey_tool_init(&tool, &tc);
    bn_real q[4], Cr[3][3];
    bn_nav_state_attitude(&nav.mech.x, q);
    bn_q_to_dcm(q, Cr);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) C[i][j] = static_cast<double>(Cr[i][j]);
    for (int i = 0; i < BN_EKF_NMAX; ++i)
      for (int j = 0; j < BN_EKF_NMAX; ++j) nav.ekf.P[i][j] = i == j ? BN_R(1e-6) : BN_R(0.0);
  }
  void set(int i, int j, double v)
  {
    nav.ekf.P[i][j] = nav.ekf.P[j][i] = static_cast<bn_real>(v);
  }
  bn::survey_station station()
  {
    bn::tie_on tie;
    bn::station_builder b(tool, tie, 0.9, 100.0);
    double ins[3] = {0, 0, 0}, f[3] = {0, 0, 9.8}, w[3] = {0, 0, 0};
    b.station_now(100.0, nav, 500.0, ins, f, w);
    return b.stations().at(0);
  }
};

// inclination of the tool axis t (l, ENU)
double inc_of(const double t[3]) { return std::atan2(std::hypot(t[0], t[1]), -t[2]); }

}  // namespace

int main()
{
  {  // exactly vertical: inc is |phi_EN|, sigma_inc sqrt(P_EE + P_NN)
    fixture fx(0.0);
    const double s = 3e-4;
    fx.set(BN_EKF_ATT + 0, BN_EKF_ATT + 0, s * s);
    fx.set(BN_EKF_ATT + 1, BN_EKF_ATT + 1, 4.0 * s * s);
    fx.set(BN_EKF_ATT + 2, BN_EKF_ATT + 2, 100.0 * s * s);
    const bn::survey_station st = fx.station();
    check_true("vertical: the tool axis exactly down", -fx.C[0][2] == 0.0 && -fx.C[1][2] == 0.0);
    check_near("vertical: sigma_inc = sqrt(P_EE + P_NN) (deg)", st.s_inc_deg,
               std::sqrt(5.0) * s / kD2R, 0.0, 1e-6);  // P is bn_real: float rounding
  }
  {  // 30 deg, correlated attitude errors: the linear sigma
    fixture fx(30.0 * kD2R);
    const double s = 1e-4;
    const double P[3][3] = {{1.0, 0.3, -0.2}, {0.3, 2.0, 0.5}, {-0.2, 0.5, 4.0}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) fx.set(BN_EKF_ATT + i, BN_EKF_ATT + j, P[i][j] * s * s);
    double t[3];  // the tool axis in l: -z body
    for (int i = 0; i < 3; ++i) t[i] = -fx.C[i][2];
    double J[3], Ja[3];
    for (int j = 0; j < 3; ++j) {  // d inc / d phi_j, phi x t by a central difference
      const double h = 1e-7;
      double e[3] = {0, 0, 0}, tp[3], tm[3];
      e[j] = h;
      const double c[3] = {e[1] * t[2] - e[2] * t[1], e[2] * t[0] - e[0] * t[2], e[0] * t[1] - e[1] * t[0]};
      for (int i = 0; i < 3; ++i) {
        tp[i] = t[i] + c[i];
        tm[i] = t[i] - c[i];
      }
      J[j] = (inc_of(tp) - inc_of(tm)) / (2.0 * h);
      Ja[j] = std::remainder(std::atan2(tp[0], tp[1]) - std::atan2(tm[0], tm[1]), 2.0 * kPi) / (2.0 * h);
    }
    double v = 0.0, va = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        v += J[i] * P[i][j] * s * s * J[j];
        va += Ja[i] * P[i][j] * s * s * Ja[j];
      }
    const bn::survey_station st = fx.station();
    check_near("30 deg: inclination (deg)", st.inc_deg, 30.0, 1e-4, 0.0);
    check_near("30 deg: sigma_inc = sqrt(J P J^T) (deg)", st.s_inc_deg, std::sqrt(v) / kD2R, 0.0, 1e-6);
    check_near("30 deg: sigma_azi = sqrt(J P J^T) (deg)", st.s_azi_deg, std::sqrt(va) / kD2R, 0.0, 1e-6);
  }
  for (double S_deg : {5.0, 0.4}) {  // the heading's second order
    fixture fx(15.0 * kD2R);
    const double S = S_deg * kD2R, d = 50.0, s = 0.3;
    // a turn psi about up moves a point d east of the pivot by d psi north
    const double Jn = d;
    fx.set(BN_EKF_ATT + 2, BN_EKF_ATT + 2, S * S);
    fx.set(BN_EKF_POS + 1, BN_EKF_ATT + 2, Jn * S * S);
    fx.set(BN_EKF_POS + 0, BN_EKF_POS + 0, s * s);
    fx.set(BN_EKF_POS + 1, BN_EKF_POS + 1, s * s + Jn * Jn * S * S);
    const double S2 = S * S;
    const double across = std::sqrt(s * s + d * d * 0.5 * (1.0 - std::exp(-2.0 * S2)));
    const double along =
        std::sqrt(s * s + d * d * (1.5 - 2.0 * std::exp(-0.5 * S2) + 0.5 * std::exp(-2.0 * S2)));
    const bn::survey_station st = fx.station();
    char l[96];
    std::snprintf(l, sizeof l, "heading %.1f deg: major axis, across (m)", S_deg);
    check_near(l, st.ell_major_m, across, 0.0, 1e-5);
    std::snprintf(l, sizeof l, "heading %.1f deg: minor axis, along d (m)", S_deg);
    check_near(l, st.ell_minor_m, along, 0.0, 1e-5);
    std::snprintf(l, sizeof l, "heading %.1f deg: major axis' azimuth (deg)", S_deg);
    check_near(l, std::remainder(st.ell_azi_deg, 180.0), 0.0, 1e-3, 0.0);
    std::snprintf(l, sizeof l, "heading %.1f deg: sigma_east = the along axis (m)", S_deg);
    check_near(l, st.s_east_m, along, 0.0, 1e-5);
  }
  return check_failures();
}
