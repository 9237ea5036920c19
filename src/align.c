/* bn_align: coarse alignment (equations in bn_align.h). */
#include "borenav/bn_align.h"

#include "borenav/bn_math.h"

static int bn_v3_finite(const bn_real v[3])
{
  return bn_isfinite(v[0]) && bn_isfinite(v[1]) && bn_isfinite(v[2]);
}

bn_status bn_align_coarse(const bn_real f_b[3], const bn_real w_b[3], bn_real C_b2l[3][3])
{
  bn_real u[3], e[3], n[3], fn, en, wn;
  int j;
  if (!f_b || !w_b || !C_b2l) return BN_E_ARG;
  if (!bn_v3_finite(f_b) || !bn_v3_finite(w_b)) return BN_E_NANINF;
  fn = bn_v3_norm(f_b);
  wn = bn_v3_norm(w_b);
  if (!(fn >= BN_R(0.5))) return BN_E_SINGULAR;
  bn_v3_scale(f_b, BN_R(1.0) / fn, u);
  bn_v3_cross(w_b, u, e); /* |e| = |w_perp| */
  en = bn_v3_norm(e);
  if (!(en > BN_R(1e-3) * wn) || !(en > BN_R(0.0))) return BN_E_SINGULAR;
  bn_v3_scale(e, BN_R(1.0) / en, e);
  bn_v3_cross(u, e, n);
  /* u and e are unit and orthogonal to rounding; n = u x e is unit to
   * rounding, normalising it keeps the float DCM orthonormal to ~eps */
  bn_v3_scale(n, BN_R(1.0) / bn_v3_norm(n), n);
  for (j = 0; j < 3; ++j) {
    C_b2l[0][j] = e[j];
    C_b2l[1][j] = n[j];
    C_b2l[2][j] = u[j];
  }
  return BN_OK;
}

bn_status bn_align_predict(const bn_align_spec *spec, bn_real T_s, bn_real lat_rad,
                           bn_real g_mps2, bn_real we_rps, bn_align_accuracy *out)
{
  bn_real tilt, wh, gy;
  if (!spec || !out) return BN_E_ARG;
  if (!(T_s > BN_R(0.0)) || !(g_mps2 > BN_R(0.0)) || !(we_rps > BN_R(0.0))) return BN_E_ARG;
  if (!(bn_fabs(lat_rad) < BN_R(89.0) * BN_DEG)) return BN_E_ARG;
  tilt = bn_sqrt(spec->accel_bias_mps2 * spec->accel_bias_mps2 +
                 spec->vrw_mps_rs * spec->vrw_mps_rs / T_s) / g_mps2;
  wh = we_rps * bn_cos(lat_rad);
  gy = (spec->gyro_bias_rps * spec->gyro_bias_rps + spec->arw_rad_rs * spec->arw_rad_rs / T_s) /
       (wh * wh);
  out->tilt_rad = tilt;
  out->azimuth_rad = bn_sqrt(gy + (tilt * bn_tan(lat_rad)) * (tilt * bn_tan(lat_rad)));
  if (!bn_isfinite(out->tilt_rad) || !bn_isfinite(out->azimuth_rad)) return BN_E_ARG;
  return BN_OK;
}

void bn_align_axis_rotation(const bn_real a[3], bn_real beta_rad, bn_real R[3][3])
{
  bn_real c = bn_cos(beta_rad), s = bn_sin(beta_rad), v = BN_R(1.0) - c;
  R[0][0] = c + v * a[0] * a[0];
  R[0][1] = v * a[0] * a[1] - s * a[2];
  R[0][2] = v * a[0] * a[2] + s * a[1];
  R[1][0] = v * a[1] * a[0] + s * a[2];
  R[1][1] = c + v * a[1] * a[1];
  R[1][2] = v * a[1] * a[2] - s * a[0];
  R[2][0] = v * a[2] * a[0] - s * a[1];
  R[2][1] = v * a[2] * a[1] + s * a[0];
  R[2][2] = c + v * a[2] * a[2];
}

/* b_perp from d = w1 - R w2 = (I - R) b: on the plane normal to a, I - R
 * acts as (1 - cos beta) P - sin beta [a x] (P = I - a a^T), whose inverse
 * there is ((1 - cos beta) P + sin beta [a x]) / (2 (1 - cos beta)). */
static void bn_perp_bias(const bn_real a[3], bn_real beta, const bn_real d[3], bn_real b[3])
{
  bn_real c = bn_cos(beta), s = bn_sin(beta), v = BN_R(1.0) - c;
  bn_real dp[3], axd[3], ad = bn_v3_dot(a, d);
  bn_v3_axpy(d, -ad, a, dp);      /* P d */
  bn_v3_cross(a, dp, axd);        /* [a x] P d = a x d */
  b[0] = (v * dp[0] + s * axd[0]) / (BN_R(2.0) * v);
  b[1] = (v * dp[1] + s * axd[1]) / (BN_R(2.0) * v);
  b[2] = (v * dp[2] + s * axd[2]) / (BN_R(2.0) * v);
}

bn_status bn_align_two_position(const bn_real f1_b[3], const bn_real w1_b[3],
                                const bn_real f2_b[3], const bn_real w2_b[3],
                                const bn_real a_b[3], bn_real beta_rad,
                                bn_real C1_b2l[3][3], bn_real C2_b2l[3][3],
                                bn_real bg_perp_b[3], bn_real ba_perp_b[3])
{
  bn_real a[3], R[3][3], t[3], d[3], bg[3], ba[3], w1[3], f1[3], an;
  bn_status st;
  if (!f1_b || !w1_b || !f2_b || !w2_b || !a_b || !C1_b2l) return BN_E_ARG;
  if (!bn_v3_finite(f1_b) || !bn_v3_finite(w1_b) || !bn_v3_finite(f2_b) ||
      !bn_v3_finite(w2_b) || !bn_v3_finite(a_b) || !bn_isfinite(beta_rad))
    return BN_E_NANINF;
  if (!(bn_fabs(bn_sin(BN_R(0.5) * beta_rad)) > BN_R(0.1))) return BN_E_ARG;
  an = bn_v3_norm(a_b);
  if (!(an > BN_R(0.0))) return BN_E_SINGULAR;
  bn_v3_scale(a_b, BN_R(1.0) / an, a);
  bn_align_axis_rotation(a, beta_rad, R);
  bn_m3_mulv((const bn_real(*)[3])R, w2_b, t);
  bn_v3_sub(w1_b, t, d);
  bn_perp_bias(a, beta_rad, d, bg);
  bn_m3_mulv((const bn_real(*)[3])R, f2_b, t);
  bn_v3_sub(f1_b, t, d);
  bn_perp_bias(a, beta_rad, d, ba);
  bn_v3_sub(w1_b, bg, w1);
  bn_v3_sub(f1_b, ba, f1);
  st = bn_align_coarse(f1, w1, C1_b2l);
  if (st != BN_OK) return st;
  if (C2_b2l) bn_m3_mul((const bn_real(*)[3])C1_b2l, (const bn_real(*)[3])R, C2_b2l);
  if (bg_perp_b) bn_v3_copy(bg_perp_b, bg);
  if (ba_perp_b) bn_v3_copy(ba_perp_b, ba);
  return BN_OK;
}
