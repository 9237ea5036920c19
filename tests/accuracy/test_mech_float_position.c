/*
 * test_mech_float_position: a slow drift is not lost in the float build.
 *
 * 30 m/h at 400 Hz moves 2.1e-5 m per step, below the resolution of a float
 * latitude in radians (6e-8 rad x 6.37e6 m = 0.4 m): a plain float sum
 * would never move.  The position is kept as a compensated pair (TwoSum).
 *  (a) the accumulator alone: 14.4 M increments (10 h at 400 Hz) against the
 *      exact double product;
 *  (b) the whole mechanization moving north at a constant 30 m/h for 10 h
 *      at 400 Hz, height held (the thesis's pipe-length aid), on readings
 *      computed here: f_l = (2 w_ie + w_el) x v - g_l at the true position,
 *      f_b = C_l2b f_l, w_ib_b = C_l2b (w_ie + w_el), attitude constant in l.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_math.h"
#include "borenav/bn_mech.h"
#include "check.h"

#define PI 3.14159265358979323846

int main(void)
{
  const double lat0 = 51.0794278 * PI / 180.0, lon0 = -114.132858 * PI / 180.0, h0 = 1106.6;
  const double rate = 400.0, T = 10.0 * 3600.0, v = 30.0 / 3600.0, dt = 1.0 / rate;
  const long n = (long)(T * rate + 0.5);
  const bn_earth *E = bn_earth_wgs84();
  bn_real M, N;
  long k;
  bn_earth_radii(E, (bn_real)lat0, &M, &N);
  {
    bn_nav_state x;
    bn_real z[3] = {0, 0, 0};
    bn_real d = (bn_real)(v * dt / ((double)M + h0)), plain = (bn_real)lat0;
    double want = lat0 + (double)n * (double)d;
    bn_nav_state_set(&x, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, z, 0, 0, 0);
    for (k = 0; k < n; ++k) {
      bn_nav_state_add_position(&x, d, BN_R(0.0), BN_R(0.0));
      plain += d;
    }
    printf("accumulator: compensated error %.3e m, plain sum error %.3e m (of %.1f m)\n",
           (bn_nav_state_lat(&x) - want) * (double)M, ((double)plain - want) * (double)M,
           (want - lat0) * (double)M);
    /* Double: the pair's rounding is ~1e-24 m per step.  Float: each add
     * rounds d + lo, |lo| <= ulp(lat)/2 = 3e-8 rad, at ulp(3e-8)/2 =
     * 1.8e-15 rad = 1.1e-8 m; a constant increment can repeat that rounding
     * every step, so 14.4 M steps are bounded by 0.163 m (5e-4 of the 300 m;
     * the plain float sum loses all of it). */
    check_near("compensated latitude after 10 h (m)", (bn_nav_state_lat(&x) - lat0) * (double)M,
               (want - lat0) * (double)M, BN_REAL_IS_FLOAT ? 0.163 : 1e-6, 0.0);
    if (BN_REAL_IS_FLOAT)
      check_true("a plain float sum loses more than 100 m of the 300 m",
                 fabs(((double)plain - want) * (double)M) > 100.0);
  }
  {
    bn_mech m;
    bn_mech_cfg cfg = bn_mech_cfg_default();
    bn_nav_state x0;
    bn_real v0[3] = {0, (bn_real)v, 0}, C[3][3];
    const double pitch = 1.0 * PI / 180, roll = 2.0 * PI / 180, azi = 40.0 * PI / 180;
    double north, want;
    cfg.hold_height = 1;
    cfg.hold_height_m = (bn_real)h0;
    bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)pitch,
                     (bn_real)roll, (bn_real)azi);
  bn_nav_state_set_position(&x0, lat0, lon0, h0);
    bn_mech_init(&m, &cfg, &x0);
    bn_euler_to_dcm((bn_real)pitch, (bn_real)roll, (bn_real)azi, C);
    for (k = 1; k <= n; ++k) {
      double tm = ((double)k - 0.5) * dt, lat = lat0 + v * tm / ((double)M + h0);
      double we = E->we_rps, g = (double)bn_earth_gravity(E, (bn_real)lat, (bn_real)h0);
      double w_ie[3] = {0.0, we * cos(lat), we * sin(lat)};
      double w_el[3] = {-v / ((double)M + h0), 0.0, 0.0};
      double vv[3] = {0.0, v, 0.0}, a[3], f[3], w[3];
      bn_sample s;
      int i;
      for (i = 0; i < 3; ++i) a[i] = 2.0 * w_ie[i] + w_el[i];
      f[0] = a[1] * vv[2] - a[2] * vv[1];
      f[1] = a[2] * vv[0] - a[0] * vv[2];
      f[2] = a[0] * vv[1] - a[1] * vv[0] + g;
      for (i = 0; i < 3; ++i) w[i] = w_ie[i] + w_el[i];
      s.dt_s = (bn_real)dt;
      for (i = 0; i < 3; ++i) {
        s.dv_b[i] = (bn_real)(((double)C[0][i] * f[0] + (double)C[1][i] * f[1] +
                               (double)C[2][i] * f[2]) * dt);
        s.dtheta_b[i] = (bn_real)(((double)C[0][i] * w[0] + (double)C[1][i] * w[1] +
                                   (double)C[2][i] * w[2]) * dt);
      }
      if (bn_mech_step(&m, &s) != BN_OK) break;
    }
    north = (bn_nav_state_lat(&m.x) - lat0) * ((double)M + h0);
    want = v * T;
    printf("mechanization 10 h at 400 Hz, 30 m/h north: %.4f m (want %.4f m)\n", north, want);
    /* Double: truncation only (the readings are mid-interval values, exact
     * to O(dt^2) for this slow motion): 1 cm.  Float: the Schuler-bounded
     * rounding of the velocity increments (test_mech_stationary: up to 3 m
     * at 400 Hz) plus the accumulator's 0.163 m above; without the
     * compensated sum the run would end at 0 m. */
    check_near("north travel after 10 h (m)", north, want, BN_REAL_IS_FLOAT ? 3.2 : 0.01, 0.0);
  }
  return check_failures();
}
