/**
 * @file bn_guard.h
 * @brief The sensor-stream guard: every raw sample is checked here before it
 *        reaches the per-sample path (bn_nav_step calls it first).
 *
 * Per sample, in this order (docs/reliability.md "The sensor stream"):
 *   1. validation: a NaN/Inf in dt or any channel (BN_E_NANINF), dt <= 0
 *      (BN_E_ARG), dt absurd: shorter than dt_min_ratio nominal intervals or
 *      longer than gap_max_s (BN_E_RANGE), a channel's mean rate beyond
 *      what the sensor can output (bn_guard_limit: BN_E_RANGE).  The sample
 *      is refused and the guard (and the navigation behind it) is left
 *      exactly as it was.
 *   2. time gap: dt > gap_ratio nominal intervals (samples were dropped).
 *      The lost time T is dt minus the sample's own interval; its motion is
 *      unknown.  With gap_fill the lost increment is estimated as the mean
 *      of the rates at the gap's two ends times T, and the variance of what
 *      that estimate does not know is returned for the filter (see
 *      bn_guard_step); BN_GUARD_GAP is raised.
 *   3. spike: a causal Hampel test per channel on the mean rate of the
 *      sample's own interval against the BN_GUARD_WIN samples before it;
 *      a suspect is held back one sample (replaced by the window median)
 *      and the next sample decides: back at the old level, it was a spike
 *      (its excess is dropped); still away, the level really changed and
 *      the held-back excess is added to the next sample (the integral is
 *      kept, one interval late).  BN_GUARD_SPIKE on the held-back sample.
 *   4. saturation: a channel at its range (within 1.5 LSB): BN_GUARD_SATURATED
 *      and the variance of the clipped, unknown excess for the filter.
 *   5. stuck: the same raw increment repeated stuck_n[c] samples in a row
 *      (bn_guard_stuck_count derives stuck_n from the noise/LSB ratio):
 *      BN_GUARD_STUCK while the repeat lasts; the value is used as it is.
 *      Only a channel that looked noisy when the repeat began counts (at
 *      least 3 sign changes of its first difference over the BN_GUARD_WIN
 *      samples before): a noise-free channel (a simulated log) holding a
 *      value is not a frozen sensor.
 * Channels: 0..2 gyro x, y, z (rates rad/s, increments rad), 3..5
 * accelerometer x, y, z (m/s^2, m/s).
 *
 * No heap, no stdio; all state in the caller-owned bn_guard (it is part of
 * bn_nav, so a checkpoint saves it).
 */
#ifndef BORENAV_BN_GUARD_H
#define BORENAV_BN_GUARD_H

#include "bn_config.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BN_GUARD_WIN 9 /**< Hampel window: the samples before the tested one */
#define BN_GUARD_NCH 6 /**< channels: gyro x, y, z, accelerometer x, y, z */

/** Flags of the last sample (the same bits as BN_NAV_GAP ... in bn_nav.h). */
enum {
  BN_GUARD_GAP = 64,        /**< samples were lost before this one (dt > gap_ratio dt_nom) */
  BN_GUARD_SPIKE = 128,     /**< a channel of this sample was held back as a spike suspect */
  BN_GUARD_SATURATED = 256, /**< a channel of this sample is at its range */
  BN_GUARD_STUCK = 512      /**< a channel has repeated one raw value stuck_n times or more */
};

/** A channel's mean rate beyond this many ranges is refused (a clipping
 *  sensor outputs at most its range; twice leaves room for the LSB and the
 *  reader's own limit, which is the same: docs/reliability.md). */
#define BN_GUARD_LIMIT_RATIO BN_R(2.0)
/** Limits of a channel without a range (range 0): 1e4 rad/s, 1e5 m/s^2
 *  (10^4 g0), beyond any strapdown sensor; they keep the sums finite. */
#define BN_GUARD_RATE_MAX_RPS BN_R(1.0e4)
#define BN_GUARD_FORCE_MAX_MPS2 BN_R(1.0e5)

/** What the spike test does. */
enum {
  BN_GUARD_SPIKE_OFF = 0,    /**< no test */
  BN_GUARD_SPIKE_FLAG = 1,   /**< test, flag and count; the sample passes unchanged */
  BN_GUARD_SPIKE_REPLACE = 2 /**< test, flag, count and hold back / replace (default) */
};

typedef struct {
  bn_real dt_nom_s;      /**< nominal sample interval (s), > 0 */
  bn_real dt_min_ratio;  /**< dt below dt_min_ratio * dt_nom_s is refused (default 0.5) */
  bn_real gap_ratio;     /**< dt above gap_ratio * dt_nom_s is a gap (default 1.5) */
  bn_real gap_max_s;     /**< dt above this is refused (s; default 1000 dt_nom_s) */
  uint8_t gap_fill;      /**< 1: estimate the lost motion and inflate (default); 0: flag only */
  uint8_t inc_nominal;   /**< 1: a gap sample's increments cover one nominal interval, the
                              LN-200's own output (default); 0: they cover the whole dt
                              (a rate log multiplied by dt) */
  bn_real gap_w_rps;     /**< rms change of the rate inside a gap that its two ends do not
                              show (rad/s; default 0.1 deg/s) */
  bn_real gap_f_mps2;    /**< the same for the specific force (m/s^2; default 0.1) */
  uint8_t spike_mode;    /**< BN_GUARD_SPIKE_* (default BN_GUARD_SPIKE_REPLACE) */
  bn_real spike_k;       /**< threshold in robust sigmas (1.4826 MAD, 1.0483 median |diff|) and
                              noise sigmas (default 8: the window of 9 makes them noisy) */
  bn_real alpha_max_rps2; /**< largest angular acceleration the tool makes (rad/s^2, default 10):
                               a rate change of alpha dt_nom per sample is motion, never a spike */
  bn_real jerk_max_mps3;  /**< the same for the specific force (m/s^3, default 200) */
  bn_real noise[BN_GUARD_NCH]; /**< per-sample noise sd of each channel's mean rate
                                    (rad/s, m/s^2); 0 none */
  bn_real range[BN_GUARD_NCH]; /**< each channel's range (rad/s, m/s^2); 0: no saturation test */
  bn_real lsb[BN_GUARD_NCH];   /**< each channel's increment LSB (rad, m/s); 0 unknown */
  uint16_t stuck_n[BN_GUARD_NCH]; /**< repeats of one raw value that make the channel stuck;
                                       0: no test (default) */
} bn_guard_cfg;

typedef struct {
  bn_guard_cfg cfg;
  bn_real win[BN_GUARD_NCH][BN_GUARD_WIN]; /**< mean rates of the last samples (ring) */
  uint8_t head;          /**< next slot of win */
  uint8_t count;         /**< filled slots (the test runs when BN_GUARD_WIN) */
  uint8_t have_prev;     /**< 1 after the first accepted sample */
  uint8_t pending;       /**< bit c: channel c was held back at the last sample */
  bn_real prev_rate[BN_GUARD_NCH];  /**< mean rates passed on for the last sample */
  bn_real prev_raw[BN_GUARD_NCH];   /**< last raw increments (stuck test) */
  uint16_t rep[BN_GUARD_NCH];       /**< how many samples in a row had that raw value */
  uint8_t noisy;                    /**< bit c: channel c was noisy when its repeat began */
  bn_real held[BN_GUARD_NCH];       /**< increment held back from a suspect (rad, m/s) */
  bn_real held_med[BN_GUARD_NCH];   /**< the window median at the suspect */
  bn_real held_thr[BN_GUARD_NCH];   /**< the threshold at the suspect */
  uint32_t sat_run[2];   /**< samples in a row with a gyro / accelerometer channel clipped */
  unsigned flags;        /**< BN_GUARD_* of the last sample */
  bn_real limit[BN_GUARD_NCH]; /**< bn_guard_limit of each channel, set at init */
  bn_real var_att_rad2;  /**< attitude variance to add for the last sample (rad^2, per axis) */
  bn_real var_vel_m2ps2; /**< velocity variance to add for the last sample (m^2/s^2, per axis) */
  uint32_t n_samples;    /**< samples accepted */
  uint32_t n_gaps;       /**< gap samples */
  uint32_t n_lost;       /**< nominal intervals lost in the gaps (rounded per gap) */
  uint32_t n_suspects;   /**< channel-samples held back */
  uint32_t n_spikes;     /**< suspects confirmed as spikes */
  uint32_t n_levels;     /**< suspects that were real changes of level */
  uint32_t n_saturated;  /**< samples with a channel at its range */
  uint32_t n_stuck;      /**< stuck episodes (a run reaching stuck_n) */
  uint32_t n_stuck_samples; /**< samples flagged stuck */
} bn_guard;

/**
 * Defaults for an LN-200 at rate_hz: the thresholds above, ranges
 * 1000 deg/s and 40 g0, LSB 2^-19 rad and 2^-14 m/s, no noise, no stuck test.
 */
bn_guard_cfg bn_guard_cfg_default(bn_real rate_hz);

/**
 * @return BN_OK; BN_E_ARG for NULL, dt_nom_s <= 0, ratios out of order
 *         (0 <= dt_min_ratio < 1 < gap_ratio), gap_max_s <= gap_ratio dt_nom,
 *         spike_k <= 0 with a spike test, a negative noise/range/LSB.
 */
bn_status bn_guard_init(bn_guard *g, const bn_guard_cfg *cfg);

/**
 * One raw sample through the guard.
 * @param[in,out] g   the guard
 * @param[in]     in  the raw sample
 * @param[out]    out the sample to navigate with (may alias in)
 * @return BN_OK; BN_FLAGGED when a flag is raised (g->flags); BN_E_ARG (NULL,
 *         dt <= 0), BN_E_NANINF (NaN/Inf in dt or a channel), BN_E_RANGE
 *         (dt < dt_min_ratio dt_nom or dt > gap_max_s, or a channel's
 *         mean rate over its interval beyond bn_guard_limit): refused, g
 *         and out untouched.  Every accepted channel is bounded by its
 *         limit, so every increment passed on (a held-back excess added
 *         one sample late, a gap's fill) is finite.
 * @par Gap (lost time T = dt - dt_nom)
 *   with r_0 the last sample's mean rate and r_1 this one's over its own
 *   nominal interval, the increment passed on is
 *     x = r_1 dt_nom + (r_0 + r_1) T / 2
 *   (the rate goes from r_0 to r_1 at an unknown instant inside the gap,
 *   uniform: the estimate's error (r_1 - r_0)(tau - T/2) has variance
 *   (r_1 - r_0)^2 T^2 / 12), and the variance added per axis is
 *     var = max_axis (r_1 - r_0)^2 T^2 / 12 + (sigma_dyn T)^2
 *   with sigma_dyn = gap_w_rps (attitude) or gap_f_mps2 (velocity): the
 *   largest body axis bounds every local axis (a rotation's rows are unit).
 * @par Spike (Hampel, causal)
 *   m = median of the window, s = 1.4826 median|w - m|, s_d = 1.0483
 *   median|w_(j+1) - w_j| (the scale of its sample-to-sample changes: a
 *   vibration's), thr = max(k s, k s_d, k noise, alpha_max dt_nom |
 *   jerk_max dt_nom);
 *   suspect when |r - m| > thr and |r - r_prev| > thr (a step passes its
 *   second sample).  Pearson, "Outliers in process modeling and
 *   identification", IEEE TCST 10(1), 2002.
 * @par Saturation
 *   |x| >= range dt - 1.5 lsb; the clipped excess is unknown: its 1-sigma
 *   is taken as range dt per sample (the true rate up to twice the range),
 *   of one sign while the clipping lasts, so that after n clipped samples
 *   in a row the added sd is n range dt: the n-th adds (2n - 1)(range dt)^2
 *   to the attitude (gyro) or velocity (accelerometer) variance per axis.
 */
bn_status bn_guard_step(bn_guard *g, const bn_sample *in, bn_sample *out);

/**
 * The largest mean rate channel i (0..2 gyro, rad/s; 3..5 accelerometer,
 * m/s^2) may show before bn_guard_step refuses the sample:
 * BN_GUARD_LIMIT_RATIO range[i], or BN_GUARD_RATE_MAX_RPS /
 * BN_GUARD_FORCE_MAX_MPS2 when range[i] is 0.
 */
bn_real bn_guard_limit(const bn_guard_cfg *c, int i);

/**
 * Repeats of one raw value after which a channel is called stuck: the
 * probability that white noise of sd sigma (before quantization) repeats a
 * quantized output stuck_n - 1 times in a row is below p_false.
 * @param sigma_inc  per-sample noise sd of the increment (rad or m/s)
 * @param lsb        increment LSB (same unit)
 * @param p_false    false-alarm probability per sample, in (0, 1)
 * @return stuck_n, or 0 (no test) when sigma or lsb is not positive, or
 *         sigma < lsb / 2 (the noise no longer dithers the quantizer: a
 *         steady input repeats, or cycles, by itself), or n > 65535.
 * @par Model
 *   the quantizer carries its residual r, so the output repeats when the
 *   new input moves r + noise by less than half an LSB; the chance is
 *   largest at r = 0: p = P(|n| < lsb/2) = erf(lsb / (2 sqrt(2) sigma)),
 *   a bound on the stay probability of every sample whatever came before
 *   (repeats cluster: at sigma = 0.53 LSB a Monte Carlo repeats 40 % of the
 *   time but in runs of up to 22 in 4e5 samples, which an independent 40 %
 *   would make in one such run out of 500); n = 1 + ceil(ln p_false / ln p).
 */
uint16_t bn_guard_stuck_count(double sigma_inc, double lsb, double p_false);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_GUARD_H */
