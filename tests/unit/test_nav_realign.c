/*
 * test_nav_realign: a gyro clip beyond the small-angle model, then rest
 * (bn_nav.h, "Attitude lost and re-aligned").  Closed-form readings of an
 * LN-200 (white noise and biases, seeded) at 51 N: 120 s at rest with the
 * attitude given, a 90 deg turn about the body z axis at 10 deg/s with the
 * gyros' range set to 5 deg/s (the z gyro's output, noise included, pins
 * at 5 deg/s: the navigation misses 45 deg of heading), then 180 s at
 * rest.  The truth is the
 * closed-form attitude.  Checks:
 *  - at the end of the turn the azimuth error (45 deg) lies within 3 of its
 *    sigma (the guard's inflation for the clipped excess);
 *  - the clip loses the attitude (BN_NAV_ATT_LOST) and the rest re-aligns it
 *    (BN_NAV_REALIGNED), and the loss ends within the rest;
 *  - at 20 s into the rest and at the end, the azimuth error lies within 3
 *    of the solution's own sigmas, the tilt errors within 3 tilt sigmas: no
 *    confident wrong answer (before the re-alignment, 0.05 deg of azimuth
 *    sigma against 20 deg of error in accuracy.stream_saturating);
 *  - the azimuth sigma after 10 s of re-alignment lies between the ARW's
 *    information limit and bn_align_predict's with the filter's largest bias
 *    sigmas;
 *  - the horizontal accelerometer bias sigmas, unobservable at rest, keep
 *    their size through the re-alignments;
 *  - at the end the error is a gyrocompass's (under 5 deg), not the clip's
 *    45 deg.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_align.h"
#include "borenav/bn_math.h"
#include "borenav/bn_nav.h"
#include "check.h"
#include "testrng.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

static double wrap180(double a)
{
  while (a > 180.0) a -= 360.0;
  while (a < -180.0) a += 360.0;
  return a;
}

/* body-to-ENU DCM of the level-ish tool after turning by psi about body z */
static void truth_dcm(const bn_real C0[3][3], double psi, double C[3][3])
{
  double c = cos(psi), s = sin(psi);
  int r;
  for (r = 0; r < 3; ++r) { /* C = C0 Rz(psi) */
    C[r][0] = (double)C0[r][0] * c + (double)C0[r][1] * s;
    C[r][1] = -(double)C0[r][0] * s + (double)C0[r][1] * c;
    C[r][2] = (double)C0[r][2];
  }
}

/* errors of the solution against C_true: azimuth, pitch, roll (deg) */
static void att_errors(const bn_nav_solution *sol, const double Ct[3][3], double e[3])
{
  bn_real Cs[3][3], Cr[3][3], p, r, a, pt, rt, at;
  int i, j;
  bn_q_to_dcm(sol->q_b2l, Cs);
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) Cr[i][j] = (bn_real)Ct[i][j];
  (void)bn_dcm_to_euler((const bn_real(*)[3])Cs, BN_R(1e-3), &p, &r, &a);
  (void)bn_dcm_to_euler((const bn_real(*)[3])Cr, BN_R(1e-3), &pt, &rt, &at);
  e[0] = wrap180((double)(a - at) / DEG);
  e[1] = (double)(p - pt) / DEG;
  e[2] = (double)(r - rt) / DEG;
}

int main(void)
{
  const double lat0 = 51.0794278 * DEG, lon0 = -114.132858 * DEG, h0 = 1106.6;
  const double rate = 100.0, dt = 1.0 / rate;
  const double t_rest1 = 120.0, w_turn = 10.0 * DEG, t_turn = 9.0, t_rest2 = 180.0;
  const double pitch = 1.0 * DEG, roll = 2.0 * DEG, azi = 40.0 * DEG;
  const double ba[3] = {1.0e-3, -2.0e-3, 2.0e-3}, bg[3] = {3e-6, 4e-6, -2e-6};
  const double arw = 0.07 * DEG / 60, vrw = 0.07 / 60, range = 5.0 * DEG;
  const bn_earth *E = bn_earth_wgs84();
  const double g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0);
  const double w_ie[3] = {0.0, E->we_rps * cos(lat0), E->we_rps * sin(lat0)};
  bn_nav nav;
  bn_nav_cfg cfg = bn_nav_cfg_default((bn_real)rate);
  bn_nav_state x0;
  bn_real v0[3] = {0, 0, 0}, C0[3][3];
  bn_test_rng rng = {4242u, 0, 0.0};
  const long n1 = (long)(t_rest1 * rate), n2 = n1 + (long)(t_turn * rate);
  const long n = n2 + (long)(t_rest2 * rate), k_mid = n2 + (long)(20.0 * rate);
  long k, k_lost = -1, k_found = -1, n_realigned = 0;
  double sba_before = 0.0;
  int i, pred_checked = 0;
  bn_status st = BN_OK;
  cfg.zupt.g_mps2 = (bn_real)g;
  for (i = 0; i < 3; ++i) cfg.guard.range[i] = (bn_real)range;
  bn_euler_to_dcm((bn_real)pitch, (bn_real)roll, (bn_real)azi, C0);
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)pitch,
                   (bn_real)roll, (bn_real)azi);
  bn_nav_state_set_position(&x0, lat0, lon0, h0);
  check_true("init OK", bn_nav_init(&nav, &cfg, &x0) == BN_OK);
  for (k = 1; k <= n && st == BN_OK; ++k) {
    /* the turn's angle at the sample's end; its rate over the sample */
    double psi = (k <= n1) ? 0.0 : (k <= n2 ? (double)(k - n1) * dt * w_turn : t_turn * w_turn);
    double wz = (k > n1 && k <= n2) ? w_turn : 0.0, C[3][3];
    bn_sample s;
    bn_nav_solution sol;
    truth_dcm((const bn_real(*)[3])C0, psi, C);
    s.dt_s = (bn_real)dt;
    for (i = 0; i < 3; ++i) {
      double w = C[1][i] * w_ie[1] + C[2][i] * w_ie[2] + (i == 2 ? wz : 0.0) + bg[i];
      w += arw / sqrt(dt) * bn_test_randn(&rng);
      if (w > range) w = range; /* the gyro's output clips at its range, noise and all */
      if (w < -range) w = -range;
      s.dtheta_b[i] = (bn_real)(w * dt);
      s.dv_b[i] = (bn_real)((C[2][i] * g + ba[i]) * dt + vrw * sqrt(dt) * bn_test_randn(&rng));
    }
    st = bn_nav_step(&nav, &s);
    if (k == n1) {
      double s0 = (double)bn_ekf_sigma(&nav.ekf, BN_EKF_BA + 0);
      double s1 = (double)bn_ekf_sigma(&nav.ekf, BN_EKF_BA + 1);
      sba_before = s0 < s1 ? s0 : s1;
    }
    if (k % 100 == 0 && st == BN_OK) bn_nav_aid_height(&nav, h0, BN_R(0.01));
    bn_nav_get_solution(&nav, &sol);
    if ((sol.flags & BN_NAV_ATT_LOST) && k_lost < 0) k_lost = k;
    if (sol.flags & BN_NAV_REALIGNED) {
      n_realigned++;
      if (!pred_checked && nav.ra_T >= BN_R(10.0)) {
        /* the sigma it set lies between the information limit of the
         * rest so far (the ARW alone: ARW / sqrt(T) / (We cos lat)) and
         * bn_align_predict's with the filter's largest bias sigmas taken
         * for every axis (a bound from above) */
        bn_align_spec sp;
        bn_align_accuracy acc;
        double sbg = 0.0, sba = 0.0, lo;
        for (i = 0; i < 3; ++i) {
          double a = (double)bn_ekf_sigma(&nav.ekf, BN_EKF_BG + i);
          double b = (double)bn_ekf_sigma(&nav.ekf, BN_EKF_BA + i);
          if (a > sbg) sbg = a;
          if (b > sba) sba = b;
        }
        sp.accel_bias_mps2 = (bn_real)sba;
        sp.vrw_mps_rs = (bn_real)vrw;
        sp.gyro_bias_rps = (bn_real)sbg;
        sp.arw_rad_rs = (bn_real)arw;
        (void)bn_align_predict(&sp, nav.ra_T, (bn_real)lat0, (bn_real)g, E->we_r, &acc);
        lo = arw / sqrt((double)nav.ra_T) / (E->we_rps * cos(lat0));
        printf("re-aligned after %.2f s of rest: azimuth sigma %.3f deg, in [%.3f, %.3f] deg\n",
               (double)nav.ra_T, (double)sol.sigma_att_rad[2] / DEG, lo / DEG,
               (double)acc.azimuth_rad / DEG);
        check_true("re-alignment's azimuth sigma within [ARW limit, bn_align_predict]",
                   (double)sol.sigma_att_rad[2] >= lo &&
                       (double)sol.sigma_att_rad[2] <= (double)acc.azimuth_rad);
        {
          double s0 = (double)bn_ekf_sigma(&nav.ekf, BN_EKF_BA + 0);
          double s1 = (double)bn_ekf_sigma(&nav.ekf, BN_EKF_BA + 1);
          printf("horizontal accelerometer bias sigmas %.2e %.2e m/s^2 (before the turn %.2e)\n",
                 s0, s1, sba_before);
          /* the rest cannot tell tilt from a horizontal accelerometer bias:
           * a re-alignment must not make it look as if it could (the
           * decorrelated version took it to 5e-4) */
          check_true("horizontal accel bias sigmas kept (> 0.8 of before the turn)",
                     s0 > 0.8 * sba_before && s1 > 0.8 * sba_before);
        }
        pred_checked = 1;
      }
    }
    if (k_lost >= 0 && k_found < 0 && !(sol.flags & BN_NAV_ATT_LOST)) k_found = k;
    if (k == n2 || k == k_mid || k == n) {
      double e[3];
      att_errors(&sol, (const double(*)[3])C, e);
      printf("t = %6.1f s: azimuth error %8.3f deg (sigma %.3f), pitch %7.3f, roll %7.3f "
             "(tilt sigma %.3f %.3f)\n",
             (double)k * dt, e[0], (double)sol.sigma_att_rad[2] / DEG, e[1], e[2],
             (double)sol.sigma_att_rad[0] / DEG, (double)sol.sigma_att_rad[1] / DEG);
      if (k == n2) {
        check_true("the clip left tens of degrees of azimuth error", fabs(e[0]) > 30.0);
        /* the guard's inflation: the clipped excess, up to the range, as
         * 1-sigma growing linearly over the clip (bn_guard.h): 45 deg */
        check_near("end of the clip: azimuth error within 3 sigma", e[0], 0.0,
                   3.0 * (double)sol.sigma_att_rad[2] / DEG, 0.0);
      } else {
        const char *when = (k == n) ? "at the end" : "20 s into the rest";
        char lab[96];
        double st_max = (double)(sol.sigma_att_rad[0] > sol.sigma_att_rad[1]
                                     ? sol.sigma_att_rad[0] : sol.sigma_att_rad[1]) / DEG;
        snprintf(lab, sizeof lab, "azimuth error within 3 sigma, %s", when);
        check_near(lab, e[0], 0.0, 3.0 * (double)sol.sigma_att_rad[2] / DEG, 0.0);
        snprintf(lab, sizeof lab, "pitch error within 3 tilt sigma, %s", when);
        check_near(lab, e[1], 0.0, 3.0 * st_max, 0.0);
        snprintf(lab, sizeof lab, "roll error within 3 tilt sigma, %s", when);
        check_near(lab, e[2], 0.0, 3.0 * st_max, 0.0);
        if (k == n) check_near("a gyrocompass's azimuth at the end", e[0], 0.0, 5.0, 0.0);
      }
    }
  }
  check_true("all samples accepted", st == BN_OK);
  printf("lost at sample %ld (turn %ld..%ld), found at %ld, %ld re-alignments, %u losses\n",
         k_lost, n1 + 1, n2, k_found, n_realigned, (unsigned)nav.n_lost);
  check_true("the clip lost the attitude, during the turn", k_lost > n1 && k_lost <= n2);
  check_true("the rest re-aligned it", n_realigned > 0 && pred_checked);
  check_true("the loss ended within the rest", k_found > n2 && k_found <= n);
  check_true("one loss", nav.n_lost == 1);
  return check_failures();
}
