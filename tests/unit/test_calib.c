/*
 * test_calib.c: bn_calib_apply against the sensor model it inverts,
 * evaluated here: raw = (I + S) true + b (thesis eq. 2.4 and 2.11 with
 * misalignment).  Compensating the raw readings must give back the true
 * rates and specific forces; on increments the bias enters times dt.
 * Also the refusals: non-finite, out-of-range and singular parameters,
 * dt <= 0, a NaN sample.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_calib.h"
#include "check.h"

#define RL(x) ((bn_real)(x))

int main(void)
{
  bn_calib_params p = bn_calib_params_zero();
  bn_calib c;
  const double Sa[3][3] = {{-4.1e-4, 2.0e-4, -1.5e-4}, {3.0e-5, -6.3e-4, 8.0e-5}, {-2.2e-4, 1.1e-4, -3.6e-4}};
  const double Sg[3][3] = {{1e-4, -3e-5, 2e-5}, {4e-5, -2e-4, 1e-5}, {0.0, 5e-5, 3e-4}};
  const double ba[3] = {0.00182, 0.00095, 0.00174};
  const double bg[3] = {-0.0000203 * 0.0174532925, -0.0001198 * 0.0174532925, 0.0001566 * 0.0174532925};
  const double ft[3] = {1.2, -3.4, 9.1}, wt[3] = {0.01, -0.2, 0.05};
  const double dt = 0.0025;
  double raw_f[3], raw_w[3];
  bn_sample s, o;
  int i, j;
  for (i = 0; i < 3; ++i) {
    p.accel_bias_mps2[i] = RL(ba[i]);
    p.gyro_bias_rps[i] = RL(bg[i]);
    for (j = 0; j < 3; ++j) {
      p.accel_sm[i][j] = RL(Sa[i][j]);
      p.gyro_sm[i][j] = RL(Sg[i][j]);
    }
  }
  check_true("init", bn_calib_init(&c, &p) == BN_OK);
  for (i = 0; i < 3; ++i) {
    raw_f[i] = ba[i] + ft[i];
    raw_w[i] = bg[i] + wt[i];
    for (j = 0; j < 3; ++j) {
      raw_f[i] += (double)p.accel_sm[i][j] * ft[j];
      raw_w[i] += (double)p.gyro_sm[i][j] * wt[j];
    }
  }
  s.dt_s = RL(dt);
  for (i = 0; i < 3; ++i) {
    s.dv_b[i] = RL(raw_f[i] * dt);
    s.dtheta_b[i] = RL(raw_w[i] * dt);
  }
  check_true("apply", bn_calib_apply(&c, &s, &o) == BN_OK);
  /* double: a 3x3 adjugate inverse and one product on O(10) inputs, a few
   * tens of eps relative; float: the same in float, 1e-6 relative */
  for (i = 0; i < 3; ++i) {
    char label[64];
    snprintf(label, sizeof label, "dv_b[%d] / dt = true f (m/s^2)", i);
    check_near(label, (double)o.dv_b[i] / dt, ft[i], 0.0, BN_REAL_IS_FLOAT ? 2e-6 : 1e-13);
    snprintf(label, sizeof label, "dtheta_b[%d] / dt = true w (rad/s)", i);
    check_near(label, (double)o.dtheta_b[i] / dt, wt[i], BN_REAL_IS_FLOAT ? 2e-8 : 1e-16,
               BN_REAL_IS_FLOAT ? 2e-6 : 1e-13);
  }
  check_true("dt preserved", o.dt_s == s.dt_s);
  {
    bn_real w[3], f[3], wm[3], fm[3];
    for (i = 0; i < 3; ++i) { wm[i] = RL(raw_w[i]); fm[i] = RL(raw_f[i]); }
    bn_calib_apply_rates(&c, wm, fm, w, f);
    check_near("apply_rates f_z", (double)f[2], ft[2], 0.0, BN_REAL_IS_FLOAT ? 2e-6 : 1e-13);
    check_near("apply_rates w_y", (double)w[1], wt[1], 0.0, BN_REAL_IS_FLOAT ? 2e-6 : 1e-13);
  }
  /* in place */
  o = s;
  bn_calib_apply(&c, &o, &o);
  check_near("in-place apply dv_b[0]/dt", (double)o.dv_b[0] / dt, ft[0], 0.0, BN_REAL_IS_FLOAT ? 2e-6 : 1e-13);
  /* zero parameters copy the input */
  {
    bn_calib_params z = bn_calib_params_zero();
    bn_calib_init(&c, &z);
    bn_calib_apply(&c, &s, &o);
    check_true("zero calibration is the identity", o.dv_b[1] == s.dv_b[1] && o.dtheta_b[2] == s.dtheta_b[2]);
  }
  /* refusals */
  {
    bn_calib_params q = p;
    q.accel_sm[1][1] = RL(0.7);
    check_true("scale factor 0.7 refused (BN_E_RANGE)", bn_calib_init(&c, &q) == BN_E_RANGE);
    q = p;
    q.gyro_bias_rps[0] = RL(NAN);
    check_true("NaN parameter refused", bn_calib_init(&c, &q) == BN_E_NANINF);
    q = p;
    /* I + S singular within range: rows (0.5, 0.5, 0) and (0.5, 0.5, 0) */
    q.accel_sm[0][0] = RL(-0.5); q.accel_sm[0][1] = RL(0.5);
    q.accel_sm[1][0] = RL(0.5); q.accel_sm[1][1] = RL(-0.5);
    check_true("singular I + S refused", bn_calib_init(&c, &q) == BN_E_SINGULAR);
    bn_calib_init(&c, &p);
    s.dt_s = RL(0.0);
    check_true("dt = 0 refused", bn_calib_apply(&c, &s, &o) == BN_E_ARG);
    s.dt_s = RL(dt);
    s.dv_b[2] = RL(INFINITY);
    check_true("Inf sample refused", bn_calib_apply(&c, &s, &o) == BN_E_NANINF);
  }
  return check_failures();
}
