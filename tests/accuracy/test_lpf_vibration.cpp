// test_lpf_vibration.cpp: the adaptive low-pass (bn_lpf) on the thesis's
// vibration (section 3.3.1, Fig. 3.10: 0.2 rad/s left visible vibration,
// 0.02 rad/s was chosen).
// 1. Oracle on white noise: the recursion w(n) = (1-mu) w(n-1) + mu u(n) on
//    white input of variance s^2 has the steady-state output variance
//    s^2 mu/(2 - mu) (a geometric sum), so the filtered sd is sqrt(mu/(2-mu))
//    of the input's: 0.0995 at 0.02 rad/s, 0.314 at 0.2 rad/s (1 Hz), a
//    ratio of 3.2 (100000 seeded samples: within 5 %).
// 2. The project's LN-200 error model (cli/imu_model.h, built-in ln200)
//    vibrating at the vibration test's 6/6/20 g p-p
//    (data/imu/vibration_test.conditions.csv) for 1 h, at rest, level, 400 Hz
//    averaged to 1 Hz as the thesis did.  Its 1 Hz vibration noise is not
//    white: the parasitic oscillation enters as differences v(t) - v(t - dt)
//    (and quantization as carried residuals), so its lag-1 autocorrelation
//    is negative and its spectrum rises with frequency.  For such a
//    spectrum the low-pass removes more than from white noise, so the
//    white-noise figures are bounds: filtered sd <= sqrt(mu/(2-mu)) of the
//    input's, and 0.2 rad/s leaves >= 3.2x (10 % margin) the noise
//    0.02 rad/s leaves.  The mean (DC) is kept.
#include <cmath>
#include <cstdio>
#include <vector>

#include "borenav/bn_lpf.h"
#include "check.h"
#include "test_rng.h"
#include "imu_model.h"
#include "../unit/imu_static.h"

int main()
{
  {
    test_rng r;
    test_rng_seed(&r, 99);
    const long N = 100000;
    std::vector<double> u(N);
    for (double &v : u) v = 3.0 + 0.5 * test_rng_normal(&r);
    for (double wc : {0.02, 0.2}) {
      bn_lpf f;
      bn_lpf_cfg cfg = bn_lpf_cfg_default();
      cfg.omega_c_rps = static_cast<bn_real>(wc);
      bn_lpf_init(&f, &cfg);
      double m1 = 0, v1 = 0;
      std::vector<double> y(N);
      for (long k = 0; k < N; ++k) {
        bn_real o;
        bn_lpf_step(&f, static_cast<bn_real>(u[k]), &o, nullptr);
        y[k] = static_cast<double>(o);
      }
      for (long k = 1000; k < N; ++k) m1 += y[k];
      m1 /= static_cast<double>(N - 1000);
      for (long k = 1000; k < N; ++k) v1 += (y[k] - m1) * (y[k] - m1);
      const double mu = static_cast<double>(f.mu);
      char l[96];
      std::snprintf(l, sizeof l, "white noise: filtered sd / input sd at %.2f rad/s = sqrt(mu/(2-mu))", wc);
      check_near(l, std::sqrt(v1 / static_cast<double>(N - 1000)) / 0.5, std::sqrt(mu / (2.0 - mu)), 0.0, 0.05);
    }
  }
  bn::imu_spec spec;
  bn::imu_spec_builtin("ln200", spec);
  bn::imu_model m(spec, 31337);
  bn::imu_conditions vib;
  vib.vibrating = true;
  vib.vib_g_pp[0] = 6;
  vib.vib_g_pp[1] = 6;
  vib.vib_g_pp[2] = 20;
  const double lat = 51.0794278 * imu_test::kPi / 180.0, h = 1106.6, dt = 1.0 / 400.0;
  double C[3][3];
  imu_test::level_north(C);
  const imu_test::static_input in = imu_test::stationary(C, lat, h);
  double xth[3], xv[3];
  for (int i = 0; i < 3; ++i) xth[i] = in.w_b[i] * dt, xv[i] = in.f_b[i] * dt;
  const long n1 = 3600;
  std::vector<double> gx, az;
  double t = 0;
  for (long k = 0; k < n1; ++k) {
    double sw = 0, sa = 0;
    for (int j = 0; j < 400; ++j) {
      t += dt;
      bn::imu_output o = m.apply(xth, xv, dt, t, vib);
      sw += o.dtheta[0];
      sa += o.dv[2];
    }
    gx.push_back(sw);  // 1 s sums = 1 Hz mean rates (rad/s, m/s^2)
    az.push_back(sa);
  }
  const double wcs[2] = {0.02, 0.2};
  double ratio_meas[2][2], white[2] = {0, 0};
  const char *names[2] = {"gyro x", "accel z"};
  for (int c = 0; c < 2; ++c) {
    const std::vector<double> &x = c == 0 ? gx : az;
    const long skip = 300;  // 6 time constants at 0.02 rad/s
    double m0 = 0, v0 = 0, r1 = 0;
    for (long k = skip; k < n1; ++k) m0 += x[k];
    m0 /= static_cast<double>(n1 - skip);
    for (long k = skip; k < n1; ++k) v0 += (x[k] - m0) * (x[k] - m0);
    for (long k = skip + 1; k < n1; ++k) r1 += (x[k] - m0) * (x[k - 1] - m0);
    char l[128];
    std::snprintf(l, sizeof l, "%s: 1 Hz vibration noise: lag-1 autocorrelation negative", names[c]);
    check_true(l, r1 / v0 < -0.1);
    for (int j = 0; j < 2; ++j) {
      bn_lpf f;
      bn_lpf_cfg cfg = bn_lpf_cfg_default();
      cfg.omega_c_rps = static_cast<bn_real>(wcs[j]);
      cfg.dt_s = BN_R(1.0);
      bn_lpf_init(&f, &cfg);
      std::vector<double> y;
      for (long k = 0; k < n1; ++k) {
        bn_real o;
        bn_lpf_step(&f, static_cast<bn_real>(x[k]), &o, nullptr);
        y.push_back(static_cast<double>(o));
      }
      double m1 = 0, v1 = 0;
      for (long k = skip; k < n1; ++k) m1 += y[k];
      m1 /= static_cast<double>(n1 - skip);
      for (long k = skip; k < n1; ++k) v1 += (y[k] - m1) * (y[k] - m1);
      const double mu = static_cast<double>(f.mu);
      ratio_meas[c][j] = std::sqrt(v1 / v0);
      std::snprintf(l, sizeof l, "%s: filtered/unfiltered sd at %.2f rad/s (%.4f) <= white bound %.4f", names[c],
                    wcs[j], ratio_meas[c][j], std::sqrt(mu / (2.0 - mu)));
      check_true(l, ratio_meas[c][j] <= std::sqrt(mu / (2.0 - mu)));
      white[j] = std::sqrt(mu / (2.0 - mu));
      std::snprintf(l, sizeof l, "%s: DC kept (mean out - mean in, relative to the sd)", names[c]);
      check_near(l, (m1 - m0) / std::sqrt(v0 / static_cast<double>(n1 - skip)), 0.0, 20.0, 0.0);
    }
    std::snprintf(l, sizeof l, "%s: 0.2 rad/s leaves %.1fx the noise of 0.02 rad/s, >= 0.9 x white %.2fx", names[c],
                  ratio_meas[c][1] / ratio_meas[c][0], white[1] / white[0]);
    check_true(l, ratio_meas[c][1] / ratio_meas[c][0] >= 0.9 * white[1] / white[0]);
    std::printf("%s: 1 Hz noise sd %.3g; left at 0.02 rad/s %.3f, at 0.2 rad/s %.3f (%.1fx more)\n",
                names[c], std::sqrt(v0 / static_cast<double>(n1 - skip)), ratio_meas[c][0], ratio_meas[c][1],
                ratio_meas[c][1] / ratio_meas[c][0]);
  }
  return check_failures();
}
