// test_flp_arw.cpp: what the FLP can and cannot do to a white-noise gyro
// (docs/frontend.md, section 3), against oracles it did not compute:
//  - the Allan deviation of white rate noise is s sqrt(dt/tau) (IEEE Std
//    952); a filter whose DC gain is 1 leaves it unchanged at tau far above
//    its memory: at tau = 1000 s (20 M) the filtered output's Allan ARW must
//    equal the input's within 15 % (overlapping estimator on 24 h: ~5 %
//    relative sd), although its per-sample standard deviation is cut to
//    below 0.4 of the input's (the thesis's "ARW" metric);
//  - the thesis's step size 1/(lambda_max + lambda_min) on a channel whose
//    mean is small against its noise (an East-West gyro) fails the
//    mean-square bound (mu M r0 > 2) and diverges; bn_flp_init refuses it
//    when given the input power.
// Data: 24 h of 1 Hz white noise at the LN-200's ARW (2.04e-5 rad/s per 1 s
// sample) about an Earth-rate mean, seeded (tests/common/rng.h).
#include <cmath>
#include <cstdio>
#include <vector>

#include "borenav/bn_flp.h"
#include "check.h"
#include "flp_tools.h"
#include "test_rng.h"

int main()
{
  const double kDeg = 3.14159265358979323846 / 180.0, sd = 0.07 * kDeg / 60.0;
  const long N = 86400, skip = 3600;
  const int M = 50;
  // gyro x of a level IMU at 51.08 deg N heading 97.7 deg: mean -4.5e-5 rad/s
  for (int ch = 0; ch < 2; ++ch) {
    const double mean = ch == 0 ? -4.5e-5 : -7.6e-6;
    test_rng r;
    test_rng_seed(&r, 42 + ch);
    std::vector<double> x(N);
    for (double &v : x) v = mean + sd * test_rng_normal(&r);
    std::vector<double> head(x.begin(), x.begin() + 1200);
    bn::flp_eigen e = bn::flp_estimate(head, M, false);
    std::printf("channel mean %.3g: mu_thesis %.3g, mu M r0 = %.2f\n", mean, e.mu_thesis,
                e.mu_thesis * M * e.power);
    std::vector<bn_real> w(M), h(2 * M);
    bn_flp f;
    bn_flp_cfg c = bn_flp_cfg_default(M);
    c.normalized = 0;
    c.mean_mode = BN_FLP_MEAN_NONE;
    c.mu = static_cast<bn_real>(e.mu_thesis);
    c.input_power = static_cast<bn_real>(e.power);
    bn_status st = bn_flp_init(&f, &c, w.data(), h.data());
    if (ch == 1) {
      check_true("East-West gyro: the thesis mu fails mu M r0 < 2 (BN_E_RANGE)",
                 st == BN_E_RANGE && e.mu_thesis * M * e.power > 2.0);
      c.input_power = BN_R(0.0);
      bn_flp_init(&f, &c, w.data(), h.data());
      bool diverged = false;
      for (long k = 0; k < N && !diverged; ++k)
        diverged = bn_flp_step(&f, static_cast<bn_real>(x[k]), nullptr, nullptr) == BN_E_STATE;
      check_true("... and diverges when run unchecked", diverged);
      continue;
    }
    check_true("North-South gyro: the thesis mu passes the check", st == BN_OK);
    // a tenth of the thesis mu: the form that does cut the per-sample sd
    c.mu = static_cast<bn_real>(0.1 * e.mu_thesis);
    bn_flp_init(&f, &c, w.data(), h.data());
    std::vector<double> y;
    y.reserve(N);
    for (long k = 0; k < N; ++k) {
      bn_real o;
      bn_flp_step(&f, static_cast<bn_real>(x[k]), &o, nullptr);
      if (k >= skip) y.push_back(static_cast<double>(o));
    }
    std::vector<double> xs(x.begin() + skip, x.end());
    double m_in = 0, m_out = 0, v_in = 0, v_out = 0;
    for (std::size_t k = 0; k < xs.size(); ++k) { m_in += xs[k]; m_out += y[k]; }
    m_in /= static_cast<double>(xs.size());
    m_out /= static_cast<double>(xs.size());
    for (std::size_t k = 0; k < xs.size(); ++k) {
      v_in += (xs[k] - m_in) * (xs[k] - m_in);
      v_out += (y[k] - m_out) * (y[k] - m_out);
    }
    double ratio = std::sqrt(v_out / v_in);
    char l[120];
    std::snprintf(l, sizeof l, "per-sample sd cut to %.3f of the input (thesis metric %.4f deg/sqrt(h))",
                  ratio, 0.07 * ratio);
    check_true(l, ratio < 0.4);
    double a_in = bn::allan_deviation(xs, 1.0, 1000), a_out = bn::allan_deviation(y, 1.0, 1000);
    check_near("input Allan ARW at 1000 s = the simulated ARW (deg/sqrt(h))",
               a_in * std::sqrt(1000.0) / kDeg * 60.0, 0.07, 0.0, 0.15);
    check_near("filtered Allan ARW at 1000 s = the input's (deg/sqrt(h))",
               a_out * std::sqrt(1000.0) / kDeg * 60.0, a_in * std::sqrt(1000.0) / kDeg * 60.0, 0.0, 0.15);
    check_near("DC gain: mean out = mean in (rad/s)", m_out, m_in, 0.02 * std::fabs(m_in), 0.0);
  }
  return check_failures();
}
