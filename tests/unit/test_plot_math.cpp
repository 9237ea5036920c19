// test_plot_math: the geometry behind `borenav plot` (cli/plot_math.h)
// against oracles it does not use:
//  - euler_dcm against the core's bn_euler_to_dcm (and the inverse formulas
//    of conventions.md: pitch = asin(R32), roll = atan2(-R31, R33),
//    azimuth = atan2(R12, R22));
//  - drilling_angles against the industry's sensor formulas (Williamson,
//    SPE 67616, as written in conventions.md) applied to gravity and Earth
//    rate in tool axes;
//  - attitude_error against estimates made by rotating the truth by a known
//    angle about East, North or Up;
//  - cov_ellipse against covariances built from known semi-axes and angle.
#include <cmath>
#include <cstdio>

#include "borenav/bn_math.h"
#include "check.h"
#include "plot_math.h"
#include "testrng.h"

namespace {

const double kPi = 3.14159265358979323846, D2R = kPi / 180.0, R2D = 180.0 / kPi;

void mul(const double A[3][3], const double B[3][3], double C[3][3])
{
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      C[i][j] = 0;
      for (int k = 0; k < 3; ++k) C[i][j] += A[i][k] * B[k][j];
    }
}

// rotation by angle about a local axis (0 E, 1 N, 2 U), right-handed
void axis_rot(int ax, double ang, double M[3][3])
{
  const double c = std::cos(ang), s = std::sin(ang);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M[i][j] = (i == j) ? 1.0 : 0.0;
  const int i = (ax + 1) % 3, j = (ax + 2) % 3;
  M[i][i] = c;
  M[j][j] = c;
  M[i][j] = -s;
  M[j][i] = s;
}

// uniform in (0, 1)
double u01(bn_test_rng *r) { return 0.5 * (bn_test_unif(r) + 1.0); }

// angle difference wrapped to (-180, 180]
double wrap(double d)
{
  while (d > 180) d -= 360;
  while (d <= -180) d += 360;
  return d;
}

}  // namespace

int main()
{
  bn_check_verbose = 0;
  bn_test_rng rng = {2026, 0, 0.0};
  // the core computes in bn_real: float rounds the DCM at 6e-8
#if BN_REAL_IS_FLOAT
  const double dcm_tol = 3e-7;
#else
  const double dcm_tol = 1e-15;
#endif
  bool range_ok = true;
  for (int n = 0; n < 200; ++n) {
    const double p = (u01(&rng) * 170 - 85) * D2R;
    const double r = (u01(&rng) * 360 - 180) * D2R;
    const double a = u01(&rng) * 2 * kPi;
    double R[3][3];
    bn::euler_dcm(p, r, a, R);
    bn_real C[3][3];
    bn_euler_to_dcm(static_cast<bn_real>(p), static_cast<bn_real>(r), static_cast<bn_real>(a), C);
    double worst = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) worst = std::fmax(worst, std::fabs(R[i][j] - static_cast<double>(C[i][j])));
    check_near("euler_dcm vs bn_euler_to_dcm", worst, 0, dcm_tol, 0);
    // conventions.md's inverse formulas give the angles back (double: 1e-12 rad)
    check_near("pitch = asin(R32)", std::asin(R[2][1]), p, 1e-12, 0);
    check_near("roll = atan2(-R31, R33)", std::atan2(-R[2][0], R[2][2]), r, 1e-12, 0);
    check_near("azimuth = atan2(R12, R22)",
               wrap((std::atan2(R[0][1], R[1][1]) - a) * R2D), 0, 1e-10, 0);

    // drilling angles vs the sensor formulas on gravity and Earth rate in
    // tool axes (x_t = -x_b, y_t = y_b, z_t = -z_b for a_b = -z, r_b = +y)
    const double lat = 51.08 * D2R;
    const double Gl[3] = {0, 0, -9.81};                           // gravity, down
    const double Wl[3] = {0, 7.292115e-5 * std::cos(lat), 7.292115e-5 * std::sin(lat)};
    double Gb[3], Wb[3];
    for (int j = 0; j < 3; ++j) {
      Gb[j] = R[0][j] * Gl[0] + R[1][j] * Gl[1] + R[2][j] * Gl[2];  // R^T
      Wb[j] = R[0][j] * Wl[0] + R[1][j] * Wl[1] + R[2][j] * Wl[2];
    }
    const double G[3] = {-Gb[0], Gb[1], -Gb[2]}, V[3] = {-Wb[0], Wb[1], -Wb[2]};
    const double gxy2 = G[0] * G[0] + G[1] * G[1], gn = std::sqrt(gxy2 + G[2] * G[2]);
    const double I_ref = std::atan2(std::sqrt(gxy2), G[2]) * R2D;
    const double GTF_ref = std::atan2(-G[0], -G[1]) * R2D;
    const double A_ref = std::atan2((G[0] * V[1] - G[1] * V[0]) * gn,
                                    V[2] * gxy2 - G[2] * (G[0] * V[0] + G[1] * V[1])) *
                         R2D;
    double I, A, T;
    bn::drilling_angles(p * R2D, r * R2D, a * R2D, I, A, T);
    check_near("inclination vs sensor formula", I, I_ref, 1e-9, 0);
    if (I_ref > 1.0 && I_ref < 179.0) {
      // both well defined away from vertical (1/sin I amplifies rounding)
      check_near("borehole azimuth vs sensor formula", wrap(A - A_ref), 0, 1e-8, 0);
      check_near("toolface vs sensor formula", wrap(T - GTF_ref), 0, 1e-8, 0);
      range_ok = range_ok && A >= 0 && A < 360 && T >= 0 && T < 360;
    }

    // attitude error: the truth turned by d about East, North, Up
    const double d = (u01(&rng) * 2 - 1) * 2.0 * D2R;  // within +-2 deg
    for (int ax = 0; ax < 3; ++ax) {
      double M[3][3], E[3][3];
      axis_rot(ax, d, M);
      mul(M, R, E);
      const double pe = std::asin(E[2][1]) * R2D, re = std::atan2(-E[2][0], E[2][2]) * R2D,
                   ae = std::atan2(E[0][1], E[1][1]) * R2D;
      double out[3];
      bn::attitude_error(pe, re, ae, p * R2D, r * R2D, a * R2D, out);
      // a rotation about Up by d turns the azimuth by -d (azimuth is clockwise)
      const double want[3] = {ax == 0 ? d * R2D : 0, ax == 1 ? d * R2D : 0, ax == 2 ? -d * R2D : 0};
      for (int k = 0; k < 3; ++k) check_near("attitude error component", out[k], want[k], 1e-9, 0);
    }
  }
  check_true("azimuth and toolface in [0, 360)", range_ok);
  // the flagged verticals: azimuth and toolface undefined
  double I, A, T;
  bn::drilling_angles(0, 0, 30, I, A, T);
  check_near("vertical: inclination 0", I, 0, 1e-12, 0);
  check_true("vertical: azimuth and toolface NaN", std::isnan(A) && std::isnan(T));
  // a horizontal tool pointing north, high side up: roll the -z axis to
  // north... with pitch 0 the -z axis turns toward +x_l rotated by psi; check
  // the closed form of one case: pitch 0, roll 90, azimuth 90 puts -z along
  // -R[:,2] = (-cps sph, sps sph, 0) = (0, 1, 0) = north: I = 90, A = 0
  bn::drilling_angles(0, 90, 90, I, A, T);
  check_near("horizontal north: inclination", I, 90, 1e-12, 0);
  check_near("horizontal north: azimuth", wrap(A), 0, 1e-12, 0);

  // ellipses from covariances of known shape
  for (int n = 0; n < 100; ++n) {
    const double a = 0.1 + 10 * u01(&rng), b = a * (0.05 + 0.9 * u01(&rng));
    const double th = (u01(&rng) - 0.5) * kPi * 0.999;  // (-90, 90) deg
    const double c = std::cos(th), s = std::sin(th);
    const double sxx = a * a * c * c + b * b * s * s, syy = a * a * s * s + b * b * c * c,
                 sxy = (a * a - b * b) * c * s;
    double ga, gb, gt;
    bn::cov_ellipse(sxx, sxy, syy, ga, gb, gt);
    check_near("ellipse major", ga, a, 0, 1e-12);
    check_near("ellipse minor", gb, b, 0, 1e-10);
    check_near("ellipse angle", gt, th, 1e-10, 0);
  }
  double ga, gb, gt;
  bn::cov_ellipse(4, 0, 1, ga, gb, gt);
  check_near("diagonal: a = 2", ga, 2, 1e-15, 0);
  check_near("diagonal: b = 1", gb, 1, 1e-15, 0);
  check_near("diagonal: angle 0", gt, 0, 1e-15, 0);
  bn::cov_ellipse(1, 0, 9, ga, gb, gt);
  check_near("diagonal, y major: angle 90 deg", std::fabs(gt), kPi / 2, 1e-15, 0);
  return check_failures();
}
