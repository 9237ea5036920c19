/*
 * test_ekf: the error-state filter against closed forms and known truth.
 *  1. A ZUPT on an uncorrelated velocity state shrinks its variance to the
 *     scalar Kalman value P R / (P + R) and moves the state by K nu.
 *  2. The gate rejects an injected outlier, reports its test ratio, and
 *     leaves state and covariance untouched.
 *  3. Prediction from rest grows the velocity variance as the theory of a
 *     tilt error says: sigma_v(T) ~ g sigma_tilt T for short T.
 *  4. A stationary hour with known sensor biases, ZUPT + ZARU + height at
 *     1 Hz: the filter recovers what theory says is observable at rest in
 *     one orientation -- the vertical accelerometer bias, the north and up
 *     (local-frame) gyro biases, the tilt -- and the east gyro bias only in
 *     combination with azimuth: phi_U -> -db_gE/(We cos lat) (the
 *     gyrocompassing limit).  Horizontal accelerometer biases are not
 *     separable from tilt; the test checks the tilt absorbs them exactly
 *     (phi = -b x up / g) instead.
 *  5. An azimuth correction keeps what the rows know about the
 *     accelerometer errors, with 15 and with 21 states: at rest they see
 *     the l-frame combination [f x] phi - C (db_a + diag(f_b) ds_a) (g
 *     times the tilt plus the errors in l), whose horizontal variance a P
 *     built from that ambiguity has at zero; after a 3 deg azimuth
 *     correction at feedback the same combination, now at the corrected
 *     C, must still have none, and its vertical variance must be the same,
 *     where keeping P as it was in body axes leaves (3 deg x sigma_ba)^2
 *     (bn_ekf.h, "The attitude correction and the accelerometer errors").
 *  6. The accelerometer scale block of F has no column for a body axis
 *     whose specific force is within 3 sigma of the attitude error's g phi.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "borenav/bn_ekf.h"
#include "borenav/bn_math.h"
#include "check.h"

#define PI 3.14159265358979323846
static const double lat0 = 51.0794278 * PI / 180.0, lon0 = -114.132858 * PI / 180.0, h0 = 1106.6;

static void test_zupt_closed_form(void)
{
  bn_ekf f;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_nav_state x;
  bn_real v0[3] = {BN_R(0.05), BN_R(-0.02), BN_R(0.01)};
  bn_ekf_innov inf[3];
  double P0, R, want;
  bn_status st;
  c.p0_vel_mps[0] = c.p0_vel_mps[1] = c.p0_vel_mps[2] = BN_R(0.1);
  bn_ekf_init(&f, &c);
  bn_nav_state_set(&x, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, 0, 0, 0);
  P0 = (double)f.P[BN_EKF_VEL][BN_EKF_VEL];
  R = 0.01 * 0.01;
  st = bn_ekf_update_zupt(&f, &x, BN_R(0.01), inf);
  check_true("zupt: status OK", st == BN_OK);
  want = P0 * R / (P0 + R);
  check_near("zupt: vE variance = P R/(P+R)", (double)f.P[BN_EKF_VEL][BN_EKF_VEL], want, 0.0,
             BN_REAL_IS_FLOAT ? 1e-5 : 1e-12);
  check_near("zupt: dvE = K nu", (double)f.x[BN_EKF_VEL], P0 / (P0 + R) * 0.05, 0.0,
             BN_REAL_IS_FLOAT ? 1e-5 : 1e-12);
  check_near("zupt: innovation var = P + R", (double)inf[0].innov_var, P0 + R, 0.0,
             BN_REAL_IS_FLOAT ? 1e-6 : 1e-12);
  check_true("zupt: vE variance shrank", f.P[BN_EKF_VEL][BN_EKF_VEL] < (bn_real)P0);
  bn_ekf_feedback(&f, &x, bn_earth_wgs84());
  check_near("zupt: velocity corrected toward 0", (double)x.v_l[0], 0.05 * R / (P0 + R), 1e-7,
             1e-6);
}

static void test_gate(void)
{
  bn_ekf f;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_nav_state x;
  bn_real v0[3] = {BN_R(5.0), 0, 0}, P00;
  bn_ekf_innov inf[3];
  bn_status st;
  bn_ekf_init(&f, &c);
  bn_nav_state_set(&x, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, 0, 0, 0);
  P00 = f.P[BN_EKF_VEL][BN_EKF_VEL];
  /* 5 m/s against sigma_v 0.01 and R 1e-6: nu^2/S = 25/1.01e-4 ~ 2.5e5 */
  st = bn_ekf_update_zupt(&f, &x, BN_R(0.001), inf);
  check_true("gate: outlier rejected (BN_REJECTED)", st == BN_REJECTED && inf[0].status == BN_REJECTED);
  check_near("gate: test ratio reported", (double)inf[0].test_ratio,
             25.0 / ((double)P00 + 1e-6) / 16.0, 0.0, 1e-5);
  check_true("gate: state untouched", f.x[BN_EKF_VEL] == BN_R(0.0));
  check_true("gate: covariance untouched", f.P[BN_EKF_VEL][BN_EKF_VEL] == P00);
  check_true("gate: the other axes pass", inf[1].status == BN_OK && inf[2].status == BN_OK);
  check_true("gate: rejection counted", f.n_reject == 1);
}

/* stationary readings with biases: f_b = C^T [0,0,g] + b_a, w = C^T w_ie + b_g */
static void reading(const bn_real C[3][3], double g, double dt, const double ba[3],
                    const double bg[3], bn_sample *s)
{
  const bn_earth *E = bn_earth_wgs84();
  double w_ie[3] = {0.0, E->we_rps * cos(lat0), E->we_rps * sin(lat0)};
  int i;
  s->dt_s = (bn_real)dt;
  for (i = 0; i < 3; ++i) {
    s->dtheta_b[i] = (bn_real)(((double)C[1][i] * w_ie[1] + (double)C[2][i] * w_ie[2] + bg[i]) * dt);
    s->dv_b[i] = (bn_real)(((double)C[2][i] * g + ba[i]) * dt);
  }
}

static void test_predict_growth(void)
{
  bn_ekf f;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_nav_state x;
  bn_real v0[3] = {0, 0, 0}, C[3][3];
  const bn_earth *E = bn_earth_wgs84();
  double g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0), z3[3] = {0, 0, 0};
  bn_sample s;
  int k;
  c.p0_vel_mps[0] = c.p0_vel_mps[1] = c.p0_vel_mps[2] = BN_R(1e-4);
  c.p0_att_rad[0] = c.p0_att_rad[1] = BN_R(1e-3);
  bn_ekf_init(&f, &c);
  bn_nav_state_set(&x, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, 0, 0, 0);
  bn_euler_to_dcm(0, 0, 0, C);
  reading((const bn_real(*)[3])C, g, 0.01, z3, z3, &s);
  for (k = 0; k < 1000; ++k) { /* 10 s at 100 Hz, predictions every 0.1 s */
    bn_ekf_accumulate(&f, &x, E, &s);
    if (k % 10 == 9) bn_ekf_predict(&f, &x, E);
  }
  /* tilt 1e-3 rad x g x 10 s = 0.098 m/s; plus VRW (1.2e-3 sqrt(10) = 3.7e-3)
   * and the initial 1e-4, in quadrature; the accel bias (2.9e-3 m/s^2 x 10 s
   * = 0.029) too: sqrt(0.0981^2 + 0.029^2 + 0.0037^2) = 0.1024 */
  check_near("predict: vN sigma after 10 s from a 1 mrad tilt (m/s)",
             (double)bn_ekf_sigma(&f, BN_EKF_VEL + 1), 0.1024, 0.0, 0.02);
  check_true("predict: P finite and positive definite", bn_ekf_health(&f, &x) == 0);
}

static void test_stationary_biases(void)
{
  const bn_earth *E = bn_earth_wgs84();
  const double rate = 100.0, dt = 1.0 / rate, T = 3600.0;
  const double pitch = 3.0 * PI / 180, roll = -2.0 * PI / 180, azi = 97.675 * PI / 180;
  /* LN-200-like biases in body axes */
  const double ba[3] = {2.0e-3, -1.5e-3, 2.5e-3};                     /* m/s^2 */
  const double bg[3] = {4.8e-6, -3.0e-6, 2.4e-6};                     /* rad/s ~ 1, 0.6, 0.5 deg/h */
  bn_ekf f;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_mech m;
  bn_mech_cfg mc = bn_mech_cfg_default();
  bn_nav_state x0;
  bn_real v0[3] = {0, 0, 0}, Ct[3][3];
  bn_sample raw, s;
  double g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0);
  double wsum[3] = {0, 0, 0}, wT = 0.0;
  long k, n = (long)(T * rate);
  int i;
  bn_euler_to_dcm((bn_real)pitch, (bn_real)roll, (bn_real)azi, Ct);
  reading((const bn_real(*)[3])Ct, g, dt, ba, bg, &raw);
  bn_ekf_init(&f, &c);
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)pitch,
                   (bn_real)roll, (bn_real)azi);
  bn_mech_init(&m, &mc, &x0);
  for (k = 1; k <= n; ++k) {
    bn_ekf_compensate(&f, &raw, &s);
    bn_ekf_accumulate(&f, &m.x, E, &s);
    bn_mech_step(&m, &s);
    for (i = 0; i < 3; ++i) wsum[i] += (double)s.dtheta_b[i];
    wT += dt;
    if (k % 10 == 0) bn_ekf_predict(&f, &m.x, E);
    if (k % 100 == 0) {
      bn_real wm[3];
      for (i = 0; i < 3; ++i) wm[i] = (bn_real)(wsum[i] / wT);
      bn_ekf_update_zupt(&f, &m.x, BN_R(0.001), NULL);
      /* ZARU sigma: ARW over the 1 s window */
      bn_ekf_update_zaru(&f, &m.x, E, wm, c.arw_rad_rts[0] / (bn_real)sqrt(wT), NULL);
      bn_ekf_update_height(&f, &m.x, h0, BN_R(0.01), NULL);
      bn_ekf_feedback(&f, &m.x, E);
      wsum[0] = wsum[1] = wsum[2] = wT = 0.0;
    }
  }
  {
    /* truth, in the local frame: b_l = C b_b */
    double bg_l[3], ba_l[3], est_bg_l[3], est_ba_l[3], phi[3];
    bn_real q[4], qt[4], qtc[4], dq[4], rv[3], Cc[3][3];
    double We = E->we_rps, cl = cos(lat0);
    for (i = 0; i < 3; ++i) {
      bg_l[i] = (double)Ct[i][0] * bg[0] + (double)Ct[i][1] * bg[1] + (double)Ct[i][2] * bg[2];
      ba_l[i] = (double)Ct[i][0] * ba[0] + (double)Ct[i][1] * ba[1] + (double)Ct[i][2] * ba[2];
      est_bg_l[i] = (double)Ct[i][0] * (double)f.b_g_rps[0] + (double)Ct[i][1] * (double)f.b_g_rps[1] +
                    (double)Ct[i][2] * (double)f.b_g_rps[2];
      est_ba_l[i] = (double)Ct[i][0] * (double)f.b_a_mps2[0] + (double)Ct[i][1] * (double)f.b_a_mps2[1] +
                    (double)Ct[i][2] * (double)f.b_a_mps2[2];
    }
    /* attitude error phi (est vs truth): C_est = (I - [phi x]) C_true ->
     * exp(-phi) = C_est C_true^T */
    bn_nav_state_attitude(&m.x, q);
    bn_dcm_to_q((const bn_real(*)[3])Ct, qt);
    bn_q_conj(qt, qtc);
    bn_q_mul(q, qtc, dq);
    bn_q_to_rotvec(dq, rv);
    for (i = 0; i < 3; ++i) phi[i] = -(double)rv[i];
    (void)Cc;
    printf("gyro bias l-frame: true % .3e % .3e % .3e, est % .3e % .3e % .3e rad/s\n", bg_l[0],
           bg_l[1], bg_l[2], est_bg_l[0], est_bg_l[1], est_bg_l[2]);
    printf("accel bias l-frame: true % .3e % .3e % .3e, est % .3e % .3e % .3e m/s^2\n", ba_l[0],
           ba_l[1], ba_l[2], est_ba_l[0], est_ba_l[1], est_ba_l[2]);
    printf("attitude error phi (E, N, U): % .3e % .3e % .3e rad\n", phi[0], phi[1], phi[2]);
    /* Observable at rest (error-free data, so the filter should be close
     * after an hour; bounds: a few percent of the bias, or the filter's own
     * 3 sigma where larger):
     *  - north and up gyro bias (l frame): ZARU rows N, U;
     *  - vertical accel bias: ZUPT on vU with height fixed. */
    check_near("stationary: gyro bias north (l) rad/s", est_bg_l[1], bg_l[1], 2e-8, 0.0);
    check_near("stationary: gyro bias up (l) rad/s", est_bg_l[2], bg_l[2], 2e-8, 0.0);
    check_near("stationary: accel bias up (l) m/s^2", est_ba_l[2], ba_l[2], 2e-5, 0.0);
    /* The east gyro bias and the azimuth are one combination: the ZARU
     * east row in l is -db_gE + (w_ie x phi)_E = -db_gE + We cos(lat) phi_U
     * - We sin(lat) phi_N, driven to zero; so the azimuth error is
     * phi_U = (db_gE + We sin(lat) phi_N) / (We cos(lat)), the
     * gyrocompassing limit. */
    check_near("stationary: We cos(lat) phi_U - We sin(lat) phi_N = east gyro bias error",
               We * (cl * phi[2] - sin(lat0) * phi[1]), est_bg_l[0] - bg_l[0], 2e-9, 0.0);
    /* horizontal accel bias is absorbed as tilt: the level solution sees
     * f + b, so the tilt error cancels b: g phi_N = -(est-true) ba_E ...
     * velocity stays zero when [f x] phi - C db_a = 0: g (-phi_N, phi_E)
     * = (db_E, db_N) with f = g e_U */
    check_near("stationary: tilt absorbs east accel bias: -g phi_N = dba_E (m/s^2)",
               -g * phi[1], est_ba_l[0] - ba_l[0], 2e-6, 0.0);
    check_near("stationary: tilt absorbs north accel bias: g phi_E = dba_N (m/s^2)",
               g * phi[0], est_ba_l[1] - ba_l[1], 2e-6, 0.0);
    check_true("stationary: P healthy", bn_ekf_health(&f, &m.x) == 0);
  }
}

/* the l-frame combination the rows see at rest, [f x] phi - C (db_a +
 * diag(f_b) ds_a) (rows E, N, U; f = g e_U, f_b = C^T f; the scale term
 * with 21 states), and its covariance h P h^T */
static void combo_cov(const bn_ekf *f, const bn_real C[3][3], double g, double out[3][3])
{
  double h[3][BN_EKF_NMAX], fb[3];
  int i, j, k;
  memset(h, 0, sizeof h);
  for (j = 0; j < 3; ++j) fb[j] = (double)C[2][j] * g;
  /* [f x] phi with f = (0, 0, g): (-g phi_N, g phi_E, 0) */
  h[0][BN_EKF_ATT + 1] = -g;
  h[1][BN_EKF_ATT + 0] = g;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      h[i][BN_EKF_BA + j] = -(double)C[i][j];
      if (f->n > 15) h[i][BN_EKF_SA + j] = -(double)C[i][j] * fb[j];
    }
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      double s = 0.0;
      int a;
      for (a = 0; a < f->n; ++a)
        for (k = 0; k < f->n; ++k) s += h[i][a] * (double)f->P[a][k] * h[j][k];
      out[i][j] = s;
    }
}

static void test_feedback_keeps_accel_knowledge(int scale_states)
{
  const bn_earth *E = bn_earth_wgs84();
  const double g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0);
  const double sb[3] = {100e-6 * 9.80665, 300e-6 * 9.80665, 200e-6 * 9.80665}; /* m/s^2 */
  const double ss[3] = {500e-6, 400e-6, 250e-6};                               /* 1 */
  const double psi = 3.0 * PI / 180.0;
  const int nz = scale_states ? 6 : 3;
  bn_ekf f;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_nav_state x;
  bn_real v0[3] = {0, 0, 0}, C0[3][3], C1[3][3], q[4];
  double L[BN_EKF_NMAX][6], sz[6], fb[3], cov0[3][3], cov1[3][3];
  char label[96];
  int i, j, k;
  c.scale_states = (uint8_t)scale_states;
  c.sa_sigma[0] = c.sa_sigma[1] = c.sa_sigma[2] = BN_R(5e-4);
  bn_ekf_init(&f, &c);
  /* a tool at 15 deg, toolface 40, azimuth 60 (pitch, roll, yaw) */
  bn_nav_state_set(&x, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)(0.26),
                   (bn_real)(0.7), (bn_real)(1.05));
  bn_nav_state_attitude(&x, q);
  bn_q_to_dcm(q, C0);
  for (j = 0; j < 3; ++j) fb[j] = (double)C0[2][j] * g;
  f.f_lp[0] = f.f_lp[1] = BN_R(0.0);
  f.f_lp[2] = (bn_real)g; /* F's low-passed specific force: at rest */
  /* P = L diag(sz^2) L^T: the independent sources z = (db_a, ds_a), and the
   * tilt that cancels their l-frame effect e = C (db_a + diag(f_b) ds_a),
   * phi_E = e_N / g, phi_N = -e_E / g (so [f x] phi = e horizontally);
   * the azimuth 5 deg, independent */
  memset(L, 0, sizeof L);
  for (k = 0; k < 3; ++k) {
    sz[k] = sb[k];
    sz[3 + k] = ss[k];
    L[BN_EKF_BA + k][k] = 1.0;
    L[BN_EKF_ATT + 0][k] = (double)C0[1][k] / g;
    L[BN_EKF_ATT + 1][k] = -(double)C0[0][k] / g;
    if (scale_states) {
      L[BN_EKF_SA + k][3 + k] = 1.0;
      L[BN_EKF_ATT + 0][3 + k] = (double)C0[1][k] * fb[k] / g;
      L[BN_EKF_ATT + 1][3 + k] = -(double)C0[0][k] * fb[k] / g;
    }
  }
  for (i = 0; i < BN_EKF_NMAX; ++i)
    for (j = 0; j < BN_EKF_NMAX; ++j) {
      double s = (i == j) ? 1e-20 : 0.0;
      for (k = 0; k < nz; ++k) s += L[i][k] * sz[k] * sz[k] * L[j][k];
      f.P[i][j] = (bn_real)s;
    }
  f.P[BN_EKF_ATT + 2][BN_EKF_ATT + 2] = (bn_real)(0.0873 * 0.0873);
  combo_cov(&f, (const bn_real(*)[3])C0, g, cov0);
  f.x[BN_EKF_ATT + 2] = (bn_real)psi; /* the azimuth correction */
  bn_ekf_feedback(&f, &x, E);
  bn_nav_state_attitude(&x, q);
  bn_q_to_dcm(q, C1);
  { /* R = C1 C0^T = exp([psi e_U x]): R_10 = sin psi = -R_01 */
    double r10 = 0.0, r01 = 0.0;
    for (k = 0; k < 3; ++k) {
      r10 += (double)C1[1][k] * (double)C0[0][k];
      r01 += (double)C1[0][k] * (double)C0[1][k];
    }
    check_near("feedback: the correction turned C about the vertical by psi (sin)",
               0.5 * (r10 - r01), sin(psi), BN_REAL_IS_FLOAT ? 1e-6 : 1e-12, 0.0);
  }
  combo_cov(&f, (const bn_real(*)[3])C1, g, cov1);
  /* horizontally the combination has no variance (the tilt cancels it);
   * vertically it is the accelerometer errors' own, unchanged by a turn
   * about the vertical. Keeping the errors' P in the old body axes leaves
   * (3 deg x sigma)^2 = 2.4e-8 (m/s^2)^2 horizontally for the 300 ug
   * bias: the tolerances are 1000x (double) and 40x (float) below it */
  for (i = 0; i < 2; ++i) {
    snprintf(label, sizeof label, "feedback (%d states): the rows' combination %c: 0 before", f.n,
             "EN"[i]);
    check_near(label, cov0[i][i], 0.0, BN_REAL_IS_FLOAT ? 1e-11 : 1e-14, 0.0);
    snprintf(label, sizeof label, "feedback (%d states): ... and after the azimuth correction",
             f.n);
    check_near(label, cov1[i][i], 0.0, BN_REAL_IS_FLOAT ? 6e-10 : 2.4e-11, 0.0);
  }
  snprintf(label, sizeof label, "feedback (%d states): its vertical variance unchanged", f.n);
  check_near(label, cov1[2][2], cov0[2][2], 0.0, BN_REAL_IS_FLOAT ? 1e-5 : 1e-9);
  check_true("feedback: P healthy", bn_ekf_health(&f, &x) == 0);
}

/* Phi's accelerometer-scale columns after one prediction of a tool at rest
 * with pitch p (rad): the length of Phi[vel][SA + j] over the velocity rows */
static void scale_columns(double pitch, double out[3])
{
  bn_ekf f;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_nav_state x;
  bn_real v0[3] = {0, 0, 0}, C[3][3], q[4];
  const bn_earth *E = bn_earth_wgs84();
  double g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0), z3[3] = {0, 0, 0};
  bn_sample s;
  int i, j, k;
  c.scale_states = 1;
  c.sa_sigma[0] = c.sa_sigma[1] = c.sa_sigma[2] = BN_R(5e-4);
  c.sg_sigma[0] = c.sg_sigma[1] = c.sg_sigma[2] = BN_R(1e-4);
  bn_ekf_init(&f, &c);
  bn_nav_state_set(&x, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)pitch, 0, 0);
  bn_nav_state_attitude(&x, q);
  bn_q_to_dcm(q, C);
  reading((const bn_real(*)[3])C, g, 0.01, z3, z3, &s);
  for (k = 0; k < 10; ++k) bn_ekf_accumulate(&f, &x, E, &s);
  bn_ekf_predict(&f, &x, E);
  for (j = 0; j < 3; ++j) {
    out[j] = 0.0;
    for (i = 0; i < 3; ++i) {
      double e = (double)f.Phi[BN_EKF_VEL + i][BN_EKF_SA + j];
      out[j] += e * e;
    }
    out[j] = sqrt(out[j]);
  }
}

/* 6. The scale block of F drops an axis whose specific force is within 3
 *    sigma of g phi (bn_ekf.h, "Scale factors"): the default tilt sigma is
 *    1 mrad, the threshold 3 g sqrt(2) 1e-3 = 0.042 m/s^2. A level tool
 *    (f_b = g e_z): no column for x and y, g T for z; pitched 1 deg
 *    (g sin 1 deg = 0.17 m/s^2 on one cross axis): that axis gets its
 *    column, f T; pitched 0.1 deg (0.017 m/s^2, inside the threshold): not. */
static void test_scale_column_threshold(void)
{
  const double g = (double)bn_earth_gravity(bn_earth_wgs84(), (bn_real)lat0, (bn_real)h0);
  const double T = 0.1, d2r = PI / 180.0, tol = BN_REAL_IS_FLOAT ? 1e-6 : 1e-12;
  double col[3], sum;
  scale_columns(0.0, col);
  check_near("scale columns, level: x none", col[0], 0.0, 0.0, 0.0);
  check_near("scale columns, level: y none", col[1], 0.0, 0.0, 0.0);
  check_near("scale columns, level: z is g T (m/s)", col[2], g * T, 0.0, 1e-4);
  scale_columns(1.0 * d2r, col);
  sum = col[0] + col[1];
  check_near("scale columns, 1 deg: the cross axis with g sin 1 deg gets f T (m/s)", sum,
             g * sin(1.0 * d2r) * T, 0.0, 2e-3);
  check_true("scale columns, 1 deg: only one cross axis", col[0] * col[1] == 0.0);
  scale_columns(0.1 * d2r, col);
  check_near("scale columns, 0.1 deg: inside the threshold, none", col[0] + col[1], 0.0, tol, 0.0);
}

int main(void)
{
  test_zupt_closed_form();
  test_gate();
  test_predict_growth();
  test_stationary_biases();
  test_feedback_keeps_accel_knowledge(0);
  test_feedback_keeps_accel_knowledge(1);
  test_scale_column_threshold();
  return check_failures();
}
