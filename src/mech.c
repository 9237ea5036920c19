/* bn_mech: strapdown mechanization in the local-level ENU frame.
 * The equations are in bn_mech.h; comments here say why. */
#include "borenav/bn_mech.h"

#include "borenav/bn_math.h"

bn_mech_cfg bn_mech_cfg_default(void)
{
  bn_mech_cfg c;
  bn_zero_bytes(&c, sizeof c);
  c.earth = *bn_earth_wgs84();
  c.coning = 1;
  c.sculling = 1;
  c.first_order = 0;
  c.hold_height = 0;
  c.hold_height_m = BN_R(0.0);
  return c;
}

/* hi + lo += d, exactly (Knuth's TwoSum: no assumption on magnitudes, so
 * it stays exact near h = 0 where the increment can exceed the sum). */
static void bn_two_sum_add(bn_real *hi, bn_real *lo, bn_real d)
{
  bn_real y = d + *lo;
  bn_real t = *hi + y;
  bn_real bp = t - *hi;
  *lo = (*hi - (t - bp)) + (y - bp);
  *hi = t;
}

/* the unit quaternion [sqrt(1 - |e|^2), e] of a residual's vector part */
static void bn_q_from_vec(const bn_real e[3], bn_real r[4])
{
  bn_real s2 = BN_R(1.0) - bn_v3_dot(e, e);
  r[0] = bn_sqrt(s2 > BN_R(0.0) ? s2 : BN_R(0.0));
  r[1] = e[0];
  r[2] = e[1];
  r[3] = e[2];
}

static int bn_v3_finite(const bn_real v[3])
{
  return bn_isfinite(v[0]) && bn_isfinite(v[1]) && bn_isfinite(v[2]);
}

static int bn_state_finite(const bn_nav_state *x)
{
  /* A NaN or infinity anywhere makes the sum NaN or infinite; the values
   * are far from overflow (|lat|, |lon| < 4, |h| and |v| << 1e30). */
  bn_real s = x->lat_rad + x->lon_rad + x->h_m + x->lat_lo + x->lon_lo + x->h_lo + x->v_l[0] +
              x->v_l[1] + x->v_l[2] + x->q_b2l[0] + x->q_b2l[1] + x->q_b2l[2] + x->q_b2l[3] +
              x->q_lo[0] + x->q_lo[1] + x->q_lo[2];
  return bn_isfinite(s);
}

void bn_nav_state_attitude(const bn_nav_state *x, bn_real q_b2l[4])
{
  bn_real dq[4];
  bn_q_from_vec(x->q_lo, dq);
  bn_q_mul(x->q_b2l, dq, q_b2l);
  (void)bn_q_normalize(q_b2l);
}

void bn_nav_state_fold(bn_nav_state *x)
{
  bn_nav_state_attitude(x, x->q_b2l);
  bn_v3_set(x->q_lo, BN_R(0.0), BN_R(0.0), BN_R(0.0));
}

void bn_nav_state_set(bn_nav_state *x, bn_real lat_rad, bn_real lon_rad, bn_real h_m,
                      const bn_real v_l[3], bn_real pitch_rad, bn_real roll_rad,
                      bn_real azimuth_rad)
{
  bn_real C[3][3];
  x->lat_rad = lat_rad;
  x->lon_rad = lon_rad;
  x->h_m = h_m;
  x->lat_lo = x->lon_lo = x->h_lo = BN_R(0.0);
  bn_v3_copy(x->v_l, v_l);
  bn_euler_to_dcm(pitch_rad, roll_rad, azimuth_rad, C);
  bn_dcm_to_q((const bn_real(*)[3])C, x->q_b2l);
  bn_v3_set(x->q_lo, BN_R(0.0), BN_R(0.0), BN_R(0.0));
}

/* value = hi + lo with hi = (bn_real)v.  The volatile is a workaround, not
 * style: GCC 12's SLP vectorizer (-O2 and -O3 on x86-64) folds the
 * double -> float -> double round trip of two such splits into an identity
 * and returns lo = 0 (seen here: a float build started 0.06 m east of where
 * it was told; tests/unit/test_nav.c catches it).  Forcing the float through
 * memory keeps the rounding.  Called once per initialisation, not per sample. */
static void bn_split(double v, bn_real *hi, bn_real *lo)
{
  volatile bn_real h = (bn_real)v;
  bn_real hv = h;
  *hi = hv;
  *lo = (bn_real)(v - (double)hv);
}

void bn_nav_state_set_position(bn_nav_state *x, double lat_rad, double lon_rad, double h_m)
{
  bn_split(lat_rad, &x->lat_rad, &x->lat_lo);
  bn_split(lon_rad, &x->lon_rad, &x->lon_lo);
  bn_split(h_m, &x->h_m, &x->h_lo);
}

double bn_nav_state_lat(const bn_nav_state *x) { return (double)x->lat_rad + (double)x->lat_lo; }
double bn_nav_state_lon(const bn_nav_state *x) { return (double)x->lon_rad + (double)x->lon_lo; }
double bn_nav_state_h(const bn_nav_state *x) { return (double)x->h_m + (double)x->h_lo; }

void bn_nav_state_add_position(bn_nav_state *x, bn_real dlat_rad, bn_real dlon_rad, bn_real dh_m)
{
  bn_two_sum_add(&x->lat_rad, &x->lat_lo, dlat_rad);
  bn_two_sum_add(&x->lon_rad, &x->lon_lo, dlon_rad);
  bn_two_sum_add(&x->h_m, &x->h_lo, dh_m);
}

bn_status bn_mech_init(bn_mech *m, const bn_mech_cfg *cfg, const bn_nav_state *x0)
{
  bn_nav_state x;
  if (!m || !cfg || !x0) return BN_E_ARG;
  if (!bn_state_finite(x0)) return BN_E_NANINF;
  if (!(bn_fabs(x0->lat_rad) < BN_PI / BN_R(2.0))) return BN_E_ARG;
  if (cfg->hold_height && !bn_isfinite(cfg->hold_height_m)) return BN_E_NANINF;
  x = *x0;
  if (bn_q_normalize(x.q_b2l) != BN_OK) return BN_E_SINGULAR;
  bn_nav_state_fold(&x);
  m->cfg = *cfg;
  bn_earth_refresh(&m->cfg.earth); /* the caller may have changed a double */
  m->x = x;
  if (cfg->hold_height) {
    m->x.h_m = cfg->hold_height_m;
    m->x.h_lo = BN_R(0.0);
    m->x.v_l[2] = BN_R(0.0);
  }
  bn_v3_set(m->dtheta_prev, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  bn_v3_set(m->dv_prev, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  bn_v3_set(m->dv_l_prev, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  m->dlat_prev = BN_R(0.0);
  m->dh_prev = BN_R(0.0);
  m->dt_prev = BN_R(0.0);
  m->n_steps = 0;
  return BN_OK;
}

bn_status bn_mech_step(bn_mech *m, const bn_sample *s)
{
  const bn_earth *E;
  bn_nav_state x;
  bn_real dt, ex, M, N;
  bn_real lat_mid, h_mid, v_mid[3];
  bn_real w_ie[3], w_il[3], zeta[3];
  bn_earth_local el;
  bn_real C[3][3], dvb[3], t1[3], t2[3], dvl[3], cor[3];
  bn_real g, dlat, dlon, dh, vn_sum, q_full[4];
  int use_prev;

  if (!m || !s) return BN_E_ARG;
  dt = s->dt_s;
  if (!bn_isfinite(dt) || !bn_v3_finite(s->dtheta_b) || !bn_v3_finite(s->dv_b))
    return BN_E_NANINF;
  if (!(dt > BN_R(0.0))) return BN_E_ARG;

  E = &m->cfg.earth;
  x = m->x;
  /* The two-sample corrections assume the previous sample is the
   * neighbouring interval of about the same length; after a gap (or at the
   * first step) they are skipped rather than fed a stale increment. */
  use_prev = m->dt_prev > BN_R(0.0) && bn_fabs(dt - m->dt_prev) <= BN_R(0.25) * dt;
  ex = (m->dt_prev > BN_R(0.0)) ? BN_R(0.5) * dt / m->dt_prev : BN_R(0.0);

  /* Mid-interval position and velocity, extrapolated from the last step:
   * the rates below are then second-order accurate. */
  lat_mid = x.lat_rad + ex * m->dlat_prev;
  h_mid = x.h_m + ex * m->dh_prev;
  bn_v3_axpy(x.v_l, ex, m->dv_l_prev, v_mid);

  bn_earth_local_eval(E, lat_mid, h_mid, v_mid, &el);
  bn_v3_copy(w_ie, el.w_ie_l);
  bn_v3_add(w_ie, el.w_el_l, w_il);
  bn_v3_scale(w_il, dt, zeta);
  g = el.g_mps2;

  /* ---- velocity (uses the attitude at the start of the interval) ---- */
  bn_nav_state_attitude(&x, q_full);
  bn_q_to_dcm(q_full, C);
  {
    /* rotation correction, exact for a constant rate and a constant body
     * specific force (Savage 1998, eq. 7.2.2.2-22):
     * a (dtheta x dv) + b dtheta x (dtheta x dv), a = (1 - cos th)/th^2,
     * b = (1 - sin th / th)/th^2; to first order the classical 0.5 dtheta x dv.
     * The second-order term matters at 1 Hz: for 1 deg/s it is
     * (w dt)^2 g / 6 ~ 5e-4 m/s per step. */
    bn_real th2 = bn_v3_dot(s->dtheta_b, s->dtheta_b), a, b;
    if (th2 < BN_R(2.5e-3)) {
      /* series to th^6 for th < 0.05: omitted terms < 1e-17 relative.
       * Horner form, as in bn_q_from_rotvec: th^6 of a resting tool's
       * 400 Hz increment (~2e-7 rad) is a float subnormal */
      a = BN_R(0.5) - th2 * (BN_R(1.0) / BN_R(24.0) -
                             th2 * (BN_R(1.0) / BN_R(720.0) - th2 * (BN_R(1.0) / BN_R(40320.0))));
      b = BN_R(1.0) / BN_R(6.0) -
          th2 * (BN_R(1.0) / BN_R(120.0) -
                 th2 * (BN_R(1.0) / BN_R(5040.0) - th2 * (BN_R(1.0) / BN_R(362880.0))));
    } else {
      bn_real th = bn_sqrt(th2);
      a = (BN_R(1.0) - bn_cos(th)) / th2;
      b = (BN_R(1.0) - bn_sin(th) / th) / th2;
    }
    bn_v3_cross(s->dtheta_b, s->dv_b, t1);
    bn_v3_cross(s->dtheta_b, t1, t2);
    bn_v3_axpy(s->dv_b, a, t1, dvb);
    bn_v3_axpy(dvb, b, t2, dvb);
  }
  if (m->cfg.sculling && use_prev) {
    bn_v3_cross(m->dtheta_prev, s->dv_b, t1);
    bn_v3_cross(m->dv_prev, s->dtheta_b, t2);
    bn_v3_add(t1, t2, t1);
    bn_v3_axpy(dvb, BN_R(1.0) / BN_R(12.0), t1, dvb);
  }
  /* Frame rotation of l within the step, to second order: with u(tau) the
   * body terms, the exact integral of exp(-[zeta tau/dt x]) C u is
   * C dvb - 1/2 zeta x C dv - 1/3 zeta x C (dtheta x dv)
   *       + 1/6 zeta x (zeta x C dv)
   * for constant rates and body force (docs/mechanization.md).  The usual
   * (I - 0.5 [zeta x]) C dvb leaves -1/12 zeta x (zeta x f) dt, which is
   * 1.7e-9 m/s^2 of vertical error at rest at 1 Hz: the unstable vertical
   * channel turns that into 0.15 m in an hour. */
  bn_m3_mulv((const bn_real(*)[3])C, dvb, dvl);        /* C dvb */
  bn_m3_mulv((const bn_real(*)[3])C, s->dv_b, t1);     /* C dv */
  bn_v3_cross(zeta, t1, t2);                           /* zeta x C dv */
  bn_v3_axpy(dvl, -BN_R(0.5), t2, dvl);
  bn_v3_cross(zeta, t2, t2);                           /* zeta x (zeta x C dv) */
  bn_v3_axpy(dvl, BN_R(1.0) / BN_R(6.0), t2, dvl);
  bn_v3_cross(s->dtheta_b, s->dv_b, t1);
  bn_m3_mulv((const bn_real(*)[3])C, t1, t1);          /* C (dtheta x dv) */
  bn_v3_cross(zeta, t1, t2);
  bn_v3_axpy(dvl, -BN_R(1.0) / BN_R(3.0), t2, dvl);
  /* gravity and Coriolis: (g_l - (2 w_ie + w_el) x v) dt */
  bn_v3_axpy(w_il, BN_R(1.0), w_ie, t1);
  bn_v3_cross(t1, v_mid, cor);
  dvl[0] -= cor[0] * dt;
  dvl[1] -= cor[1] * dt;
  dvl[2] += (-g - cor[2]) * dt;
  bn_v3_add(x.v_l, dvl, x.v_l);
  if (m->cfg.hold_height) {
    x.v_l[2] = BN_R(0.0);
    dvl[2] = BN_R(0.0);
  }

  /* ---- attitude ---- */
  if (m->cfg.first_order) {
    /* the thesis's form: w_lb_b = w_ib_b - C_l2b w_il_l, first-order
     * quaternion integration, then renormalisation */
    bn_real w_lb_dt[3], dq[4];
    bn_m3_tmulv((const bn_real(*)[3])C, zeta, t1);
    bn_v3_sub(s->dtheta_b, t1, w_lb_dt);
    dq[0] = BN_R(0.0);
    dq[1] = BN_R(0.5) * w_lb_dt[0];
    dq[2] = BN_R(0.5) * w_lb_dt[1];
    dq[3] = BN_R(0.5) * w_lb_dt[2];
    bn_q_mul(q_full, dq, dq);
    bn_v3_copy(x.q_b2l + 1, q_full + 1);
    x.q_b2l[0] = q_full[0];
    x.q_b2l[0] += dq[0];
    x.q_b2l[1] += dq[1];
    x.q_b2l[2] += dq[2];
    x.q_b2l[3] += dq[3];
    bn_v3_set(x.q_lo, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  } else {
    bn_real phi[3], qb[4], ql[4];
    bn_v3_copy(phi, s->dtheta_b);
    if (m->cfg.coning && use_prev) {
      bn_v3_cross(m->dtheta_prev, s->dtheta_b, t1);
      bn_v3_axpy(phi, BN_R(1.0) / BN_R(12.0), t1, phi);
    }
    {
      /* The step's body rotation, with the local frame's turn moved to the
       * body side (exp(-zeta) q = q exp(-C_l2b zeta) exactly), is composed
       * into the residual r = [sqrt(1 - |e|^2), e] as unit quaternions --
       * r = r exp(-C_l2b zeta) exp(phi) -- and r is folded into q_b2l when
       * |e| exceeds BN_MECH_FOLD (and at every step of a fast rotation).
       * Composition is exact; the point is precision: in float a 400 Hz
       * step turns q by ~1e-7 rad, near the 6e-8 resolution of a unit
       * quaternion, and applied to q directly the same rounding repeated
       * every step drifted a resting attitude by 1.8e-3 rad in an hour.  The
       * residual's vector part holds the small rotation at full relative
       * precision. */
      bn_real a[3], qa[4], r[4];
      bn_m3_tmulv((const bn_real(*)[3])C, zeta, a);
      bn_v3_scale(a, -BN_R(1.0), a);
      bn_q_from_rotvec(a, qa);
      bn_q_from_rotvec(phi, qb);
      bn_q_mul(qa, qb, ql);
      bn_q_from_vec(x.q_lo, r);
      bn_q_mul(r, ql, r);
      if (r[0] < BN_R(0.0)) { /* same rotation, the scalar kept positive */
        r[1] = -r[1];
        r[2] = -r[2];
        r[3] = -r[3];
      }
      bn_v3_copy(x.q_lo, r + 1);
      if (bn_v3_dot(x.q_lo, x.q_lo) >= BN_MECH_FOLD * BN_MECH_FOLD) bn_nav_state_fold(&x);
    }
  }
  /* In the exact update q_b2l changes only in the fold, which normalises
   * it; normalising it again every step looks redundant, but in float it
   * moves q_b2l by an ulp now and then, and the float golden files
   * (tests/golden) were made with it: dropping it moved the 1 Hz sample's
   * height by 0.03 m (tolerance 0.002 m). Kept. */
  if (bn_q_normalize(x.q_b2l) != BN_OK) return BN_E_STATE;

  /* ---- position: trapezoid rule on the start and end velocities ---- */
  if (m->cfg.hold_height) {
    dh = BN_R(0.0);
    x.h_m = m->cfg.hold_height_m;
    x.h_lo = BN_R(0.0);
  } else {
    dh = BN_R(0.5) * (m->x.v_l[2] + x.v_l[2]) * dt;
  }
  /* The radii and cos(lat) come from the extrapolated mid-interval latitude:
   * its error (second order in the step) changes M and N by e^2 times that,
   * far below rounding. */
  h_mid = m->x.h_m + BN_R(0.5) * dh;
  vn_sum = m->x.v_l[1] + x.v_l[1];
  M = el.M_m;
  N = el.N_m;
  dlat = BN_R(0.5) * vn_sum * dt / (M + h_mid);
  dlon = BN_R(0.5) * (m->x.v_l[0] + x.v_l[0]) * dt / ((N + h_mid) * el.cos_lat);
  bn_nav_state_add_position(&x, dlat, dlon, dh);

  if (!bn_state_finite(&x)) return BN_E_STATE; /* m->x untouched */
  if (!(bn_fabs(x.lat_rad) < BN_PI / BN_R(2.0))) return BN_E_STATE;

  m->x = x;
  bn_v3_copy(m->dtheta_prev, s->dtheta_b);
  bn_v3_copy(m->dv_prev, s->dv_b);
  bn_v3_copy(m->dv_l_prev, dvl);
  m->dlat_prev = dlat;
  m->dh_prev = dh;
  m->dt_prev = dt;
  m->n_steps++;
  return BN_OK;
}
