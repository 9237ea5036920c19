// The replay oracle checked against a different computation: the closed-form
// interval integrals of tests/tools/closed_form_imu.h against Gauss-Legendre
// quadrature of the instantaneous readings w_ib_b = w u + C_b2l^T w_ie_l and
// f_b = C_b2l^T [0, 0, g] built from the attitude alone, and the stationary
// readings against conventions.md's formulas.
#include <cmath>
#include <cstdio>

#include "../tools/closed_form_imu.h"
#include "check.h"

namespace {

// instantaneous readings at t (the segment's rate found from the attitude
// difference over +-1 us would be circular; use the profile's segment list)
void readings(const cf::imu &m, const std::vector<cf::segment> &segs, double t, double w[3],
              double f[3])
{
  cf::mat3 C = m.attitude(t);
  const double we[3] = {0.0, cf::kWe * std::cos(m.lat()), cf::kWe * std::sin(m.lat())};
  const double g = cf::gravity(m.lat(), m.h());
  for (int r = 0; r < 3; ++r) {
    w[r] = C.m[0][r] * we[0] + C.m[1][r] * we[1] + C.m[2][r] * we[2];
    f[r] = C.m[2][r] * g;
  }
  for (const cf::segment &s : segs)
    if (t >= s.t0 && t < s.t1) w[s.axis] += s.rate_rps;
}

}  // namespace

int main()
{
  const std::vector<cf::segment> segs = cf::sample_profile();
  const cf::imu m(cf::kSiteLatDeg * cf::kDeg, cf::kSiteLonDeg * cf::kDeg, cf::kSiteH,
                  cf::kPitch0Deg * cf::kDeg, cf::kRoll0Deg * cf::kDeg,
                  cf::kAzimuth0Deg * cf::kDeg, segs);
  // 5-point Gauss-Legendre on each piece between segment boundaries: exact
  // for degree-9 polynomials; the integrands are sines of 1 deg/s * 1 s, so
  // the quadrature error is ~ (0.0175 rad)^10 / 10! relative, far below the
  // 1e-15 relative tolerance (rounding of ~10 terms of size |v| * L).
  const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                        0.9061798459386640};
  const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                        0.4786286704993665, 0.2369268850561891};
  // intervals: at rest, inside a turn, across a turn's start (600) and end
  // (689.5 .. 690.5), a 400 Hz interval, inside the last turn
  const double iv[][2] = {{10, 11}, {640, 641}, {599.5, 600.5}, {689.5, 690.5},
                          {700.25, 700.2525}, {1300, 1301}, {760, 790}};
  for (const auto &ab : iv) {
    double dth[3], dv[3];
    m.increments(ab[0], ab[1], dth, dv);
    double qth[3] = {0, 0, 0}, qv[3] = {0, 0, 0};
    // split at the profile's boundaries so each piece is smooth
    std::vector<double> cuts = {ab[0]};
    for (const cf::segment &s : segs)
      if (s.t0 > ab[0] && s.t0 < ab[1]) cuts.push_back(s.t0);
    cuts.push_back(ab[1]);
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double lo = cuts[c], hi = cuts[c + 1], hl = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
      for (int k = 0; k < 5; ++k) {
        double w[3], f[3];
        readings(m, segs, mid + hl * xg[k], w, f);
        for (int r = 0; r < 3; ++r) {
          qth[r] += wg[k] * hl * w[r];
          qv[r] += wg[k] * hl * f[r];
        }
      }
    }
    const double L = ab[1] - ab[0];
    for (int r = 0; r < 3; ++r) {
      char lab[96];
      std::snprintf(lab, sizeof lab, "dtheta[%d] over (%g, %g]", r, ab[0], ab[1]);
      // 1e-15 rad/s * L: rounding of the rate terms (|w| <= 0.0175 rad/s)
      check_near(lab, dth[r], qth[r], 1e-15 * L, 1e-12);
      std::snprintf(lab, sizeof lab, "dv[%d] over (%g, %g]", r, ab[0], ab[1]);
      // 1e-13 m/s^2 * L: rounding of terms of size g = 9.8 m/s^2
      check_near(lab, dv[r], qv[r], 1e-13 * L, 1e-13);
    }
  }
  // at rest: f_b = g [-cth sph, sth, cth cph], w = We cos(lat) ... (conventions.md)
  {
    double dth[3], dv[3];
    m.increments(0.0, 1.0, dth, dv);
    const double th = cf::kPitch0Deg * cf::kDeg, ph = cf::kRoll0Deg * cf::kDeg;
    const double g = cf::gravity(m.lat(), m.h());
    check_near("rest fx", dv[0], -g * std::cos(th) * std::sin(ph), 1e-14, 0);
    check_near("rest fy", dv[1], g * std::sin(th), 1e-14, 0);
    check_near("rest fz", dv[2], g * std::cos(th) * std::cos(ph), 1e-14, 0);
    const double wn = std::sqrt(dth[0] * dth[0] + dth[1] * dth[1] + dth[2] * dth[2]);
    check_true("rest readings finite", std::isfinite(dth[0] + dth[1] + dth[2] + dv[0] + dv[1] + dv[2]));
    check_near("rest |w| = We", wn, cf::kWe, 1e-19, 0);
    // accelerometer levelling and gyrocompassing (conventions.md) give back
    // the start attitude: tilt from f, then the levelled gyro readings
    // w_h = Rx(pitch) Ry(roll) w_b give azimuth = atan2(-w_hx, w_hy)
    const double pitch = std::atan(dv[1] / std::hypot(dv[0], dv[2]));
    const double roll = std::atan2(-dv[0], dv[2]);
    check_near("rest pitch from f (deg)", pitch / cf::kDeg, cf::kPitch0Deg, 1e-12, 0);
    check_near("rest roll from f (deg)", roll / cf::kDeg, cf::kRoll0Deg, 1e-12, 0);
    const cf::mat3 Ch = cf::dcm_from_euler(pitch, roll, 0.0);
    double wh[3];
    for (int r = 0; r < 3; ++r) wh[r] = Ch.m[r][0] * dth[0] + Ch.m[r][1] * dth[1] + Ch.m[r][2] * dth[2];
    // 1e-9 deg: rounding of rates of 7e-5 rad/s (relative 1e-15) is 1e-11 rad
    check_near("rest azimuth by gyrocompassing (deg)", std::atan2(-wh[0], wh[1]) / cf::kDeg,
               cf::kAzimuth0Deg, 1e-9, 0);
    check_near("rest levelled vertical rate = We sin(lat)", wh[2],
               cf::kWe * std::sin(m.lat()), 1e-18, 0);
  }
  // the attitude after a +90 deg turn about z: azimuth 30 -> about -60 = 300
  // (turning about body up is counter-clockwise seen from above)
  {
    double p, r, az;
    cf::euler_from_dcm(m.attitude(690.0), p, r, az);
    check_near("azimuth after +90 deg about z (tilt 2.5 deg: within 0.2 deg)", az / cf::kDeg,
               300.0, 0.2, 0);
  }
  return check_failures();
}
