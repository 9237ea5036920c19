/* bn_lpf: one-weight LMS canceller as a low-pass (equations in bn_lpf.h). */
#include "borenav/bn_lpf.h"

#include <stddef.h>

bn_lpf_cfg bn_lpf_cfg_default(void)
{
  bn_lpf_cfg c;
  c.omega_c_rps = BN_R(0.02);
  c.dt_s = BN_R(1.0);
  c.start_at_first = 1;
  return c;
}

bn_real bn_lpf_mu(bn_real omega_c_rps, bn_real dt_s)
{
  bn_real th, s, k;
  if (!bn_isfinite(omega_c_rps) || !bn_isfinite(dt_s)) return BN_R(0.0);
  if (!(omega_c_rps > BN_R(0.0)) || !(dt_s > BN_R(0.0))) return BN_R(0.0);
  th = omega_c_rps * dt_s;
  if (!(th < BN_PI)) return BN_R(0.0);
  /* 1 - cos(th) = 2 sin^2(th/2): exact for small th, where 1 - cos loses
   * all digits in float (th = 5e-5 at 0.02 rad/s and 400 Hz). */
  s = bn_sin(BN_R(0.5) * th);
  k = BN_R(2.0) * s * s;
  /* sqrt(k^2 + 2k) - k = 2k / (sqrt(k^2 + 2k) + k): no cancellation */
  return BN_R(2.0) * k / (bn_sqrt(k * k + BN_R(2.0) * k) + k);
}

bn_status bn_lpf_init(bn_lpf *f, const bn_lpf_cfg *cfg)
{
  bn_real mu;
  if (!f || !cfg) return BN_E_ARG;
  if (!bn_isfinite(cfg->omega_c_rps) || !bn_isfinite(cfg->dt_s)) return BN_E_NANINF;
  mu = bn_lpf_mu(cfg->omega_c_rps, cfg->dt_s);
  if (!(mu > BN_R(0.0))) return BN_E_ARG;
  f->mu = mu;
  f->w = BN_R(0.0);
  f->start_at_first = cfg->start_at_first ? 1 : 0;
  f->started = 0;
  return BN_OK;
}

bn_status bn_lpf_step(bn_lpf *f, bn_real u, bn_real *lo, bn_real *hi)
{
  bn_real e;
  if (!f) return BN_E_ARG;
  if (!bn_isfinite(u)) return BN_E_NANINF;
  if (!f->started) {
    f->started = 1;
    if (f->start_at_first) f->w = u;
  }
  e = u - f->w;
  f->w += f->mu * e;
  if (lo) *lo = f->w;
  if (hi) *hi = e;
  return BN_OK;
}

bn_status bn_lpf_imu_init(bn_lpf_imu *f, const bn_lpf_cfg *cfg)
{
  int i;
  bn_status st;
  if (!f) return BN_E_ARG;
  for (i = 0; i < 6; ++i) {
    st = bn_lpf_init(&f->ch[i], cfg);
    if (st != BN_OK) return st;
  }
  return BN_OK;
}

bn_status bn_lpf_imu_step(bn_lpf_imu *f, const bn_sample *in, bn_sample *out)
{
  bn_real u[6], dt;
  int i;
  if (!f || !in || !out) return BN_E_ARG;
  dt = in->dt_s;
  if (!bn_isfinite(dt)) return BN_E_NANINF;
  if (!(dt > BN_R(0.0))) return BN_E_ARG;
  for (i = 0; i < 3; ++i) {
    u[i] = in->dtheta_b[i] / dt;
    u[i + 3] = in->dv_b[i] / dt;
  }
  for (i = 0; i < 6; ++i)
    if (!bn_isfinite(u[i])) return BN_E_NANINF;
  for (i = 0; i < 6; ++i) (void)bn_lpf_step(&f->ch[i], u[i], &u[i], NULL);
  for (i = 0; i < 3; ++i) {
    out->dtheta_b[i] = u[i] * dt;
    out->dv_b[i] = u[i + 3] * dt;
  }
  out->dt_s = dt;
  return BN_OK;
}
