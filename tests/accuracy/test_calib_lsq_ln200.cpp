// test_calib_lsq_ln200.cpp: borenav calibrate's pipeline (cli/calib_fit.h:
// blocks -> static windows found from the data -> 12-parameter least squares
// and gyro biases) on a six-position set made by the project's LN-200 error
// model (cli/imu_model.h, built-in ln200: turn-on bias, scale factor,
// misalignment, white noise, Gauss-Markov instability, quantization) at
// 400 Hz, 20 min per position, one continuous run, exact stationary inputs
// (tests/unit/imu_static.h).  Oracle: the values the model drew
// (accel_truth(), gyro_truth()); bound: 4 sd of a window mean,
//   sd_w^2 = N^2 / T + sigma_gm^2 (2 tc / T) (1 - (tc / T)(1 - exp(-T / tc)))
// (white noise N, Gauss-Markov sigma and tc), taken fully correlated between
// windows (the GM state runs on): bias <= sd_w, scale factor and
// misalignment <= sd_w / g (a difference of two windows over 2 g, the two
// errors anti-correlated at worst); gyro bias <= sd_w plus the misalignment
// and scale-factor coupling of the Earth rate the static fit cannot remove
// (4 sigma_m We + 4 sigma_s We).
#include <cmath>
#include <cstdio>

#include "calib_fit.h"
#include "check.h"
#include "imu_model.h"
#include "../unit/imu_static.h"

int main()
{
  bn::imu_spec s;
  bn::imu_spec_builtin("ln200", s);
  const double dt = 1.0 / 400.0, T = 1200.0;
  const long n = static_cast<long>(T / dt + 0.5);  // NOLINT(bugprone-incorrect-roundings): T / dt > 0
  const double lat = 51.0794278 * imu_test::kPi / 180.0, h = 1106.6;
  const double g = imu_test::gravity(lat, h);
  bn::imu_model m(s, 777);
  bn::imu_conditions still;
  bn::block_builder bb(400);
  double t = 0;
  long line = 0;
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 2; ++d) {
      double C[3][3];
      imu_test::axis_up(k, d == 0 ? 1 : -1, C);
      const imu_test::static_input in = imu_test::stationary(C, lat, h);
      double xth[3], xv[3];
      for (int i = 0; i < 3; ++i) xth[i] = in.w_b[i] * dt, xv[i] = in.f_b[i] * dt;
      for (long j = 0; j < n; ++j) {
        t += dt;
        bn::imu_output o = m.apply(xth, xv, dt, t, still);
        double w[3], f[3];
        for (int i = 0; i < 3; ++i) w[i] = o.dtheta[i] / dt, f[i] = o.dv[i] / dt;
        bb.add(t, dt, ++line, w, f);
      }
    }
  bb.finish();
  std::vector<bn::static_window> win;
  std::string err;
  bool ok = bn::find_static_windows(bb.blocks(), bn::segment_options(), win, err);
  check_true(("six windows found: " + err).c_str(), ok && win.size() == 6);
  bn::calib_fit_result r;
  ok = ok && bn::fit_multi_position(win, g, imu_test::kWe, lat, r, err);
  check_true(("least squares: " + err).c_str(), ok);
  if (!ok) return check_failures();

  auto gm_mean_var = [](double sig, double tc, double Tl) {
    return sig * sig * (2 * tc / Tl) * (1 - (tc / Tl) * (1 - std::exp(-Tl / tc)));
  };
  const double ug = 1e6 / 9.80665, dph = 180.0 / imu_test::kPi * 3600.0;
  const double Tw = win[0].s.T;  // window length after the trimmed blocks
  char lab[128];
  for (int i = 0; i < 3; ++i) {
    const double Na = bn::imu_model::rw_si(s.accel, 1, i);
    const double sga = s.accel.instability_sigma[i] * bn::imu_model::bias_unit_si(1);
    const double sda = std::sqrt(Na * Na / Tw + gm_mean_var(sga, s.accel.instability_tau_s[i], Tw));
    std::snprintf(lab, sizeof lab, "accel %c bias (ug), 4 sd = %.3g", "xyz"[i], 4 * sda * ug);
    check_near(lab, r.cal.accel_bias_mps2[i] * ug, m.accel_truth().bias[i] * ug, 4 * sda * ug, 0);
    for (int j = 0; j < 3; ++j) {
      double want = i == j ? m.accel_truth().scale[i] : m.accel_truth().misalign[i][j];
      std::snprintf(lab, sizeof lab, "accel S_%c%c (ppm | urad), 4 sd = %.3g", "xyz"[i], "xyz"[j],
                    4 * sda / g * 1e6);
      check_near(lab, r.cal.accel_sm[i][j] * 1e6, want * 1e6, 4 * sda / g * 1e6, 0);
    }
    const double Ng = bn::imu_model::rw_si(s.gyro, 0, i);
    const double sgg = s.gyro.instability_sigma[i] * bn::imu_model::bias_unit_si(0);
    const double sdg = std::sqrt(Ng * Ng / Tw + gm_mean_var(sgg, s.gyro.instability_tau_s[i], Tw));
    const double cross = 4 * (s.gyro.misalign_sigma_urad[i] + s.gyro.scale_sigma_ppm[i]) * 1e-6 * imu_test::kWe;
    std::snprintf(lab, sizeof lab, "gyro %c bias (deg/h), 4 sd = %.3g", "xyz"[i], 4 * sdg * dph);
    check_near(lab, r.cal.gyro_bias_rps[i] * dph, m.gyro_truth().bias[i] * dph, (4 * sdg + cross) * dph, 0);
  }
  // the fit's own standard deviations (white-noise assumption) are below
  // the bound that includes the instability; its residual-based ones see
  // the instability: report both
  std::printf("fit sd (white-noise) b_z %.3g ug, from residuals %.3g ug\n", r.accel_bias_sd[2] * ug,
              r.accel_bias_sd_resid[2] * ug);
  return check_failures();
}
