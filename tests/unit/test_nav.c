/*
 * test_nav: the facade's whole per-sample path at rest, with LN-200 white
 * noise and biases (seeded), the detector deciding ZUPT/ZARU by itself and
 * height aided at 1 Hz: after 30 min the filter's estimates of what is
 * observable at rest (vertical accel bias, north and up gyro biases in the
 * local frame) lie within 3 sigma of the truth, the position within 3 sigma
 * of the start, and every bad sample is refused without touching the state.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "borenav/bn_math.h"
#include "borenav/bn_nav.h"
#include "check.h"
#include "testrng.h"

#define PI 3.14159265358979323846

int main(void)
{
  const double lat0 = 51.0794278 * PI / 180.0, lon0 = -114.132858 * PI / 180.0, h0 = 1106.6;
  const double rate = 100.0, dt = 1.0 / rate, T = 1800.0;
  const double pitch = 1.0 * PI / 180, roll = 2.0 * PI / 180, azi = 250.0 * PI / 180;
  const double ba[3] = {1.0e-3, -2.0e-3, 2.0e-3}, bg[3] = {3e-6, 4e-6, -2e-6};
  const double arw = 0.07 * PI / 180 / 60, vrw = 0.07 / 60;
  const bn_earth *E = bn_earth_wgs84();
  double g = (double)bn_earth_gravity(E, (bn_real)lat0, (bn_real)h0);
  double w_ie[3] = {0.0, E->we_rps * cos(lat0), E->we_rps * sin(lat0)};
  bn_nav nav;
  bn_nav_cfg cfg = bn_nav_cfg_default((bn_real)rate);
  bn_nav_state x0;
  bn_real v0[3] = {0, 0, 0}, C[3][3];
  bn_test_rng r = {777u, 0, 0.0};
  long k, n = (long)(T * rate);
  int i;
  bn_status st;
  cfg.zupt.g_mps2 = (bn_real)g;
  bn_euler_to_dcm((bn_real)pitch, (bn_real)roll, (bn_real)azi, C);
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)pitch,
                   (bn_real)roll, (bn_real)azi);
  bn_nav_state_set_position(&x0, lat0, lon0, h0);
  st = bn_nav_init(&nav, &cfg, &x0);
  check_true("init OK", st == BN_OK);
  for (k = 1; k <= n; ++k) {
    bn_sample s;
    s.dt_s = (bn_real)dt;
    for (i = 0; i < 3; ++i) {
      double w = (double)C[1][i] * w_ie[1] + (double)C[2][i] * w_ie[2];
      s.dtheta_b[i] = (bn_real)((w + bg[i]) * dt + arw * sqrt(dt) * bn_test_randn(&r));
      s.dv_b[i] = (bn_real)(((double)C[2][i] * g + ba[i]) * dt + vrw * sqrt(dt) * bn_test_randn(&r));
    }
    st = bn_nav_step(&nav, &s);
    if (st != BN_OK) break;
    if (k % 100 == 0) bn_nav_aid_height(&nav, h0, BN_R(0.01));
    if (k == n / 2) {
      /* a bad sample is refused and changes nothing */
      bn_nav before = nav;
      bn_sample bad = s;
      bad.dv_b[1] = (bn_real)NAN;
      check_true("NaN sample refused with BN_E_NANINF", bn_nav_step(&nav, &bad) == BN_E_NANINF);
      check_true("state untouched by the NaN sample", memcmp(&before.mech.x, &nav.mech.x,
                                                             sizeof nav.mech.x) == 0);
      bad = s;
      bad.dt_s = 0;
      check_true("dt = 0 refused with BN_E_ARG", bn_nav_step(&nav, &bad) == BN_E_ARG);
    }
  }
  check_true("all samples accepted", st == BN_OK);
  printf("ZUPT epochs %u, ZARU %u, height %u, rejected %u\n", (unsigned)nav.n_zupt,
         (unsigned)nav.n_zaru, (unsigned)nav.n_height, (unsigned)nav.n_rejected);
  check_true("the detector found the rest: ZUPT at >= 95 % of the 10 Hz epochs",
             nav.n_zupt >= (uint32_t)(0.95 * T * 10.0));
  {
    double bgl[3], bgl_est[3], bal[3], bal_est[3], sig;
    const bn_ekf *f = &nav.ekf;
    bn_nav_solution sol;
    double dN, dE, dU;
    bn_real M, N;
    for (i = 0; i < 3; ++i) {
      bgl[i] = (double)C[i][0] * bg[0] + (double)C[i][1] * bg[1] + (double)C[i][2] * bg[2];
      bal[i] = (double)C[i][0] * ba[0] + (double)C[i][1] * ba[1] + (double)C[i][2] * ba[2];
      bgl_est[i] = (double)C[i][0] * (double)f->b_g_rps[0] + (double)C[i][1] * (double)f->b_g_rps[1] +
                   (double)C[i][2] * (double)f->b_g_rps[2];
      bal_est[i] = (double)C[i][0] * (double)f->b_a_mps2[0] + (double)C[i][1] * (double)f->b_a_mps2[1] +
                   (double)C[i][2] * (double)f->b_a_mps2[2];
    }
    /* 3 sigma of the filter for that l-frame component: var = c^T P c with
     * c the row of C_b2l for the axis (the body covariance rotated to l) */
    {
      double s_gN = 0, s_gU = 0, s_aU = 0;
      int a, b;
      for (a = 0; a < 3; ++a)
        for (b = 0; b < 3; ++b) {
          s_gN += (double)C[1][a] * (double)f->P[BN_EKF_BG + a][BN_EKF_BG + b] * (double)C[1][b];
          s_gU += (double)C[2][a] * (double)f->P[BN_EKF_BG + a][BN_EKF_BG + b] * (double)C[2][b];
          s_aU += (double)C[2][a] * (double)f->P[BN_EKF_BA + a][BN_EKF_BA + b] * (double)C[2][b];
        }
      s_gN = sqrt(s_gN); s_gU = sqrt(s_gU); s_aU = sqrt(s_aU);
      printf("gyro bias N, U (l): est % .3e % .3e, true % .3e % .3e, sigma %.2e %.2e rad/s\n",
             bgl_est[1], bgl_est[2], bgl[1], bgl[2], s_gN, s_gU);
      check_near("gyro bias north (l) within 3 sigma", bgl_est[1], bgl[1], 3.0 * s_gN, 0.0);
      check_near("gyro bias up (l) within 3 sigma", bgl_est[2], bgl[2], 3.0 * s_gU, 0.0);
      printf("accel bias U (l): est % .4e true % .4e sigma %.2e m/s^2\n", bal_est[2], bal[2], s_aU);
      check_near("accel bias up (l) within 3 sigma", bal_est[2], bal[2], 3.0 * s_aU, 0.0);
      /* and the filter learned: those sigmas fell well below their priors */
      {
        /* The ZARU watches these bias components continuously with noise
         * density ARW^2; against a Gauss-Markov bias (q = 2 sigma^2 / tau)
         * the scalar Riccati equation 0 = -2P/tau + q - P^2/R settles at
         * P = R (sqrt(1/tau^2 + q/R) - 1/tau): about 1.5e-6 rad/s for the
         * LN-200 (0.3 deg/h), not lower however long the rest. */
        double R = arw * arw, q = 2.0 * 4.8481e-6 * 4.8481e-6 / 3600.0, tau = 3600.0;
        double pss = sqrt(R * (sqrt(1.0 / (tau * tau) + q / R) - 1.0 / tau));
        printf("gyro bias steady-state sigma (Riccati): %.3e rad/s\n", pss);
        check_near("gyro bias north sigma vs Riccati steady state", s_gN, pss, 0.0, 0.25);
        check_near("gyro bias up sigma vs Riccati steady state", s_gU, pss, 0.0, 0.25);
      }
      check_true("accel U bias sigma < 0.1 of the 300 ug prior", s_aU < 0.1 * 2.94e-3);
    }
    (void)sig;
    bn_nav_get_solution(&nav, &sol);
    bn_earth_radii(E, (bn_real)lat0, &M, &N);
    dN = (sol.lat_rad - lat0) * ((double)M + h0);
    dE = (sol.lon_rad - lon0) * ((double)N + h0) * cos(lat0);
    dU = sol.h_m - h0;
    printf("position error E N U: %.4f %.4f %.4f m (sigma %.4f %.4f %.4f)\n", dE, dN, dU,
           (double)sol.sigma_pos_m[0], (double)sol.sigma_pos_m[1], (double)sol.sigma_pos_m[2]);
    check_near("east within 3 sigma", dE, 0.0, 3.0 * (double)sol.sigma_pos_m[0], 0.0);
    check_near("north within 3 sigma", dN, 0.0, 3.0 * (double)sol.sigma_pos_m[1], 0.0);
    check_near("up within 3 sigma", dU, 0.0, 3.0 * (double)sol.sigma_pos_m[2], 0.0);
    check_true("solution flagged stationary", (sol.flags & BN_NAV_STATIONARY) != 0);
    check_true("filter healthy", bn_ekf_health(f, &nav.mech.x) == 0);
  }
  return check_failures();
}
