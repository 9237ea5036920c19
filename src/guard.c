/* bn_guard: checks of every raw sample before the per-sample path (see bn_guard.h). */
#include "borenav/bn_guard.h"

#include "borenav/bn_math.h"

#include <math.h>
#include <stddef.h>

bn_guard_cfg bn_guard_cfg_default(bn_real rate_hz)
{
  bn_guard_cfg c;
  int i;
  bn_zero_bytes(&c, sizeof c);
  c.dt_nom_s = (rate_hz > BN_R(0.0)) ? BN_R(1.0) / rate_hz : BN_R(0.0);
  c.dt_min_ratio = BN_R(0.5);
  c.gap_ratio = BN_R(1.5);
  c.gap_max_s = BN_R(1000.0) * c.dt_nom_s;
  c.gap_fill = 1;
  c.inc_nominal = 1;
  c.gap_w_rps = BN_R(0.1) * BN_DEG;
  c.gap_f_mps2 = BN_R(0.1);
  c.spike_mode = BN_GUARD_SPIKE_REPLACE;
  c.spike_k = BN_R(8.0);
  c.alpha_max_rps2 = BN_R(10.0);
  c.jerk_max_mps3 = BN_R(200.0);
  for (i = 0; i < 3; ++i) {
    c.range[i] = BN_R(1000.0) * BN_DEG;          /* LN-200: +-1000 deg/s */
    c.range[i + 3] = BN_R(40.0) * BN_R(9.80665); /* +-40 g0 */
    c.lsb[i] = BN_R(1.0) / BN_R(524288.0);       /* 2^-19 rad */
    c.lsb[i + 3] = BN_R(1.0) / BN_R(16384.0);    /* 2^-14 m/s */
  }
  for (i = 0; i < BN_GUARD_NCH; ++i) {
    c.noise[i] = BN_R(0.0);
    c.stuck_n[i] = 0;
  }
  return c;
}

bn_status bn_guard_init(bn_guard *g, const bn_guard_cfg *cfg)
{
  int i, j;
  if (!g || !cfg) return BN_E_ARG;
  if (!(cfg->dt_nom_s > BN_R(0.0)) || !(cfg->dt_min_ratio >= BN_R(0.0)) ||
      !(cfg->dt_min_ratio < BN_R(1.0)) || !(cfg->gap_ratio > BN_R(1.0)) ||
      !(cfg->gap_max_s > cfg->gap_ratio * cfg->dt_nom_s) || !(cfg->gap_w_rps >= BN_R(0.0)) ||
      !(cfg->gap_f_mps2 >= BN_R(0.0)) || !(cfg->alpha_max_rps2 >= BN_R(0.0)) ||
      !(cfg->jerk_max_mps3 >= BN_R(0.0)) || cfg->spike_mode > BN_GUARD_SPIKE_REPLACE ||
      (cfg->spike_mode != BN_GUARD_SPIKE_OFF && !(cfg->spike_k > BN_R(0.0))))
    return BN_E_ARG;
  for (i = 0; i < BN_GUARD_NCH; ++i)
    if (!(cfg->noise[i] >= BN_R(0.0)) || !(cfg->range[i] >= BN_R(0.0)) ||
        !(cfg->lsb[i] >= BN_R(0.0)))
      return BN_E_ARG;
  g->cfg = *cfg;
  for (i = 0; i < BN_GUARD_NCH; ++i) {
    for (j = 0; j < BN_GUARD_WIN; ++j) g->win[i][j] = BN_R(0.0);
    g->prev_rate[i] = g->prev_raw[i] = BN_R(0.0);
    g->held[i] = g->held_med[i] = g->held_thr[i] = BN_R(0.0);
    g->rep[i] = 0;
    g->limit[i] = bn_guard_limit(cfg, i);
  }
  g->head = g->count = g->have_prev = g->pending = 0;
  g->sat_run[0] = g->sat_run[1] = 0;
  g->noisy = 0;
  g->flags = 0;
  g->var_att_rad2 = g->var_vel_m2ps2 = BN_R(0.0);
  g->n_samples = g->n_gaps = g->n_lost = 0;
  g->n_suspects = g->n_spikes = g->n_levels = 0;
  g->n_saturated = g->n_stuck = g->n_stuck_samples = 0;
  return BN_OK;
}

/* The median of n (<= BN_GUARD_WIN) values, by insertion sort of a copy:
 * 36 compare-swaps for the window of 9, cheap beside the mechanization. */
static bn_real bn_guard_median(const bn_real *x, int n)
{
  bn_real a[BN_GUARD_WIN];
  int i, j;
  /* the callers pass the full window (8 or 9); out of range is no median */
  if (n <= 0 || n > BN_GUARD_WIN) return BN_R(0.0);
  for (i = 0; i < n; ++i) a[i] = x[i];
  for (i = 1; i < n; ++i) {
    bn_real v = a[i];
    for (j = i; j > 0 && a[j - 1] > v; --j) a[j] = a[j - 1];
    a[j] = v;
  }
  return (n & 1) ? a[n / 2] : BN_R(0.5) * (a[n / 2 - 1] + a[n / 2]);
}

static bn_real bn_guard_max(bn_real a, bn_real b) { return a > b ? a : b; }

bn_real bn_guard_limit(const bn_guard_cfg *c, int i)
{
  if (c->range[i] > BN_R(0.0)) return BN_GUARD_LIMIT_RATIO * c->range[i];
  return i < 3 ? BN_GUARD_RATE_MAX_RPS : BN_GUARD_FORCE_MAX_MPS2;
}

/* 1 when channel i's window looks like noise: at least 3 sign changes of
 * its first difference (zero differences skipped) over the BN_GUARD_WIN
 * samples, oldest first.  White noise changes sign at 2 of 3 steps; a
 * smooth motion at most once or twice over 9 samples. */
static int bn_guard_noisy(const bn_guard *g, int i)
{
  bn_real last = BN_R(0.0);
  int j, flips = 0;
  if (g->count < BN_GUARD_WIN) return 0;
  for (j = 1; j < BN_GUARD_WIN; ++j) {
    bn_real d = g->win[i][(g->head + j) % BN_GUARD_WIN] - g->win[i][(g->head + j - 1) % BN_GUARD_WIN];
    if (d == BN_R(0.0)) continue;
    if ((d > BN_R(0.0)) != (last > BN_R(0.0)) && last != BN_R(0.0)) ++flips;
    last = d;
  }
  return flips >= 3;
}

bn_status bn_guard_step(bn_guard *g, const bn_sample *in, bn_sample *out)
{
  const bn_guard_cfg *c;
  bn_real raw[BN_GUARD_NCH], rate[BN_GUARD_NCH], x[BN_GUARD_NCH];
  bn_real dt, T = BN_R(0.0), own, inv_own, inv_dt, var_a = BN_R(0.0), var_v = BN_R(0.0);
  unsigned flags = 0, pend = 0;
  uint32_t sat_run[2];
  int i, gap;
  if (!g || !in || !out) return BN_E_ARG;
  c = &g->cfg;
  dt = in->dt_s;
  for (i = 0; i < 3; ++i) {
    raw[i] = in->dtheta_b[i];
    raw[i + 3] = in->dv_b[i];
  }
  /* 1. validation: refused samples leave every member as it was */
  if (!bn_isfinite(dt)) return BN_E_NANINF;
  for (i = 0; i < BN_GUARD_NCH; ++i)
    if (!bn_isfinite(raw[i])) return BN_E_NANINF;
  if (!(dt > BN_R(0.0))) return BN_E_ARG;
  if (dt < c->dt_min_ratio * c->dt_nom_s || dt > c->gap_max_s) return BN_E_RANGE;

  /* 2. gap: the sample's own interval and the mean rate over it */
  gap = dt > c->gap_ratio * c->dt_nom_s;
  own = dt;
  if (gap) {
    T = dt - c->dt_nom_s;
    own = c->inc_nominal ? c->dt_nom_s : dt; /* the interval the increments cover */
  }
  inv_own = BN_R(1.0) / own;
  for (i = 0; i < BN_GUARD_NCH; ++i) {
    /* a rate no sensor of this range can output is a corrupt word, not a
     * measurement: refused like a NaN (and the bound keeps every sum below
     * finite: a held-back 1e306 rad spike once overflowed the gap fill) */
    rate[i] = raw[i] * inv_own;
    if (!(bn_fabs(rate[i]) <= g->limit[i])) return BN_E_RANGE;
    x[i] = raw[i];
  }
  if (gap) {
    flags |= BN_GUARD_GAP;
    g->n_gaps++;
    g->n_lost += (uint32_t)(T / c->dt_nom_s + BN_R(0.5));
    /* a window older than itself says nothing about the level now */
    if (T > (bn_real)BN_GUARD_WIN * c->dt_nom_s) g->count = 0;
  }

  /* 3. spike: decide last sample's suspects, then test this one */
  if (c->spike_mode != BN_GUARD_SPIKE_OFF) {
    for (i = 0; i < BN_GUARD_NCH; ++i) {
      if (g->pending & (1u << i)) {
        if (bn_fabs(rate[i] - g->held_med[i]) <= g->held_thr[i]) {
          g->n_spikes++; /* back at the old level: the held-back excess was a spike */
        } else {
          g->n_levels++; /* the level changed: deliver the excess one interval late */
          if (c->spike_mode == BN_GUARD_SPIKE_REPLACE) x[i] += g->held[i];
        }
      } else if (g->count == BN_GUARD_WIN) {
        bn_real dev[BN_GUARD_WIN], m, s, thr;
        const bn_real jump = bn_fabs(rate[i] - g->win[i][(g->head + BN_GUARD_WIN - 1) % BN_GUARD_WIN]);
        int j;
        /* the threshold is at least its floors: a sample that does not jump
         * from the one before by that much cannot be a suspect, and the two
         * medians (most of the guard's cost) are skipped */
        thr = bn_guard_max(c->spike_k * c->noise[i],
                           (i < 3 ? c->alpha_max_rps2 : c->jerk_max_mps3) * c->dt_nom_s);
        if (!(jump > thr)) continue;
        /* the scale of the window's sample-to-sample changes: a vibration
         * (an oscillation of a few samples' period) changes a lot from one
         * sample to the next while its MAD may be small (at a quarter of
         * the sample rate half the window sits near zero); for white noise
         * median |d| = 0.6745 sqrt(2) sigma, hence 1.0483 */
        for (j = 0; j + 1 < BN_GUARD_WIN; ++j)
          dev[j] = bn_fabs(g->win[i][(g->head + j + 1) % BN_GUARD_WIN] -
                           g->win[i][(g->head + j) % BN_GUARD_WIN]);
        s = BN_R(1.0483) * bn_guard_median(dev, BN_GUARD_WIN - 1);
        thr = bn_guard_max(thr, c->spike_k * s);
        if (!(jump > thr)) continue;
        m = bn_guard_median(g->win[i], BN_GUARD_WIN);
        for (j = 0; j < BN_GUARD_WIN; ++j) dev[j] = bn_fabs(g->win[i][j] - m);
        s = BN_R(1.4826) * bn_guard_median(dev, BN_GUARD_WIN);
        thr = bn_guard_max(thr, c->spike_k * s);
        if (bn_fabs(rate[i] - m) > thr && jump > thr) {
          flags |= BN_GUARD_SPIKE;
          pend |= 1u << i;
          g->n_suspects++;
          g->held_med[i] = m;
          g->held_thr[i] = thr;
          if (c->spike_mode == BN_GUARD_SPIKE_REPLACE) {
            g->held[i] = raw[i] - m * own;
            x[i] = m * own;
          } else {
            g->held[i] = BN_R(0.0);
          }
        }
      }
    }
  }

  /* 4. saturation, on the raw value: the sensor clips at its range; the
   *    clipped excess keeps its sign while the clipping lasts, so the added
   *    sd grows linearly over a run of n samples: (2n - 1) (range dt)^2 */
  {
    bn_real sa = BN_R(0.0), sv = BN_R(0.0);
    for (i = 0; i < BN_GUARD_NCH; ++i) {
      bn_real r = c->range[i] * own;
      if (c->range[i] > BN_R(0.0) && bn_fabs(raw[i]) >= r - BN_R(1.5) * c->lsb[i]) {
        flags |= BN_GUARD_SATURATED;
        if (i < 3)
          sa = bn_guard_max(sa, r * r);
        else
          sv = bn_guard_max(sv, r * r);
      }
    }
    if (flags & BN_GUARD_SATURATED) g->n_saturated++;
    sat_run[0] = sa > BN_R(0.0) ? g->sat_run[0] + 1u : 0u;
    sat_run[1] = sv > BN_R(0.0) ? g->sat_run[1] + 1u : 0u;
    var_a += (BN_R(2.0) * (bn_real)sat_run[0] - BN_R(1.0)) * sa;
    var_v += (BN_R(2.0) * (bn_real)sat_run[1] - BN_R(1.0)) * sv;
  }

  /* 5. stuck: one raw value repeated longer than the noise makes plausible,
   *    on a channel that was noisy when the repeat began (its window showed
   *    noise): a noise-free channel (a simulated log, a steady channel with
   *    noise below its LSB) holding a value is not a frozen sensor. */
  for (i = 0; i < BN_GUARD_NCH; ++i) {
    if (g->have_prev && raw[i] == g->prev_raw[i]) {
      if (g->rep[i] < 65535u) g->rep[i]++;
      if (g->rep[i] == 2) {
        if (bn_guard_noisy(g, i))
          g->noisy |= (uint8_t)(1u << i);
        else
          g->noisy &= (uint8_t)~(1u << i);
      }
    } else {
      g->rep[i] = 1;
    }
    if (c->stuck_n[i] > 0 && g->rep[i] >= c->stuck_n[i] && (g->noisy & (1u << i))) {
      if (g->rep[i] == c->stuck_n[i]) g->n_stuck++;
      flags |= BN_GUARD_STUCK;
    }
  }
  if (flags & BN_GUARD_STUCK) g->n_stuck_samples++;

  /* the gap's lost motion, from the rates at its two ends (after the spike
   * test: a spike at the end of a gap must not be spread over it) */
  if (gap && c->gap_fill) {
    bn_real ea = BN_R(0.0), ev = BN_R(0.0);
    for (i = 0; i < BN_GUARD_NCH; ++i) {
      bn_real r1 = x[i] / own, r0 = g->have_prev ? g->prev_rate[i] : r1;
      bn_real d = (r1 - r0) * T, e2 = d * d / BN_R(12.0);
      x[i] = r1 * c->dt_nom_s + BN_R(0.5) * (r0 + r1) * T;
      if (i < 3)
        ea = bn_guard_max(ea, e2);
      else
        ev = bn_guard_max(ev, e2);
    }
    var_a += ea + (c->gap_w_rps * T) * (c->gap_w_rps * T);
    var_v += ev + (c->gap_f_mps2 * T) * (c->gap_f_mps2 * T);
  }

  /* commit */
  inv_dt = BN_R(1.0) / dt;
  g->pending = (uint8_t)pend;
  g->sat_run[0] = sat_run[0];
  g->sat_run[1] = sat_run[1];
  for (i = 0; i < BN_GUARD_NCH; ++i) {
    g->win[i][g->head] = rate[i];
    g->prev_raw[i] = raw[i];
    g->prev_rate[i] = x[i] * inv_dt;
  }
  g->head = (uint8_t)((g->head + 1) % BN_GUARD_WIN);
  if (g->count < BN_GUARD_WIN) g->count++;
  g->have_prev = 1;
  g->flags = flags;
  g->var_att_rad2 = var_a;
  g->var_vel_m2ps2 = var_v;
  g->n_samples++;
  out->dt_s = dt;
  for (i = 0; i < 3; ++i) {
    out->dtheta_b[i] = x[i];
    out->dv_b[i] = x[i + 3];
  }
  return flags ? BN_FLAGGED : BN_OK;
}

uint16_t bn_guard_stuck_count(double sigma_inc, double lsb, double p_false)
{
  double p, n;
  if (!(sigma_inc > 0.0) || !(lsb > 0.0) || !(p_false > 0.0) || !(p_false < 1.0)) return 0;
  /* below half an LSB the noise no longer dithers the quantizer: a steady
   * input gives a steady or periodic output, and repeats are normal */
  if (sigma_inc < 0.5 * lsb) return 0;
  p = erf(lsb / (2.0 * sqrt(2.0) * sigma_inc));
  if (!(p > 0.0) || !(p < 1.0)) return 0;
  n = 1.0 + ceil(log(p_false) / log(p));
  if (!(n <= 65535.0)) return 0;
  return (uint16_t)n;
}
