/* bn_calib: sensor compensation (model and equations in bn_calib.h). */
#include "borenav/bn_calib.h"

#include "borenav/bn_math.h"

bn_calib_params bn_calib_params_zero(void)
{
  bn_calib_params p;
  int i, j;
  for (i = 0; i < 3; ++i) {
    p.accel_bias_mps2[i] = BN_R(0.0);
    p.gyro_bias_rps[i] = BN_R(0.0);
    for (j = 0; j < 3; ++j) {
      p.accel_sm[i][j] = BN_R(0.0);
      p.gyro_sm[i][j] = BN_R(0.0);
    }
  }
  return p;
}

/* out = (I + S)^-1 by the adjugate; S small, so I + S is well conditioned
 * whenever init's range check passes. */
static bn_status bn_inv_i_plus(const bn_real S[3][3], bn_real out[3][3])
{
  bn_real A[3][3], det;
  int i, j;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) A[i][j] = S[i][j] + ((i == j) ? BN_R(1.0) : BN_R(0.0));
  out[0][0] = A[1][1] * A[2][2] - A[1][2] * A[2][1];
  out[0][1] = A[0][2] * A[2][1] - A[0][1] * A[2][2];
  out[0][2] = A[0][1] * A[1][2] - A[0][2] * A[1][1];
  out[1][0] = A[1][2] * A[2][0] - A[1][0] * A[2][2];
  out[1][1] = A[0][0] * A[2][2] - A[0][2] * A[2][0];
  out[1][2] = A[0][2] * A[1][0] - A[0][0] * A[1][2];
  out[2][0] = A[1][0] * A[2][1] - A[1][1] * A[2][0];
  out[2][1] = A[0][1] * A[2][0] - A[0][0] * A[2][1];
  out[2][2] = A[0][0] * A[1][1] - A[0][1] * A[1][0];
  det = A[0][0] * out[0][0] + A[0][1] * out[1][0] + A[0][2] * out[2][0];
  if (!(bn_fabs(det) >= BN_R(1e-3))) return BN_E_SINGULAR;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) out[i][j] /= det;
  return BN_OK;
}

static bn_status bn_check_params(const bn_calib_params *p)
{
  int i, j;
  for (i = 0; i < 3; ++i) {
    if (!bn_isfinite(p->accel_bias_mps2[i]) || !bn_isfinite(p->gyro_bias_rps[i]))
      return BN_E_NANINF;
    for (j = 0; j < 3; ++j) {
      if (!bn_isfinite(p->accel_sm[i][j]) || !bn_isfinite(p->gyro_sm[i][j])) return BN_E_NANINF;
    }
  }
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      if (bn_fabs(p->accel_sm[i][j]) > BN_R(0.5) || bn_fabs(p->gyro_sm[i][j]) > BN_R(0.5))
        return BN_E_RANGE;
  return BN_OK;
}

bn_status bn_calib_init(bn_calib *c, const bn_calib_params *p)
{
  bn_status st;
  bn_real Ka[3][3], Kg[3][3];
  if (!c || !p) return BN_E_ARG;
  st = bn_check_params(p);
  if (st != BN_OK) return st;
  if (bn_inv_i_plus((const bn_real(*)[3])p->accel_sm, Ka) != BN_OK) return BN_E_SINGULAR;
  if (bn_inv_i_plus((const bn_real(*)[3])p->gyro_sm, Kg) != BN_OK) return BN_E_SINGULAR;
  c->p = *p;
  bn_m3_copy(c->K_a, (const bn_real(*)[3])Ka);
  bn_m3_copy(c->K_g, (const bn_real(*)[3])Kg);
  return BN_OK;
}

bn_status bn_calib_apply(const bn_calib *c, const bn_sample *in, bn_sample *out)
{
  bn_real dth[3], dv[3], dt;
  int i;
  if (!c || !in || !out) return BN_E_ARG;
  dt = in->dt_s;
  if (!bn_isfinite(dt)) return BN_E_NANINF;
  if (!(dt > BN_R(0.0))) return BN_E_ARG;
  for (i = 0; i < 3; ++i) {
    if (!bn_isfinite(in->dtheta_b[i]) || !bn_isfinite(in->dv_b[i])) return BN_E_NANINF;
    dth[i] = in->dtheta_b[i] - c->p.gyro_bias_rps[i] * dt;
    dv[i] = in->dv_b[i] - c->p.accel_bias_mps2[i] * dt;
  }
  bn_m3_mulv((const bn_real(*)[3])c->K_g, dth, out->dtheta_b);
  bn_m3_mulv((const bn_real(*)[3])c->K_a, dv, out->dv_b);
  out->dt_s = dt;
  return BN_OK;
}

bn_status bn_calib_apply_rates(const bn_calib *c, const bn_real w_meas_rps[3],
                               const bn_real f_meas_mps2[3], bn_real w_rps[3],
                               bn_real f_mps2[3])
{
  bn_real w[3], f[3];
  if (!c || !w_meas_rps || !f_meas_mps2 || !w_rps || !f_mps2) return BN_E_ARG;
  bn_v3_sub(w_meas_rps, c->p.gyro_bias_rps, w);
  bn_v3_sub(f_meas_mps2, c->p.accel_bias_mps2, f);
  bn_m3_mulv((const bn_real(*)[3])c->K_g, w, w_rps);
  bn_m3_mulv((const bn_real(*)[3])c->K_a, f, f_mps2);
  return BN_OK;
}
