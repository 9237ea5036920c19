// six_position.h: a simulated static multi-position calibration session for
// the tests of `borenav calibrate` (tests/unit/test_calib_fit.cpp,
// tests/front/gen_positions.cpp): exact static readings of a given set of
// orientations at a fixed place, the sensor model l_a = (I + S_a) f + b_a,
// l_w = w + b_g applied, plus seeded white Gaussian noise; non-static
// transitions (a 10 deg/s turn) between the holds.  The sim and IMU-model
// branches had not landed when this was written, so the test makes its own
// data; the physics is conventions.md's (ENU, f = [0, 0, g] at rest,
// w_ie = We [0, cos lat, sin lat]).
#ifndef BN_TESTS_SIX_POSITION_H
#define BN_TESTS_SIX_POSITION_H

#include <cmath>
#include <array>
#include <functional>
#include <vector>

#include "test_rng.h"

namespace sixpos {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWe = 7.292115e-5;

inline double gravity(double lat, double h)
{
  double s2 = std::sin(lat) * std::sin(lat);
  return 9.7803267715 * (1.0 + 0.0052790414 * s2 + 0.0000232718 * s2 * s2) +
         (-0.000003087691089 + 0.000000004397731 * s2) * h + 0.000000000000721 * h * h;
}

struct session {
  double rate_hz = 10.0, hold_s = 300.0, move_s = 10.0;
  double lat = 51.0794278 * kPi / 180.0, h = 1106.6;
  double ba[3] = {0.0018, -0.0009, 0.0017};                               // m/s^2
  double Sa[3][3] = {{-4.1e-4, 3.0e-4, -2.0e-4}, {1.5e-4, -6.3e-4, 2.5e-4}, {-1.0e-4, 2.0e-4, -3.6e-4}};
  double bg[3] = {-0.0732 * kPi / 180 / 3600, -0.4315 * kPi / 180 / 3600, 0.5639 * kPi / 180 / 3600};
  double sd_f = 3.7e-3;  // per sample (m/s^2): VRW 0.07 m/s/sqrt(h) at 10 Hz
  double sd_w = 6.4e-5;  // per sample (rad/s): ARW 0.07 deg/sqrt(h) at 10 Hz
  unsigned long long seed = 1;
  // gravity direction (up) in body axes per hold, entries -1, 0, 1
  std::vector<std::array<int, 3>> ups = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
};

// C_b2l rows [e_b; n_b; u_b] for body up direction u (unit) and an azimuth
// angle alpha about it
inline void attitude(const double u[3], double alpha, double C[3][3])
{
  double t[3] = {1, 0, 0};
  if (std::fabs(u[0]) > 0.9) { t[0] = 0; t[1] = 1; }
  double d = t[0] * u[0] + t[1] * u[1] + t[2] * u[2];
  double e0[3] = {t[0] - d * u[0], t[1] - d * u[1], t[2] - d * u[2]};
  double n = std::sqrt(e0[0] * e0[0] + e0[1] * e0[1] + e0[2] * e0[2]);
  for (double &x : e0) x /= n;
  double n0[3] = {u[1] * e0[2] - u[2] * e0[1], u[2] * e0[0] - u[0] * e0[2], u[0] * e0[1] - u[1] * e0[0]};
  for (int j = 0; j < 3; ++j) {
    C[0][j] = std::cos(alpha) * e0[j] + std::sin(alpha) * n0[j];
    C[1][j] = -std::sin(alpha) * e0[j] + std::cos(alpha) * n0[j];
    C[2][j] = u[j];
  }
}

// Emit the session sample by sample: emit(t_end, dt, w[3], f[3]).
inline void run(const session &s, const std::function<void(double, double, const double *, const double *)> &emit)
{
  test_rng r;
  test_rng_seed(&r, s.seed);
  const double dt = 1.0 / s.rate_hz, g = gravity(s.lat, s.h);
  const double fl[3] = {0, 0, g}, wl[3] = {0, kWe * std::cos(s.lat), kWe * std::sin(s.lat)};
  long k = 0;
  for (std::size_t p = 0; p < s.ups.size(); ++p) {
    double u[3], nrm = 0;
    for (int j = 0; j < 3; ++j) { u[j] = s.ups[p][j]; nrm += u[j] * u[j]; }
    for (double &x : u) x /= std::sqrt(nrm);
    double C[3][3];
    attitude(u, 0.7 + 1.3 * static_cast<double>(p), C);
    double fb[3], wb[3];
    for (int j = 0; j < 3; ++j) {
      fb[j] = C[0][j] * fl[0] + C[1][j] * fl[1] + C[2][j] * fl[2];
      wb[j] = C[0][j] * wl[0] + C[1][j] * wl[1] + C[2][j] * wl[2];
    }
    long nh = std::lround(s.hold_s * s.rate_hz);
    for (long i = 0; i < nh; ++i, ++k) {
      double f[3], w[3];
      for (int a = 0; a < 3; ++a) {
        f[a] = s.ba[a] + fb[a] + s.Sa[a][0] * fb[0] + s.Sa[a][1] * fb[1] + s.Sa[a][2] * fb[2] +
               s.sd_f * test_rng_normal(&r);
        w[a] = wb[a] + s.bg[a] + s.sd_w * test_rng_normal(&r);
      }
      emit(static_cast<double>(k + 1) * dt, dt, w, f);
    }
    if (p + 1 < s.ups.size()) {
      long nm = std::lround(s.move_s * s.rate_hz);
      for (long i = 0; i < nm; ++i, ++k) {
        const double w[3] = {0.17, 0.05, -0.03};  // about 10 deg/s: not static
        emit(static_cast<double>(k + 1) * dt, dt, w, fb);
      }
    }
  }
}

}  // namespace sixpos
#endif
