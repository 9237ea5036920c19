/* bn_zupt: block GLRT stationary detector (see bn_zupt.h). */
#include "borenav/bn_zupt.h"

#include "borenav/bn_math.h"

bn_zupt_cfg bn_zupt_cfg_default(bn_real rate_hz, bn_real g_mps2)
{
  bn_zupt_cfg c;
  bn_zero_bytes(&c, sizeof c);
  bn_real dt = BN_R(1.0) / rate_hz;
  bn_real n = BN_R(0.25) * rate_hz;
  c.block_n = (uint16_t)((n < BN_R(5.0)) ? BN_R(5.0) : ((n > BN_R(4000.0)) ? BN_R(4000.0) : n));
  c.enter_blocks = 2;
  c.sf_mps2 = (BN_R(0.07) / BN_R(60.0)) / bn_sqrt(dt);
  c.sw_rps = (BN_R(0.07) * BN_DEG / BN_R(60.0)) / bn_sqrt(dt);
  c.g_mps2 = g_mps2;
  c.we_rps = BN_R(7.292115e-5);
  c.tol_f_mps2 = BN_R(3.0) * BN_R(300e-6) * BN_R(9.80665);
  c.tol_w_rps = BN_R(3.0) * BN_DEG / BN_R(3600.0);
  c.z_margin = BN_R(5.0);
  return c;
}

static void bn_zupt_clear_block(bn_zupt *z)
{
  int i;
  z->k = 0;
  for (i = 0; i < 3; ++i) z->sdf[i] = z->sdw[i] = BN_R(0.0);
  z->sdf2 = z->sdw2 = BN_R(0.0);
  z->acc_s = BN_R(0.0);
  z->smf = z->smf2 = z->smw = z->smw2 = BN_R(0.0);
  z->sjf = z->sjw = BN_R(0.0);
}

/* Residual variance of y_j, j = 0..W-1, about its least-squares line, from
 * sy = sum y, syy = sum y^2, sjy = sum j y (W - 2 degrees of freedom):
 *   SSE = Syy - Sjy^2 / Sjj,  Syy = syy - sy^2/W,  Sjy = sjy - sj sy / W,
 *   Sjj = W (W^2 - 1) / 12  (the centred sum of j^2; sj = W (W - 1) / 2). */
static bn_real bn_zupt_detrended_var(bn_real sy, bn_real syy, bn_real sjy, bn_real W)
{
  bn_real Syy = syy - sy * sy / W;
  bn_real Sjy = sjy - BN_R(0.5) * (W - BN_R(1.0)) * sy;
  bn_real Sjj = W * (W * W - BN_R(1.0)) / BN_R(12.0);
  bn_real sse = Syy - Sjy * Sjy / Sjj;
  return (sse > BN_R(0.0)) ? sse / (W - BN_R(2.0)) : BN_R(0.0);
}

bn_status bn_zupt_init(bn_zupt *z, const bn_zupt_cfg *cfg)
{
  bn_real W, nu;
  int i;
  if (!z || !cfg) return BN_E_ARG;
  if (cfg->block_n < 3 || !(cfg->sf_mps2 > BN_R(0.0)) || !(cfg->sw_rps > BN_R(0.0)) ||
      !(cfg->g_mps2 > BN_R(0.0)) || !(cfg->z_margin >= BN_R(0.0)) || cfg->enter_blocks < 1 ||
      !(cfg->tol_f_mps2 >= BN_R(0.0)) || !(cfg->tol_w_rps >= BN_R(0.0)))
    return BN_E_ARG;
  z->cfg = *cfg;
  W = (bn_real)cfg->block_n;
  nu = BN_R(6.0) * W - BN_R(4.0);
  z->threshold = (nu + cfg->z_margin * bn_sqrt(BN_R(2.0) * nu)) / W;
  bn_zupt_clear_block(z);
  z->T = BN_R(0.0);
  z->noise_f_mps2 = z->noise_w_rps = BN_R(0.0);
  for (i = 0; i < 3; ++i) z->f_mean[i] = z->w_mean[i] = z->f0[i] = z->w0[i] = BN_R(0.0);
  z->block_s = BN_R(0.0);
  z->run = 0;
  z->stationary = 0;
  z->mode = BN_ZUPT_AUTO;
  return BN_OK;
}

static bn_real bn_dead(bn_real e, bn_real tol)
{
  bn_real a = bn_fabs(e) - tol;
  return (a > BN_R(0.0)) ? a : BN_R(0.0);
}

int bn_zupt_step(bn_zupt *z, const bn_sample *s)
{
  bn_real f[3], w[3], inv, nf, nw;
  int i;
  if (!(s->dt_s > BN_R(0.0))) return BN_E_ARG;
  if (!bn_isfinite(s->dt_s)) return BN_E_NANINF;
  inv = BN_R(1.0) / s->dt_s;
  for (i = 0; i < 3; ++i) {
    f[i] = s->dv_b[i] * inv;
    w[i] = s->dtheta_b[i] * inv;
    if (!bn_isfinite(f[i]) || !bn_isfinite(w[i])) return BN_E_NANINF;
  }
  nf = bn_v3_norm(f); /* each magnitude once: three uses below */
  nw = bn_v3_norm(w);
  if (z->k == 0) {
    bn_v3_copy(z->f0, f);
    bn_v3_copy(z->w0, w);
    z->m0f = nf;
    z->m0w = nw;
  }
  {
    bn_real df = nf - z->m0f, dw = nw - z->m0w, j = (bn_real)z->k;
    z->sjf += j * df;
    z->sjw += j * dw;
    z->smf += df;
    z->smf2 += df * df;
    z->smw += dw;
    z->smw2 += dw * dw;
  }
  for (i = 0; i < 3; ++i) {
    bn_real df = f[i] - z->f0[i], dw = w[i] - z->w0[i];
    z->sdf[i] += df;
    z->sdw[i] += dw;
    z->sdf2 += df * df;
    z->sdw2 += dw * dw;
  }
  z->acc_s += s->dt_s;
  if (z->stationary && z->mode == BN_ZUPT_AUTO) {
    /* Leave at once on a sample far outside the rest hypothesis (7 sigma of
     * the magnitude tests, bias budgets as dead zones; 7 sigma: a false exit
     * at rest once in 4e10 samples): a vibration or a turn
     * that starts within a block would otherwise be taken for rest until
     * the block ends (at 1 Hz, up to 4 s of wrong ZUPTs). */
    const bn_zupt_cfg *c = &z->cfg;
    bn_real ef = bn_dead(nf - c->g_mps2, c->tol_f_mps2) / c->sf_mps2;
    bn_real ew = bn_dead(nw - c->we_rps, c->tol_w_rps) / c->sw_rps;
    if (ef * ef + ew * ew > BN_R(49.0)) {
      z->stationary = 0;
      z->run = 0;
    }
  }
  if (++z->k < z->cfg.block_n) return 0;
  {
    const bn_zupt_cfg *c = &z->cfg;
    bn_real W = (bn_real)z->k, varf, varw, T;
    varf = z->sdf2 - bn_v3_dot(z->sdf, z->sdf) / W; /* sum |f - mean|^2 */
    varw = z->sdw2 - bn_v3_dot(z->sdw, z->sdw) / W;
    for (i = 0; i < 3; ++i) {
      z->f_mean[i] = z->f0[i] + z->sdf[i] / W;
      z->w_mean[i] = z->w0[i] + z->sdw[i] / W;
    }
    {
      bn_real ef = bn_dead(bn_v3_norm(z->f_mean) - c->g_mps2, c->tol_f_mps2);
      bn_real ew = bn_dead(bn_v3_norm(z->w_mean) - c->we_rps, c->tol_w_rps);
      T = (varf + W * ef * ef) / (c->sf_mps2 * c->sf_mps2) +
          (varw + W * ew * ew) / (c->sw_rps * c->sw_rps);
      T /= W;
    }
    z->T = T;
    {
      z->noise_f_mps2 = bn_sqrt(bn_zupt_detrended_var(z->smf, z->smf2, z->sjf, W));
      z->noise_w_rps = bn_sqrt(bn_zupt_detrended_var(z->smw, z->smw2, z->sjw, W));
    }
    z->block_s = z->acc_s;
    if (T < z->threshold) {
      if (z->run < 255) z->run++;
    } else {
      z->run = 0;
    }
    if (z->mode == BN_ZUPT_FORCE_STATIONARY)
      z->stationary = 1;
    else if (z->mode == BN_ZUPT_FORCE_MOVING)
      z->stationary = 0;
    else
      z->stationary = (z->run >= c->enter_blocks) ? (uint8_t)1 : (uint8_t)0;
    bn_zupt_clear_block(z);
  }
  return 1;
}

void bn_zupt_force(bn_zupt *z, uint8_t mode)
{
  z->mode = mode;
  if (mode == BN_ZUPT_FORCE_STATIONARY) z->stationary = 1;
  if (mode == BN_ZUPT_FORCE_MOVING) z->stationary = 0;
}
