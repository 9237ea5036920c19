// test_calib_fit.cpp: the calibration fitting of `borenav calibrate`
// (cli/calib_fit.h) against oracles it did not compute:
//  - the thesis's Table 3.3 gyro means give its Table 3.4 drifts (eq. 2.14)
//    within 5e-6 deg/s (half the last digit Table 3.3 prints), and Table
//    3.1's accelerometer means its Table 3.2 biases (eq. 2.9) within 3e-5
//    m/s^2 (Table 3.2's scale factors do not follow from Table 3.1 with one
//    g: thesis-notes.md; not tested);
//  - simulated six-position sessions (tests/front/six_position.h: exact
//    static readings plus seeded white noise; the simulator and IMU-model
//    branches had not landed): the injected bias, scale factor, misalignment
//    and gyro bias come back within 4 sigma, sigma from the closed form of
//    the six-position design: A^T N A = n diag(6, 2 g^2, 2 g^2, 2 g^2), so
//    sd(b) = s_f / sqrt(6 n), sd(S_ij) = s_f / (g sqrt(2 n)), and each gyro
//    axis is vertical in two windows: sd(b_g) = s_w / sqrt(2 n); the fit's
//    own reported sd must match these within 10 %;
//  - refusals: a rotating (non-stationary) log; orientation sets that leave
//    parameters unobservable (only +-z; three positions), naming them;
//    a window far from any cube orientation.
#include <cmath>
#include <cstdio>
#include <string>

#include "calib_fit.h"
#include "check.h"
#include "six_position.h"

using namespace bn;

namespace {

const double kD2R = 3.14159265358979323846 / 180.0;

std::vector<static_window> windows_of(const sixpos::session &s, bool &ok, std::string &err)
{
  block_builder bb(std::lround(s.rate_hz));
  long line = 0;
  sixpos::run(s, [&](double t, double dt, const double *w, const double *f) { bb.add(t, dt, ++line, w, f); });
  bb.finish();
  std::vector<static_window> win;
  segment_options opt;
  ok = find_static_windows(bb.blocks(), opt, win, err);
  return win;
}

}  // namespace

int main()
{
  // 1. Tables 3.3 -> 3.4 (deg/s), 3.1 -> 3.2 (m/s^2)
  {
    const double up[3] = {0.00330, 0.00317, 0.00344}, down[3] = {-0.00334, -0.00341, -0.00312};
    const double drift[3] = {-0.0000203, -0.0001198, 0.0001566};
    const double aup[3] = {9.8021, 9.8039, 9.8042}, adown[3] = {-9.7984, -9.8020, -9.8007};
    const double bias[3] = {0.00182, 0.00095, 0.00174};
    for (int k = 0; k < 3; ++k) {
      updown_axis r = updown_from_means(aup[k], adown[k], up[k], down[k], 9.8);
      std::string l = std::string("Table 3.4 drift (deg/s) gyro ") + "XYZ"[k];
      check_near(l.c_str(), r.d, drift[k], 5e-6, 0.0);
      l = std::string("Table 3.4 drift (deg/h) gyro ") + "XYZ"[k];
      check_near(l.c_str(), r.d * 3600.0, drift[k] * 3600.0, 5e-6 * 3600.0, 0.0);
      l = std::string("Table 3.2 bias (m/s^2) accel ") + "XYZ"[k];
      check_near(l.c_str(), r.b, bias[k], 3e-5, 0.0);
    }
  }

  // 2. six positions, three seeds
  for (unsigned long long seed = 1; seed <= 3; ++seed) {
    sixpos::session s;
    s.seed = seed;
    bool ok;
    std::string err;
    std::vector<static_window> win = windows_of(s, ok, err);
    check_true(("six positions segmented: " + err).c_str(), ok && win.size() == 6);
    if (!ok || win.size() != 6) continue;
    const double g = sixpos::gravity(s.lat, s.h);
    // each window: the hold less its first and last 1 s block
    const double n = (s.hold_s - 2.0) * s.rate_hz;
    check_near("samples per window", static_cast<double>(win[0].s.n), n, 0.0, 0.0);
    calib_fit_result r;
    ok = fit_multi_position(win, g, sixpos::kWe, s.lat, r, err);
    check_true(("least squares: " + err).c_str(), ok);
    const double sb = s.sd_f / std::sqrt(6.0 * n), sS = s.sd_f / (g * std::sqrt(2.0 * n)),
                 sg = s.sd_w / std::sqrt(2.0 * n);
    char l[96];
    for (int i = 0; i < 3; ++i) {
      std::snprintf(l, sizeof l, "seed %llu accel bias %c (m/s^2), 4 sigma", seed, "xyz"[i]);
      check_near(l, r.cal.accel_bias_mps2[i], s.ba[i], 4.0 * sb, 0.0);
      std::snprintf(l, sizeof l, "seed %llu reported sd(b_%c) = closed form", seed, "xyz"[i]);
      check_near(l, r.accel_bias_sd[i], sb, 0.0, 0.1);
      for (int j = 0; j < 3; ++j) {
        std::snprintf(l, sizeof l, "seed %llu accel S_%c%c, 4 sigma", seed, "xyz"[i], "xyz"[j]);
        check_near(l, r.cal.accel_sm[i][j], s.Sa[i][j], 4.0 * sS, 0.0);
        std::snprintf(l, sizeof l, "seed %llu reported sd(S_%c%c) = closed form", seed, "xyz"[i], "xyz"[j]);
        check_near(l, r.accel_sm_sd[i][j], sS, 0.0, 0.1);
      }
      std::snprintf(l, sizeof l, "seed %llu gyro bias %c (rad/s), 4 sigma", seed, "xyz"[i]);
      check_near(l, r.cal.gyro_bias_rps[i], s.bg[i], 4.0 * sg, 0.0);
      std::snprintf(l, sizeof l, "seed %llu reported sd(b_g%c) = closed form", seed, "xyz"[i]);
      check_near(l, r.gyro_bias_sd[i], sg, 0.0, 0.1);
    }
    // up/down on the same windows: bias and scale (diagonal) within 4 sigma
    // (each from 2 windows: sd(b) = s_f/sqrt(2n), sd(s) = s_f/(g sqrt(2n)));
    // the misalignment it ignores biases nothing here: at +-e_k the
    // off-diagonal terms S_kj f_j vanish
    calib_values ud;
    ok = fit_updown(win, g, ud, err);
    check_true("up/down fit", ok);
    for (int i = 0; i < 3; ++i) {
      std::snprintf(l, sizeof l, "seed %llu up/down bias %c, 4 sigma", seed, "xyz"[i]);
      check_near(l, ud.accel_bias_mps2[i], s.ba[i], 4.0 * s.sd_f / std::sqrt(2.0 * n), 0.0);
      std::snprintf(l, sizeof l, "seed %llu up/down scale %c, 4 sigma", seed, "xyz"[i]);
      check_near(l, ud.accel_sm[i][i], s.Sa[i][i], 4.0 * sS, 0.0);
      std::snprintf(l, sizeof l, "seed %llu up/down gyro drift %c (eq. 2.14), 4 sigma", seed, "xyz"[i]);
      check_near(l, ud.gyro_bias_rps[i], s.bg[i], 4.0 * sg, 0.0);
    }
  }

  // 3. refusals
  {
    // a rotating log: one long "hold" whose samples all rotate
    block_builder bb(10);
    for (long k = 0; k < 6000; ++k) {
      const double w[3] = {0.0, 0.0, 0.05}, f[3] = {0.0, 0.0, 9.81};  // 2.9 deg/s
      bb.add(0.1 * static_cast<double>(k + 1), 0.1, k + 1, w, f);
    }
    bb.finish();
    std::vector<static_window> win;
    std::string err;
    bool ok = find_static_windows(bb.blocks(), segment_options(), win, err);
    std::printf("message: %s\n", err.c_str());
    check_true("rotating log refused as not stationary",
               !ok && err.find("not stationary") != std::string::npos);
  }
  {
    sixpos::session s;
    s.ups = {{0, 0, 1}, {0, 0, -1}};
    bool ok;
    std::string err;
    std::vector<static_window> win = windows_of(s, ok, err);
    calib_fit_result r;
    ok = fit_multi_position(win, sixpos::gravity(s.lat, s.h), sixpos::kWe, s.lat, r, err);
    std::printf("message: %s\n", err.c_str());
    check_true("only +-z: refused, naming the x and y sensitivities",
               !ok && err.find("x-axis sensitivities") != std::string::npos &&
                   err.find("y-axis sensitivities") != std::string::npos &&
                   err.find("z-axis") == std::string::npos);
  }
  {
    sixpos::session s;
    s.ups = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    bool ok;
    std::string err;
    std::vector<static_window> win = windows_of(s, ok, err);
    calib_fit_result r;
    ok = fit_multi_position(win, sixpos::gravity(s.lat, s.h), sixpos::kWe, s.lat, r, err);
    std::printf("message: %s\n", err.c_str());
    check_true("three positions +x +y +z: biases not separable from the scale factors",
               !ok && err.find("the biases b_a") != std::string::npos);
  }
  {
    sixpos::session s;
    s.ups = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {1, 1, 1}};
    bool ok;
    std::string err;
    std::vector<static_window> win = windows_of(s, ok, err);
    check_true("seven positions incl. a cube corner: segmented", ok && win.size() == 7);
    calib_fit_result r;
    ok = fit_multi_position(win, sixpos::gravity(s.lat, s.h), sixpos::kWe, s.lat, r, err);
    check_true("seven positions: fit with 3 degrees of freedom", ok && r.dof == 3);
    check_near("seven positions: accel bias z within 4 sigma", r.cal.accel_bias_mps2[2], s.ba[2],
               4.0 * r.accel_bias_sd[2], 0.0);
  }
  {
    // a tilted window (20 deg off a face) is refused
    sixpos::session s;
    s.ups = {{0, 0, 1}};
    block_builder bb(10);
    long line = 0;
    double c = std::cos(20 * kD2R), sn = std::sin(20 * kD2R);
    for (long k = 0; k < 3000; ++k) {
      const double w[3] = {0, 0, 5e-5}, f[3] = {9.81 * sn, 0.0, 9.81 * c};
      bb.add(0.1 * static_cast<double>(k + 1), 0.1, ++line, w, f);
    }
    bb.finish();
    std::vector<static_window> win;
    std::string err;
    bool ok = find_static_windows(bb.blocks(), segment_options(), win, err);
    std::printf("message: %s\n", err.c_str());
    check_true("a window 20 deg off every cube orientation is refused",
               !ok && err.find("nominal orientation") != std::string::npos);
  }
  return check_failures();
}
