// test_imu_six_position.cpp: the thesis's six-position (up/down) calibration
// (section 2.3.1, equations 2.9, 2.10, 2.14) applied to a simulated set made
// by the ln200 error model on exact stationary inputs (imu_static.h): each
// body axis up then down, 20 min each at 400 Hz, one continuous run (the
// turn-on values stay, the Gauss-Markov state runs on; the rotations between
// positions are not simulated).  The formulas
//   accel  b = (l_up + l_down) / 2,  s = (l_up - l_down - 2 g) / (2 g)
//   gyro   d = (l_up + l_down) / 2
// must give back the drawn turn-on biases and scale factors within the
// noise bound of 20-min means: sd_pos^2 = N^2 / T + var of a GM's T-mean,
//   sigma^2 (2 tc / T) (1 - (tc / T)(1 - exp(-T / tc))),
// and for (up + down)/2 at most sd_pos (the two positions' GM errors may be
// correlated; the bound takes them fully correlated).  4 sd allowed, plus the
// misalignment cross-coupling of the horizontal Earth rate for the gyros
// (|m| We cos lat <= 4 sigma_m We = 0.003 deg/h), which the formula does not
// remove.
#include <cmath>
#include <cstdio>

#include "check.h"
#include "imu_model.h"
#include "../unit/imu_static.h"

int main()
{
  bn_check_verbose = 1;
  bn::imu_spec s;
  bn::imu_spec_builtin("ln200", s);
  const double dt = 1.0 / 400.0, T = 1200.0;
  const long n = static_cast<long>(T / dt);
  const double lat = 51.0794278 * imu_test::kPi / 180.0, h = 1106.6;
  const double g = imu_test::gravity(lat, h);
  bn::imu_model m(s, 20261213);
  bn::imu_conditions still;
  double l[3][2][2];  // [axis][up=0/down=1][gyro=0/accel=1], means (rad/s, m/s^2)
  double t = 0;
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 2; ++d) {
      double C[3][3];
      imu_test::axis_up(k, d == 0 ? 1 : -1, C);
      const imu_test::static_input in = imu_test::stationary(C, lat, h);
      double xth[3], xv[3];
      for (int i = 0; i < 3; ++i) xth[i] = in.w_b[i] * dt, xv[i] = in.f_b[i] * dt;
      double sg = 0, sa = 0;
      for (long j = 0; j < n; ++j) {
        t += dt;
        bn::imu_output o = m.apply(xth, xv, dt, t, still);
        sg += o.dtheta[k];
        sa += o.dv[k];
      }
      l[k][d][0] = sg / T;
      l[k][d][1] = sa / T;
    }
  const double dph = 180.0 / imu_test::kPi * 3600.0, ug = 1e6 / 9.80665;
  auto gm_mean_var = [](double sig, double tc, double Tl) {
    return sig * sig * (2 * tc / Tl) * (1 - (tc / Tl) * (1 - std::exp(-Tl / tc)));
  };
  for (int k = 0; k < 3; ++k) {
    char lab[128];
    // gyros
    {
      const double N = bn::imu_model::rw_si(s.gyro, 0, k);
      const double sig = s.gyro.instability_sigma[k] * bn::imu_model::bias_unit_si(0);
      const double sd = std::sqrt(N * N / T + gm_mean_var(sig, s.gyro.instability_tau_s[k], T));
      const double d = (l[k][0][0] + l[k][1][0]) / 2;
      const double cross = 4 * s.gyro.misalign_sigma_urad[k] * 1e-6 * imu_test::kWe;
      std::snprintf(lab, sizeof lab, "gyro %c drift d (deg/h), 4 sd = %.3g", "xyz"[k], 4 * sd * dph);
      check_near(lab, d * dph, m.gyro_truth().bias[k] * dph, (4 * sd + cross) * dph, 0);
    }
    // accelerometers
    {
      const double N = bn::imu_model::rw_si(s.accel, 1, k);
      const double sig = s.accel.instability_sigma[k] * bn::imu_model::bias_unit_si(1);
      const double sd = std::sqrt(N * N / T + gm_mean_var(sig, s.accel.instability_tau_s[k], T));
      const double b = (l[k][0][1] + l[k][1][1]) / 2;
      const double sf = (l[k][0][1] - l[k][1][1] - 2 * g) / (2 * g);
      std::snprintf(lab, sizeof lab, "accel %c bias b (ug), 4 sd = %.3g", "xyz"[k], 4 * sd * ug);
      check_near(lab, b * ug, m.accel_truth().bias[k] * ug, 4 * sd * ug, 0);
      std::snprintf(lab, sizeof lab, "accel %c scale factor s (ppm), 4 sd = %.3g", "xyz"[k],
                    4 * sd / g * 1e6);
      check_near(lab, sf * 1e6, m.accel_truth().scale[k] * 1e6, 4 * sd / g * 1e6, 0);
    }
    std::printf("   axis %c means: gyro up %.6f down %.6f deg/s; accel up %.5f down %.5f m/s^2\n",
                "xyz"[k], l[k][0][0] * 180 / imu_test::kPi, l[k][1][0] * 180 / imu_test::kPi,
                l[k][0][1], l[k][1][1]);
  }
  return check_failures();
}
