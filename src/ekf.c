/* bn_ekf: closed-loop error-state EKF (equations in bn_ekf.h). */
#include "borenav/bn_ekf.h"

#include <stddef.h>

#include "borenav/bn_earth.h"
#include "borenav/bn_math.h"

#define BN_SQ(x) ((x) * (x))

bn_ekf_cfg bn_ekf_cfg_default(void)
{
  bn_ekf_cfg c;
  int i;
  bn_zero_bytes(&c, sizeof c);
  /* LN-200 class (thesis Table 2.1 and Table 3.1; docs/filter.md):
   * ARW 0.07 deg/sqrt(h), VRW 0.07 m/s/sqrt(h), gyro bias 1 deg/h,
   * accel bias 300 micro-g, both as 1 h Gauss-Markov processes. */
  const bn_real arw = BN_R(0.07) * BN_DEG / BN_R(60.0);
  const bn_real vrw = BN_R(0.07) / BN_R(60.0);
  const bn_real bg = BN_R(1.0) * BN_DEG / BN_R(3600.0);
  const bn_real ba = BN_R(300e-6) * BN_R(9.80665);
  c.scale_states = 0;
  for (i = 0; i < 3; ++i) {
    c.vrw_mps_rts[i] = vrw;
    c.arw_rad_rts[i] = arw;
    c.ba_sigma_mps2[i] = ba;
    c.ba_tau_s[i] = BN_R(3600.0);
    c.bg_sigma_rps[i] = bg;
    c.bg_tau_s[i] = BN_R(3600.0);
    c.sa_sigma[i] = BN_R(100e-6);
    c.sg_sigma[i] = BN_R(100e-6);
    c.p0_pos_m[i] = BN_R(0.01);
    c.p0_vel_mps[i] = BN_R(0.01);
    c.p0_att_rad[i] = BN_R(1e-3);
  }
  c.p0_att_rad[2] = BN_R(1e-2); /* azimuth: a coarse gyrocompass is ~0.5 deg */
  c.p0_ba_scale = BN_R(1.0);
  c.p0_bg_scale = BN_R(1.0);
  /* Floors keep P positive definite in float over long stationary runs:
   * a thousandth or less of the smallest sigma each state reaches in use. */
  for (i = 0; i < 3; ++i) {
    c.floor_var[BN_EKF_POS + i] = BN_R(1e-8);          /* (0.1 mm)^2 */
    c.floor_var[BN_EKF_VEL + i] = BN_R(1e-10);         /* (10 um/s)^2 */
    c.floor_var[BN_EKF_ATT + i] = BN_R(1e-14);         /* (0.1 urad)^2 */
    c.floor_var[BN_EKF_BA + i] = BN_R(1e-12);          /* (1 um/s^2)^2 */
    c.floor_var[BN_EKF_BG + i] = BN_R(1e-18);          /* (1e-9 rad/s)^2 */
    c.floor_var[BN_EKF_SA + i] = BN_R(1e-14);
    c.floor_var[BN_EKF_SG + i] = BN_R(1e-14);
  }
  /* the along-hole and hole-line states sit after the rest (from 15 or
   * 21): their floors are those indices' (1e-14: 0.1 um of distance, 1e-7
   * of scale) */
  for (i = 21; i < BN_EKF_NMAX; ++i) c.floor_var[i] = BN_R(1e-14);
  c.along_hole = 0;
  c.hole_line = 0;
  c.tool_axis_b[2] = -BN_R(1.0); /* downhole: -z (conventions.md) */
  c.md_scale_sigma = BN_R(0.0);
  c.gate = BN_R(16.0);
  c.f_tau_s = BN_R(60.0);
  return c;
}

static int bn_pos(bn_real v) { return bn_isfinite(v) && v > BN_R(0.0); }

bn_status bn_ekf_init(bn_ekf *f, const bn_ekf_cfg *cfg)
{
  int i, j;
  if (!f || !cfg) return BN_E_ARG;
  for (i = 0; i < 3; ++i) {
    if (!bn_pos(cfg->vrw_mps_rts[i]) || !bn_pos(cfg->arw_rad_rts[i]) ||
        !bn_pos(cfg->ba_sigma_mps2[i]) || !bn_pos(cfg->ba_tau_s[i]) ||
        !bn_pos(cfg->bg_sigma_rps[i]) || !bn_pos(cfg->bg_tau_s[i]) ||
        !bn_pos(cfg->p0_pos_m[i]) || !bn_pos(cfg->p0_vel_mps[i]) || !bn_pos(cfg->p0_att_rad[i]))
      return BN_E_ARG;
    if (cfg->scale_states && (!bn_pos(cfg->sa_sigma[i]) || !bn_pos(cfg->sg_sigma[i])))
      return BN_E_ARG;
  }
  if (!bn_pos(cfg->p0_ba_scale) || !bn_pos(cfg->p0_bg_scale) || !bn_pos(cfg->gate) ||
      !(cfg->f_tau_s >= BN_R(0.0)) || !bn_isfinite(cfg->f_tau_s) || cfg->along_hole > 2 ||
      cfg->hole_line > 1)
    return BN_E_ARG;
  if (cfg->along_hole || cfg->hole_line) {
    bn_real na = bn_v3_dot(cfg->tool_axis_b, cfg->tool_axis_b);
    if (!bn_isfinite(na)) return BN_E_NANINF;
    if (!(bn_fabs(na - BN_R(1.0)) < BN_R(1e-3))) return BN_E_ARG; /* not a unit axis */
    if (cfg->along_hole == 2 && !bn_pos(cfg->md_scale_sigma)) return BN_E_ARG;
  }
  f->cfg = *cfg;
  f->n = cfg->scale_states ? (uint8_t)21 : (uint8_t)15;
  f->i_ah = cfg->along_hole ? f->n : (uint8_t)0;
  f->n = (uint8_t)(f->n + cfg->along_hole);
  f->i_hl = cfg->hole_line ? f->n : (uint8_t)0;
  f->n = (uint8_t)(f->n + 3 * cfg->hole_line);
  f->ah_started = f->hl_started = 0;
  for (i = 0; i < BN_EKF_NMAX; ++i) {
    f->x[i] = BN_R(0.0);
    for (j = 0; j < BN_EKF_NMAX; ++j) f->P[i][j] = BN_R(0.0);
    if (!(cfg->floor_var[i] >= BN_R(0.0))) return BN_E_ARG;
  }
  for (i = 0; i < 3; ++i) {
    f->P[BN_EKF_POS + i][BN_EKF_POS + i] = BN_SQ(cfg->p0_pos_m[i]);
    f->P[BN_EKF_VEL + i][BN_EKF_VEL + i] = BN_SQ(cfg->p0_vel_mps[i]);
    f->P[BN_EKF_ATT + i][BN_EKF_ATT + i] = BN_SQ(cfg->p0_att_rad[i]);
    f->P[BN_EKF_BA + i][BN_EKF_BA + i] = BN_SQ(cfg->p0_ba_scale * cfg->ba_sigma_mps2[i]);
    f->P[BN_EKF_BG + i][BN_EKF_BG + i] = BN_SQ(cfg->p0_bg_scale * cfg->bg_sigma_rps[i]);
    if (cfg->scale_states) {
      f->P[BN_EKF_SA + i][BN_EKF_SA + i] = BN_SQ(cfg->sa_sigma[i]);
      f->P[BN_EKF_SG + i][BN_EKF_SG + i] = BN_SQ(cfg->sg_sigma[i]);
    }
    f->b_a_mps2[i] = f->b_g_rps[i] = BN_R(0.0);
    f->s_a[i] = f->s_g[i] = BN_R(0.0);
  }
  /* the distance before the first reading is a placeholder (1 m):
   * bn_ekf_along_hole_start replaces it, and nothing reads it before */
  if (f->i_ah) f->P[f->i_ah][f->i_ah] = BN_R(1.0);
  if (cfg->along_hole == 2) f->P[f->i_ah + 1][f->i_ah + 1] = BN_SQ(cfg->md_scale_sigma);
  if (f->i_hl)
    for (i = 0; i < 3; ++i) f->P[f->i_hl + i][f->i_hl + i] = BN_R(1.0); /* placeholder, as above */
  f->s_ah_m = f->md0_m = 0.0;
  f->k_md = BN_R(0.0);
  f->q_hl[0] = f->q_hl[1] = f->q_hl[2] = BN_R(0.0);
  {
    bn_ekf_accum z = {0};
    f->acc = z;
  }
  for (i = 0; i < BN_EKF_NMAX; ++i) f->x_fed[i] = BN_R(0.0);
  f->q_scale_a = f->q_scale_g = BN_R(1.0);
  f->q_bg_extra = BN_R(0.0);
  f->hook = NULL;
  f->hook_ctx = NULL;
  f->f_lp[0] = f->f_lp[1] = f->f_lp[2] = BN_R(0.0);
  bn_v3_set(f->v_lin, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  bn_v3_set(f->v_lin_prev, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  f->v_lin_set = f->v_lin_prev_set = 0;
  f->n_predict = f->n_update = f->n_reject = 0;
  return BN_OK;
}

void bn_ekf_compensate(const bn_ekf *f, const bn_sample *in, bn_sample *out)
{
  int i;
  bn_real dt = in->dt_s;
  out->dt_s = dt;
  for (i = 0; i < 3; ++i) {
    out->dtheta_b[i] = (in->dtheta_b[i] - f->b_g_rps[i] * dt) / (BN_R(1.0) + f->s_g[i]);
    out->dv_b[i] = (in->dv_b[i] - f->b_a_mps2[i] * dt) / (BN_R(1.0) + f->s_a[i]);
  }
}

static void bn_att_dcm(const bn_nav_state *x, bn_real C[3][3])
{
  bn_real q[4];
  bn_nav_state_attitude(x, q);
  bn_q_to_dcm(q, C);
}

void bn_ekf_accumulate(bn_ekf *f, const bn_nav_state *x, const bn_earth *E, const bn_sample *s)
{
  bn_ekf_accum *a = &f->acc;
  bn_real C[3][3], t[3];
  bn_earth_local el;
  int i, j;
  bn_att_dcm(x, C);
  bn_earth_local_eval(E, x->lat_rad, x->h_m, x->v_l, &el);
  bn_m3_mulv((const bn_real(*)[3])C, s->dv_b, t);
  bn_v3_add(a->f_l_dt, t, a->f_l_dt);
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      a->C_dt[i][j] += C[i][j] * s->dt_s;
      a->Cw_dt[i][j] += C[i][j] * s->dtheta_b[j];
    }
  if (f->i_ah || f->i_hl) {
    bn_real a_l[3], u;
    bn_m3_mulv((const bn_real(*)[3])C, f->cfg.tool_axis_b, a_l);
    u = bn_v3_dot(a_l, x->v_l);
    a->ah_dt += u * s->dt_s;
    for (i = 0; i < 3; ++i) a->hl_dt[i] += (x->v_l[i] - u * a_l[i]) * s->dt_s;
  }
  if (f->cfg.scale_states) {
    /* sum C_ij C_kj dt: the scale block's C diag(C^T f) for any f_F fixed
     * in l over the interval (bn_ekf.h, "Scale factors") */
    int k;
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j) {
        bn_real cd = C[i][j] * s->dt_s;
        for (k = i; k < 3; ++k) a->CC_dt[i][j][k] += cd * C[k][j];
      }
  }
  for (i = 0; i < 3; ++i) {
    a->w_il_dt[i] += (el.w_ie_l[i] + el.w_el_l[i]) * s->dt_s;
    a->w_c_dt[i] += (BN_R(2.0) * el.w_ie_l[i] + el.w_el_l[i]) * s->dt_s;
  }
  a->T_s += s->dt_s;
}

/* out = A B for the leading n x n blocks (out must not alias A or B) */
static void bn_mat_mul(int n, bn_real A[BN_EKF_NMAX][BN_EKF_NMAX],
                       bn_real B[BN_EKF_NMAX][BN_EKF_NMAX], bn_real out[BN_EKF_NMAX][BN_EKF_NMAX])
{
  int i, j, k;
  for (i = 0; i < n; ++i) {
    for (j = 0; j < n; ++j) out[i][j] = BN_R(0.0);
    for (k = 0; k < n; ++k) {
      bn_real a = A[i][k];
      if (a == BN_R(0.0)) continue; /* Phi and F are sparse */
      for (j = 0; j < n; ++j) out[i][j] += a * B[k][j];
    }
  }
}

/* The column indices of the non-zeros of row i of A (leading n); returns
 * their count.  Built per row where it is used, so the lists cost 21 bytes
 * of stack, not 21 x 21 (the firmware's stack budget, docs/firmware.md). */
static int bn_row_nz(int n, const bn_real *a, uint8_t idx[BN_EKF_NMAX])
{
  int k, c = 0;
  for (k = 0; k < n; ++k)
    if (a[k] != BN_R(0.0)) idx[c++] = (uint8_t)k;
  return c;
}

/* out = A B for the leading n x n blocks over A's non-zeros (out must not
 * alias A or B).  Skipping A's zeros changes no bit: the dense sum only
 * adds exact zeros. */
static void bn_mat_mul_nz(int n, bn_real (*A)[BN_EKF_NMAX], bn_real (*B)[BN_EKF_NMAX],
                          bn_real (*restrict out)[BN_EKF_NMAX])
{
  uint8_t idx[BN_EKF_NMAX];
  int i, j, m, c;
  for (i = 0; i < n; ++i) {
    bn_real *restrict o = out[i];
    c = bn_row_nz(n, A[i], idx);
    for (j = 0; j < n; ++j) o[j] = BN_R(0.0);
    for (m = 0; m < c; ++m) {
      const bn_real *restrict b = B[idx[m]];
      bn_real a = A[i][idx[m]];
      for (j = 0; j < n; ++j) o[j] += a * b[j];
    }
  }
}

/* out = A B^T where the result is known to be symmetric (A = Phi W with W
 * symmetric, B = Phi): the upper triangle is computed over B's non-zeros
 * per row, and mirrored (out must not alias A or B). */
static void bn_mat_mul_bt_sym(int n, bn_real (*A)[BN_EKF_NMAX], bn_real (*B)[BN_EKF_NMAX],
                              bn_real (*restrict out)[BN_EKF_NMAX])
{
  uint8_t idx[BN_EKF_NMAX];
  int i, j, m, c;
  for (j = 0; j < n; ++j) {
    c = bn_row_nz(n, B[j], idx);
    for (i = 0; i <= j; ++i) {
      bn_real s = BN_R(0.0);
      for (m = 0; m < c; ++m) s += A[i][idx[m]] * B[j][idx[m]];
      out[i][j] = out[j][i] = s;
    }
  }
}

/* per-state variance floors (P is kept exactly symmetric by construction) */
static void bn_floor_diag(bn_ekf *f)
{
  int i;
  for (i = 0; i < f->n; ++i)
    if (f->P[i][i] < f->cfg.floor_var[i]) f->P[i][i] = f->cfg.floor_var[i];
}

static void bn_set_skew(bn_real M[BN_EKF_NMAX][BN_EKF_NMAX], int r, int c, const bn_real v[3],
                        bn_real s)
{
  M[r + 0][c + 1] += -s * v[2];
  M[r + 0][c + 2] += s * v[1];
  M[r + 1][c + 0] += s * v[2];
  M[r + 1][c + 2] += -s * v[0];
  M[r + 2][c + 0] += -s * v[1];
  M[r + 2][c + 1] += s * v[0];
}

void bn_ekf_set_v_lin(bn_ekf *f, const bn_real v_l[3])
{
  if (!f) return;
  if (v_l && bn_isfinite(v_l[0]) && bn_isfinite(v_l[1]) && bn_isfinite(v_l[2])) {
    bn_v3_copy(f->v_lin, v_l);
    f->v_lin_set = 1;
  } else {
    f->v_lin_set = 0;
  }
}

bn_status bn_ekf_predict(bn_ekf *f, const bn_nav_state *x, const bn_earth *E)
{
  const bn_ekf_accum *a = &f->acc;
  const bn_ekf_cfg *c = &f->cfg;
  int n = f->n, i, j, k;
  bn_real T = a->T_s, Cm[3][3], Qv[3][3], Qa[3][3];
  bn_earth_local el;
  if (!(T > BN_R(0.0))) return BN_FLAGGED;
  if (f->hook) f->hook(f->hook_ctx, f, BN_EKF_HOOK_BEFORE_PREDICT);
  for (i = 0; i < BN_EKF_NMAX; ++i) f->x_fed[i] = BN_R(0.0);
  bn_earth_local_eval(E, x->lat_rad, x->h_m, x->v_l, &el);

  /* F T from the interval sums */
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) f->F[i][j] = BN_R(0.0);
  for (i = 0; i < 3; ++i) {
    f->F[BN_EKF_POS + i][BN_EKF_VEL + i] = T;
    f->F[BN_EKF_BA + i][BN_EKF_BA + i] = -T / c->ba_tau_s[i];
    f->F[BN_EKF_BG + i][BN_EKF_BG + i] = -T / c->bg_tau_s[i];
    for (j = 0; j < 3; ++j) {
      f->F[BN_EKF_VEL + i][BN_EKF_BA + j] = -a->C_dt[i][j];
      f->F[BN_EKF_ATT + i][BN_EKF_BG + j] = a->C_dt[i][j];
      if (c->scale_states) f->F[BN_EKF_ATT + i][BN_EKF_SG + j] = a->Cw_dt[i][j];
    }
  }
  {
    /* [f_l x] phi with the low-passed f_l plus what of the interval's own
     * mean stands out of its white noise (bn_ekf.h, "The specific force in
     * F"); the first prediction starts the low-pass at its mean */
    bn_real kf = (f->n_predict == 0 || c->f_tau_s <= BN_R(0.0)) ? BN_R(1.0) : T / (c->f_tau_s + T);
    bn_real vrw = c->vrw_mps_rts[0], thr, fT[3];
    if (c->vrw_mps_rts[1] > vrw) vrw = c->vrw_mps_rts[1];
    if (c->vrw_mps_rts[2] > vrw) vrw = c->vrw_mps_rts[2];
    thr = BN_EKF_F_K * vrw * bn_sqrt(f->q_scale_a / T);
    for (i = 0; i < 3; ++i) {
      bn_real fm = a->f_l_dt[i] / T, d;
      f->f_lp[i] += kf * (fm - f->f_lp[i]);
      d = fm - f->f_lp[i];
      if (c->f_tau_s <= BN_R(0.0) || !(bn_fabs(d) > thr))
        d = BN_R(0.0);
      else
        d -= (d > BN_R(0.0)) ? thr : -thr;
      fT[i] = (f->f_lp[i] + d) * T;
    }
    if (f->v_lin_set && f->v_lin_prev_set) {
      /* the specific force of the rows' velocity (bn_ekf.h): the low-pass
       * above keeps running, for the epochs without one */
      bn_real vm[3], wv[3];
      for (i = 0; i < 3; ++i) vm[i] = BN_R(0.5) * (f->v_lin[i] + f->v_lin_prev[i]);
      bn_v3_cross(a->w_c_dt, vm, wv);
      for (i = 0; i < 3; ++i) fT[i] = f->v_lin[i] - f->v_lin_prev[i] + wv[i];
      fT[2] += el.g_mps2 * T;
    }
    if (f->i_ah || f->i_hl) {
      /* the along-hole and hole-line rows, v the rows' velocity when given
       * (bn_ekf.h, "The along-hole states", "The hole-line states"):
       *   d(ds_ah) = (a_l T) . dv + (v x a_l T) . phi
       *   d(dq_hl) = (I - a a^T) T dv - u T [a x] phi - a T (v_p x a) . phi */
      bn_real aT[3], am[3], va[3], vr[3], na;
      for (i = 0; i < 3; ++i) {
        aT[i] = BN_R(0.0);
        for (k = 0; k < 3; ++k) aT[i] += a->C_dt[i][k] * c->tool_axis_b[k];
        vr[i] = (f->v_lin_set && f->v_lin_prev_set) ? BN_R(0.5) * (f->v_lin[i] + f->v_lin_prev[i])
                                                     : x->v_l[i];
      }
      if (f->i_ah) {
        const int r = f->i_ah;
        bn_v3_cross(vr, aT, va);
        for (i = 0; i < 3; ++i) {
          f->F[r][BN_EKF_VEL + i] = aT[i];
          f->F[r][BN_EKF_ATT + i] = va[i];
        }
      }
      na = bn_v3_norm(aT);
      if (f->i_hl && na > BN_R(0.0)) {
        const int r = f->i_hl;
        bn_real u, vp[3], pa[3];
        bn_v3_scale(aT, BN_R(1.0) / na, am); /* the interval's mean axis, unit */
        u = bn_v3_dot(am, vr);
        for (i = 0; i < 3; ++i) vp[i] = vr[i] - u * am[i];
        bn_v3_cross(vp, am, pa);
        for (i = 0; i < 3; ++i)
          for (j = 0; j < 3; ++j)
            f->F[r + i][BN_EKF_VEL + j] = (((i == j) ? BN_R(1.0) : BN_R(0.0)) - am[i] * am[j]) * T;
        bn_set_skew(f->F, r, BN_EKF_ATT, am, -u * T); /* -u T [a x] */
        for (i = 0; i < 3; ++i)
          for (j = 0; j < 3; ++j) f->F[r + i][BN_EKF_ATT + j] -= am[i] * pa[j] * T;
      }
    }
    bn_v3_copy(f->v_lin_prev, f->v_lin);
    f->v_lin_prev_set = f->v_lin_set;
    f->v_lin_set = 0;
    bn_set_skew(f->F, BN_EKF_VEL, BN_EKF_ATT, fT, BN_R(1.0));
    if (c->scale_states) {
      /* -C diag(C^T f_F) T from the sums (only k >= i stored: symmetric);
       * no column for a body axis whose (C^T f_F) T is within BN_EKF_F_K
       * sigma of the attitude error's g phi T (bn_ekf.h, "Scale factors") */
      const bn_real thr_sa = BN_EKF_F_K * el.g_mps2 * T * T *
                             bn_sqrt(f->P[BN_EKF_ATT][BN_EKF_ATT] +
                                     f->P[BN_EKF_ATT + 1][BN_EKF_ATT + 1]);
      for (j = 0; j < 3; ++j) {
        bn_real fb = BN_R(0.0); /* (sum C dt)^T (f_F T): the axis's f T^2 */
        for (k = 0; k < 3; ++k) fb += a->C_dt[k][j] * fT[k];
        for (i = 0; i < 3; ++i) {
          bn_real t = BN_R(0.0);
          if (bn_fabs(fb) > thr_sa)
            for (k = 0; k < 3; ++k)
              t += ((k >= i) ? a->CC_dt[i][j][k] : a->CC_dt[k][j][i]) * fT[k];
          f->F[BN_EKF_VEL + i][BN_EKF_SA + j] = -t / T;
        }
      }
    }
  }
  bn_set_skew(f->F, BN_EKF_VEL, BN_EKF_VEL, a->w_c_dt, -BN_R(1.0));  /* -[(2we+wel) x] dv */
  bn_set_skew(f->F, BN_EKF_ATT, BN_EKF_ATT, a->w_il_dt, -BN_R(1.0)); /* -[w_il x] phi */
  /* vertical gravity gradient: g decreases 2 g / R per metre of height */
  f->F[BN_EKF_VEL + 2][BN_EKF_POS + 2] =
      BN_R(2.0) * el.g_mps2 / (bn_sqrt(el.M_m * el.N_m) + x->h_m) * T;
  f->F[BN_EKF_ATT + 0][BN_EKF_VEL + 1] = -T / (el.M_m + x->h_m);
  f->F[BN_EKF_ATT + 1][BN_EKF_VEL + 0] = T / (el.N_m + x->h_m);
  f->F[BN_EKF_ATT + 2][BN_EKF_VEL + 0] = T * (el.sin_lat / el.cos_lat) / (el.N_m + x->h_m);

  /* Phi = I + F T + (F T)^2 / 2 */
  bn_mat_mul(n, f->F, f->F, f->Phi);
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j)
      f->Phi[i][j] = BN_R(0.5) * f->Phi[i][j] + f->F[i][j] + ((i == j) ? BN_R(1.0) : BN_R(0.0));

  /* Qd = G Qc G^T T, rotated white noise with the interval's mean C */
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) Cm[i][j] = a->C_dt[i][j] / T;
  for (i = 0; i < 3; ++i)
    for (j = i; j < 3; ++j) { /* upper triangle, mirrored: P stays exactly symmetric */
      bn_real sv = BN_R(0.0), sa = BN_R(0.0);
      for (k = 0; k < 3; ++k) {
        sv += Cm[i][k] * BN_SQ(c->vrw_mps_rts[k]) * Cm[j][k];
        sa += Cm[i][k] * BN_SQ(c->arw_rad_rts[k]) * Cm[j][k];
      }
      Qv[i][j] = Qv[j][i] = sv * T * f->q_scale_a;
      Qa[i][j] = Qa[j][i] = sa * T * f->q_scale_g;
    }
  /* W = P + Qd/2 */
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) f->W[i][j] = f->P[i][j];
  for (i = 0; i < 3; ++i) {
    for (j = 0; j < 3; ++j) {
      f->W[BN_EKF_VEL + i][BN_EKF_VEL + j] += BN_R(0.5) * Qv[i][j];
      f->W[BN_EKF_ATT + i][BN_EKF_ATT + j] += BN_R(0.5) * Qa[i][j];
    }
    f->W[BN_EKF_BA + i][BN_EKF_BA + i] +=
        BN_R(0.5) * BN_R(2.0) * BN_SQ(c->ba_sigma_mps2[i]) / c->ba_tau_s[i] * T;
    f->W[BN_EKF_BG + i][BN_EKF_BG + i] +=
        BN_R(0.5) * (BN_R(2.0) * BN_SQ(c->bg_sigma_rps[i]) / c->bg_tau_s[i] + f->q_bg_extra) * T;
  }
  /* P = Phi W Phi^T + Qd/2 (F is free now: reuse it as workspace).  Phi is
   * sparse (the bias rows are diagonal; about half of the 15 x 15 entries
   * are zero) and the product symmetric: both are used, which is what
   * makes the prediction cost a third of the dense one (docs/benchmarks.md) */
  bn_mat_mul_nz(n, f->Phi, f->W, f->F);
  bn_mat_mul_bt_sym(n, f->F, f->Phi, f->P);
  for (i = 0; i < 3; ++i) {
    for (j = 0; j < 3; ++j) {
      f->P[BN_EKF_VEL + i][BN_EKF_VEL + j] += BN_R(0.5) * Qv[i][j];
      f->P[BN_EKF_ATT + i][BN_EKF_ATT + j] += BN_R(0.5) * Qa[i][j];
    }
    f->P[BN_EKF_BA + i][BN_EKF_BA + i] += BN_SQ(c->ba_sigma_mps2[i]) / c->ba_tau_s[i] * T;
    f->P[BN_EKF_BG + i][BN_EKF_BG + i] +=
        (BN_SQ(c->bg_sigma_rps[i]) / c->bg_tau_s[i] + BN_R(0.5) * f->q_bg_extra) * T;
  }
  /* the error state propagates too (it is zero after each feedback) */
  {
    bn_real xn[BN_EKF_NMAX];
    int nz = 0;
    for (i = 0; i < n; ++i) nz |= (f->x[i] != BN_R(0.0));
    if (nz) {
      for (i = 0; i < n; ++i) {
        bn_real s = BN_R(0.0);
        for (j = 0; j < n; ++j) s += f->Phi[i][j] * f->x[j];
        xn[i] = s;
      }
      for (i = 0; i < n; ++i) f->x[i] = xn[i];
    }
  }
  bn_floor_diag(f);
  f->s_ah_m += (double)a->ah_dt;
  for (i = 0; i < 3; ++i) f->q_hl[i] += a->hl_dt[i];
  {
    bn_ekf_accum z = {0};
    f->acc = z;
  }
  f->n_predict++;
  if (f->hook) f->hook(f->hook_ctx, f, BN_EKF_HOOK_AFTER_PREDICT);
  for (i = 0; i < n; ++i)
    if (!bn_isfinite(f->P[i][i])) return BN_E_STATE;
  return BN_OK;
}

void bn_ekf_set_noise(bn_ekf *f, bn_real scale_a, bn_real scale_g, bn_real bg_rw_rps_rts)
{
  f->q_scale_a = (scale_a > BN_R(1.0)) ? scale_a : BN_R(1.0);
  f->q_scale_g = (scale_g > BN_R(1.0)) ? scale_g : BN_R(1.0);
  f->q_bg_extra = (bg_rw_rps_rts > BN_R(0.0)) ? bg_rw_rps_rts * bg_rw_rps_rts : BN_R(0.0);
}

void bn_ekf_inflate(bn_ekf *f, int i, bn_real var_add)
{
  if (i < 0 || i >= f->n || !(var_add > BN_R(0.0))) return;
  f->P[i][i] += var_add;
}

bn_status bn_ekf_update(bn_ekf *f, const bn_real h[BN_EKF_NMAX], bn_real z, bn_real R,
                        bn_real gate, bn_ekf_innov *info)
{
  int n = f->n, i, j, m, nh = 0;
  uint8_t hnz[BN_EKF_NMAX];
  bn_real u[BN_EKF_NMAX], K[BN_EKF_NMAX], ah[BN_EKF_NMAX];
  bn_real S, nu, hx = BN_R(0.0), ratio;
  bn_ekf_innov dummy;
  if (!info) info = &dummy;
  info->innov = info->innov_var = info->test_ratio = BN_R(0.0);
  if (!bn_isfinite(z) || !bn_isfinite(R)) return info->status = BN_E_NANINF;
  if (!(R > BN_R(0.0))) return info->status = BN_E_ARG;
  if (!(gate > BN_R(0.0))) gate = f->cfg.gate;
  /* h is sparse (ZUPT, height: one non-zero; ZARU: four; axial speed:
   * six): u = P h and h x over its non-zeros only (the dense sums only add
   * exact zeros, so no bit changes) */
  for (j = 0; j < n; ++j)
    if (h[j] != BN_R(0.0)) hnz[nh++] = (uint8_t)j;
  for (i = 0; i < n; ++i) {
    bn_real s = BN_R(0.0);
    for (m = 0; m < nh; ++m) s += f->P[i][hnz[m]] * h[hnz[m]];
    u[i] = s;
  }
  for (m = 0; m < nh; ++m) hx += h[hnz[m]] * f->x[hnz[m]];
  S = R;
  for (m = 0; m < nh; ++m) S += h[hnz[m]] * u[hnz[m]];
  nu = z - hx;
  info->innov = nu;
  info->innov_var = S;
  if (!(S > BN_R(0.0)) || !bn_isfinite(S)) return info->status = BN_E_SINGULAR;
  ratio = nu * nu / (S * gate);
  info->test_ratio = ratio;
  if (!(ratio <= BN_R(1.0))) {
    f->n_reject++;
    return info->status = BN_REJECTED;
  }
  for (i = 0; i < n; ++i) {
    K[i] = u[i] / S;
    f->x[i] += K[i] * nu;
  }
  /* Joseph form in O(n^2): A = (I - K h) P = P - K u^T; a = A h (over h's
   * non-zeros); P = A (I - K h)^T + R K K^T = A - a K^T + R K K^T, then
   * symmetrised.  (Tried: the same form expanded for a symmetric P,
   * P - K u^T - u K^T + S K K^T on one triangle, 2.5x fewer instructions;
   * but in float it rounds worse -- the lab tutorial's end error moved from
   * 13.2 to 14.3 m against 13.1 m in double -- so this evaluation stays.) */
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) f->P[i][j] -= K[i] * u[j];
  for (i = 0; i < n; ++i) {
    bn_real s = BN_R(0.0);
    for (m = 0; m < nh; ++m) s += f->P[i][hnz[m]] * h[hnz[m]];
    ah[i] = s;
  }
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) f->P[i][j] += -ah[i] * K[j] + R * K[i] * K[j];
  for (i = 0; i < n; ++i)
    for (j = i + 1; j < n; ++j) {
      bn_real mm = BN_R(0.5) * (f->P[i][j] + f->P[j][i]);
      f->P[i][j] = f->P[j][i] = mm;
    }
  bn_floor_diag(f);
  f->n_update++;
  return info->status = BN_OK;
}

static bn_status bn_worse(bn_status a, bn_status b)
{
  if (a < 0 || b < 0) return (a < b) ? a : b;
  return (a > b) ? a : b;
}

static void bn_h_zero(bn_real h[BN_EKF_NMAX])
{
  int i;
  for (i = 0; i < BN_EKF_NMAX; ++i) h[i] = BN_R(0.0);
}

bn_status bn_ekf_update_zupt(bn_ekf *f, const bn_nav_state *x, bn_real sigma_mps,
                             bn_ekf_innov info[3])
{
  bn_real h[BN_EKF_NMAX];
  bn_status st = BN_OK;
  int i;
  for (i = 0; i < 3; ++i) {
    bn_h_zero(h);
    h[BN_EKF_VEL + i] = BN_R(1.0);
    st = bn_worse(st, bn_ekf_update(f, h, x->v_l[i], sigma_mps * sigma_mps, BN_R(0.0),
                                    info ? &info[i] : NULL));
  }
  return st;
}

bn_status bn_ekf_update_zaru(bn_ekf *f, const bn_nav_state *x, const bn_earth *E,
                             const bn_real w_mean_b[3], bn_real sigma_rps, bn_ekf_innov info[3])
{
  bn_real C[3][3], w_ie[3], pred[3], Sw[3][3], h[BN_EKF_NMAX];
  bn_status st = BN_OK;
  int i, j, k;
  bn_att_dcm(x, C);
  bn_earth_rate_l(E, x->lat_rad, w_ie);
  bn_m3_tmulv((const bn_real(*)[3])C, w_ie, pred);
  bn_m3_skew(w_ie, Sw);
  for (i = 0; i < 3; ++i) {
    bn_h_zero(h);
    h[BN_EKF_BG + i] = -BN_R(1.0);
    /* the scale error multiplies the true rate, the predicted Earth rate:
     * the measured mean carries the noise of the innovation itself */
    if (f->cfg.scale_states) h[BN_EKF_SG + i] = -pred[i];
    for (j = 0; j < 3; ++j) {
      bn_real s = BN_R(0.0);
      for (k = 0; k < 3; ++k) s += C[k][i] * Sw[k][j]; /* (C^T [w_ie x])_ij */
      h[BN_EKF_ATT + j] = s;
    }
    st = bn_worse(st, bn_ekf_update(f, h, w_mean_b[i] - pred[i], sigma_rps * sigma_rps,
                                    BN_R(0.0), info ? &info[i] : NULL));
  }
  return st;
}

bn_status bn_ekf_update_height(bn_ekf *f, const bn_nav_state *x, double h_meas_m,
                               bn_real sigma_m, bn_ekf_innov *info)
{
  bn_real h[BN_EKF_NMAX];
  bn_h_zero(h);
  h[BN_EKF_POS + 2] = BN_R(1.0);
  return bn_ekf_update(f, h, (bn_real)(bn_nav_state_h(x) - h_meas_m), sigma_m * sigma_m,
                       BN_R(0.0), info);
}

bn_status bn_ekf_update_body_velocity(bn_ekf *f, const bn_nav_state *x,
                                      const bn_real v_b_meas_mps[3], const bn_real sigma_mps[3],
                                      unsigned mask, bn_ekf_innov info[3])
{
  bn_real C[3][3], vb[3], Sv[3][3], h[BN_EKF_NMAX];
  bn_status st = BN_OK;
  int i, j, k;
  bn_att_dcm(x, C);
  bn_m3_tmulv((const bn_real(*)[3])C, x->v_l, vb);
  bn_m3_skew(x->v_l, Sv);
  for (i = 0; i < 3; ++i) {
    if (!(mask & (1u << i))) continue;
    bn_h_zero(h);
    for (j = 0; j < 3; ++j) {
      bn_real s = BN_R(0.0);
      h[BN_EKF_VEL + j] = C[j][i];
      for (k = 0; k < 3; ++k) s += C[k][i] * Sv[k][j];
      h[BN_EKF_ATT + j] = -s;
    }
    st = bn_worse(st, bn_ekf_update(f, h, vb[i] - v_b_meas_mps[i], sigma_mps[i] * sigma_mps[i],
                                    BN_R(0.0), info ? &info[i] : NULL));
  }
  return st;
}

bn_status bn_ekf_update_body_velocity_dir(bn_ekf *f, const bn_nav_state *x, const bn_real u_b[3],
                                          bn_real v_meas_mps, bn_real sigma_mps, bn_ekf_innov *info)
{
  return bn_ekf_update_body_velocity_ref(f, x, u_b, x->v_l, v_meas_mps, sigma_mps, info);
}

bn_status bn_ekf_update_body_velocity_ref(bn_ekf *f, const bn_nav_state *x, const bn_real u_b[3],
                                          const bn_real v_ref_l[3], bn_real v_meas_mps,
                                          bn_real sigma_mps, bn_ekf_innov *info)
{
  bn_real C[3][3], u_l[3], t[3], h[BN_EKF_NMAX];
  int j;
  bn_att_dcm(x, C);
  bn_m3_mulv((const bn_real(*)[3])C, u_b, u_l);
  bn_h_zero(h);
  /* phi block: -(u_l)^T [v x] = (v x u_l)^T ... row vector r with
   * r . phi = -u_l . (v x phi) = -phi . (u_l x v) => r = -(u_l x v) = v x u_l,
   * v the true velocity, for which v_ref stands */
  bn_v3_cross(v_ref_l, u_l, t);
  for (j = 0; j < 3; ++j) {
    h[BN_EKF_VEL + j] = u_l[j];
    h[BN_EKF_ATT + j] = t[j];
  }
  return bn_ekf_update(f, h, bn_v3_dot(u_l, x->v_l) - v_meas_mps, sigma_mps * sigma_mps,
                       BN_R(0.0), info);
}

bn_status bn_ekf_update_position(bn_ekf *f, const bn_real dpos_enu_m[3], const bn_real sigma_m[3],
                                 unsigned mask, bn_ekf_innov info[3])
{
  bn_real h[BN_EKF_NMAX];
  bn_status st = BN_OK;
  int i;
  for (i = 0; i < 3; ++i) {
    if (!(mask & (1u << i))) continue;
    bn_h_zero(h);
    h[BN_EKF_POS + i] = BN_R(1.0);
    st = bn_worse(st, bn_ekf_update(f, h, dpos_enu_m[i], sigma_m[i] * sigma_m[i], BN_R(0.0),
                                    info ? &info[i] : NULL));
  }
  return st;
}

bn_status bn_ekf_along_hole_start(bn_ekf *f, double md_m, bn_real sigma_m)
{
  int i;
  const int r = f->i_ah;
  if (!r) return BN_E_STATE;
  if (!bn_isfinite(md_m) || !bn_isfinite(sigma_m)) return BN_E_NANINF;
  if (!(sigma_m > BN_R(0.0))) return BN_E_ARG;
  /* s_est = md_m now: its error is the reading's, independent of the rest */
  f->s_ah_m = md_m - (double)f->acc.ah_dt;
  f->md0_m = md_m;
  for (i = 0; i < f->n; ++i) f->P[r][i] = f->P[i][r] = BN_R(0.0);
  f->P[r][r] = BN_SQ(sigma_m);
  f->x[r] = BN_R(0.0);
  f->ah_started = 1;
  return BN_OK;
}

double bn_ekf_along_hole(const bn_ekf *f) { return f->s_ah_m + (double)f->acc.ah_dt; }

bn_status bn_ekf_update_along_hole(bn_ekf *f, double md_m, bn_real sigma_m, bn_ekf_innov *info)
{
  bn_real h[BN_EKF_NMAX];
  double D, z;
  if (!f->i_ah || !f->ah_started) return BN_E_STATE;
  if (!bn_isfinite(md_m) || !bn_isfinite(sigma_m)) return BN_E_NANINF;
  bn_h_zero(h);
  D = md_m - f->md0_m;
  h[f->i_ah] = BN_R(1.0);
  if (f->cfg.along_hole == 2) h[f->i_ah + 1] = (bn_real)D;
  z = bn_ekf_along_hole(f) - (md_m - (double)f->k_md * D);
  return bn_ekf_update(f, h, (bn_real)z, BN_SQ(sigma_m), BN_R(0.0), info);
}

bn_status bn_ekf_hole_line_start(bn_ekf *f, const bn_real q0_l[3], bn_real sigma_m)
{
  int i, j;
  const int r = f->i_hl;
  if (!r) return BN_E_STATE;
  if (!bn_isfinite(sigma_m)) return BN_E_NANINF;
  if (!(sigma_m > BN_R(0.0))) return BN_E_ARG;
  if (q0_l && (!bn_isfinite(q0_l[0]) || !bn_isfinite(q0_l[1]) || !bn_isfinite(q0_l[2])))
    return BN_E_NANINF;
  for (j = 0; j < 3; ++j) {
    f->q_hl[j] = (q0_l ? q0_l[j] : BN_R(0.0)) - f->acc.hl_dt[j]; /* q = q0 now */
    for (i = 0; i < f->n; ++i) f->P[r + j][i] = f->P[i][r + j] = BN_R(0.0);
    f->P[r + j][r + j] = BN_SQ(sigma_m);
    f->x[r + j] = BN_R(0.0);
  }
  f->hl_started = 1;
  return BN_OK;
}

void bn_ekf_hole_line(const bn_ekf *f, bn_real q_l[3])
{
  int i;
  for (i = 0; i < 3; ++i) q_l[i] = f->q_hl[i] + f->acc.hl_dt[i];
}

bn_status bn_ekf_update_hole_line(bn_ekf *f, const bn_real q_meas_l[3], bn_real sigma_m,
                                  bn_ekf_innov info[3])
{
  bn_real h[BN_EKF_NMAX], q[3];
  bn_status st = BN_OK;
  int i;
  if (!f->i_hl || !f->hl_started) return BN_E_STATE;
  if (!bn_isfinite(sigma_m)) return BN_E_NANINF;
  bn_ekf_hole_line(f, q);
  for (i = 0; i < 3; ++i) {
    bn_real z = q[i] - (q_meas_l ? q_meas_l[i] : BN_R(0.0));
    bn_h_zero(h);
    h[f->i_hl + i] = BN_R(1.0);
    st = bn_worse(st, bn_ekf_update(f, h, z, sigma_m * sigma_m, BN_R(0.0), info ? &info[i] : NULL));
  }
  return st;
}

/* The reset of the accelerometer errors under the attitude correction
 * C1 = exp([phi x]) C0 (bn_ekf.h, "The attitude correction and the
 * accelerometer errors"): P <- G P G^T with G the identity but the bias
 * rows, db_a <- T db_a + (T - I) diag(f_b) ds_a, T = C1^T C0, f_b the body
 * specific force (the scale term only with 21 states). */
static void bn_reset_accel(bn_ekf *f, const bn_real T[3][3], const bn_real f_b[3])
{
  const int n = f->n;
  bn_real B[3][3], t[3];
  int i, j, k;
  for (i = 0; i < 3; ++i)
    for (k = 0; k < 3; ++k) B[i][k] = (T[i][k] - (i == k ? BN_R(1.0) : BN_R(0.0))) * f_b[k];
  for (j = 0; j < n; ++j) { /* rows: G P */
    for (i = 0; i < 3; ++i) {
      t[i] = BN_R(0.0);
      for (k = 0; k < 3; ++k) t[i] += T[i][k] * f->P[BN_EKF_BA + k][j];
      if (f->cfg.scale_states)
        for (k = 0; k < 3; ++k) t[i] += B[i][k] * f->P[BN_EKF_SA + k][j];
    }
    for (i = 0; i < 3; ++i) f->P[BN_EKF_BA + i][j] = t[i];
  }
  for (j = 0; j < n; ++j) { /* columns: (G P) G^T */
    for (i = 0; i < 3; ++i) {
      t[i] = BN_R(0.0);
      for (k = 0; k < 3; ++k) t[i] += f->P[j][BN_EKF_BA + k] * T[i][k];
      if (f->cfg.scale_states)
        for (k = 0; k < 3; ++k) t[i] += f->P[j][BN_EKF_SA + k] * B[i][k];
    }
    for (i = 0; i < 3; ++i) f->P[j][BN_EKF_BA + i] = t[i];
  }
}

void bn_ekf_feedback(bn_ekf *f, bn_nav_state *x, const bn_earth *E)
{
  bn_real M, N, dq[4], rv[3], C0[3][3], T[3][3], u[3], f_b[3];
  int i;
  bn_earth_radii(E, x->lat_rad, &M, &N);
  bn_nav_state_add_position(x, -f->x[BN_EKF_POS + 1] / (M + x->h_m),
                            -f->x[BN_EKF_POS + 0] / ((N + x->h_m) * bn_cos(x->lat_rad)),
                            -f->x[BN_EKF_POS + 2]);
  for (i = 0; i < 3; ++i) x->v_l[i] -= f->x[BN_EKF_VEL + i];
  bn_nav_state_fold(x);
  for (i = 0; i < 3; ++i) rv[i] = f->x[BN_EKF_ATT + i];
  /* the body-axes turn of the correction, T = C1^T C0 = exp(-[(C0^T phi) x]) */
  bn_att_dcm(x, C0);
  bn_m3_tmulv((const bn_real(*)[3])C0, rv, u);
  for (i = 0; i < 3; ++i) u[i] = -u[i];
  bn_q_from_rotvec(u, dq);
  bn_q_to_dcm(dq, T);
  bn_m3_tmulv((const bn_real(*)[3])C0, f->f_lp, f_b); /* F's low-passed f_l, in body axes */
  bn_reset_accel(f, (const bn_real(*)[3])T, f_b);
  bn_q_from_rotvec(rv, dq);
  bn_q_mul(dq, x->q_b2l, x->q_b2l); /* C = exp([phi x]) C_est */
  (void)bn_q_normalize(x->q_b2l);
  for (i = 0; i < 3; ++i) {
    f->b_a_mps2[i] -= f->x[BN_EKF_BA + i];
    f->b_g_rps[i] -= f->x[BN_EKF_BG + i];
    if (f->cfg.scale_states) {
      f->s_a[i] -= f->x[BN_EKF_SA + i];
      f->s_g[i] -= f->x[BN_EKF_SG + i];
    }
  }
  if (f->i_ah) {
    f->s_ah_m -= (double)f->x[f->i_ah];
    if (f->cfg.along_hole == 2) f->k_md -= f->x[f->i_ah + 1];
  }
  if (f->i_hl)
    for (i = 0; i < 3; ++i) f->q_hl[i] -= f->x[f->i_hl + i];
  for (i = 0; i < BN_EKF_NMAX; ++i) {
    f->x_fed[i] += f->x[i];
    f->x[i] = BN_R(0.0);
  }
}

unsigned bn_ekf_health(const bn_ekf *f, const bn_nav_state *x)
{
  unsigned flags = 0;
  int i, j, n = f->n;
  bn_real qn;
  for (i = 0; i < n; ++i) {
    if (!bn_isfinite(f->x[i])) flags |= BN_EKF_HEALTH_NANINF;
    for (j = 0; j < n; ++j)
      if (!bn_isfinite(f->P[i][j])) flags |= BN_EKF_HEALTH_NANINF;
    if (!(f->P[i][i] > BN_R(0.0))) flags |= BN_EKF_HEALTH_NOT_PD;
  }
  if (!(flags & BN_EKF_HEALTH_NANINF))
    for (i = 0; i < n; ++i)
      for (j = i + 1; j < n; ++j)
        if (f->P[i][j] * f->P[i][j] > f->P[i][i] * f->P[j][j] * (BN_R(1.0) + BN_R(1e-3)))
          flags |= BN_EKF_HEALTH_NOT_PD;
  if (x) {
    qn = x->q_b2l[0] * x->q_b2l[0] + x->q_b2l[1] * x->q_b2l[1] + x->q_b2l[2] * x->q_b2l[2] +
         x->q_b2l[3] * x->q_b2l[3];
    if (!(bn_fabs(qn - BN_R(1.0)) < BN_R(1e-4))) flags |= BN_EKF_HEALTH_QUAT;
  }
  return flags;
}

bn_real bn_ekf_sigma(const bn_ekf *f, int i)
{
  if (i < 0 || i >= f->n) return BN_R(0.0);
  return bn_sqrt(f->P[i][i] > BN_R(0.0) ? f->P[i][i] : BN_R(0.0));
}
