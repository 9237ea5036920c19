/*
 * test_mech_rotation: the attitude update against closed-form rotations.
 *
 * Oracles (computed here from the motion, never by the mechanization):
 *  1. Constant rate w about a body axis u with the Earth turning beneath:
 *     C_b2l(t) = C0 R(u, w t), l fixed to the Earth at a fixed point.  The
 *     gyro increment over (t0, t1] is the exact integral of
 *     w_ib_b = w u + R(u, -w t) C0^T w_ie_l:
 *       int R(u,-wt) a dt = a (S1-S0)/w + (u x a)(C1-C0)/w
 *                           + u (u.a) [(t1-t0) - (S1-S0)/w],
 *     S = sin(wt), C = cos(wt); the accelerometer increment likewise with
 *     a = C0^T [0, 0, g].  Exact attitude is C0 R(u, w t).
 *  2. Classical coning, Earth rate switched off (We = 0, so l is inertial):
 *     C(t) = Rz(W t) Rx(alpha) Rz(-W t), whose body rate is
 *     w_b = W [-sin a sin Wt, sin a cos Wt, cos a - 1] (derivation in
 *     docs/mechanization.md), integrated exactly per interval.  The
 *     single-sample update drifts about z at W a^2 (W dt)^2 / 12 for small
 *     alpha (Ignagni 1990: the uncorrected coning error); the two-sample
 *     correction leaves W a^2 (W dt)^4 / 960.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_math.h"
#include "borenav/bn_mech.h"
#include "check.h"

#define M_PI 3.14159265358979323846

static const double lat0 = 51.0794278 * M_PI / 180.0, lon0 = -114.132858 * M_PI / 180.0,
                    h0 = 1106.6;

/* R(u, th) a (Rodrigues), double */
static void rot(const double u[3], double th, const double a[3], double out[3])
{
  double c = cos(th), s = sin(th);
  double ua = u[0] * a[0] + u[1] * a[1] + u[2] * a[2];
  double uxa[3] = {u[1] * a[2] - u[2] * a[1], u[2] * a[0] - u[0] * a[2],
                   u[0] * a[1] - u[1] * a[0]};
  int i;
  for (i = 0; i < 3; ++i) out[i] = a[i] * c + uxa[i] * s + u[i] * ua * (1.0 - c);
}

/* int_{t0}^{t1} R(u, -w t) a dt */
static void int_rot(const double u[3], double w, const double a[3], double t0, double t1,
                    double out[3])
{
  double S = (sin(w * t1) - sin(w * t0)) / w, Cc = (cos(w * t1) - cos(w * t0)) / w;
  double ua = u[0] * a[0] + u[1] * a[1] + u[2] * a[2];
  double uxa[3] = {u[1] * a[2] - u[2] * a[1], u[2] * a[0] - u[0] * a[2],
                   u[0] * a[1] - u[1] * a[0]};
  int i;
  for (i = 0; i < 3; ++i) out[i] = a[i] * S + uxa[i] * Cc + u[i] * ua * ((t1 - t0) - S);
}

static void m3d_mul(double A[3][3], double B[3][3], double out[3][3])
{
  int i, j;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) out[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
}

/* angle of the rotation C_est^T C_true (rad), from the trace */
static double dcm_angle(bn_real Ce[3][3], double Ct[3][3])
{
  double tr = 0.0, c;
  int i, k;
  for (i = 0; i < 3; ++i)
    for (k = 0; k < 3; ++k) tr += (double)Ce[k][i] * Ct[k][i];
  c = 0.5 * (tr - 1.0);
  if (c > 1.0) c = 1.0;
  /* acos loses precision near 0: use the skew part instead */
  {
    double Rm[3][3], v[3];
    int j;
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j) {
        Rm[i][j] = 0.0;
        for (k = 0; k < 3; ++k) Rm[i][j] += (double)Ce[k][i] * Ct[k][j];
      }
    v[0] = 0.5 * (Rm[2][1] - Rm[1][2]);
    v[1] = 0.5 * (Rm[0][2] - Rm[2][0]);
    v[2] = 0.5 * (Rm[1][0] - Rm[0][1]);
    return atan2(sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), c);
  }
}

static void rot_matrix(const double u[3], double th, double R[3][3])
{
  double e[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, col[3];
  int i, j;
  for (j = 0; j < 3; ++j) {
    rot(u, th, e[j], col);
    for (i = 0; i < 3; ++i) R[i][j] = col[i];
  }
}

/* constant rate about body axis `axis`, for T seconds at `rate` Hz */
static double run_constant_rate(int axis, double rate_hz, double T, int first_order)
{
  const bn_earth *E = bn_earth_wgs84();
  double u[3] = {0, 0, 0};
  double w = 1.0 * M_PI / 180.0; /* 1 deg/s, the thesis's lab rotations */
  double dt = 1.0 / rate_hz, C0[3][3], Ct[3][3], R[3][3], w_ie[3], g, a_w[3], a_f[3];
  double g_up[3];
  bn_real C0r[3][3], Ce[3][3], v0[3] = {0, 0, 0};
  bn_mech m;
  bn_mech_cfg cfg = bn_mech_cfg_default();
  bn_nav_state x0;
  long k, n = (long)(T * rate_hz + 0.5);
  int i, j;
  u[axis] = 1.0;
  cfg.first_order = (uint8_t)first_order;
  bn_euler_to_dcm((bn_real)(10.0 * M_PI / 180), (bn_real)(-20.0 * M_PI / 180),
                  (bn_real)(97.675 * M_PI / 180), C0r);
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) C0[i][j] = (double)C0r[i][j];
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0,
                   (bn_real)(10.0 * M_PI / 180), (bn_real)(-20.0 * M_PI / 180),
                   (bn_real)(97.675 * M_PI / 180));
  bn_mech_init(&m, &cfg, &x0);
  w_ie[0] = 0.0; w_ie[1] = E->we_rps * cos(lat0); w_ie[2] = E->we_rps * sin(lat0);
  g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0);
  g_up[0] = 0; g_up[1] = 0; g_up[2] = g;
  for (i = 0; i < 3; ++i) {
    a_w[i] = C0[0][i] * w_ie[0] + C0[1][i] * w_ie[1] + C0[2][i] * w_ie[2];
    a_f[i] = C0[0][i] * g_up[0] + C0[1][i] * g_up[1] + C0[2][i] * g_up[2];
  }
  for (k = 1; k <= n; ++k) {
    double t0 = (double)(k - 1) * dt, t1 = (double)k * dt, dth[3], dv[3];
    bn_sample s;
    int_rot(u, w, a_w, t0, t1, dth);
    int_rot(u, w, a_f, t0, t1, dv);
    for (i = 0; i < 3; ++i) dth[i] += w * u[i] * dt;
    s.dt_s = (bn_real)dt;
    for (i = 0; i < 3; ++i) {
      s.dtheta_b[i] = (bn_real)dth[i];
      s.dv_b[i] = (bn_real)dv[i];
    }
    if (bn_mech_step(&m, &s) != BN_OK) return 1e9;
  }
  rot_matrix(u, w * (double)n * dt, R);
  m3d_mul(C0, R, Ct);
  {
    bn_real q[4];
    bn_nav_state_attitude(&m.x, q);
    bn_q_to_dcm(q, Ce);
  }
  return dcm_angle(Ce, Ct);
}

/* classical coning for T s: returns the attitude error about the cone axis
 * z (rad, signed: the z part of the rotation vector of C_est^T C_true) */
static double run_coning(double alpha, double W, double rate_hz, double T, int coning,
                         int first_order)
{
  double dt = 1.0 / rate_hz, sa = sin(alpha), ca = cos(alpha), g = 9.8;
  bn_mech m;
  bn_mech_cfg cfg = bn_mech_cfg_default();
  bn_nav_state x0;
  bn_real v0[3] = {0, 0, 0}, Ce[3][3], Cr[3][3];
  double Ct[3][3], A[3][3], B[3][3], At[3][3], tmp[3][3], ez[3] = {0, 0, 1}, ex[3] = {1, 0, 0};
  long k, n = (long)(T * rate_hz + 0.5);
  int i, j;
  cfg.earth.we_rps = 0.0; /* l is then an inertial frame */
  cfg.coning = (uint8_t)coning;
  cfg.first_order = (uint8_t)first_order;
  cfg.hold_height = 1;
  cfg.hold_height_m = 0;
  bn_nav_state_set(&x0, (bn_real)lat0, BN_R(0.0), BN_R(0.0), v0, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  /* q(0) = Rx(alpha) as a DCM: rows of Rx in conventions' pitch form */
  bn_euler_to_dcm((bn_real)alpha, BN_R(0.0), BN_R(0.0), Cr); /* Rx(theta) */
  bn_dcm_to_q((const bn_real(*)[3])Cr, x0.q_b2l);
  bn_mech_init(&m, &cfg, &x0);
  for (k = 1; k <= n; ++k) {
    double t0 = (double)(k - 1) * dt, t1 = (double)k * dt;
    bn_sample s;
    double c1 = cos(W * t1), c0 = cos(W * t0), s1 = sin(W * t1), s0 = sin(W * t0);
    s.dt_s = (bn_real)dt;
    s.dtheta_b[0] = (bn_real)(sa * (c1 - c0));
    s.dtheta_b[1] = (bn_real)(sa * (s1 - s0));
    s.dtheta_b[2] = (bn_real)(W * (ca - 1.0) * dt);
    s.dv_b[0] = (bn_real)(g * sa * (c1 - c0) / W);
    s.dv_b[1] = (bn_real)(g * sa * (s1 - s0) / W);
    s.dv_b[2] = (bn_real)(g * ca * dt);
    if (bn_mech_step(&m, &s) != BN_OK) return 1e9;
  }
  rot_matrix(ez, W * (double)n * dt, A);
  rot_matrix(ex, alpha, B);
  rot_matrix(ez, -W * (double)n * dt, At);
  m3d_mul(A, B, tmp);
  m3d_mul(tmp, At, Ct);
  {
    bn_real q[4];
    bn_nav_state_attitude(&m.x, q);
    bn_q_to_dcm(q, Ce);
  }
  {
    double Rm[3][3];
    int k2;
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j) {
        Rm[i][j] = 0.0;
        for (k2 = 0; k2 < 3; ++k2) Rm[i][j] += (double)Ce[k2][i] * Ct[k2][j];
      }
    /* z of the skew part, in the frame of the true attitude's cone axis */
    return 0.5 * (Rm[1][0] - Rm[0][1]);
  }
}

int main(void)
{
  char label[96];
  int axis;
  /* Constant rate 1 deg/s for 360 s (a full turn) at 1 Hz.  The increments
   * are exact; the two-sample coning term removes the body-rate x Earth-rate
   * non-commutativity to O(dt^3) per step: measured 1e-8 rad at 1 Hz,
   * falling as dt^3 (1e-11 at 10 Hz).  The bound 5e-8 rad leaves margin for
   * the velocity-to-attitude coupling through the transport rate.  Float:
   * each step's exponential and product round at ~6e-8 rad; 360 steps of
   * random-walk-like rounding stay under 2e-5 rad. */
  double tol = BN_REAL_IS_FLOAT ? 2e-5 : 5e-8;
  for (axis = 0; axis < 3; ++axis) {
    double e = run_constant_rate(axis, 1.0, 360.0, 0);
    snprintf(label, sizeof label, "const rate axis %d, exact update, err rad", axis);
    check_near(label, e, 0.0, tol, 0.0);
  }
  /* The thesis's first-order update at 1 Hz.  It subtracts the frame rate
   * C_l2b w_il dt with the attitude at the start of the step while the body
   * turns by w dt within it: a leading error of about 0.5 w |w_il| dt per
   * step, i.e. a few 1e-4 rad over the 360 s turn (0.5 x 0.0175 x 7.3e-5 x
   * 360 = 2.3e-4).  Bounded here at 5e-4 rad and required to be at least 100x
   * the exact update's error; the measured figures are in docs/mechanization.md. */
  for (axis = 0; axis < 3; ++axis) {
    double e1 = run_constant_rate(axis, 1.0, 360.0, 1);
    double e0 = run_constant_rate(axis, 1.0, 360.0, 0);
    snprintf(label, sizeof label, "const rate axis %d, first-order, err rad", axis);
    check_near(label, e1, 0.0, 5e-4, 0.0);
    if (!BN_REAL_IS_FLOAT) {
      snprintf(label, sizeof label, "axis %d first-order error > 100 x exact error", axis);
      check_true(label, e1 > 100.0 * e0);
    }
  }
  {
    /* Classical coning: alpha = 1 deg, W = 2 pi rad/s (a 1 Hz cone) at
     * 100 Hz.  The drift rate is measured between 20 s and 60 s so the first
     * step (which has no previous sample for the correction) drops out.
     * Theory for small alpha: the uncorrected update drifts at
     * W a^2 (W dt)^2 / 12 (the single-sample coning error); the correction
     * with the previous sample leaves Miller's two-sample residual
     * W a^2 (W T)^4 / 960 with T = 2 dt, the span of the two samples it uses,
     * i.e. W a^2 (W dt)^4 / 60. */
    double alpha = 1.0 * M_PI / 180.0, W = 2.0 * M_PI, rate = 100.0;
    double Wdt = W / rate;
    double d_off = fabs(run_coning(alpha, W, rate, 60.0, 0, 0) - run_coning(alpha, W, rate, 20.0, 0, 0)) / 40.0;
    double d_on = fabs(run_coning(alpha, W, rate, 60.0, 1, 0) - run_coning(alpha, W, rate, 20.0, 1, 0)) / 40.0;
    double d_fo = fabs(run_coning(alpha, W, rate, 60.0, 0, 1) - run_coning(alpha, W, rate, 20.0, 0, 1)) / 40.0;
    double th_off = W * alpha * alpha * Wdt * Wdt / 12.0;
    double th_on = W * alpha * alpha * Wdt * Wdt * Wdt * Wdt / 60.0;
    printf("coning drift: uncorrected %.4e rad/s (theory %.4e), corrected %.4e rad/s "
           "(theory %.4e), ratio %.1f (theory %.1f)\n", d_off, th_off, d_on, th_on, d_off / d_on,
           th_off / th_on);
    /* The thesis's first-order update: each step's quaternion increment
     * 0.5 q [0, dtheta] is the rotation dtheta to first order and, like the
     * uncorrected exact update, ignores the coning term; its drift is
     * reported beside the others and must not be better than the uncorrected
     * exact update (to 5 %). */
    printf("coning drift: thesis first-order %.4e rad/s\n", d_fo);
    check_true("first-order coning drift >= 0.95 x uncorrected exact", d_fo >= 0.95 * d_off);
    /* 5 %: the small-angle theory neglects relative O(alpha^2, (W dt)^2) ~ 4e-3 */
    check_near("coning drift uncorrected vs theory (rad/s)", d_off, th_off, 0.0, 0.05);
    if (!BN_REAL_IS_FLOAT) {
      check_near("coning drift two-sample vs theory (rad/s)", d_on, th_on, 0.0, 0.05);
      check_true("coning correction gains the expected order: ratio > 0.9 * 5/(W dt)^2",
                 d_off / d_on > 0.9 * 5.0 / (Wdt * Wdt));
    } else {
      /* in float the residual 5e-10 rad/s x 40 s = 2e-8 rad is below the
       * rounding of 4000 quaternion products (~1e-5 rad, random walk) */
      check_near("coning drift two-sample (float rounding bound, rad/s)", d_on, 0.0, 5e-7, 0.0);
    }
  }
  return check_failures();
}
