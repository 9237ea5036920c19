// test_imu_allan_recovery.cpp: a long static log made by the IMU model on the
// exact stationary input of imu_static.h (level, y North, lat 51.08 deg),
// read back by the Allan analysis of `borenav allan` (cli/allan.h).
// Oracles: the configured ARW / VRW; the closed-form Allan curve of the
// configured noise (white N^2/tau + first-order Gauss-Markov + quantization
// LSB^2/(4 tau^2); IEEE Std 952-1997 Annex C, the GM form in
// docs/imu_model.md) read by the same rule; the drawn turn-on bias.
// Spec: ln200 with a stronger, faster in-run instability (gyro 3 deg/h,
// accel 100 ug, tau 30 s) so that its hump stands above the white noise
// within a test-sized record (the ln200 default's 0.1 deg/h is buried under
// 0.07 deg/sqrt(h) until tau ~ 10^4 s).  20 Hz, 5*10^4 s: 10^6 samples.
#include <cmath>
#include <cstdio>
#include <vector>

#include "allan.h"
#include "check.h"
#include "imu_model.h"
#include "../unit/imu_static.h"

static double gm_avar(double sigma, double T, double tau)
{
  const double x = tau / T;
  return 2.0 * sigma * sigma / (x * x) * (x - 1.5 + 2.0 * std::exp(-x) - 0.5 * std::exp(-2.0 * x));
}

int main()
{
  bn_check_verbose = 1;
  bn::imu_spec s;
  bn::imu_spec_builtin("ln200", s);
  for (int i = 0; i < 3; ++i) {
    s.gyro.instability_sigma[i] = 3.0;
    s.gyro.instability_tau_s[i] = 30.0;
    s.accel.instability_sigma[i] = 100.0;
    s.accel.instability_tau_s[i] = 30.0;
  }
  const double rate = 20.0, dt = 1.0 / rate, T_len = 50000.0;
  const long n = static_cast<long>(T_len * rate);
  double C[3][3];
  imu_test::level_north(C);
  const double lat = 51.0794278 * imu_test::kPi / 180.0;
  const imu_test::static_input in = imu_test::stationary(C, lat, 1106.6);
  double xth[3], xv[3];
  for (int i = 0; i < 3; ++i) xth[i] = in.w_b[i] * dt, xv[i] = in.f_b[i] * dt;
  bn::imu_model m(s, 2026);
  std::vector<std::vector<double>> y(6, std::vector<double>(static_cast<std::size_t>(n)));
  bn::imu_conditions still;
  for (long k = 0; k < n; ++k) {
    bn::imu_output o = m.apply(xth, xv, dt, (k + 1) * dt, still);
    for (int i = 0; i < 3; ++i) {
      y[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = o.dtheta[i] / dt;
      y[static_cast<std::size_t>(3 + i)][static_cast<std::size_t>(k)] = o.dv[i] / dt;
    }
  }
  const double dph = 180.0 / imu_test::kPi * 3600.0, ug = 1e6 / 9.80665;
  for (int ch = 0; ch < 6; ++ch) {
    const bool gyro = ch < 3;
    const int i = ch % 3;
    const bn::imu_triad_spec &t = gyro ? s.gyro : s.accel;
    const bn::imu_triad_truth &tr = gyro ? m.gyro_truth() : m.accel_truth();
    const double *x = gyro ? in.w_b : in.f_b;
    // the mean: exact + (S + M) exact + b0 (+ the GM's and white noise's mean)
    double mean = 0;
    for (double v : y[static_cast<std::size_t>(ch)]) mean += v;
    mean /= static_cast<double>(n);
    double want = x[i] * (1 + tr.scale[i]) + tr.bias[i];
    for (int j = 0; j < 3; ++j) want += tr.misalign[i][j] * x[j];
    const double unit = bn::imu_model::bias_unit_si(gyro ? 0 : 1);
    const double Nsi = bn::imu_model::rw_si(t, gyro ? 0 : 1, i);
    const double sig = t.instability_sigma[i] * unit, T = t.instability_tau_s[i];
    // sd of the record mean: white N / sqrt(L) and the GM's 2 sigma^2 T / L
    const double sd_mean = std::sqrt(Nsi * Nsi / T_len + 2 * sig * sig * T / T_len);
    char lab[128];
    std::snprintf(lab, sizeof lab, "%s%c turn-on bias %s (drawn %.4g), 4 sd of the mean",
                  gyro ? "gyro " : "accel ", "xyz"[i], gyro ? "deg/h" : "ug",
                  tr.bias[i] * (gyro ? dph : ug));
    check_near(lab, (mean - want + tr.bias[i]) * (gyro ? dph : ug), tr.bias[i] * (gyro ? dph : ug),
               4 * sd_mean * (gyro ? dph : ug), 0);

    std::vector<bn::allan_point> c = bn::allan_overlapping(y[static_cast<std::size_t>(ch)], dt);
    std::vector<double>().swap(y[static_cast<std::size_t>(ch)]);
    bn::allan_readings r = bn::allan_read(c);
    // the closed-form curve at the same taus, read by the same rule
    std::vector<bn::allan_point> model = c;
    const double lsb = t.lsb[i];
    for (bn::allan_point &p : model)
      p.adev = std::sqrt(Nsi * Nsi / p.tau_s + gm_avar(sig, T, p.tau_s) +
                         lsb * lsb / (4 * p.tau_s * p.tau_s));
    bn::allan_readings rm = bn::allan_read(model);
    // ARW/VRW vs configured, 10 % (the GM adds 0.6 % at 1 s, the estimate's
    // sd there is 0.2 %)
    std::snprintf(lab, sizeof lab, "%s%c %s", gyro ? "gyro " : "accel ", "xyz"[i],
                  gyro ? "ARW (deg/sqrt(h))" : "VRW (m/s/sqrt(h))");
    const double arw_read = gyro ? r.white * 180 / imu_test::kPi * 60 : r.white * 60;
    check_near(lab, arw_read, t.random_walk[i], 0, 0.10);
    std::snprintf(lab, sizeof lab, "%s%c bias instability (%s) at tau %g s", gyro ? "gyro " : "accel ",
                  "xyz"[i], gyro ? "deg/h" : "ug", r.bias_tau_s);
    check_near(lab, r.bias * (gyro ? dph : ug), rm.bias * (gyro ? dph : ug), 0, 0.10);
    check_true("  its flat part stands above the white noise", r.bias_resolved);
    std::printf("   (closed form read at tau %g s; GM sigma %g, hump 0.6174 sigma / 0.664 = %.4g)\n",
                rm.bias_tau_s, t.instability_sigma[i], 0.6174 * t.instability_sigma[i] / 0.664);
    // the whole curve, where it is well determined (>= 100 clusters: the
    // overlapping estimator's sd is below ~10 %; 3 sd allowed at 25 %)
    double worst = 0;
    for (std::size_t k = 0; k < c.size(); ++k)
      if (c[k].clusters >= 100) worst = std::fmax(worst, std::fabs(c[k].adev / model[k].adev - 1));
    std::snprintf(lab, sizeof lab, "%s%c curve vs closed form, max rel dev", gyro ? "gyro " : "accel ",
                  "xyz"[i]);
    check_near(lab, worst, 0, 0.25, 0);
  }
  return check_failures();
}
