/* bn_nav: the per-sample path, top to bottom (see bn_nav.h). */
#include "borenav/bn_nav.h"

#include <stddef.h>

#include "borenav/bn_align.h"
#include "borenav/bn_math.h"

bn_nav_cfg bn_nav_cfg_default(bn_real rate_hz)
{
  bn_nav_cfg c;
  bn_real p = BN_R(0.1) * rate_hz;
  bn_zero_bytes(&c, sizeof c);
  c.mech = bn_mech_cfg_default();
  c.ekf = bn_ekf_cfg_default();
  c.zupt = bn_zupt_cfg_default(rate_hz, BN_R(9.81));
  c.filter = 1;
  c.zupt_on = 1;
  c.zaru = 1;
  c.predict_n = (uint16_t)((p < BN_R(1.0)) ? BN_R(1.0) : p);
  c.zupt_sigma_mps = BN_R(0.001);
  c.adapt_noise = 1;
  c.vib_ratio = BN_R(10.0);
  c.vib_bg_rw_rps_rts = BN_R(0.0);
  c.vib_bg_step_rps = BN_R(50.0) * BN_DEG / BN_R(3600.0);
  c.zupt_reset_n = 5;
  c.vib_blocks = 2;
  c.axis_hold_s = BN_R(30.0);
  c.guard = bn_guard_cfg_default(rate_hz);
  c.guard.noise[0] = c.guard.noise[1] = c.guard.noise[2] = c.zupt.sw_rps;
  c.guard.noise[3] = c.guard.noise[4] = c.guard.noise[5] = c.zupt.sf_mps2;
  return c;
}

static const bn_ekf_innov bn_innov_none = {BN_R(0.0), BN_R(0.0), BN_R(0.0), BN_OK};

static void bn_nav_clear_innov(bn_nav *n)
{
  n->last_zupt[0] = n->last_zupt[1] = n->last_zupt[2] = bn_innov_none;
  n->last_zaru[0] = n->last_zaru[1] = n->last_zaru[2] = bn_innov_none;
  n->last_height = bn_innov_none;
  n->last_axial = bn_innov_none;
  n->last_borehole[0] = n->last_borehole[1] = bn_innov_none;
  n->last_hole_line[0] = n->last_hole_line[1] = n->last_hole_line[2] = bn_innov_none;
}

bn_status bn_nav_init(bn_nav *n, const bn_nav_cfg *cfg, const bn_nav_state *x0)
{
  bn_status st;
  bn_zupt_cfg zc;
  if (!n || !cfg || !x0 || cfg->predict_n < 1 || !(cfg->zupt_sigma_mps > BN_R(0.0)) ||
      !(cfg->axis_hold_s >= BN_R(0.0)))
    return BN_E_ARG;
  bn_zero_bytes(n, sizeof *n); /* padding and workspace defined (bn_math.h) */
  n->cfg = *cfg;
  bn_earth_refresh(&n->cfg.mech.earth);
  st = bn_mech_init(&n->mech, &cfg->mech, x0);
  if (st != BN_OK) return st;
  st = bn_ekf_init(&n->ekf, &cfg->ekf);
  if (st != BN_OK) return st;
  zc = cfg->zupt;
  zc.we_rps = n->cfg.mech.earth.we_r;
  st = bn_zupt_init(&n->zupt, &zc);
  if (st != BN_OK) return st;
  st = bn_guard_init(&n->guard, &cfg->guard);
  if (st != BN_OK) return st;
  n->since_predict = 0;
  bn_v3_set(n->w_sum, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  n->w_T = BN_R(0.0);
  n->flags = 0;
  bn_nav_clear_innov(n);
  n->n_samples = n->n_zupt = n->n_zaru = n->n_height = n->n_rejected = 0;
  n->n_axial = n->n_borehole = n->n_resets = 0;
  n->zupt_rej_run = 0;
  n->vibrating = 0;
  n->vib_run = 0;
  n->att_lost = 0;
  n->ra_T = BN_R(0.0);
  n->n_realign = n->n_lost = 0;
  n->lpf = NULL;
  bn_v3_set(n->w_b_rps, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  n->ax_set = n->v_lin_ok = 0; /* ax_b, lever_b_m, v_lin, ax_age_s: zeroed above */
  return BN_OK;
}

static void bn_nav_count(bn_nav *n, const bn_ekf_innov *inf, int k)
{
  int i;
  for (i = 0; i < k; ++i)
    if (inf[i].status == BN_REJECTED) {
      n->n_rejected++;
      n->flags |= BN_NAV_REJECTED;
    }
}

/* A completed detector block while the attitude is lost (bn_nav.h, "Attitude
 * lost and re-aligned"): add it to the stationary period's sums, or start
 * them afresh when the tool moves; at a stationary block re-align from the
 * period so far.
 *
 * The covariance of the new attitude error, to first order (conventions of
 * bn_ekf.h: C = exp([phi x]) C_est, bias errors dba = b_a,est - b_a, dbg
 * likewise; body-frame biases seen in ENU as da = C dba, dg = C dbg).  The
 * period's means are f_b - dba + n_f and w_b - dbg + n_w, n_f, n_w the
 * white noise averaged over T (variances VRW^2/T, ARW^2/T per axis).  The
 * levelling makes C_est (f_b - dba + n_f) vertical, so
 *   phi_E = da'_N / g,  phi_N = -da'_E / g      (da' = C (dba - n_f))
 * and the gyrocompass puts no rate on the estimated East axis, so
 *   phi_U = dg'_E / (We cos lat) + tan(lat) phi_N   (dg' = C (dbg - n_w)).
 * So phi = Ja dba + Jg dbg + noise: the new attitude errors are a function
 * of the bias errors, not independent of them.  Written in P (J the 3 x n
 * row block with Ja, Jg at the bias states):
 *   P_phi,x   = J P_.,x                  (every state x but phi)
 *   P_phi,phi = J P J^T + Ja Na Ja^T + Jg Ng Jg^T
 * Decorrelating instead (each block's alignment an independent look) told
 * the filter at every block anew that the tilt is known, and the ZUPTs,
 * which see g tilt + da, shrank the horizontal accelerometer bias sigma
 * from 2.8e-3 to 5e-4 m/s^2 in 10 s of rest against a 2e-3 error
 * (tests/unit/test_nav_realign).  The scale-factor states are left out of J
 * (the Earth rate times 1e-4 is below the noise). */
static void bn_nav_realign_block(bn_nav *n)
{
  const bn_zupt *z = &n->zupt;
  bn_ekf *f = &n->ekf;
  bn_real fb[3], wb[3], C[3][3], g, wn, tl, Ja[3][3], Jg[3], JP[3][BN_EKF_NMAX];
  bn_real Q[3][3];
  int i, j, k, lost = 0;
  if (!z->stationary) {
    n->ra_T = BN_R(0.0);
    return;
  }
  if (!(n->ra_T > BN_R(0.0))) {
    bn_v3_set(n->ra_f, BN_R(0.0), BN_R(0.0), BN_R(0.0));
    bn_v3_set(n->ra_w, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  }
  bn_v3_axpy(n->ra_f, z->block_s, z->f_mean, n->ra_f);
  bn_v3_axpy(n->ra_w, z->block_s, z->w_mean, n->ra_w);
  n->ra_T += z->block_s;
  bn_v3_scale(n->ra_f, BN_R(1.0) / n->ra_T, fb);
  bn_v3_scale(n->ra_w, BN_R(1.0) / n->ra_T, wb);
  g = bn_v3_norm(fb);
  wn = n->cfg.mech.earth.we_r * bn_cos(n->mech.x.lat_rad);
  if (bn_align_coarse(fb, wb, C) != BN_OK || !(wn > BN_R(1e-3) * n->cfg.mech.earth.we_r))
    return; /* no usable Earth rate (a pole) or gravity: stay lost */
  tl = bn_tan(n->mech.x.lat_rad);
  /* Ja: rows E, N, U of phi, columns the body bias axes (C's North row
   * over g, minus its East row over g, tan(lat) times the second); Jg: the
   * U row only, C's East row over wn */
  for (k = 0; k < 3; ++k) {
    Ja[0][k] = C[1][k] / g;
    Ja[1][k] = -C[0][k] / g;
    Ja[2][k] = -tl * C[0][k] / g;
    Jg[k] = C[0][k] / wn;
  }
  for (i = 0; i < 3; ++i)
    for (j = 0; j < BN_EKF_NMAX; ++j) { /* every column: states past n stay 0 */
      bn_real v = BN_R(0.0);
      if (j < f->n) {
        for (k = 0; k < 3; ++k) v += Ja[i][k] * f->P[BN_EKF_BA + k][j];
        if (i == 2)
          for (k = 0; k < 3; ++k) v += Jg[k] * f->P[BN_EKF_BG + k][j];
      }
      JP[i][j] = v;
    }
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      bn_real v = BN_R(0.0);
      for (k = 0; k < 3; ++k) {
        v += JP[i][BN_EKF_BA + k] * Ja[j][k];
        v += Ja[i][k] * Ja[j][k] * f->cfg.vrw_mps_rts[k] * f->cfg.vrw_mps_rts[k] / n->ra_T;
      }
      if (j == 2)
        for (k = 0; k < 3; ++k) v += JP[i][BN_EKF_BG + k] * Jg[k];
      if (i == 2 && j == 2)
        for (k = 0; k < 3; ++k)
          v += Jg[k] * Jg[k] * f->cfg.arw_rad_rts[k] * f->cfg.arw_rad_rts[k] / n->ra_T;
      Q[i][j] = v;
    }
  for (i = 0; i < 3; ++i) {
    for (j = 0; j < f->n; ++j)
      if (j < BN_EKF_ATT || j >= BN_EKF_ATT + 3) f->P[BN_EKF_ATT + i][j] = f->P[j][BN_EKF_ATT + i] = JP[i][j];
    for (j = 0; j < 3; ++j) f->P[BN_EKF_ATT + i][BN_EKF_ATT + j] = BN_R(0.5) * (Q[i][j] + Q[j][i]);
    f->x[BN_EKF_ATT + i] = BN_R(0.0);
    if (!(f->P[BN_EKF_ATT + i][BN_EKF_ATT + i] < BN_NAV_ATT_LOST_VAR)) lost = 1;
  }
  /* F's low-passed specific force (bn_ekf.h) still holds the gravity the
   * lost attitude put into the horizontal, which F would read as a steady
   * acceleration that shows the heading: it restarts from the aligned one */
  bn_m3_mulv((const bn_real(*)[3])C, fb, f->f_lp);
  bn_dcm_to_q((const bn_real(*)[3])C, n->mech.x.q_b2l);
  (void)bn_q_normalize(n->mech.x.q_b2l);
  bn_v3_set(n->mech.x.q_lo, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  n->flags |= BN_NAV_REALIGNED;
  n->n_realign++;
  /* the rates so far are in the alignment: the next ZARU takes only later
   * ones, or it would count the period's rate noise twice */
  bn_v3_set(n->w_sum, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  n->w_T = BN_R(0.0);
  if (!lost) n->att_lost = 0;
}

static void bn_nav_lin_velocity(bn_nav *n);

bn_status bn_nav_step(bn_nav *n, const bn_sample *raw_in)
{
  int block;
  bn_sample s, gs, u;
  bn_nav_state x_before;
  bn_real dth_raw[3];
  const bn_sample *raw = &gs;
  bn_status st;
  const bn_earth *E;
  if (!n || !raw_in) return BN_E_ARG;
  /* 0. the guard: a refused sample leaves the whole instance as it was */
  st = bn_guard_step(&n->guard, raw_in, &gs);
  if (st < 0) return st;
  E = &n->cfg.mech.earth;
  n->flags = n->guard.flags;

  /* 1. sensor compensation */
  if (n->cfg.filter)
    bn_ekf_compensate(&n->ekf, raw, &s);
  else
    s = *raw;
  /* the optional low-pass sits behind the detector (it would hide the
   * vibration that must veto a ZUPT): the detector gets the unfiltered
   * sample u, the mechanization the filtered s */
  u = s;
  bn_v3_copy(dth_raw, s.dtheta_b);
  if (n->lpf) {
    st = bn_lpf_imu_step(n->lpf, &s, &s);
    if (st != BN_OK) return st;
  }
  /* 4. mechanization first: a sample it refuses (BN_E_STATE, its state
   *    restored) must not reach the detector or the filter's sums either,
   *    or the next prediction takes it and the filter never recovers */
  x_before = n->mech.x;
  st = bn_mech_step(&n->mech, &s);
  if (st != BN_OK) return st;
  if (n->cfg.filter &&
      (n->guard.var_att_rad2 > BN_R(0.0) || n->guard.var_vel_m2ps2 > BN_R(0.0))) {
    /* what a gap or a clipped channel leaves unknown (bn_guard.h); after
     * the mechanization, which may still refuse the sample (the filter
     * then is as it was); nothing to add on a clean sample (bn_ekf_inflate
     * ignores 0: the test saves its six calls) */
    int i;
    for (i = 0; i < 3; ++i) {
      bn_ekf_inflate(&n->ekf, BN_EKF_ATT + i, n->guard.var_att_rad2);
      bn_ekf_inflate(&n->ekf, BN_EKF_VEL + i, n->guard.var_vel_m2ps2);
    }
    for (i = 0; i < 3; ++i)
      if (n->ekf.P[BN_EKF_ATT + i][BN_EKF_ATT + i] > BN_NAV_ATT_LOST_VAR && !n->att_lost) {
        n->att_lost = 1; /* beyond the small-angle model (bn_nav.h) */
        n->ra_T = BN_R(0.0);
        n->n_lost++;
      }
  }
  /* 2. stationary detector on the compensated, unfiltered sample; each
   *    completed block also measures the sensor noise, which sets the
   *    filter's process noise (vibration: thesis sec. 3.3) */
  block = bn_zupt_step(&n->zupt, &u) == 1;
  if (block && n->cfg.filter && n->cfg.adapt_noise) {
    bn_real ka = n->zupt.noise_f_mps2 / n->zupt.cfg.sf_mps2;
    bn_real kg = n->zupt.noise_w_rps / n->zupt.cfg.sw_rps;
    /* vibration is sustained: a single noisy block is more likely the start
     * or stop of a turn (its rate step shows as variance), so it takes
     * vib_blocks blocks in a row, and the noise scale follows the declared
     * state, not each block */
    uint8_t vib;
    if (ka > n->cfg.vib_ratio || kg > n->cfg.vib_ratio) {
      if (n->vib_run < 255) n->vib_run++;
    } else {
      n->vib_run = 0;
    }
    vib = (n->vib_run >= n->cfg.vib_blocks) ? (uint8_t)1 : (uint8_t)0;
    if (!vib) ka = kg = BN_R(1.0);
    if (vib != n->vibrating && n->cfg.vib_bg_step_rps > BN_R(0.0)) {
      /* the gyro means shift when a vibration starts and shift back when it
       * stops (thesis sec. 3.3): a step in the bias, not a drift */
      int i;
      for (i = 0; i < 3; ++i)
        bn_ekf_inflate(&n->ekf, BN_EKF_BG + i, n->cfg.vib_bg_step_rps * n->cfg.vib_bg_step_rps);
    }
    n->vibrating = vib;
    bn_ekf_set_noise(&n->ekf, ka * ka, kg * kg, n->vibrating ? n->cfg.vib_bg_rw_rps_rts : BN_R(0.0));
  }
  if (n->vibrating) n->flags |= BN_NAV_VIBRATING;
  /* 3. interval sums with the state before the step */
  if (n->cfg.filter) bn_ekf_accumulate(&n->ekf, &x_before, E, &s);
  /* a lost attitude is re-aligned from the stationary blocks (bn_nav.h) */
  if (block && n->att_lost && n->cfg.filter) bn_nav_realign_block(n);
  if (n->att_lost) n->flags |= BN_NAV_ATT_LOST;
  n->n_samples++;
  bn_v3_scale(s.dtheta_b, BN_R(1.0) / s.dt_s, n->w_b_rps);
  if (n->ax_set) n->ax_age_s += s.dt_s;
  if (n->zupt.stationary) {
    n->flags |= BN_NAV_STATIONARY;
    /* ZARU measures the rate at rest: the detector's unfiltered sample, not
     * the low-pass's (which still decays from the last turn) */
    bn_v3_add(n->w_sum, dth_raw, n->w_sum);
    n->w_T += s.dt_s;
  } else {
    bn_v3_set(n->w_sum, BN_R(0.0), BN_R(0.0), BN_R(0.0));
    n->w_T = BN_R(0.0);
  }
  /* 5. prediction, stationary updates, feedback */
  if (n->cfg.filter && ++n->since_predict >= n->cfg.predict_n) {
    n->since_predict = 0;
    bn_nav_clear_innov(n); /* the last_* records describe this epoch only */
    bn_nav_lin_velocity(n);
    bn_ekf_set_v_lin(&n->ekf, n->v_lin_ok ? n->v_lin : NULL);
    st = bn_ekf_predict(&n->ekf, &n->mech.x, E);
    if (st < 0) return st;
    if (n->cfg.zupt_on && n->zupt.stationary) {
      if (bn_ekf_update_zupt(&n->ekf, &n->mech.x, n->cfg.zupt_sigma_mps, n->last_zupt) ==
          BN_REJECTED) {
        /* The detector says the tool is at rest, the filter says it moves:
         * after zupt_reset_n such epochs in a row the INS is the one that is
         * wrong (e.g. after a vibration its errors outgrew its covariance);
         * open the velocity covariance to the innovation and take the ZUPT. */
        if (n->cfg.zupt_reset_n && ++n->zupt_rej_run >= n->cfg.zupt_reset_n) {
          int i;
          bn_ekf_feedback(&n->ekf, &n->mech.x, E); /* the axes that passed */
          for (i = 0; i < 3; ++i)
            bn_ekf_inflate(&n->ekf, BN_EKF_VEL + i,
                           BN_R(4.0) * n->mech.x.v_l[i] * n->mech.x.v_l[i]);
          (void)bn_ekf_update_zupt(&n->ekf, &n->mech.x, n->cfg.zupt_sigma_mps, n->last_zupt);
          n->zupt_rej_run = 0;
          n->n_resets++;
          n->flags |= BN_NAV_RESET;
        }
      } else {
        n->zupt_rej_run = 0;
      }
      bn_nav_count(n, n->last_zupt, 3);
      n->n_zupt++;
      n->flags |= BN_NAV_ZUPT_DONE;
      /* not while the attitude is lost: the rate it expects (the Earth's,
       * through the attitude) is then wrong by tens of deg/h, which the
       * update would put into the gyro bias that the re-alignment needs */
      if (n->cfg.zaru && n->w_T > BN_R(0.0) && !n->att_lost) {
        bn_real wm[3], sig;
        bn_v3_scale(n->w_sum, BN_R(1.0) / n->w_T, wm);
        /* the mean of white rate noise over w_T: ARW / sqrt(w_T) (largest axis) */
        sig = n->cfg.ekf.arw_rad_rts[0];
        if (n->cfg.ekf.arw_rad_rts[1] > sig) sig = n->cfg.ekf.arw_rad_rts[1];
        if (n->cfg.ekf.arw_rad_rts[2] > sig) sig = n->cfg.ekf.arw_rad_rts[2];
        (void)bn_ekf_update_zaru(&n->ekf, &n->mech.x, E, wm, sig / bn_sqrt(n->w_T), n->last_zaru);
        bn_nav_count(n, n->last_zaru, 3);
        n->n_zaru++;
        bn_v3_set(n->w_sum, BN_R(0.0), BN_R(0.0), BN_R(0.0));
        n->w_T = BN_R(0.0);
      }
      bn_ekf_feedback(&n->ekf, &n->mech.x, E);
    }
    if (bn_ekf_health(&n->ekf, &n->mech.x)) n->flags |= BN_NAV_UNHEALTHY;
  }
  return BN_OK;
}

static bn_status bn_nav_finish_aid(bn_nav *n, bn_status st);

bn_status bn_nav_aid_height(bn_nav *n, double h_m, bn_real sigma_m)
{
  bn_status st;
  if (!n) return BN_E_ARG;
  if (!n->cfg.filter) return BN_E_STATE;
  st = bn_ekf_update_height(&n->ekf, &n->mech.x, h_m, sigma_m, &n->last_height);
  if (st == BN_OK) n->n_height++;
  return bn_nav_finish_aid(n, st);
}

static bn_status bn_nav_finish_aid(bn_nav *n, bn_status st)
{
  if (st == BN_OK) {
    bn_ekf_feedback(&n->ekf, &n->mech.x, &n->cfg.mech.earth);
  } else if (st == BN_REJECTED) {
    n->n_rejected++;
    n->flags |= BN_NAV_REJECTED;
  }
  return st;
}

/* The velocity the along-hole and borehole rows are linearised at: the
 * tool moves along its axis, so the true velocity is the estimate's
 * component along the axis (plus the lever arm's, body vl_b, NULL for
 * none); the rest of the estimate is velocity error, and linearising at it
 * would read (error x attitude error) as information.  C: the attitude's
 * body-to-ENU DCM (the caller's, computed once per aid). */
static void bn_nav_axial_velocity(const bn_nav *n, const bn_real C[3][3], const bn_real a_b[3],
                                  const bn_real vl_b[3], bn_real v_ref[3])
{
  bn_real a_l[3], s, na;
  bn_m3_mulv(C, a_b, a_l);
  na = bn_v3_dot(a_l, a_l);
  s = na > BN_R(0.0) ? bn_v3_dot(a_l, n->mech.x.v_l) / na : BN_R(0.0);
  bn_v3_scale(a_l, s, v_ref);
  if (vl_b) {
    bn_real vl_l[3];
    bn_m3_mulv(C, vl_b, vl_l);
    bn_v3_add(v_ref, vl_l, v_ref);
  }
}

/* The sensor's lever-arm velocity relative to the Earth, body axes:
 * (w_ib - C_l2b w_ie) x r. */
static void bn_nav_lever_velocity(const bn_nav *n, const bn_real C[3][3], const bn_real r_b[3],
                                  bn_real vl_b[3])
{
  bn_real w_ie[3], w_ie_b[3], w[3];
  bn_earth_rate_l(&n->cfg.mech.earth, n->mech.x.lat_rad, w_ie);
  bn_m3_tmulv(C, w_ie, w_ie_b);
  bn_v3_sub(n->w_b_rps, w_ie_b, w);
  bn_v3_cross(w, r_b, vl_b);
}

/* This epoch's rows' velocity n->v_lin (bn_nav.h, "The rows' velocity"),
 * from the state before the prediction: zero at a ZUPT epoch, else along
 * the last aid's axis plus the lever arm's velocity; none (v_lin_ok 0)
 * before the first along-hole or borehole aid, more than axis_hold_s after
 * the last, or while the attitude is lost. */
static void bn_nav_lin_velocity(bn_nav *n)
{
  if (!n->ax_set || n->ax_age_s > n->cfg.axis_hold_s || n->att_lost) {
    n->v_lin_ok = 0;
    return;
  }
  if (n->cfg.zupt_on && n->zupt.stationary) {
    bn_v3_set(n->v_lin, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  } else {
    bn_real q[4], C[3][3], vl[3];
    bn_nav_state_attitude(&n->mech.x, q);
    bn_q_to_dcm(q, C);
    bn_nav_lever_velocity(n, (const bn_real(*)[3])C, n->lever_b_m, vl);
    bn_nav_axial_velocity(n, (const bn_real(*)[3])C, n->ax_b, vl, n->v_lin);
    if (!bn_isfinite(n->v_lin[0]) || !bn_isfinite(n->v_lin[1]) || !bn_isfinite(n->v_lin[2])) {
      n->v_lin_ok = 0; /* a diverged velocity: F keeps its low-pass */
      return;
    }
  }
  n->v_lin_ok = 1;
}

static const bn_real bn_zero3[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};

/* A lever arm for the borehole and hole-line aids (NULL: none): kept for
 * the rows' velocity of the epochs after (bn_nav.h), so refused when not
 * finite or beyond a tool's radius rather than carried into F. */
static bn_status bn_nav_lever_check(const bn_real lever_b_m[3])
{
  if (!lever_b_m) return BN_OK;
  if (!bn_isfinite(lever_b_m[0]) || !bn_isfinite(lever_b_m[1]) || !bn_isfinite(lever_b_m[2]))
    return BN_E_NANINF;
  if (!(bn_v3_dot(lever_b_m, lever_b_m) <= BN_NAV_LEVER_MAX_M * BN_NAV_LEVER_MAX_M))
    return BN_E_RANGE;
  return BN_OK;
}

/* An along-hole or borehole aid gave the axis a_b (and the lever arm;
 * NULL: the last one stays, as for a depth reading, which has none). */
static void bn_nav_axis_seen(bn_nav *n, const bn_real a_b[3], const bn_real lever_b_m[3])
{
  bn_v3_copy(n->ax_b, a_b);
  if (lever_b_m) bn_v3_copy(n->lever_b_m, lever_b_m);
  n->ax_set = 1;
  n->ax_age_s = BN_R(0.0);
}

bn_status bn_nav_aid_axial_speed(bn_nav *n, const bn_real a_b[3], bn_real v_mps, bn_real sigma_mps)
{
  bn_status st;
  if (!n || !a_b) return BN_E_ARG;
  if (!n->cfg.filter) return BN_E_STATE;
  {
    bn_real q[4], C[3][3], vr[3];
    bn_nav_state_attitude(&n->mech.x, q);
    bn_q_to_dcm(q, C);
    if (n->v_lin_ok)
      bn_v3_copy(vr, n->v_lin);
    else
      bn_nav_axial_velocity(n, (const bn_real(*)[3])C, a_b, NULL, vr);
    st = bn_ekf_update_body_velocity_ref(&n->ekf, &n->mech.x, a_b, vr, v_mps, sigma_mps, &n->last_axial);
    if (st == BN_OK) bn_nav_axis_seen(n, a_b, NULL);
  }
  if (st == BN_OK) n->n_axial++;
  return bn_nav_finish_aid(n, st);
}

bn_status bn_nav_aid_depth(bn_nav *n, double md_m, bn_real sigma_m)
{
  bn_status st;
  if (!n) return BN_E_ARG;
  if (!n->cfg.filter || !n->ekf.i_ah) return BN_E_STATE;
  if (!n->ekf.ah_started) {
    st = bn_ekf_along_hole_start(&n->ekf, md_m, sigma_m);
    n->last_axial = bn_innov_none;
    if (st == BN_OK) bn_nav_axis_seen(n, n->cfg.ekf.tool_axis_b, NULL);
    return st;
  }
  st = bn_ekf_update_along_hole(&n->ekf, md_m, sigma_m, &n->last_axial);
  if (st == BN_OK) {
    bn_nav_axis_seen(n, n->cfg.ekf.tool_axis_b, NULL);
    n->n_axial++;
  }
  return bn_nav_finish_aid(n, st);
}

bn_status bn_nav_aid_hole_line(bn_nav *n, const bn_real lever_b_m[3], bn_real sigma_m)
{
  bn_status st;
  bn_real q[4], C[3][3], a_l[3], r_l[3], p[3], u;
  int i;
  if (!n) return BN_E_ARG;
  if (!n->cfg.filter || !n->ekf.i_hl) return BN_E_STATE;
  st = bn_nav_lever_check(lever_b_m);
  if (st != BN_OK) return st;
  /* the lever arm's offset across the axis, (I - a a^T) C r */
  bn_v3_set(p, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  if (lever_b_m) {
    bn_nav_state_attitude(&n->mech.x, q);
    bn_q_to_dcm(q, C);
    bn_m3_mulv((const bn_real(*)[3])C, n->cfg.ekf.tool_axis_b, a_l);
    bn_m3_mulv((const bn_real(*)[3])C, lever_b_m, r_l);
    u = bn_v3_dot(a_l, r_l);
    for (i = 0; i < 3; ++i) p[i] = r_l[i] - u * a_l[i];
  }
  if (!n->ekf.hl_started) {
    st = bn_ekf_hole_line_start(&n->ekf, p, sigma_m);
    if (st == BN_OK) bn_nav_axis_seen(n, n->cfg.ekf.tool_axis_b, lever_b_m ? lever_b_m : bn_zero3);
    return st;
  }
  st = bn_ekf_update_hole_line(&n->ekf, p, sigma_m, n->last_hole_line);
  if (st == BN_OK) {
    bn_nav_axis_seen(n, n->cfg.ekf.tool_axis_b, lever_b_m ? lever_b_m : bn_zero3);
    n->n_hole_line++;
  }
  return bn_nav_finish_aid(n, st);
}

bn_status bn_nav_aid_borehole(bn_nav *n, const bn_real x_t_b[3], const bn_real y_t_b[3],
                              const bn_real lever_b_m[3], bn_real sigma_mps)
{
  bn_status st, s2;
  bn_real q[4], C[3][3], vl[3];
  if (!n || !x_t_b || !y_t_b) return BN_E_ARG;
  if (!n->cfg.filter) return BN_E_STATE;
  st = bn_nav_lever_check(lever_b_m);
  if (st != BN_OK) return st;
  bn_nav_state_attitude(&n->mech.x, q);
  bn_q_to_dcm(q, C);
  /* the lever-arm velocity of the sensor: (w_ib - C_l2b w_ie) x r */
  bn_v3_set(vl, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  if (lever_b_m) bn_nav_lever_velocity(n, (const bn_real(*)[3])C, lever_b_m, vl);
  {
    bn_real a_b[3], vr[3];
    bn_v3_cross(x_t_b, y_t_b, a_b);
    if (n->v_lin_ok)
      bn_v3_copy(vr, n->v_lin);
    else
      bn_nav_axial_velocity(n, (const bn_real(*)[3])C, a_b, lever_b_m ? vl : NULL, vr);
    st = bn_ekf_update_body_velocity_ref(&n->ekf, &n->mech.x, x_t_b, vr, bn_v3_dot(vl, x_t_b),
                                         sigma_mps, &n->last_borehole[0]);
    s2 = bn_ekf_update_body_velocity_ref(&n->ekf, &n->mech.x, y_t_b, vr, bn_v3_dot(vl, y_t_b),
                                         sigma_mps, &n->last_borehole[1]);
    if (st == BN_OK || s2 == BN_OK) bn_nav_axis_seen(n, a_b, lever_b_m ? lever_b_m : bn_zero3);
  }
  bn_nav_count(n, n->last_borehole, 2);
  if (st == BN_OK || s2 == BN_OK) {
    n->n_borehole++;
    bn_ekf_feedback(&n->ekf, &n->mech.x, &n->cfg.mech.earth);
  }
  /* the worse of the two: errors (negative) first, then BN_REJECTED */
  if (st < 0 || s2 < 0) return (st < s2) ? st : s2;
  return (st > s2) ? st : s2;
}

void bn_nav_force_stationary(bn_nav *n, uint8_t mode) { bn_zupt_force(&n->zupt, mode); }

void bn_nav_get_solution(const bn_nav *n, bn_nav_solution *o)
{
  int i;
  o->lat_rad = bn_nav_state_lat(&n->mech.x);
  o->lon_rad = bn_nav_state_lon(&n->mech.x);
  o->h_m = bn_nav_state_h(&n->mech.x);
  bn_v3_copy(o->v_l, n->mech.x.v_l);
  bn_nav_state_attitude(&n->mech.x, o->q_b2l);
  for (i = 0; i < 3; ++i) {
    o->sigma_pos_m[i] = n->cfg.filter ? bn_ekf_sigma(&n->ekf, BN_EKF_POS + i) : BN_R(0.0);
    o->sigma_vel_mps[i] = n->cfg.filter ? bn_ekf_sigma(&n->ekf, BN_EKF_VEL + i) : BN_R(0.0);
    o->sigma_att_rad[i] = n->cfg.filter ? bn_ekf_sigma(&n->ekf, BN_EKF_ATT + i) : BN_R(0.0);
  }
  o->flags = n->flags;
}
