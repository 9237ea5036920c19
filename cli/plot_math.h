// plot_math.h: the geometry behind `borenav plot` (cli/plot.cpp), separate
// so that it is unit-tested (tests/unit/test_plot_math.cpp): the attitude
// DCM of conventions.md, drilling angles from it, the attitude error between
// two attitudes, and the 1-sigma ellipse of a 2x2 covariance.  Double
// precision whatever bn_real is (host code).
#ifndef BN_CLI_PLOT_MATH_H
#define BN_CLI_PLOT_MATH_H

namespace bn {

// Body-to-local (ENU) DCM R_b^l = Rz(-psi) Rx(theta) Ry(phi) of
// conventions.md, from pitch theta, roll phi, azimuth psi (rad).
void euler_dcm(double pitch_rad, double roll_rad, double azimuth_rad, double R[3][3]);

// Drilling angles (deg) for the default mounting, tool axis a_b = -z and
// toolface reference r_b = +y (conventions.md "Drilling angles"):
// inclination I = acos(-t_U), borehole azimuth A = atan2(t_E, t_N) in
// [0, 360), gravity toolface GTF = atan2(t . (h x r), h . r) in [0, 360),
// with t = R a_b, r = R r_b, h the high side.  A and GTF are NaN within
// 0.1 deg of vertical, where they are undefined.
void drilling_angles(double pitch_deg, double roll_deg, double azimuth_deg, double &inc_deg,
                     double &azi_deg, double &gtf_deg);

// Attitude error of an estimate against the truth (deg): with
// C_est = (I + [phi x]) C_true and phi in ENU, out = {phi_E, phi_N, -phi_U}
// (tilt about east, tilt about north, azimuth error: the azimuth turns about
// -Up), each the asin of the skew part of C_est C_true^T.
void attitude_error(double pitch_est_deg, double roll_est_deg, double azi_est_deg,
                    double pitch_true_deg, double roll_true_deg, double azi_true_deg,
                    double out_deg[3]);

// Semi-axes a >= b and direction of a (rad, from +x toward +y) of the
// 1-sigma ellipse of the covariance [sxx sxy; sxy syy] (its eigen-
// decomposition in closed form).
void cov_ellipse(double sxx, double sxy, double syy, double &a, double &b, double &angle_rad);

}  // namespace bn
#endif
