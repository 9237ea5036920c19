/*
 * test_drilling_aids: the along-axis and cross-axis velocity measurements.
 *  1. The measurement row of bn_ekf_update_body_velocity_dir against a
 *     finite difference: perturb a state by a known error (velocity and
 *     attitude, estimate minus truth as in bn_ekf.h), evaluate
 *     z = u_b . (C_est^T v_est) - u_b . (C^T v) directly, compare with the
 *     innovation the update reports for x = 0 (which is z itself).
 *  2. Through the facade: a tool drilling straight down an inclined hole
 *     (inclination 60 deg, azimuth 45 deg, 36 m/h along its axis), readings
 *     computed here (f_l = (2 w_ie + w_el) x v - g_l, w = w_ie + w_el,
 *     attitude constant in l), started with a 5 cm/s velocity error across
 *     the axis and 2 cm/s along it: the borehole constraint and the axial
 *     speed from measured depth at 1 Hz remove both within a minute.
 *  3. The along-hole speed carries no attitude information: a heading or
 *     tilt error turns the computed velocity and the computed tool axis
 *     together, and the tool moves along its axis.  Right after start-up
 *     (no velocity-attitude correlation yet) with a 5 cm/s velocity error
 *     across the axis, one bn_nav_aid_axial_speed must leave the attitude
 *     sigmas as they were (to 1e-9 relative); linearised at the estimate's
 *     velocity (the core before, bn_nav.h) the row's (dv x u) . phi term
 *     took 12 % off the E and N attitude sigmas in this one update
 *     (2.865 -> 2.531 deg; start sigmas 2 mm/s and 2.9 deg).
 *  4. A refused lever arm leaves nothing behind (the borehole aid, and the
 *     hole line, which shares its check; without a lever arm the hole line
 *     leaves the rows' lever at none, as the borehole aid does).
 *  5. Measured depth as the along-hole distance (bn_nav_aid_depth; bn_ekf.h,
 *     "The along-hole states"): the hole of case 2 drilled for 2000 s at
 *     10 Hz, a depth reading every 10 s with a white error of 2 cm.  Each
 *     reading enters once, so the along-hole position error is the
 *     distance's (at most a reading's, 2 cm, right after one) plus the
 *     datum's, which nothing observes: the start position's (1 cm) less
 *     the first reading's error, c = dr_0 - e_0, constant in the model
 *     (in a straight hole d(dr . a)/dt = d(ds)/dt = a . dv).  So its sigma
 *     is at most 0.02 + sqrt(0.01^2 + 0.02^2) = 4.2 cm (Cauchy-Schwarz) at
 *     any time, and the actual error within 3 of it.  The same readings as speeds
 *     over the 10 s windows (bn_nav_aid_axial_speed, sigma sqrt(2) 2 cm /
 *     10 s) are taken as independent, and the sigma random-walks: about
 *     sqrt(2 N) 2 cm = 0.4 m after N = 200 windows, while the actual error
 *     telescopes to two readings' (the contrast is checked too).
 *     Across the hole, with the borehole constraint (5 mm/s) at each epoch
 *     and the hole line (bn_nav_aid_hole_line, 1 cm) too: in the hole's
 *     vertical plane the sigma is bounded as the along-hole one (datum
 *     1 cm plus a reading 1 cm: 2.4 cm; measured 1.2 cm) where the velocity
 *     form alone random-walks (measured 7.2 cm, checked above 3x); across
 *     it horizontally the sigma is the heading error's times the departure
 *     (measured 0.20 m), which neither aid observes: the hole line must
 *     leave it (checked: at least 80 %, measured 94 %).
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_math.h"
#include "borenav/bn_nav.h"
#include "check.h"

#define PI 3.14159265358979323846
static const double lat0 = 51.0794278 * PI / 180.0, lon0 = -114.132858 * PI / 180.0, h0 = 1106.6;

static void test_row(void)
{
  bn_ekf f;
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_nav_state xt, xe;
  bn_real vt[3] = {BN_R(0.3), BN_R(-0.2), BN_R(-0.5)}, u[3] = {BN_R(0.6), BN_R(0.0), BN_R(-0.8)};
  bn_real dv[3] = {BN_R(1e-3), BN_R(-2e-3), BN_R(0.5e-3)}, phi[3] = {BN_R(2e-4), BN_R(-1e-4), BN_R(3e-4)};
  bn_real Ct[3][3], Ce[3][3], qt[4], dq[4], mphi[3], vb[3], ve[3], want, got;
  bn_ekf_innov inf;
  int i;
  bn_ekf_init(&f, &c);
  bn_nav_state_set(&xt, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, vt, BN_R(0.3), BN_R(-0.4), BN_R(1.0));
  /* estimate: v_est = v + dv, C_est = (I - [phi x]) C ~ exp(-phi) C */
  xe = xt;
  for (i = 0; i < 3; ++i) xe.v_l[i] = vt[i] + dv[i];
  bn_nav_state_attitude(&xt, qt);
  bn_v3_scale(phi, -BN_R(1.0), mphi);
  bn_q_from_rotvec(mphi, dq);
  bn_q_mul(dq, qt, xe.q_b2l);
  bn_q_to_dcm(qt, Ct);
  bn_q_to_dcm(xe.q_b2l, Ce);
  bn_m3_tmulv((const bn_real(*)[3])Ce, xe.v_l, vb);
  bn_m3_tmulv((const bn_real(*)[3])Ct, vt, ve);
  want = bn_v3_dot(u, vb) - bn_v3_dot(u, ve); /* the error the row must predict */
  /* with the huge gate the update never rejects; its innovation is z(x = 0) */
  f.cfg.gate = BN_R(1e30);
  bn_ekf_update_body_velocity_dir(&f, &xe, u, bn_v3_dot(u, ve), BN_R(0.01), &inf);
  got = inf.innov;
  /* first order in |phi| |v| ~ 2e-4: the second-order rest is 1e-8 m/s */
  check_near("body-velocity row: innovation = u.(C_est^T v_est) - u.(C^T v)", (double)got,
             (double)want, BN_REAL_IS_FLOAT ? 1e-7 : 1e-12, 0.0);
  {
    /* and that innovation equals h . dx to first order: rebuild h . dx */
    bn_real C[3][3], ul[3], t[3], hdx;
    bn_q_to_dcm(xe.q_b2l, C);
    bn_m3_mulv((const bn_real(*)[3])C, u, ul);
    bn_v3_cross(xe.v_l, ul, t);
    hdx = bn_v3_dot(ul, dv) + bn_v3_dot(t, phi);
    /* second-order rest: |phi||dv| + |phi|^2 |v| / 2 = 8.5e-7 + 4e-8 m/s */
    check_near("body-velocity row: h dx predicts the error (first order)", (double)hdx,
               (double)want, 1e-6, 0.0);
  }
}

/* The readings of a tool moving at the constant velocity v (ENU, m/s) with
 * its attitude C_b2l constant in l, at latitude lat and height h (the
 * interval's middle): f_l = (2 w_ie + w_el) x v - g_l, w = w_ie + w_el
 * (M, N the radii of curvature). */
static void hole_sample(const bn_real C[3][3], const double v[3], double lat, double h, double M,
                        double N, double dt, bn_sample *s)
{
  const bn_earth *E = bn_earth_wgs84();
  double g = (double)bn_earth_gravity(E, (bn_real)lat, (bn_real)h);
  double w_ie[3] = {0.0, E->we_rps * cos(lat), E->we_rps * sin(lat)};
  double w_el[3] = {-v[1] / (M + h), v[0] / (N + h), v[0] * tan(lat) / (N + h)};
  double a[3], f[3], w[3];
  int i;
  for (i = 0; i < 3; ++i) {
    a[i] = 2.0 * w_ie[i] + w_el[i];
    w[i] = w_ie[i] + w_el[i];
  }
  f[0] = a[1] * v[2] - a[2] * v[1];
  f[1] = a[2] * v[0] - a[0] * v[2];
  f[2] = a[0] * v[1] - a[1] * v[0] + g;
  s->dt_s = (bn_real)dt;
  for (i = 0; i < 3; ++i) {
    s->dv_b[i] = (bn_real)(((double)C[0][i] * f[0] + (double)C[1][i] * f[1] + (double)C[2][i] * f[2]) * dt);
    s->dtheta_b[i] = (bn_real)(((double)C[0][i] * w[0] + (double)C[1][i] * w[1] + (double)C[2][i] * w[2]) * dt);
  }
}

static void test_inclined_hole(void)
{
  const bn_earth *E = bn_earth_wgs84();
  const double rate = 100.0, dt = 1.0 / rate, T = 120.0, speed = 36.0 / 3600.0;
  const double inc = 60.0 * PI / 180, azi = 45.0 * PI / 180;
  bn_nav nav;
  bn_nav_cfg cfg = bn_nav_cfg_default((bn_real)rate);
  bn_nav_state x0;
  bn_real C[3][3], v0[3], a_b[3] = {0, 0, -1}, x_t[3] = {-1, 0, 0}, y_t[3] = {0, 1, 0};
  double t_l[3], v[3], M, N;
  long k, n = (long)(T * rate);
  int i;
  bn_real Mr, Nr;
  /* body attitude: tool axis a_b = -z points downhole at (inc, azi):
   * t = [sin I sin A, sin I cos A, -cos I]; with pitch p, roll 0, azimuth A:
   * C (-z) = -(column 3 of C) = [sA sp, cA sp, -cp] for roll 0 -> p = I */
  bn_euler_to_dcm((bn_real)inc, BN_R(0.0), (bn_real)azi, C);
  for (i = 0; i < 3; ++i) t_l[i] = -(double)C[i][2];
  for (i = 0; i < 3; ++i) v[i] = speed * t_l[i];
  bn_earth_radii(E, (bn_real)lat0, &Mr, &Nr);
  M = (double)Mr;
  N = (double)Nr;
  cfg.filter = 1;
  cfg.zupt_on = 0;
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)inc, BN_R(0.0), (bn_real)azi);
  bn_nav_state_set_position(&x0, lat0, lon0, h0);
  /* velocity error: 5 cm/s along x_t (cross), 2 cm/s along the axis */
  for (i = 0; i < 3; ++i)
    x0.v_l[i] = (bn_real)(v[i] + 0.05 * (double)C[i][0] * -1.0 + 0.02 * t_l[i]);
  cfg.ekf.p0_vel_mps[0] = cfg.ekf.p0_vel_mps[1] = cfg.ekf.p0_vel_mps[2] = BN_R(0.1);
  bn_nav_init(&nav, &cfg, &x0);
  for (k = 1; k <= n; ++k) {
    double tm = ((double)k - 0.5) * dt;
    bn_sample s;
    hole_sample((const bn_real(*)[3])C, v, lat0 + v[1] * tm / (M + h0), h0 + v[2] * tm, M, N, dt, &s);
    bn_nav_step(&nav, &s);
    if (nav.since_predict == 0) bn_nav_aid_borehole(&nav, x_t, y_t, NULL, BN_R(0.005));
    if (k % 100 == 0) bn_nav_aid_axial_speed(&nav, a_b, (bn_real)speed, BN_R(0.002));
  }
  {
    double err = 0.0;
    for (i = 0; i < 3; ++i) err += ((double)nav.mech.x.v_l[i] - v[i]) * ((double)nav.mech.x.v_l[i] - v[i]);
    err = sqrt(err);
    printf("inclined hole: velocity error after %g s: %.2e m/s (started at 5.4e-2); %u borehole, "
           "%u axial updates, %u rejected\n", T, err, (unsigned)nav.n_borehole,
           (unsigned)nav.n_axial, (unsigned)nav.n_rejected);
    /* the constraint's sigma 5 mm/s at 10 Hz and the axial 2 mm/s at 1 Hz
     * over 2 min leave well under 1 mm/s */
    check_near("inclined hole: velocity error removed (m/s)", err, 0.0, 1e-3, 0.0);
    check_true("inclined hole: updates applied", nav.n_borehole > 1000 && nav.n_axial >= 119);
  }
}

/* Case 5: one run of the inclined hole at 10 Hz with depth readings every
 * 10 s (error e_k, a fixed pseudo-random sequence of 1-sigma sr), as the
 * distance (as_speed 0) or as window speeds (1).  Out: the along-axis
 * position error and sigma at the end (m). */
static void depth_run(int as_speed, int hole_line, double sr, double *err_along, double *sig_along,
                      double err_cross[2], double sig_cross[2])
{
  const bn_earth *E = bn_earth_wgs84();
  const double rate = 10.0, dt = 1.0 / rate, T = 2000.0, speed = 36.0 / 3600.0;
  const double inc = 60.0 * PI / 180, azi = 45.0 * PI / 180;
  bn_nav nav;
  bn_nav_cfg cfg = bn_nav_cfg_default((bn_real)rate);
  bn_nav_state x0;
  bn_real C[3][3], v0[3] = {0, 0, 0}, a_b[3] = {0, 0, -1}, x_t[3] = {-1, 0, 0}, y_t[3] = {0, 1, 0};
  double t_l[3], v[3], M, N, md_prev = 0.0, lat = lat0, h = h0, lon = lon0, d[3], s2 = 0.0;
  unsigned long lcg = 12345u;
  long k, n = (long)(T * rate);
  int i, j;
  bn_real Mr, Nr;
  bn_euler_to_dcm((bn_real)inc, BN_R(0.0), (bn_real)azi, C);
  check_true("depth run: the tool's x axis is horizontal (lateral), y in the hole's vertical plane",
             fabs((double)C[2][0]) < 1e-6);
  for (i = 0; i < 3; ++i) t_l[i] = -(double)C[i][2];
  for (i = 0; i < 3; ++i) v[i] = speed * t_l[i];
  bn_earth_radii(E, (bn_real)lat0, &Mr, &Nr);
  M = (double)Mr;
  N = (double)Nr;
  cfg.zupt_on = 0;
  if (!as_speed) {
    cfg.ekf.along_hole = 1;
    for (i = 0; i < 3; ++i) cfg.ekf.tool_axis_b[i] = a_b[i];
  }
  cfg.ekf.hole_line = (uint8_t)hole_line;
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)inc, BN_R(0.0), (bn_real)azi);
  bn_nav_state_set_position(&x0, lat0, lon0, h0);
  for (i = 0; i < 3; ++i) x0.v_l[i] = (bn_real)v[i];
  bn_nav_init(&nav, &cfg, &x0);
  for (k = 0; k <= n; ++k) {
    double tm = (double)k * dt, md;
    if (k > 0) {
      double tmid = tm - 0.5 * dt, latm = lat0 + v[1] * tmid / (M + h0), hm = h0 + v[2] * tmid;
      bn_sample s;
      hole_sample((const bn_real(*)[3])C, v, latm, hm, M, N, dt, &s);
      lon += v[0] * dt / ((N + hm) * cos(latm));
      bn_nav_step(&nav, &s);
      if (nav.since_predict == 0) {
        bn_nav_aid_borehole(&nav, x_t, y_t, NULL, BN_R(0.005));
        if (hole_line) bn_nav_aid_hole_line(&nav, NULL, BN_R(0.01));
      }
    }
    if (k % 100 != 0) continue;
    /* a reading every 10 s: uniform on +-sqrt(3) sr (1-sigma sr) */
    lcg = (lcg * 1103515245u + 12345u) & 0x7fffffffu;
    md = speed * tm + sr * sqrt(3.0) * (2.0 * (double)lcg / 2147483647.0 - 1.0);
    if (!as_speed)
      bn_nav_aid_depth(&nav, md, (bn_real)sr);
    else if (k > 0)
      bn_nav_aid_axial_speed(&nav, a_b, (bn_real)((md - md_prev) / 10.0),
                             (bn_real)(sqrt(2.0) * sr / 10.0));
    md_prev = md;
  }
  lat = lat0 + v[1] * T / (M + h0);
  h = h0 + v[2] * T;
  d[0] = (bn_nav_state_lon(&nav.mech.x) - lon) * (N + h) * cos(lat);
  d[1] = (bn_nav_state_lat(&nav.mech.x) - lat) * (M + h);
  d[2] = bn_nav_state_h(&nav.mech.x) - h;
  *err_along = d[0] * t_l[0] + d[1] * t_l[1] + d[2] * t_l[2];
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) s2 += t_l[i] * (double)nav.ekf.P[BN_EKF_POS + i][BN_EKF_POS + j] * t_l[j];
  *sig_along = sqrt(s2);
  /* across the hole: the tool's x and y axes in l */
  for (k = 0; k < 2; ++k) {
    double e_l[3];
    for (i = 0; i < 3; ++i) e_l[i] = (double)C[i][k];
    err_cross[k] = d[0] * e_l[0] + d[1] * e_l[1] + d[2] * e_l[2];
    s2 = 0.0;
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j) s2 += e_l[i] * (double)nav.ekf.P[BN_EKF_POS + i][BN_EKF_POS + j] * e_l[j];
    sig_cross[k] = sqrt(s2);
  }
}

static void test_depth_distance(void)
{
  double e, sg, e2, sg2, e3, sg3, ec[2], sc[2], ec2[2], sc2[2], ec3[2], sc3[2];
  int k;
  depth_run(0, 0, 0.02, &e, &sg, ec, sc);
  depth_run(1, 0, 0.02, &e2, &sg2, ec2, sc2);
  depth_run(0, 1, 0.02, &e3, &sg3, ec3, sc3);
  printf("depth: along-hole error %.4f m, sigma %.4f m as the distance; %.4f m, sigma %.4f m as "
         "window speeds\n", e, sg, e2, sg2);
  check_near("depth as distance: along-hole sigma at most a reading's plus the datum's (m)", sg,
             0.0, 0.02 + sqrt(0.01 * 0.01 + 0.02 * 0.02), 0.0);
  check_true("depth as distance: the actual error within 3 sigma", fabs(e) < 3.0 * sg);
  check_true("depth as window speeds (contrast): the sigma random-walks past 0.2 m", sg2 > 0.2);
  printf("across the hole (tool x, y): errors %.4f %.4f m, sigmas %.4f %.4f m with the borehole "
         "constraint; %.4f %.4f m, sigmas %.4f %.4f m with the hole line too\n", ec[0], ec[1],
         sc[0], sc[1], ec3[0], ec3[1], sc3[0], sc3[1]);
  for (k = 0; k < 2; ++k) {
    char lab[96];
    snprintf(lab, sizeof lab, "cross-track error %d within 3 sigma, with the hole line", k);
    check_true(lab, fabs(ec3[k]) < 3.0 * sc3[k]);
    snprintf(lab, sizeof lab, "cross-track error %d within 3 sigma, borehole velocity only", k);
    check_true(lab, fabs(ec[k]) < 3.0 * sc[k]);
  }
  /* tool y (in the vertical plane of the hole): bounded by the datum's
   * 1 cm and a reading's 1 cm as the along-hole sigma is (Cauchy-Schwarz) */
  check_near("hole line: sigma across the hole in its vertical plane (m)", sc3[1], 0.0,
             0.01 + sqrt(0.01 * 0.01 + 0.01 * 0.01), 0.0);
  check_true("borehole velocity only (contrast): that sigma random-walks past 3x",
             sc[1] > 3.0 * sc3[1]);
  /* tool x (horizontal): the heading error times the departure; no aid
   * here observes heading, and the hole line must not pretend to */
  check_true("hole line: the lateral (heading) sigma keeps at least 80 % of itself",
             sc3[0] > 0.8 * sc[0]);
  check_near("hole line: the along-hole sigma as without it (m)", sg3, 0.0,
             0.02 + sqrt(0.01 * 0.01 + 0.02 * 0.02), 0.0);
}

static void test_axial_no_attitude_info(void)
{
  bn_nav nav;
  bn_nav_cfg cfg = bn_nav_cfg_default(BN_R(100.0));
  bn_nav_state x0;
  bn_real C[3][3], v0[3] = {0, 0, 0}, a_b[3] = {0, 0, -1}, s0[3], s1[3];
  const double inc = 60.0 * PI / 180, azi = 45.0 * PI / 180, speed = 0.05;
  int i;
  bn_euler_to_dcm((bn_real)inc, BN_R(0.0), (bn_real)azi, C);
  cfg.filter = 1;
  cfg.zupt_on = 0;
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, (bn_real)inc, BN_R(0.0),
                   (bn_real)azi);
  bn_nav_state_set_position(&x0, lat0, lon0, h0);
  /* moving down the axis (-z body) at 5 cm/s, with 5 cm/s of error along
   * body y (across the axis, horizontal) */
  for (i = 0; i < 3; ++i) x0.v_l[i] = (bn_real)(-speed * (double)C[i][2] + 0.05 * (double)C[i][1]);
  cfg.ekf.p0_vel_mps[0] = cfg.ekf.p0_vel_mps[1] = cfg.ekf.p0_vel_mps[2] = BN_R(0.002);
  cfg.ekf.p0_att_rad[0] = cfg.ekf.p0_att_rad[1] = cfg.ekf.p0_att_rad[2] = BN_R(0.05);
  bn_nav_init(&nav, &cfg, &x0);
  for (i = 0; i < 3; ++i) s0[i] = bn_ekf_sigma(&nav.ekf, BN_EKF_ATT + i);
  check_true("axial speed applied", bn_nav_aid_axial_speed(&nav, a_b, (bn_real)speed, BN_R(0.002)) == BN_OK);
  for (i = 0; i < 3; ++i) s1[i] = bn_ekf_sigma(&nav.ekf, BN_EKF_ATT + i);
  printf("axial speed, 5 cm/s error across the axis: attitude sigmas %.6f %.6f %.6f -> %.6f %.6f "
         "%.6f deg\n", (double)s0[0] * 180 / PI, (double)s0[1] * 180 / PI, (double)s0[2] * 180 / PI,
         (double)s1[0] * 180 / PI, (double)s1[1] * 180 / PI, (double)s1[2] * 180 / PI);
  for (i = 0; i < 3; ++i) {
    char lab[64];
    snprintf(lab, sizeof lab, "axial speed: attitude sigma %d after / before", i);
    check_near(lab, (double)s1[i] / (double)s0[i], 1.0, 1e-9, 0.0);
  }
}

/* A lever arm that is not finite or longer than BN_NAV_LEVER_MAX_M is
 * refused and leaves nothing behind: the rows' velocity of the following
 * epochs (bn_nav.h) takes the lever of an accepted update only (the fuzz
 * reproducer regress_borehole_lever_huge: a -1e300 m lever carried into F
 * made P infinite at the next prediction).  The hole line takes its lever
 * through the same check, and without one (NULL) leaves the rows' lever
 * at none, as the borehole aid does. */
static void test_borehole_bad_lever(void)
{
  bn_nav nav;
  bn_nav_cfg cfg = bn_nav_cfg_default(BN_R(100.0));
  bn_nav_state x0;
  bn_real v0[3] = {0, 0, 0}, x_t[3] = {1, 0, 0}, y_t[3] = {0, 1, 0};
  bn_real far[3] = {BN_R(1.5), BN_R(0.0), BN_R(0.0)}, ok_l[3] = {BN_R(0.02), BN_R(0.0), BN_R(0.0)};
  bn_real bad[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};
  bn_nav_solution sol;
  bn_sample s;
  bn_real huge[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};
  int k, i, finite = 1, v_ok = 1;
  bad[1] = (bn_real)HUGE_VAL; /* +inf */
  huge[0] = BN_REAL_IS_FLOAT ? (bn_real)1e30 : (bn_real)1e300;
  bn_nav_state_set(&x0, (bn_real)lat0, (bn_real)lon0, (bn_real)h0, v0, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  bn_nav_state_set_position(&x0, lat0, lon0, h0);
  cfg.ekf.hole_line = 1;
  bn_nav_init(&nav, &cfg, &x0);
  check_true("hole line: lever beyond 1 m refused (BN_E_RANGE)",
             bn_nav_aid_hole_line(&nav, far, BN_R(0.01)) == BN_E_RANGE);
  check_true("hole line: infinite lever refused (BN_E_NANINF)",
             bn_nav_aid_hole_line(&nav, bad, BN_R(0.01)) == BN_E_NANINF);
  check_true("hole line: nothing kept from the refused calls",
             nav.ax_set == 0 && nav.ekf.hl_started == 0 && nav.n_hole_line == 0);
  check_true("borehole: lever beyond 1 m refused (BN_E_RANGE)",
             bn_nav_aid_borehole(&nav, x_t, y_t, far, BN_R(0.01)) == BN_E_RANGE);
  check_true("borehole: infinite lever refused (BN_E_NANINF)",
             bn_nav_aid_borehole(&nav, x_t, y_t, bad, BN_R(0.01)) == BN_E_NANINF);
  check_true("borehole: nothing kept from the refused calls", nav.ax_set == 0 && nav.n_borehole == 0);
  check_true("borehole: a valid lever accepted",
             bn_nav_aid_borehole(&nav, x_t, y_t, ok_l, BN_R(0.01)) == BN_OK && nav.ax_set == 1);
  /* a level tool turning about its axis at 1 rad/s, 2 s of steps with a
   * refused lever at each epoch (1.5 m, then 1e300 m: 1e30 in float): a
   * kept one would make the rows' velocity C (w x r) 1.5 m/s, then
   * infinite (the fuzz finding of docs/reliability.md); the accepted
   * 0.02 m lever makes it 0.02 m/s */
  s.dt_s = BN_R(0.01);
  for (i = 0; i < 3; ++i) s.dtheta_b[i] = s.dv_b[i] = BN_R(0.0);
  s.dtheta_b[2] = BN_R(0.01);
  s.dv_b[2] = bn_earth_gravity(bn_earth_wgs84(), (bn_real)lat0, (bn_real)h0) * BN_R(0.01);
  for (k = 0; k < 200; ++k) {
    if (bn_nav_step(&nav, &s) != BN_OK) finite = 0;
    if (nav.since_predict == 0)
      (void)bn_nav_aid_borehole(&nav, x_t, y_t, (k / 10) % 2 ? huge : far, BN_R(0.01));
    if (nav.v_lin_ok && !(bn_v3_norm(nav.v_lin) < BN_R(0.1))) v_ok = 0;
  }
  check_true("borehole: the rows' velocity keeps the accepted lever (|v_lin| < 0.1 m/s)", v_ok);
  bn_nav_get_solution(&nav, &sol);
  for (i = 0; i < 3; ++i)
    if (!(sol.sigma_pos_m[i] >= BN_R(0.0) && isfinite((double)sol.sigma_pos_m[i]) &&
          isfinite((double)sol.sigma_att_rad[i])))
      finite = 0;
  check_true("borehole: the steps after refused levers stay finite", finite);
  check_true("hole line: started without a lever arm, the rows' lever is none",
             nav.lever_b_m[0] == ok_l[0] && bn_nav_aid_hole_line(&nav, NULL, BN_R(0.01)) == BN_OK &&
                 nav.ekf.hl_started == 1 && nav.lever_b_m[0] == BN_R(0.0));
}

int main(void)
{
  test_row();
  test_inclined_hole();
  test_axial_no_attitude_info();
  test_borehole_bad_lever();
  test_depth_distance();
  return check_failures();
}
