/*
 * test_ekf_heading_unobservable: at rest, the east gyro bias and the azimuth
 * error are one number (docs/drilling.md, "What bounds azimuth"): a filter
 * may learn their combination We cos(lat) psi - b_E, never psi alone.
 *
 * A level IMU at rest (azimuth 0: body x east) at 51.08 deg N, the LN-200
 * noise model of cli/replay.cpp's noise set-up (ARW 0.07 deg/sqrt(h), VRW
 * 0.07 m/s/sqrt(h), gyro bias 1.005 deg/h with tau 30 300 s, accelerometer
 * bias 300 ug with tau 22 200 s), start azimuth sigma 0.1145 rad (6.56 deg),
 * a ZUPT every 1 s step for 1000 s.  Oracle (closed form): the combination
 * known exactly leaves
 *     1 / sigma_psi^2 = 1 / sigma_psi0^2 + (We cos lat)^2 / sigma_b^2
 * i.e. 4.464 deg; a plain numpy Kalman filter of the same model gives
 * 4.478 deg (the Gauss-Markov bias decays by 3 % in 1000 s, a little less
 * information).  Tolerance: -0.5 % / +1 % of 4.464 deg.
 *
 * 1. Error-free samples: the filter must stay at the bound.
 * 2. The accelerometers' white noise in the samples, the core's default
 *    (f_l in F low-passed over f_tau_s = 60 s, bn_ekf.h): at the bound too
 *    (asserted, the same tolerance).
 * 3. The same with f_tau_s = 0, [f_l x] from each interval's noisy mean:
 *    printed, not asserted: the azimuth sigma falls to 1.8 deg (ZUPT sigma
 *    1 mm/s), the spurious heading information that the low-pass removes
 *    (it was the core's behaviour before; docs/drilling.md).
 * 4. The tool moving (printed, not asserted: a known failure): 100 s at
 *    rest (ZUPT), then accelerating north at 5 mm/s^2 to 0.05 m/s and on
 *    at that speed, aided by the along-hole and the two cross-axis
 *    (borehole) rows, 0.1 s steps.  A heading error turns the velocity and
 *    the tool axis together: the bound is the same, and the filter falls
 *    below it (3.9 deg; the plain F, exact samples, holds it): the
 *    single-position stations' optimism in miniature (docs/accuracy.md).
 * 5. Case 4 with the rows' velocity given to F (bn_ekf_set_v_lin: zero at
 *    the ZUPT epochs, the nominal velocity after): F's specific force is
 *    then the one that velocity needs, the heading's unobservable direction
 *    is carried as the rows define it, and the filter must hold the bound,
 *    with and without the accelerometer noise (asserted, the tolerance of
 *    1 and 2).
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_earth.h"
#include "borenav/bn_ekf.h"
#include "borenav/bn_mech.h"
#include "check.h"

#define PI 3.14159265358979323846

/* deterministic N(0,1): a 64-bit LCG through Box-Muller */
static unsigned long long rng_state = 12345u;
static double uniform01(void)
{
  rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
  return ((double)(rng_state >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void)
{
  double u1 = uniform01(), u2 = uniform01();
  return sqrt(-2.0 * log(u1)) * cos(2.0 * PI * u2);
}

/* mode 0: exact samples; 1: accelerometer noise; f_tau: bn_ekf_cfg.f_tau_s;
 * moving: case 4 above, 2: case 5 (the rows' velocity given to F) */
static double sigma_psi_after(int mode, double f_tau, int moving, double zupt_sigma,
                              double *combo_limit_deg)
{
  const double d2r = PI / 180.0, dph = d2r / 3600.0, lat = 51.08 * d2r;
  bn_mech_cfg mc = bn_mech_cfg_default();
  const bn_earth *E = &mc.earth;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_ekf f;
  bn_nav_state x;
  const bn_real v0[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};
  const double we = (double)E->we_rps, g = (double)bn_earth_gravity(E, (bn_real)lat, BN_R(0.0));
  const double vrw = 0.07 / 60.0, sb = 1.005 * dph, s0 = 0.1145;
  int i, k;
  for (i = 0; i < 3; ++i) {
    c.arw_rad_rts[i] = (bn_real)(0.07 * d2r / 60.0);
    c.vrw_mps_rts[i] = (bn_real)vrw;
    c.bg_sigma_rps[i] = (bn_real)sb;
    c.bg_tau_s[i] = BN_R(30300.0);
    c.ba_sigma_mps2[i] = (bn_real)(300e-6 * 9.80665);
    c.ba_tau_s[i] = BN_R(22200.0);
    c.p0_pos_m[i] = BN_R(0.01);
    c.p0_vel_mps[i] = BN_R(0.01);
    c.p0_att_rad[i] = BN_R(1e-3);
  }
  c.p0_att_rad[2] = (bn_real)s0;
  c.f_tau_s = (bn_real)f_tau;
  if (bn_ekf_init(&f, &c) != BN_OK) return -1.0;
  bn_nav_state_set(&x, (bn_real)lat, BN_R(0.0), BN_R(0.0), v0, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  {
    const double dt = moving ? 0.1 : 1.0, acc = 0.005, v_end = 0.05;
    const int steps = (int)(1000.0 / dt + 0.5);
    double vn = 0.0;
    for (k = 0; k < steps; ++k) {
      bn_sample s;
      bn_real v[3];
      const double a = (moving && k * dt >= 100.0 && vn < v_end) ? acc : 0.0;
      /* the linearisation point: level, azimuth 0 (body x east, y north),
       * the nominal velocity (no mechanization here) */
      v[0] = v[2] = BN_R(0.0);
      v[1] = (bn_real)vn;
      bn_nav_state_set(&x, (bn_real)lat, BN_R(0.0), BN_R(0.0), v, BN_R(0.0), BN_R(0.0), BN_R(0.0));
      s.dt_s = (bn_real)dt;
      s.dtheta_b[0] = BN_R(0.0);
      s.dtheta_b[1] = (bn_real)(we * cos(lat) * dt);
      s.dtheta_b[2] = (bn_real)(we * sin(lat) * dt);
      s.dv_b[0] = (bn_real)(mode ? vrw * sqrt(dt) * gauss() : 0.0);
      s.dv_b[1] = (bn_real)(a * dt + (mode ? vrw * sqrt(dt) * gauss() : 0.0));
      s.dv_b[2] = (bn_real)(g * dt);
      bn_ekf_accumulate(&f, &x, E, &s);
      if (moving == 2) {
        /* this epoch's rows' velocity: the ZUPT's zero, then the nominal */
        bn_real vl[3];
        vl[0] = vl[2] = BN_R(0.0);
        vl[1] = (k * dt < 100.0) ? BN_R(0.0) : (bn_real)(vn + a * dt);
        bn_ekf_set_v_lin(&f, vl);
      }
      (void)bn_ekf_predict(&f, &x, E);
      vn += a * dt;
      v[1] = (bn_real)vn;
      bn_nav_state_set(&x, (bn_real)lat, BN_R(0.0), BN_R(0.0), v, BN_R(0.0), BN_R(0.0), BN_R(0.0));
      if (!moving || k * dt < 100.0) {
        (void)bn_ekf_update_zupt(&f, &x, (bn_real)zupt_sigma, NULL);
      } else {
        const bn_real ux[3] = {BN_R(1.0), BN_R(0.0), BN_R(0.0)};
        const bn_real uy[3] = {BN_R(0.0), BN_R(1.0), BN_R(0.0)};
        const bn_real uz[3] = {BN_R(0.0), BN_R(0.0), BN_R(1.0)};
        (void)bn_ekf_update_body_velocity_dir(&f, &x, ux, BN_R(0.0), (bn_real)zupt_sigma, NULL);
        (void)bn_ekf_update_body_velocity_dir(&f, &x, uy, (bn_real)vn, (bn_real)zupt_sigma, NULL);
        (void)bn_ekf_update_body_velocity_dir(&f, &x, uz, BN_R(0.0), (bn_real)zupt_sigma, NULL);
      }
      bn_ekf_feedback(&f, &x, E);
    }
  }
  {
    const double wc = we * cos(lat);
    *combo_limit_deg = 1.0 / sqrt(1.0 / (s0 * s0) + wc * wc / (sb * sb)) / d2r;
  }
  return sqrt((double)f.P[BN_EKF_ATT + 2][BN_EKF_ATT + 2]) / d2r;
}

int main(void)
{
  double lim = 0.0;
  const double tau = (double)bn_ekf_cfg_default().f_tau_s;
  double exact = sigma_psi_after(0, tau, 0, 0.001, &lim);
  double noisy = sigma_psi_after(1, tau, 0, 0.001, &lim);
  double plain = sigma_psi_after(1, 0.0, 0, 0.001, &lim);
  check_near("closed-form bound (deg)", lim, 4.464, 0.002, 0.0);
  /* -0.5 % / +1 %: the GM decay gives a little less information than the
   * closed form (4.478, +0.3 %); a filter below the bound learns psi alone */
  check_true("exact samples: sigma_psi >= 0.995 x bound", exact >= 0.995 * lim);
  check_near("exact samples: sigma_psi (deg)", exact, lim * 1.0025, 0.0, 0.0075);
  check_true("noisy samples, f_l low-passed: sigma_psi >= 0.995 x bound", noisy >= 0.995 * lim);
  check_near("noisy samples, f_l low-passed: sigma_psi (deg)", noisy, lim * 1.0025, 0.0, 0.0075);
  printf("info f_tau_s = 0 ([f_l x] from each interval's noisy mean): sigma_psi %.3f deg "
         "(spurious heading information)\n", plain);
  /* docs/drilling.md's table, its 10 mm/s column (printed) */
  printf("info ZUPT sigma 10 mm/s: exact %.3f deg, noisy low-passed %.3f deg, noisy "
         "f_tau_s = 0 %.3f deg\n", sigma_psi_after(0, tau, 0, 0.01, &lim),
         sigma_psi_after(1, tau, 0, 0.01, &lim), sigma_psi_after(1, 0.0, 0, 0.01, &lim));
  /* case 4, the known failure (printed, not asserted): the along-hole and
   * borehole rows carry phi . (v x u), which cancels only with the
   * velocity-heading correlation F builds from the acceleration; the
   * low-pass delays the 5 mm/s^2 start (below the shrinkage's threshold) */
  printf("info moving (rest, then 5 mm/s^2 to 0.05 m/s north, along-hole + borehole rows, "
         "bound %.3f deg): exact %.3f deg, noisy %.3f deg; f_tau_s = 0: exact %.3f deg, noisy "
         "%.3f deg\n", lim, sigma_psi_after(0, tau, 1, 0.01, &lim),
         sigma_psi_after(1, tau, 1, 0.01, &lim), sigma_psi_after(0, 0.0, 1, 0.01, &lim),
         sigma_psi_after(1, 0.0, 1, 0.01, &lim));
  /* case 5: the same motion with the rows' velocity given to F */
  {
    double ve = sigma_psi_after(0, tau, 2, 0.01, &lim), vn = sigma_psi_after(1, tau, 2, 0.01, &lim);
    printf("info moving, the rows' velocity in F: exact %.3f deg, noisy %.3f deg\n", ve, vn);
    check_true("moving, v_lin in F, exact: sigma_psi >= 0.995 x bound", ve >= 0.995 * lim);
    check_near("moving, v_lin in F, exact: sigma_psi (deg)", ve, lim * 1.0025, 0.0, 0.0075);
    check_true("moving, v_lin in F, noisy: sigma_psi >= 0.995 x bound", vn >= 0.995 * lim);
    check_near("moving, v_lin in F, noisy: sigma_psi (deg)", vn, lim * 1.0025, 0.0, 0.0075);
  }
  return check_failures();
}
