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
 *  7. The along-hole states (bn_ekf.h, "The along-hole states"): the
 *     distance integrates the speed along the tool axis exactly; one
 *     prediction gives the distance the covariance of T a_l . dv; and the
 *     depth readings' updates are the batch least squares of a distance
 *     offset and a depth scale (2 x 2 information form, closed form).
 *  8. The hole-line states (bn_ekf.h, "The hole-line states"): the state
 *     count and the index of each optional block; the excursion integrates
 *     the velocity across the tool axis exactly; one prediction gives it
 *     the covariance (I - a a^T) T P_vv with the velocity and leaves a
 *     heading error of a tool moving along its axis (dv = v x phi, phi
 *     along up) out of it (a heading error turns v and the axis together);
 *     a reading is the scalar Kalman update per axis.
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

/* The tool of cases 7 and 8: at rest at the site, pitched 20 deg, azimuth
 * 60 deg; C its body-to-l matrix. */
static void inclined_tool(bn_nav_state *x, bn_real C[3][3])
{
  const double d2r = PI / 180.0;
  bn_real v0[3] = {0, 0, 0}, q[4];
  bn_nav_state_set(x, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)(20.0 * d2r), 0,
                   (bn_real)(60.0 * d2r));
  bn_nav_state_attitude(x, q);
  bn_q_to_dcm(q, C);
}

/* 7. The along-hole states. A tool pitched 20 deg, azimuth 60 deg, its z
 *    axis the hole's, moving at 0.05 m/s along it: 100 s at 10 Hz add 5 m
 *    to the distance.  With P_vv = sigma_v^2 I (and a tilt of 1e-6 rad, so
 *    that [f x] phi stays out), one 0.1 s prediction gives Cov(ds, dv) =
 *    T s2 a_l and Var(ds) = sigma_r^2 + T^2 s2 (|a_l| = 1), s2 = sigma_v^2
 *    + VRW^2 T / 2 (the trapezoid's half of the interval's noise).
 *    Then readings md_i = md_0 + (1 + k) d_i + e_i at distances d_i with
 *    no prediction between them: ds and dk are constants, and the
 *    sequential updates must equal the batch solution with the prior,
 *    P = (P0^-1 + H^T H / R)^-1, x = P H^T z / R, H rows [1, D_i]. */
static void test_along_hole(void)
{
  const bn_earth *E = bn_earth_wgs84();
  const double T = 0.1, sv = 0.01, sr = 0.02, ks = 1e-3;
  const double tol = BN_REAL_IS_FLOAT ? 1e-5 : 1e-12;
  bn_ekf f;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_nav_state x;
  bn_real C[3][3], a_l[3];
  bn_sample s;
  double g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0), z3[3] = {0, 0, 0}, q2;
  int i, k;
  check_true("along-hole: start without the states is refused",
             (bn_ekf_init(&f, &c), bn_ekf_along_hole_start(&f, 10.0, BN_R(0.02)) == BN_E_STATE));
  c.along_hole = 2;
  c.md_scale_sigma = (bn_real)ks;
  c.tool_axis_b[0] = c.tool_axis_b[1] = BN_R(0.0);
  c.tool_axis_b[2] = BN_R(1.0);
  c.p0_vel_mps[0] = c.p0_vel_mps[1] = c.p0_vel_mps[2] = (bn_real)sv;
  c.p0_att_rad[0] = c.p0_att_rad[1] = c.p0_att_rad[2] = BN_R(1e-6);
  c.p0_ba_scale = BN_R(1e-3);
  check_true("along-hole: init with 2 states", bn_ekf_init(&f, &c) == BN_OK && f.n == 17 && f.i_ah == 15);
  check_true("along-hole: an update before the start is refused",
             bn_ekf_update_along_hole(&f, 10.0, BN_R(0.02), NULL) == BN_E_STATE);
  inclined_tool(&x, C);
  for (i = 0; i < 3; ++i) {
    a_l[i] = C[i][2];
    x.v_l[i] = BN_R(0.05) * a_l[i];
  }
  check_true("along-hole: start", bn_ekf_along_hole_start(&f, 100.0, (bn_real)sr) == BN_OK);
  /* the readings of a still tool: f = gravity only (the state does not move) */
  reading((const bn_real(*)[3])C, g, 0.1, z3, z3, &s);
  for (k = 0; k < 1000; ++k) bn_ekf_accumulate(&f, &x, E, &s);
  check_near("along-hole: distance after 100 s at 0.05 m/s (m)", bn_ekf_along_hole(&f), 105.0,
             BN_REAL_IS_FLOAT ? 1e-4 : 1e-10, 0.0);
  {
    bn_ekf_accum zero = {0};
    f.acc = zero;
  }
  bn_ekf_accumulate(&f, &x, E, &s);
  bn_ekf_predict(&f, &x, E);
  /* the velocity noise enters by the trapezoid rule: W = P + Qd/2 */
  q2 = (double)c.vrw_mps_rts[0] * (double)c.vrw_mps_rts[0] * T / 2.0;
  for (i = 0; i < 3; ++i) {
    char lab[96];
    snprintf(lab, sizeof lab, "along-hole: Cov(ds, dv_%d) = T sigma_v^2 a_l (m^2/s)", i);
    /* relative 5e-5: the velocity's own transition turns it by the
     * Coriolis rate, |2 w_ie| T = 1.5e-5 over the interval */
    check_near(lab, (double)f.P[15][BN_EKF_VEL + i], T * (sv * sv + q2) * (double)a_l[i], 0.0,
               5e-5);
  }
  check_near("along-hole: Var(ds) = sigma_r^2 + T^2 sigma_v^2 (m^2)", (double)f.P[15][15],
             sr * sr + T * T * (sv * sv + q2), 0.0, BN_REAL_IS_FLOAT ? 1e-5 : 1e-9);
  check_near("along-hole: Var(dk) untouched", (double)f.P[16][16], ks * ks, 0.0, tol);
  {
    /* the batch solution over [ds, dk] from their prior after the
     * prediction (they are uncorrelated with each other: dk has no
     * dynamics and ds started fresh) */
    static const double d[5] = {10.0, 25.0, 40.0, 70.0, 100.0};
    static const double e[5] = {0.013, -0.021, 0.004, 0.017, -0.009};
    const double k_true = 6e-4;
    double A[2][2], b[2] = {0, 0}, det, Pb[2][2], xb[2];
    double md0 = 100.0, s_start = bn_ekf_along_hole(&f);
    A[0][0] = 1.0 / (double)f.P[15][15];
    A[1][1] = 1.0 / (ks * ks);
    A[0][1] = A[1][0] = 0.0;
    for (i = 0; i < 5; ++i) {
      bn_ekf_innov inf;
      double md = md0 + (1.0 + k_true) * d[i] + e[i], D = md - md0;
      double z = (s_start + d[i]) - md; /* the innovation at k_est = 0 */
      A[0][0] += 1.0 / (sr * sr);
      A[0][1] += D / (sr * sr);
      A[1][1] += D * D / (sr * sr);
      b[0] += z / (sr * sr);
      b[1] += D * z / (sr * sr);
      /* the tool moves d[i] along the axis: the state's distance follows */
      f.acc.ah_dt += (bn_real)(d[i] - (i ? d[i - 1] : 0.0));
      check_true("along-hole: reading accepted",
                 bn_ekf_update_along_hole(&f, md, (bn_real)sr, &inf) == BN_OK);
      bn_ekf_feedback(&f, &x, E);
    }
    A[1][0] = A[0][1];
    det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
    Pb[0][0] = A[1][1] / det;
    Pb[1][1] = A[0][0] / det;
    Pb[0][1] = -A[0][1] / det;
    xb[0] = Pb[0][0] * b[0] + Pb[0][1] * b[1];
    xb[1] = Pb[0][1] * b[0] + Pb[1][1] * b[1];
    check_near("along-hole: Var(ds) = the batch (m^2)", (double)f.P[15][15], Pb[0][0], 0.0,
               BN_REAL_IS_FLOAT ? 1e-3 : 1e-9);
    check_near("along-hole: Var(dk) = the batch", (double)f.P[16][16], Pb[1][1], 0.0,
               BN_REAL_IS_FLOAT ? 1e-3 : 1e-9);
    check_near("along-hole: Cov(ds, dk) = the batch (m)", (double)f.P[15][16], Pb[0][1], 0.0,
               BN_REAL_IS_FLOAT ? 1e-3 : 1e-9);
    /* the batch estimates the errors (estimate minus truth) of the prior
     * estimates k = 0 and s = s_start + d: feedback subtracts them */
    check_near("along-hole: scale estimate = the batch", (double)f.k_md, -xb[1], 1e-12,
               BN_REAL_IS_FLOAT ? 1e-3 : 1e-9);
    check_near("along-hole: distance correction = the batch (m)",
               bn_ekf_along_hole(&f) - (s_start + d[4]), -xb[0], 1e-12,
               BN_REAL_IS_FLOAT ? 1e-3 : 1e-9);
  }
  check_true("along-hole: P healthy", bn_ekf_health(&f, &x) == 0);
}

/* 8. The hole-line states: moving at u along the unit axis a_l plus w
 *    across it (unit p, a . p = 0) for 100 s, q = q0 + w p 100 s.  One
 *    prediction of T from a fresh start with P_vv = sigma_v^2 I and no
 *    velocity-excursion correlation: Cov(dq, dv) = (I - a a^T) (T s2 +
 *    T^3 sigma_ba^2 / 2) (s2 = sigma_v^2 + VRW^2 T / 2, the trapezoid's
 *    half of the interval's noise, as in case 7; the second term is the
 *    accelerometer bias's, through Phi's second order -C T^2 / 2 from
 *    the bias to dq, isotropic for equal axis sigmas).  A heading error phi_U with dv = v x phi in the
 *    error state, v = u a: d(dq) = (I - a a^T)(v x phi) - u (a x phi) = 0;
 *    the propagated dq must be zero to 1e-4 of u T phi (what is left is
 *    the second-order Coriolis and transport-rate terms of Phi), while a
 *    tilt error of the same size moves it by (I - a a^T) (g e_U x phi)
 *    T^2 / 2 (the velocity it makes over the interval; the -u T a x phi
 *    term cancels the initial dv's u T a x phi, as for the heading). */
static void test_hole_line(void)
{
  const bn_earth *E = bn_earth_wgs84();
  const double T = 0.1, sv = 0.01, s0 = 0.02, u = 0.05, w = 0.003;
  bn_ekf f;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_nav_state x;
  bn_real C[3][3], a_l[3], p_l[3], q[3], q0[3] = {BN_R(0.01), 0, 0};
  bn_sample s;
  double g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0), z3[3] = {0, 0, 0}, q2;
  const double sba = (double)c.ba_sigma_mps2[0];
  int i, j, k;
  bn_ekf_init(&f, &c);
  check_true("hole-line: start without the states is refused",
             bn_ekf_hole_line_start(&f, NULL, BN_R(0.01)) == BN_E_STATE);
  c.hole_line = 1;
  check_true("hole-line: 15 + 3 states, last", bn_ekf_init(&f, &c) == BN_OK && f.n == 18 && f.i_hl == 15);
  c.along_hole = 1;
  check_true("hole-line: 15 + 1 + 3 states", bn_ekf_init(&f, &c) == BN_OK && f.n == 19 &&
                                                f.i_ah == 15 && f.i_hl == 16);
  c.along_hole = 2;
  c.md_scale_sigma = BN_R(1e-3);
  c.scale_states = 1;
  check_true("hole-line: all optional states: 21 + 2 + 3 = BN_EKF_NMAX",
             bn_ekf_init(&f, &c) == BN_OK && f.n == BN_EKF_NMAX && f.i_ah == 21 && f.i_hl == 23);
  c.hole_line = 2;
  check_true("hole-line: cfg.hole_line 2 refused", bn_ekf_init(&f, &c) == BN_E_ARG);
  c.hole_line = 1;
  c.along_hole = 0;
  c.scale_states = 0;
  c.tool_axis_b[0] = c.tool_axis_b[1] = BN_R(0.0);
  c.tool_axis_b[2] = BN_R(1.0);
  c.p0_vel_mps[0] = c.p0_vel_mps[1] = c.p0_vel_mps[2] = (bn_real)sv;
  c.p0_att_rad[0] = c.p0_att_rad[1] = c.p0_att_rad[2] = BN_R(1e-6);
  bn_ekf_init(&f, &c);
  check_true("hole-line: an update before the start is refused",
             bn_ekf_update_hole_line(&f, NULL, BN_R(0.01), NULL) == BN_E_STATE);
  inclined_tool(&x, C);
  for (i = 0; i < 3; ++i) {
    a_l[i] = C[i][2];
    p_l[i] = C[i][1]; /* body y: across the axis */
    x.v_l[i] = (bn_real)(u * (double)a_l[i] + w * (double)p_l[i]);
  }
  check_true("hole-line: start", bn_ekf_hole_line_start(&f, q0, (bn_real)s0) == BN_OK);
  reading((const bn_real(*)[3])C, g, 0.1, z3, z3, &s); /* a still tool's readings */
  for (k = 0; k < 1000; ++k) bn_ekf_accumulate(&f, &x, E, &s);
  bn_ekf_hole_line(&f, q);
  for (i = 0; i < 3; ++i) {
    char lab[80];
    snprintf(lab, sizeof lab, "hole-line: q_%d after 100 s at 3 mm/s across (m)", i);
    check_near(lab, (double)q[i], (double)q0[i] + w * 100.0 * (double)p_l[i],
               BN_REAL_IS_FLOAT ? 1e-5 : 1e-12, 0.0);
  }
  /* one prediction from a fresh start, the tool moving along its axis */
  for (i = 0; i < 3; ++i) x.v_l[i] = (bn_real)(u * (double)a_l[i]);
  bn_ekf_init(&f, &c);
  bn_ekf_hole_line_start(&f, NULL, (bn_real)s0);
  bn_ekf_accumulate(&f, &x, E, &s);
  bn_ekf_predict(&f, &x, E);
  q2 = (double)c.vrw_mps_rts[0] * (double)c.vrw_mps_rts[0] * T / 2.0;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      char lab[96];
      double want = ((i == j ? 1.0 : 0.0) - (double)a_l[i] * (double)a_l[j]) *
                    (T * (sv * sv + q2) + T * T * T * sba * sba / 2.0);
      snprintf(lab, sizeof lab, "hole-line: Cov(dq_%d, dv_%d) = ((I - a a^T) T s2)_%d%d (m^2/s)", i,
               j, i, j);
      /* absolute 5e-5 of T s2: the Coriolis turn of the velocity, case 7 */
      check_near(lab, (double)f.P[15 + i][BN_EKF_VEL + j], want, 5e-5 * T * (sv * sv + q2), 0.0);
    }
  {
    /* a heading error (phi along up) with the velocity it makes, and a
     * tilt error of the same size for contrast */
    const double ph = 1e-3;
    bn_real vv[3], ph3[3] = {0, 0, (bn_real)ph}, dvv[3];
    double dq_h = 0.0, dq_t = 0.0, want_t[3], ad = 0.0;
    for (k = 0; k < 2; ++k) {
      bn_ekf_init(&f, &c);
      bn_ekf_hole_line_start(&f, NULL, (bn_real)s0);
      for (i = 0; i < 3; ++i) {
        vv[i] = x.v_l[i];
        ph3[i] = (bn_real)((i == (k ? 0 : 2)) ? ph : 0.0);
      }
      bn_v3_cross(vv, ph3, dvv);
      for (i = 0; i < 3; ++i) {
        f.x[BN_EKF_VEL + i] = dvv[i];
        f.x[BN_EKF_ATT + i] = ph3[i];
      }
      bn_ekf_accumulate(&f, &x, E, &s);
      bn_ekf_predict(&f, &x, E);
      for (i = 0; i < 3; ++i) {
        double d = fabs((double)f.x[15 + i]);
        if (k == 0 && d > dq_h) dq_h = d;
      }
    }
    /* the tilt's (k = 1, phi east): e_U x e_E = e_N */
    for (i = 0; i < 3; ++i) ad += (double)a_l[i] * (i == 1 ? 1.0 : 0.0);
    for (i = 0; i < 3; ++i) {
      want_t[i] = g * T * T * ph / 2.0 * ((i == 1 ? 1.0 : 0.0) - ad * (double)a_l[i]);
      dq_t = fmax(dq_t, fabs((double)f.x[15 + i] - want_t[i]));
    }
    printf("hole-line: one prediction's dq from a 1 mrad heading error %.3g m (u T phi = %.3g m); "
           "from a tilt error off the closed form by %.3g m (g T^2 phi / 2 = %.3g m)\n", dq_h,
           u * T * ph, dq_t, g * T * T * ph / 2.0);
    check_near("hole-line: a heading error leaves the excursion alone (m)", dq_h, 0.0,
               1e-4 * u * T * ph, 0.0);
    /* 1e-4 of it: Phi's other second-order terms (Coriolis on dv; measured 2e-7) */
    check_near("hole-line: a tilt error moves it by (I - a a^T)(g e_U x phi) T^2 / 2 (m)", dq_t,
               0.0, 1e-4 * g * T * T * ph / 2.0, 0.0);
  }
  {
    /* a reading: per axis the scalar Kalman update (no prediction yet:
     * the three excursion errors are uncorrelated, sigma s0 each) */
    const bn_real qm[3] = {BN_R(0.004), BN_R(-0.002), BN_R(0.001)};
    const double R = 0.01 * 0.01, P0 = s0 * s0;
    bn_ekf_innov inf[3];
    bn_ekf_init(&f, &c);
    bn_ekf_hole_line_start(&f, NULL, (bn_real)s0);
    check_true("hole-line: reading accepted", bn_ekf_update_hole_line(&f, qm, BN_R(0.01), inf) == BN_OK);
    for (i = 0; i < 3; ++i) {
      char lab[80];
      snprintf(lab, sizeof lab, "hole-line: Var(dq_%d) = P R / (P + R) (m^2)", i);
      check_near(lab, (double)f.P[15 + i][15 + i], P0 * R / (P0 + R), 0.0,
                 BN_REAL_IS_FLOAT ? 1e-5 : 1e-12);
      snprintf(lab, sizeof lab, "hole-line: dq_%d = K (q - q_meas) (m)", i);
      check_near(lab, (double)f.x[15 + i], P0 / (P0 + R) * -(double)qm[i], 0.0,
                 BN_REAL_IS_FLOAT ? 1e-5 : 1e-12);
    }
    bn_ekf_feedback(&f, &x, E);
    bn_ekf_hole_line(&f, q);
    check_near("hole-line: feedback moves q toward the reading (m)", (double)q[0],
               (double)qm[0] * P0 / (P0 + R), 1e-9, BN_REAL_IS_FLOAT ? 1e-5 : 1e-9);
  }
  check_true("hole-line: P healthy", bn_ekf_health(&f, &x) == 0);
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
  test_along_hole();
  test_hole_line();
  return check_failures();
}
