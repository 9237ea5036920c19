/*
 * test_mech_stationary: the mechanization against closed-form physics.
 *
 *  1. Stationary at the thesis's site (lat 51.0794278, lon -114.132858,
 *     h 1106.6 m) for 1 h on error-free readings: the IMU at rest reads
 *     f_b = C_l2b [0, 0, g] and w_ib_b = C_l2b w_ie_l (constant), computed
 *     here from the conventions' DCM; the navigator must stay put.
 *  2. Schuler oscillation: a 0.01 m/s initial north velocity error with the
 *     height held; the north velocity error oscillates at the Schuler
 *     frequency sqrt(g/(M+h)) (period 2 pi sqrt(R/g), about 84.4 min; the
 *     Foucault modulation at We sin(lat) only scales the amplitude, it does
 *     not move the zero crossings).  3 h = two periods and more.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_math.h"
#include "borenav/bn_mech.h"
#include "check.h"

#define PI 3.14159265358979323846
static const double lat0 = 51.0794278 * PI / 180.0, lon0 = -114.132858 * PI / 180.0, h0 = 1106.6;

static void stationary_sample(const bn_earth *E, double rate_hz, double pitch, double roll,
                              double azi, bn_sample *s)
{
  bn_real C[3][3];
  double g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0);
  double w_ie[3] = {0.0, E->we_rps * cos(lat0), E->we_rps * sin(lat0)};
  double dt = 1.0 / rate_hz;
  int i;
  bn_euler_to_dcm((bn_real)pitch, (bn_real)roll, (bn_real)azi, C);
  s->dt_s = (bn_real)dt;
  for (i = 0; i < 3; ++i) {
    /* C_l2b = C_b2l^T: column i of C_b2l */
    s->dtheta_b[i] = (bn_real)(((double)C[1][i] * w_ie[1] + (double)C[2][i] * w_ie[2]) * dt);
    s->dv_b[i] = (bn_real)((double)C[2][i] * g * dt);
  }
}

static double enu_dist(const bn_mech *m, double *de, double *dn, double *du)
{
  bn_real M, N;
  bn_earth_radii(&m->cfg.earth, (bn_real)lat0, &M, &N);
  *dn = (bn_nav_state_lat(&m->x) - lat0) * ((double)M + h0);
  *de = (bn_nav_state_lon(&m->x) - lon0) * ((double)N + h0) * cos(lat0);
  *du = bn_nav_state_h(&m->x) - h0;
  return sqrt(*de * *de + *dn * *dn);
}

static double att_err(const bn_mech *m, double pitch, double roll, double azi)
{
  bn_real Ct[3][3], qt[4], qc[4], dq[4], rv[3], q[4];
  bn_euler_to_dcm((bn_real)pitch, (bn_real)roll, (bn_real)azi, Ct);
  bn_dcm_to_q((const bn_real(*)[3])Ct, qt);
  bn_q_conj(qt, qc);
  bn_nav_state_attitude(&m->x, q); /* the reference times the residual */
  bn_q_mul(qc, q, dq);
  bn_q_to_rotvec(dq, rv);
  return (double)bn_v3_norm(rv);
}

static void stationary(double rate_hz, double T)
{
  const double pitch = 2.0 * PI / 180, roll = -3.0 * PI / 180, azi = 97.675 * PI / 180;
  bn_mech m;
  bn_mech_cfg cfg = bn_mech_cfg_default();
  bn_nav_state x0;
  bn_real v0[3] = {0, 0, 0};
  bn_sample s;
  long k, n = (long)(T * rate_hz + 0.5);
  double de, dn, du, dh, maxh = 0.0, maxu = 0.0;
  char label[96];
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)pitch,
                   (bn_real)roll, (bn_real)azi);
  bn_nav_state_set_position(&x0, lat0, lon0, h0);
  bn_mech_init(&m, &cfg, &x0);
  stationary_sample(&cfg.earth, rate_hz, pitch, roll, azi, &s);
  for (k = 0; k < n; ++k) {
    if (bn_mech_step(&m, &s) != BN_OK) break;
    dh = enu_dist(&m, &de, &dn, &du);
    if (dh > maxh) maxh = dh;
    if (fabs(du) > maxu) maxu = fabs(du);
  }
  /* Double: the readings balance gravity and Earth rate to rounding
   * (1e-16 relative); what is left is integration truncation, far below
   * 1 cm, and the unstable vertical channel amplifies rounding by at most
   * cosh(T/570 s) ~ 300 over 1 h.  Float: one ulp of a 9.8 m/s^2 specific
   * force (5e-7 m/s^2) is a Schuler oscillation of up to 2 x 5e-7 / (g/R)
   * = 0.65 m, and the vertical channel grows that input error by
   * cosh(3600/570) ~ 280; horizontal 1 m and vertical 100 m bound it (the
   * float vertical channel must be aided, as it is in every real run). */
  /* Float at 400 Hz, in addition: the velocity increment C dv (~0.0245 m/s)
   * rounds at up to ~2e-9 m/s per step, and error-free constant input
   * repeats the same rounding every step, i.e. a bias of up to 8e-7 m/s^2
   * and a Schuler oscillation of up to 2 x 8e-7 / (g/R) = 1 m per axis: 3 m
   * bounds it.  Real, noisy input randomises this rounding. */
  snprintf(label, sizeof label, "stationary %g Hz %g s: max horizontal m", rate_hz, T);
  check_near(label, maxh, 0.0, BN_REAL_IS_FLOAT ? (rate_hz > 10.0 ? 3.0 : 1.0) : 0.01, 0.0);
  snprintf(label, sizeof label, "stationary %g Hz %g s: max vertical m", rate_hz, T);
  check_near(label, maxu, 0.0, BN_REAL_IS_FLOAT ? 100.0 : 0.01, 0.0);
  snprintf(label, sizeof label, "stationary %g Hz %g s: attitude err rad", rate_hz, T);
  /* float: the attitude follows the float position error through the
   * transport rate: up to 3 m / R = 5e-7 rad (measured 3.9e-7 at 400 Hz,
   * 1.1e-8 at 1 Hz); the residual q_lo keeps the per-step rounding of the
   * quaternion out (without it: 1.8e-3 rad).  2e-6 bounds it. */
  check_near(label, att_err(&m, pitch, roll, azi), 0.0, BN_REAL_IS_FLOAT ? 2e-6 : 1e-6, 0.0);
}

static void schuler(void)
{
  const double rate_hz = 1.0, T = 3.0 * 3600.0, v_err = 0.01;
  const double pitch = 0.0, roll = 0.0, azi = 30.0 * PI / 180;
  bn_mech m;
  bn_mech_cfg cfg = bn_mech_cfg_default();
  bn_nav_state x0;
  bn_real v0[3] = {0, (bn_real)v_err, 0}, M, N;
  bn_sample s;
  long k, n = (long)(T * rate_hz + 0.5);
  double prev_v = v_err, t_cross[16], g, R, T_theory, T_meas;
  int nc = 0;
  cfg.hold_height = 1;
  cfg.hold_height_m = (bn_real)h0;
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)pitch,
                   (bn_real)roll, (bn_real)azi);
  bn_nav_state_set_position(&x0, lat0, lon0, h0);
  bn_mech_init(&m, &cfg, &x0);
  stationary_sample(&cfg.earth, rate_hz, pitch, roll, azi, &s);
  for (k = 1; k <= n; ++k) {
    double v;
    if (bn_mech_step(&m, &s) != BN_OK) break;
    v = (double)m.x.v_l[1];
    if ((v > 0.0) != (prev_v > 0.0) && nc < 16) /* linear interpolation of the crossing */
      t_cross[nc++] = ((double)k - 1.0 + prev_v / (prev_v - v)) / rate_hz;
    prev_v = v;
  }
  bn_earth_radii(&cfg.earth, (bn_real)lat0, &M, &N);
  g = (double)bn_earth_gravity(&cfg.earth, (bn_real)lat0, (bn_real)h0);
  R = (double)M + h0;
  T_theory = 2.0 * PI * sqrt(R / g);
  check_true("Schuler: at least 4 zero crossings in 3 h", nc >= 4);
  if (nc >= 2) {
    /* the crossings are half a period apart: fit the span */
    T_meas = 2.0 * (t_cross[nc - 1] - t_cross[0]) / (double)(nc - 1);
    printf("Schuler: %d crossings, period %.2f s = %.3f min (theory 2 pi sqrt((M+h)/g) = %.3f min)\n",
           nc, T_meas, T_meas / 60.0, T_theory / 60.0);
    check_near("Schuler period vs 2 pi sqrt((M+h)/g) (s), 1 %", T_meas, T_theory, 0.0, 0.01);
    check_near("Schuler period vs 84.4 min (s), 1 %", T_meas, 84.4 * 60.0, 0.0, 0.01);
  }
}

int main(void)
{
  stationary(1.0, 3600.0);
  stationary(400.0, 3600.0);
  schuler();
  return check_failures();
}
