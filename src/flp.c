/* bn_flp: LMS forward linear predictor (equations in bn_flp.h). */
#include "borenav/bn_flp.h"

bn_flp_cfg bn_flp_cfg_default(uint16_t order)
{
  bn_flp_cfg c;
  c.order = order;
  c.mu = BN_R(0.05);
  c.normalized = 1;
  c.nlms_eps = BN_R(0.0);
  c.mean_mode = BN_FLP_MEAN_RUNNING;
  c.mean = BN_R(0.0);
  c.mean_window = 3600u;
  c.input_power = BN_R(0.0);
  return c;
}

bn_status bn_flp_check_mu(bn_real mu, uint16_t order, bn_real power)
{
  if (!bn_isfinite(mu) || !bn_isfinite(power)) return BN_E_RANGE;
  if (!(mu > BN_R(0.0))) return BN_E_RANGE;
  if (!(mu * (bn_real)order * power < BN_R(2.0))) return BN_E_RANGE;
  return BN_OK;
}

bn_status bn_flp_init(bn_flp *f, const bn_flp_cfg *cfg, bn_real *w, bn_real *hist)
{
  unsigned k, M;
  if (!f || !cfg || !w || !hist) return BN_E_ARG;
  M = cfg->order;
  if (M == 0u || M > BN_FLP_MAX_ORDER) return BN_E_ARG;
  if (cfg->mean_mode > BN_FLP_MEAN_RUNNING) return BN_E_ARG;
  if (!bn_isfinite(cfg->mu) || !bn_isfinite(cfg->nlms_eps) || !bn_isfinite(cfg->mean) ||
      !bn_isfinite(cfg->input_power))
    return BN_E_NANINF;
  if (!(cfg->mu > BN_R(0.0)) || cfg->nlms_eps < BN_R(0.0)) return BN_E_ARG;
  if (cfg->mean_mode == BN_FLP_MEAN_RUNNING && cfg->mean_window == 0u) return BN_E_ARG;
  if (cfg->normalized) {
    if (!(cfg->mu < BN_R(2.0))) return BN_E_ARG;
  } else if (cfg->input_power > BN_R(0.0)) {
    if (bn_flp_check_mu(cfg->mu, cfg->order, cfg->input_power) != BN_OK) return BN_E_RANGE;
  }
  f->cfg = *cfg;
  f->w = w;
  f->hist = hist;
  for (k = 0; k < M; ++k) w[k] = BN_R(0.0);
  for (k = 0; k < 2u * M; ++k) hist[k] = BN_R(0.0);
  f->mean = (cfg->mean_mode == BN_FLP_MEAN_FIXED) ? cfg->mean : BN_R(0.0);
  f->power = BN_R(0.0);
  f->n = 0;
  f->head = 0;
  f->since_refresh = 0;
  return BN_OK;
}

/* push x as the newest sample: head moves back by one and x is written at
 * head and head + M, so hist[head .. head+M-1] is always x(n), x(n-1), ... */
static void bn_flp_push(bn_flp *f, bn_real x)
{
  unsigned M = f->cfg.order, k;
  bn_real old = f->hist[f->head + M - 1u]; /* the sample that leaves the window */
  f->head = (uint16_t)(f->head == 0u ? M - 1u : f->head - 1u);
  f->hist[f->head] = x;
  f->hist[f->head + M] = x;
  if (++f->since_refresh >= M) {
    /* the incremental sum drifts by rounding (and in float can go
     * negative): recompute exactly every M steps, O(1) per step */
    bn_real p = BN_R(0.0);
    const bn_real *h = f->hist + f->head;
    for (k = 0; k < M; ++k) p += h[k] * h[k];
    f->power = p;
    f->since_refresh = 0;
  } else {
    f->power += x * x - old * old;
    if (f->power < BN_R(0.0)) f->power = BN_R(0.0);
  }
}

static void bn_flp_update_mean(bn_flp *f, bn_real u)
{
  if (f->cfg.mean_mode != BN_FLP_MEAN_RUNNING) return;
  {
    uint32_t n = f->n < f->cfg.mean_window ? f->n : f->cfg.mean_window; /* samples before u */
    f->mean += (u - f->mean) / (bn_real)(n + 1u);
  }
}

bn_status bn_flp_step(bn_flp *f, bn_real u, bn_real *u_hat, bn_real *err)
{
  unsigned M, k;
  const bn_real *h;
  bn_real x, xh, e, g;
  if (!f) return BN_E_ARG;
  if (!bn_isfinite(u)) return BN_E_NANINF;
  M = f->cfg.order;
  if (f->cfg.mean_mode == BN_FLP_MEAN_NONE) f->mean = BN_R(0.0);
  if (f->n == 0u && f->cfg.mean_mode == BN_FLP_MEAN_RUNNING) f->mean = u;
  x = u - f->mean;
  if (f->n < M) {
    bn_flp_update_mean(f, u);
    bn_flp_push(f, u - f->mean);
    ++f->n;
    if (u_hat) *u_hat = u;
    if (err) *err = BN_R(0.0);
    return BN_FLAGGED;
  }
  h = f->hist + f->head; /* h[k-1] = x(n-k) */
  {
    /* four partial sums: a single running sum waits for each addition in
     * turn (latency-bound, and not vectorised without reassociation);
     * four independent ones run in parallel.  The order of the additions
     * changes, so xh changes in its last bits. */
    bn_real s0 = BN_R(0.0), s1 = BN_R(0.0), s2 = BN_R(0.0), s3 = BN_R(0.0);
    const bn_real *w = f->w;
    for (k = 0; k + 4u <= M; k += 4u) {
      s0 += w[k] * h[k];
      s1 += w[k + 1u] * h[k + 1u];
      s2 += w[k + 2u] * h[k + 2u];
      s3 += w[k + 3u] * h[k + 3u];
    }
    for (; k < M; ++k) s0 += w[k] * h[k];
    xh = (s0 + s1) + (s2 + s3);
  }
  e = x - xh;
  if (!bn_isfinite(e)) {
    for (k = 0; k < M; ++k) f->w[k] = BN_R(0.0);
    bn_flp_update_mean(f, u);
    bn_flp_push(f, u - f->mean);
    ++f->n;
    if (u_hat) *u_hat = u;
    if (err) *err = BN_R(0.0);
    return BN_E_STATE;
  }
  if (f->cfg.normalized) {
    bn_real d = f->cfg.nlms_eps + f->power;
    g = d > BN_R(0.0) ? f->cfg.mu * e / d : BN_R(0.0);
  } else {
    g = f->cfg.mu * e;
  }
  for (k = 0; k < M; ++k) f->w[k] += g * h[k];
  if (u_hat) *u_hat = xh + f->mean;
  if (err) *err = e;
  bn_flp_update_mean(f, u);
  bn_flp_push(f, u - f->mean);
  ++f->n;
  return BN_OK;
}

bn_real bn_flp_weight_sum(const bn_flp *f)
{
  bn_real s = BN_R(0.0);
  unsigned k;
  if (!f) return s;
  for (k = 0; k < f->cfg.order; ++k) s += f->w[k];
  return s;
}
