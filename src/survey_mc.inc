/* survey_mc.inc: minimum curvature and its inverse, written ONCE and
 * compiled once per real type by src/survey.c (a C99 "template"): double
 * for the `_d` functions of bn_survey.h in every build, bn_real for the
 * unsuffixed ones.  Not a translation unit of its own (the build globs *.c).
 *
 * The includer defines:
 *   MC_T            the real type
 *   MC_FN(name)     the public name of a function (adds the suffix)
 *   MC_STATION      the station struct, MC_COURSE the course struct
 *   MC_COMP         1: compensated position sums (bn_survey_station)
 *   MC_L(x)         a literal of type MC_T
 *   MC_SQRT MC_SIN MC_COS MC_TAN MC_ATAN2 MC_FABS  libm for MC_T
 * and #undefs them afterwards.  Equations and sources: bn_survey.h.
 */

/* direction cosines t = [east, north, down] of (inclination, azimuth) */
static void MC_FN(mc_dir)(MC_T inc, MC_T azi, MC_T t[3])
{
  MC_T si = MC_SIN(inc);
  t[0] = si * MC_SIN(azi);
  t[1] = si * MC_COS(azi);
  t[2] = MC_COS(inc);
}

/* sin(x)/x; the series is exact to rounding for |x| < 1e-2 (next term x^6/5040) */
static MC_T MC_FN(mc_sinc)(MC_T x)
{
  MC_T x2 = x * x;
  if (MC_FABS(x) < MC_L(1e-2)) return MC_L(1.0) - x2 / MC_L(6.0) + x2 * x2 / MC_L(120.0);
  return MC_SIN(x) / x;
}

static int MC_FN(mc_finite)(MC_T x) { return isfinite(x) ? 1 : 0; }

/* the course between two unit directions over length dmd (dmd >= 0) */
static bn_status MC_FN(mc_course)(MC_T dmd, const MC_T t1[3], const MC_T t2[3], MC_COURSE *c)
{
  MC_T d[3], s[3], nd, ns, beta, x, rf, h;
  int k;
  for (k = 0; k < 3; ++k) {
    d[k] = t2[k] - t1[k];
    s[k] = t2[k] + t1[k];
  }
  nd = MC_SQRT(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  ns = MC_SQRT(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  /* |t2 - t1| = 2 sin(beta/2), |t2 + t1| = 2 cos(beta/2): no acos near 1 */
  beta = MC_L(2.0) * MC_ATAN2(nd, ns);
  /* reversed direction: tan(beta/2) blows up, the arc plane is not unique */
  if (beta > MC_L(3.14159265358979323846) - MC_L(1e-6)) return BN_E_SINGULAR;
  if (dmd == MC_L(0.0) && beta != MC_L(0.0)) return BN_E_SINGULAR;
  x = MC_L(0.5) * beta;
  if (x < MC_L(1e-4))
    rf = MC_L(1.0) + x * x / MC_L(3.0) + MC_L(2.0) * x * x * x * x / MC_L(15.0);
  else
    rf = MC_TAN(x) / x;
  h = MC_L(0.5) * dmd * rf;
  c->dmd_m = dmd;
  c->dogleg_rad = beta;
  c->rf = rf;
  c->deast_m = h * s[0];
  c->dnorth_m = h * s[1];
  c->dtvd_m = h * s[2];
  if (dmd > MC_L(0.0)) {
    MC_T dls = beta / dmd * MC_L(57.295779513082320876798); /* deg per m */
    c->dls_deg30m = dls * MC_L(30.0);
    c->dls_deg100ft = dls * MC_L(30.48);
  } else {
    c->dls_deg30m = MC_L(0.0);
    c->dls_deg100ft = MC_L(0.0);
  }
  return BN_OK;
}

static bn_status MC_FN(mc_check)(MC_T md1, MC_T inc1, MC_T azi1, MC_T md2, MC_T inc2, MC_T azi2)
{
  /* pi plus a margin for a degree input converted in MC_T */
  const MC_T inc_max = MC_L(3.14159265358979323846) + MC_L(1e-6);
  if (!MC_FN(mc_finite)(md1) || !MC_FN(mc_finite)(inc1) || !MC_FN(mc_finite)(azi1) ||
      !MC_FN(mc_finite)(md2) || !MC_FN(mc_finite)(inc2) || !MC_FN(mc_finite)(azi2))
    return BN_E_NANINF;
  if (md2 < md1) return BN_E_ARG;
  if (inc1 < MC_L(0.0) || inc1 > inc_max || inc2 < MC_L(0.0) || inc2 > inc_max) return BN_E_ARG;
  return BN_OK;
}

bn_status MC_FN(bn_survey_mincurv)(MC_T md1_m, MC_T inc1_rad, MC_T azi1_rad, MC_T md2_m,
                                   MC_T inc2_rad, MC_T azi2_rad, MC_COURSE *c)
{
  MC_T t1[3], t2[3];
  bn_status st;
  if (!c) return BN_E_ARG;
  st = MC_FN(mc_check)(md1_m, inc1_rad, azi1_rad, md2_m, inc2_rad, azi2_rad);
  if (st != BN_OK) return st;
  MC_FN(mc_dir)(inc1_rad, azi1_rad, t1);
  MC_FN(mc_dir)(inc2_rad, azi2_rad, t2);
  return MC_FN(mc_course)(md2_m - md1_m, t1, t2, c);
}

/* p gets s1's position plus the increments of c (compensated when MC_COMP) */
static void MC_FN(mc_add)(const MC_STATION *s1, const MC_COURSE *c, MC_STATION *p)
{
#if MC_COMP
  /* Neumaier's variant of Kahan summation: the low-order part lost by each
   * addition is recovered exactly and carried in comp_m. */
  const MC_T d[3] = { c->dtvd_m, c->dnorth_m, c->deast_m };
  MC_T sum[3], comp[3];
  int k;
  for (k = 0; k < 3; ++k) {
    MC_T a = s1->sum_m[k], t = a + d[k];
    if (MC_FABS(a) >= MC_FABS(d[k]))
      comp[k] = s1->comp_m[k] + ((a - t) + d[k]);
    else
      comp[k] = s1->comp_m[k] + ((d[k] - t) + a);
    sum[k] = t;
  }
  for (k = 0; k < 3; ++k) {
    p->sum_m[k] = sum[k];
    p->comp_m[k] = comp[k];
  }
  p->tvd_m = sum[0] + comp[0];
  p->north_m = sum[1] + comp[1];
  p->east_m = sum[2] + comp[2];
#else
  p->tvd_m = s1->tvd_m + c->dtvd_m;
  p->north_m = s1->north_m + c->dnorth_m;
  p->east_m = s1->east_m + c->deast_m;
#endif
}

bn_status MC_FN(bn_survey_next)(const MC_STATION *s1, MC_STATION *s2, MC_COURSE *c)
{
  MC_COURSE cc;
  bn_status st;
  if (!s1 || !s2) return BN_E_ARG;
  st = MC_FN(bn_survey_mincurv)(s1->md_m, s1->inc_rad, s1->azi_rad, s2->md_m, s2->inc_rad,
                                s2->azi_rad, &cc);
  if (st != BN_OK) return st;
  MC_FN(mc_add)(s1, &cc, s2);
  if (c) *c = cc;
  return BN_OK;
}

bn_status MC_FN(bn_survey_interp)(const MC_STATION *s1, const MC_STATION *s2, MC_T md_m,
                                  MC_STATION *p)
{
  MC_T t1[3], t2[3], t[3], u, beta, w1, w2, n, hor;
  MC_COURSE c;
  bn_status st;
  int k;
  if (!s1 || !s2 || !p) return BN_E_ARG;
  st = MC_FN(mc_check)(s1->md_m, s1->inc_rad, s1->azi_rad, s2->md_m, s2->inc_rad, s2->azi_rad);
  if (st != BN_OK) return st;
  if (!MC_FN(mc_finite)(md_m)) return BN_E_NANINF;
  if (md_m < s1->md_m || md_m > s2->md_m) return BN_E_ARG;
  MC_FN(mc_dir)(s1->inc_rad, s1->azi_rad, t1);
  MC_FN(mc_dir)(s2->inc_rad, s2->azi_rad, t2);
  st = MC_FN(mc_course)(s2->md_m - s1->md_m, t1, t2, &c);
  if (st != BN_OK) return st;
  beta = c.dogleg_rad;
  u = (c.dmd_m > MC_L(0.0)) ? (md_m - s1->md_m) / c.dmd_m : MC_L(0.0);
  /* slerp: sin((1-u)b)/sin(b) = (1-u) sinc((1-u)b)/sinc(b), exact as b -> 0 */
  w1 = (MC_L(1.0) - u) * MC_FN(mc_sinc)((MC_L(1.0) - u) * beta) / MC_FN(mc_sinc)(beta);
  w2 = u * MC_FN(mc_sinc)(u * beta) / MC_FN(mc_sinc)(beta);
  for (k = 0; k < 3; ++k) t[k] = w1 * t1[k] + w2 * t2[k];
  n = MC_SQRT(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  for (k = 0; k < 3; ++k) t[k] /= n;
  st = MC_FN(mc_course)(md_m - s1->md_m, t1, t, &c);
  if (st != BN_OK) return st;
  MC_FN(mc_add)(s1, &c, p);
  p->md_m = md_m;
  hor = MC_SQRT(t[0] * t[0] + t[1] * t[1]);
  p->inc_rad = MC_ATAN2(hor, t[2]);
  if (hor > MC_L(0.0)) {
    MC_T a = MC_ATAN2(t[0], t[1]);
    if (a < MC_L(0.0)) a += MC_L(6.28318530717958647692);
    if (a >= MC_L(6.28318530717958647692)) a = MC_L(0.0);
    p->azi_rad = a;
  } else {
    p->azi_rad = s1->azi_rad;
  }
  return BN_OK;
}

/* the parameters of this instantiation end here */
#undef MC_T
#undef MC_FN
#undef MC_STATION
#undef MC_COURSE
#undef MC_COMP
#undef MC_L
#undef MC_SQRT
#undef MC_SIN
#undef MC_COS
#undef MC_TAN
#undef MC_ATAN2
#undef MC_FABS
