/* bn_survey: drilling geometry (see bn_survey.h for equations and sources). */
#include "borenav/bn_survey.h"

#include "borenav/bn_math.h"

/* ---- minimum curvature: one source (survey_mc.inc), two instantiations --- */

/* double, in every build: the host's survey listing */
#define MC_T double
#define MC_FN(name) name##_d
#define MC_STATION bn_survey_station_d
#define MC_COURSE bn_survey_course_d
#define MC_COMP 0
#define MC_L(x) (x)
#define MC_SQRT sqrt
#define MC_SIN sin
#define MC_COS cos
#define MC_TAN tan
#define MC_ATAN2 atan2
#define MC_FABS fabs
#include "survey_mc.inc" /* undefines the MC_ parameters */

/* bn_real, compensated position sums: per-station / per-sample core use.
 * In the double build this is a second double copy of the object code (the
 * station types differ); the source stays one. */
#define MC_T bn_real
#define MC_FN(name) name
#define MC_STATION bn_survey_station
#define MC_COURSE bn_survey_course
#define MC_COMP 1
#define MC_L(x) BN_R(x)
#define MC_SQRT bn_sqrt
#define MC_SIN bn_sin
#define MC_COS bn_cos
#define MC_TAN bn_tan
#define MC_ATAN2 bn_atan2
#define MC_FABS bn_fabs
#include "survey_mc.inc" /* undefines the MC_ parameters */

bn_status bn_survey_station_init(bn_survey_station *s, bn_real md_m, bn_real inc_rad,
                                 bn_real azi_rad, bn_real tvd_m, bn_real north_m, bn_real east_m)
{
  int k;
  if (!s) return BN_E_ARG;
  if (!bn_isfinite(md_m) || !bn_isfinite(inc_rad) || !bn_isfinite(azi_rad) ||
      !bn_isfinite(tvd_m) || !bn_isfinite(north_m) || !bn_isfinite(east_m))
    return BN_E_NANINF;
  if (inc_rad < BN_R(0.0) || inc_rad > BN_PI + BN_R(1e-6)) return BN_E_ARG;
  s->md_m = md_m;
  s->inc_rad = inc_rad;
  s->azi_rad = azi_rad;
  s->tvd_m = tvd_m;
  s->north_m = north_m;
  s->east_m = east_m;
  s->sum_m[0] = tvd_m;
  s->sum_m[1] = north_m;
  s->sum_m[2] = east_m;
  for (k = 0; k < 3; ++k) s->comp_m[k] = BN_R(0.0);
  return BN_OK;
}

/* ---- tool frame ------------------------------------------------------------ */

bn_survey_tool_cfg bn_survey_tool_cfg_default(void)
{
  bn_survey_tool_cfg c;
  bn_v3_set(c.a_b, BN_R(0.0), BN_R(0.0), BN_R(-1.0));
  bn_v3_set(c.r_b, BN_R(0.0), BN_R(1.0), BN_R(0.0));
  bn_v3_set(c.boresight_rad, BN_R(0.0), BN_R(0.0), BN_R(0.0));
  c.undef_inc_rad = BN_R(1e-3);
  c.mtf_inc_rad = BN_R(5.0) * BN_DEG;
  c.declination_rad = BN_R(0.0);
  return c;
}

static int v3_finite(const bn_real v[3])
{
  return bn_isfinite(v[0]) && bn_isfinite(v[1]) && bn_isfinite(v[2]);
}

static int m3_finite(const bn_real C[3][3])
{
  return v3_finite(C[0]) && v3_finite(C[1]) && v3_finite(C[2]);
}

bn_status bn_survey_tool_init(bn_survey_tool *tool, const bn_survey_tool_cfg *cfg)
{
  bn_real a[3], r[3], x[3], na, nr, cr[3], C0[3][3], q[4], Cb[3][3];
  int i;
  if (!tool || !cfg) return BN_E_ARG;
  if (!v3_finite(cfg->a_b) || !v3_finite(cfg->r_b) || !v3_finite(cfg->boresight_rad) ||
      !bn_isfinite(cfg->undef_inc_rad) || !bn_isfinite(cfg->mtf_inc_rad) ||
      !bn_isfinite(cfg->declination_rad))
    return BN_E_NANINF;
  if (cfg->undef_inc_rad < BN_R(0.0) || cfg->mtf_inc_rad < BN_R(0.0)) return BN_E_ARG;
  na = bn_v3_norm(cfg->a_b);
  nr = bn_v3_norm(cfg->r_b);
  if (na <= BN_R(0.0) || nr <= BN_R(0.0)) return BN_E_ARG;
  bn_v3_cross(cfg->a_b, cfg->r_b, cr);
  /* a reference within ~0.06 deg of the axis gives no usable toolface */
  if (bn_v3_norm(cr) < BN_R(1e-3) * na * nr) return BN_E_ARG;
  bn_v3_scale(cfg->a_b, BN_R(1.0) / na, a);
  bn_v3_axpy(cfg->r_b, -bn_v3_dot(cfg->r_b, a), a, r);
  bn_v3_scale(r, BN_R(1.0) / bn_v3_norm(r), r);
  bn_v3_cross(r, a, x);
  for (i = 0; i < 3; ++i) {
    C0[i][0] = x[i];
    C0[i][1] = r[i];
    C0[i][2] = a[i];
  }
  /* tool axes = nominal axes rotated by beta: C_t2t0 = Exp([beta x]) */
  bn_q_from_rotvec(cfg->boresight_rad, q);
  bn_q_to_dcm(q, Cb);
  bn_m3_mul((const bn_real(*)[3])C0, (const bn_real(*)[3])Cb, tool->C_t2b);
  tool->cfg = *cfg;
  return BN_OK;
}

/* ---- drilling angles ---------------------------------------------------------- */

static bn_real wrap_2pi(bn_real a)
{
  a = bn_wrap_2pi(a);
  /* bn_wrap_2pi of a tiny negative angle can round up to exactly 2 pi */
  return (a >= BN_TWO_PI) ? BN_R(0.0) : a;
}

/* angle from reference ref to r, about t, clockwise looking along t:
 * atan2(t.(p x r), p.r) with p = ref - (ref.t) t; *ok = 0 when p is shorter
 * than sin(tol) (ref too close to t) */
static bn_real angle_about(const bn_real t[3], const bn_real ref[3], const bn_real r[3],
                           bn_real tol, int *ok)
{
  bn_real p[3], pr[3], np;
  bn_v3_axpy(ref, -bn_v3_dot(ref, t), t, p);
  np = bn_v3_norm(p);
  if (np <= bn_sin(tol) * bn_v3_norm(ref) || np <= BN_R(0.0)) {
    *ok = 0;
    return BN_R(0.0);
  }
  *ok = 1;
  bn_v3_cross(p, r, pr);
  return wrap_2pi(bn_atan2(bn_v3_dot(t, pr), bn_v3_dot(p, r)));
}

static void finish_tf(const bn_survey_tool *tool, bn_survey_angles *a)
{
  if (a->inc_rad < tool->cfg.mtf_inc_rad ||
      a->inc_rad > BN_PI - tool->cfg.mtf_inc_rad) {
    a->flags |= BN_SURVEY_TF_IS_MTF;
    a->tf_rad = a->mtf_rad;
  } else {
    a->tf_rad = a->gtf_rad;
  }
}

static bn_status angles_status(const bn_survey_angles *a)
{
  return (a->flags & (BN_SURVEY_AZI_UNDEF | BN_SURVEY_GTF_UNDEF | BN_SURVEY_MTF_UNDEF))
             ? BN_FLAGGED
             : BN_OK;
}

bn_status bn_survey_angles_from_dcm(const bn_survey_tool *tool, const bn_real C_b2l[3][3],
                                    bn_survey_angles *a)
{
  bn_real zt[3], yt[3], t[3], r[3], hor, tol;
  static const bn_real up[3] = { BN_R(0.0), BN_R(0.0), BN_R(1.0) };
  bn_real mnorth[3];
  int ok;
  if (!tool || !C_b2l || !a) return BN_E_ARG;
  if (!m3_finite(C_b2l)) return BN_E_NANINF;
  tol = tool->cfg.undef_inc_rad;
  zt[0] = tool->C_t2b[0][2]; zt[1] = tool->C_t2b[1][2]; zt[2] = tool->C_t2b[2][2];
  yt[0] = tool->C_t2b[0][1]; yt[1] = tool->C_t2b[1][1]; yt[2] = tool->C_t2b[2][1];
  bn_m3_mulv(C_b2l, zt, t);
  bn_m3_mulv(C_b2l, yt, r);
  a->flags = 0u;
  hor = bn_sqrt(t[0] * t[0] + t[1] * t[1]);
  /* atan2 form of acos(-t_U): accurate near 0 and pi */
  a->inc_rad = bn_atan2(hor, -t[2]);
  if (a->inc_rad < tol || a->inc_rad > BN_PI - tol) {
    a->flags |= BN_SURVEY_AZI_UNDEF | BN_SURVEY_GTF_UNDEF;
    a->azi_rad = BN_R(0.0);
    a->gtf_rad = BN_R(0.0);
  } else {
    a->azi_rad = wrap_2pi(bn_atan2(t[0], t[1]));
    a->gtf_rad = angle_about(t, up, r, tol, &ok);
    if (!ok) a->flags |= BN_SURVEY_GTF_UNDEF;
  }
  /* magnetic north: horizontal, at azimuth = declination */
  bn_v3_set(mnorth, bn_sin(tool->cfg.declination_rad), bn_cos(tool->cfg.declination_rad), BN_R(0.0));
  a->mtf_rad = angle_about(t, mnorth, r, tol, &ok);
  if (!ok) a->flags |= BN_SURVEY_MTF_UNDEF;
  finish_tf(tool, a);
  return angles_status(a);
}

bn_status bn_survey_dcm_from_angles(const bn_survey_tool *tool, bn_real inc_rad, bn_real azi_rad,
                                    bn_real gtf_rad, bn_real C_b2l[3][3])
{
  bn_real si, ci, sa, ca, sg, cg, t[3], h[3], rho[3], r[3], x[3], C_t2l[3][3];
  int i;
  if (!tool || !C_b2l) return BN_E_ARG;
  if (!bn_isfinite(inc_rad) || !bn_isfinite(azi_rad) || !bn_isfinite(gtf_rad)) return BN_E_NANINF;
  if (inc_rad < BN_R(0.0) || inc_rad > BN_PI + BN_R(1e-6)) return BN_E_ARG;
  si = bn_sin(inc_rad); ci = bn_cos(inc_rad);
  sa = bn_sin(azi_rad); ca = bn_cos(azi_rad);
  sg = bn_sin(gtf_rad); cg = bn_cos(gtf_rad);
  bn_v3_set(t, si * sa, si * ca, -ci);
  bn_v3_set(h, ci * sa, ci * ca, si);
  bn_v3_cross(t, h, rho);
  for (i = 0; i < 3; ++i) r[i] = cg * h[i] + sg * rho[i];
  bn_v3_cross(r, t, x);
  for (i = 0; i < 3; ++i) {
    C_t2l[i][0] = x[i];
    C_t2l[i][1] = r[i];
    C_t2l[i][2] = t[i];
  }
  /* C_b2l = C_t2l C_b2t, C_b2t = C_t2b^T */
  {
    bn_real C_b2t[3][3];
    bn_m3_transpose(tool->C_t2b, C_b2t);
    bn_m3_mul((const bn_real(*)[3])C_t2l, (const bn_real(*)[3])C_b2t, C_b2l);
  }
  return BN_OK;
}

bn_status bn_survey_angles_from_sensors(const bn_survey_tool *tool, const bn_real f_b[3],
                                        const bn_real v_b[3], bn_survey_angles *a)
{
  bn_real G[3], V[3], g, gxy, tol, stol;
  int k;
  if (!tool || !f_b || !a) return BN_E_ARG;
  if (!v3_finite(f_b) || (v_b && !v3_finite(v_b))) return BN_E_NANINF;
  /* G = -f, in tool axes: G_t = C_t2b^T (-f_b) */
  bn_m3_tmulv(tool->C_t2b, f_b, G);
  for (k = 0; k < 3; ++k) G[k] = -G[k];
  g = bn_v3_norm(G);
  if (g <= BN_R(0.0)) return BN_E_SINGULAR;
  tol = tool->cfg.undef_inc_rad;
  stol = bn_sin(tol);
  a->flags = 0u;
  gxy = bn_sqrt(G[0] * G[0] + G[1] * G[1]);
  a->inc_rad = bn_atan2(gxy, G[2]);
  if (gxy <= stol * g) {
    a->flags |= BN_SURVEY_AZI_UNDEF | BN_SURVEY_GTF_UNDEF;
    a->gtf_rad = BN_R(0.0);
  } else {
    a->gtf_rad = wrap_2pi(bn_atan2(-G[0], -G[1]));
  }
  a->azi_rad = BN_R(0.0);
  a->mtf_rad = BN_R(0.0);
  if (!v_b) {
    a->flags |= BN_SURVEY_AZI_UNDEF | BN_SURVEY_MTF_UNDEF;
  } else {
    bn_real vxy, vn, gv[3];
    bn_m3_tmulv(tool->C_t2b, v_b, V);
    vn = bn_v3_norm(V);
    vxy = bn_sqrt(V[0] * V[0] + V[1] * V[1]);
    if (vxy <= stol * vn || vn <= BN_R(0.0))
      a->flags |= BN_SURVEY_MTF_UNDEF;
    else
      a->mtf_rad = wrap_2pi(bn_atan2(V[0], V[1]));
    /* V along G (near a magnetic or geographic pole): no horizontal reference */
    bn_v3_cross(G, V, gv);
    if (bn_v3_norm(gv) <= stol * g * vn || vn <= BN_R(0.0)) a->flags |= BN_SURVEY_AZI_UNDEF;
    if (!(a->flags & BN_SURVEY_AZI_UNDEF)) {
      bn_real num = (G[0] * V[1] - G[1] * V[0]) * g;
      bn_real den = V[2] * gxy * gxy - G[2] * (G[0] * V[0] + G[1] * V[1]);
      a->azi_rad = wrap_2pi(bn_atan2(num, den));
    }
  }
  finish_tf(tool, a);
  return angles_status(a);
}

bn_status bn_survey_thesis_angles(const bn_real f_b[3], const bn_real m_b[3], bn_real *pitch_rad,
                                  bn_real *roll_rad, bn_real *azi_rad)
{
  bn_real fx, fy, fz, mx, my, mz, th, ph, sth, cth, sph, cph, fh;
  if (!f_b || !m_b || !pitch_rad || !roll_rad || !azi_rad) return BN_E_ARG;
  if (!v3_finite(f_b) || !v3_finite(m_b)) return BN_E_NANINF;
  fx = f_b[0]; fy = f_b[1]; fz = f_b[2];
  mx = m_b[0]; my = m_b[1]; mz = m_b[2];
  fh = bn_sqrt(fx * fx + fz * fz);
  if (fh <= BN_R(0.0) && fy == BN_R(0.0)) return BN_E_SINGULAR;
  th = bn_atan2(fy, fh);         /* (1.1), atan2 so that fh = 0 is pitch +-90 deg */
  ph = bn_atan2(-fx, fz);        /* (1.2) */
  sth = bn_sin(th); cth = bn_cos(th);
  sph = bn_sin(ph); cph = bn_cos(ph);
  *pitch_rad = th;
  *roll_rad = ph;
  *azi_rad = wrap_2pi(bn_atan2(-(mx * cph + mz * sph),
                               my * cth + sth * (mx * sph - mz * cph))); /* (1.3) */
  return (BN_PI / BN_R(2.0) - bn_fabs(th) < BN_R(1e-3)) ? BN_FLAGGED : BN_OK;
}

/* ---- survey QC ------------------------------------------------------------------ */

bn_survey_qc_cfg bn_survey_qc_cfg_default(void)
{
  bn_survey_qc_cfg c;
  c.g_tol_mps2 = BN_R(0.0025) * BN_R(9.80665);
  c.w_tol_rps = BN_DEG / BN_R(3600.0);
  c.lat_tol_rad = BN_R(5.0) * BN_DEG;
  return c;
}

bn_status bn_survey_qc_check(const bn_survey_qc_cfg *cfg, const bn_earth *E, bn_real lat_rad,
                             bn_real h_m, const bn_real f_b[3], const bn_real w_b[3],
                             bn_survey_qc *q)
{
  bn_survey_qc_cfg def;
  if (!E || !f_b || !q) return BN_E_ARG;
  if (!bn_isfinite(lat_rad) || !bn_isfinite(h_m) || !v3_finite(f_b) || (w_b && !v3_finite(w_b)))
    return BN_E_NANINF;
  if (!cfg) {
    def = bn_survey_qc_cfg_default();
    cfg = &def;
  }
  q->fail = 0u;
  q->g_meas_mps2 = bn_v3_norm(f_b);
  q->g_model_mps2 = bn_earth_gravity(E, lat_rad, h_m);
  q->dg_mps2 = q->g_meas_mps2 - q->g_model_mps2;
  if (bn_fabs(q->dg_mps2) > cfg->g_tol_mps2) q->fail |= BN_SURVEY_QC_G;
  q->w_model_rps = E->we_r;
  q->w_meas_rps = BN_R(0.0);
  q->dw_rps = BN_R(0.0);
  q->lat_meas_rad = BN_R(0.0);
  q->dlat_rad = BN_R(0.0);
  if (w_b) {
    bn_real s;
    q->w_meas_rps = bn_v3_norm(w_b);
    q->dw_rps = q->w_meas_rps - q->w_model_rps;
    if (bn_fabs(q->dw_rps) > cfg->w_tol_rps) q->fail |= BN_SURVEY_QC_W;
    if (q->w_meas_rps > BN_R(0.0) && q->g_meas_mps2 > BN_R(0.0)) {
      s = bn_v3_dot(f_b, w_b) / (q->g_meas_mps2 * q->w_meas_rps);
      if (s > BN_R(1.0)) s = BN_R(1.0);
      if (s < BN_R(-1.0)) s = BN_R(-1.0);
      q->lat_meas_rad = bn_asin(s);
      q->dlat_rad = q->lat_meas_rad - lat_rad;
    } else {
      q->dlat_rad = -lat_rad;
    }
    if (bn_fabs(q->dlat_rad) > cfg->lat_tol_rad) q->fail |= BN_SURVEY_QC_LAT;
  }
  return q->fail ? BN_REJECTED : BN_OK;
}
