/**
 * @file bn_zupt.h
 * @brief Stationary detector from the IMU alone: a block test in the manner
 *        of the generalized likelihood ratio (SHOE) detector.
 *
 * @par Test statistic (Skog et al. 2010, "Zero-velocity detection: an
 *      algorithm evaluation", eq. 10, with the rate term measured against
 *      the Earth rate so that it also works on 1 Hz averaged data)
 * Over a block of W compensated, UNFILTERED samples with specific force
 * f_k = dv_k/dt_k and rate w_k = dtheta_k/dt_k:
 *
 *   T = (1/W) [ sum |f_k - f_mean|^2 / sf^2 + W d(|f_mean| - g, tol_f)^2 / sf^2
 *             + sum |w_k - w_mean|^2 / sw^2 + W d(|w_mean| - We, tol_w)^2 / sw^2 ]
 *
 * with d(e, tol) = max(0, |e| - tol) (the sensor bias budget: a biased
 * accelerometer at rest reads |f| = g + b), sf, sw the per-sample noise of
 * f and w (VRW/sqrt(dt), ARW/sqrt(dt)).  At rest W T follows approximately a
 * chi-square law with nu = 6W - 4 degrees of freedom (mean nu, variance
 * 2 nu); the block is stationary when T < (nu + z sqrt(2 nu)) / W, z the
 * configured margin (default 5).  A vibrating tool raises the variance
 * terms by orders of magnitude (thesis sec. 3.3: noise grows 200-800x), so
 * it is never declared stationary, whatever its mean motion.
 *
 * Stationary is declared after `enter_blocks` consecutive stationary blocks
 * and left at the first block that is not.  A caller can force the decision
 * (a schedule of known stationary intervals).
 *
 * Sums are kept relative to each block's first sample, so the float build
 * does not cancel 9.8 m/s^2 against itself.
 */
#ifndef BORENAV_BN_ZUPT_H
#define BORENAV_BN_ZUPT_H

#include "bn_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Configuration; units in the names. */
typedef struct {
  uint16_t block_n;      /**< samples per block W (e.g. 100 at 400 Hz, 10 at 1 Hz) */
  uint8_t enter_blocks;  /**< consecutive stationary blocks before stationary (default 2) */
  bn_real sf_mps2;       /**< per-sample specific-force noise sigma (m/s^2) */
  bn_real sw_rps;        /**< per-sample rate noise sigma (rad/s) */
  bn_real g_mps2;        /**< local gravity (m/s^2), from the Earth model */
  bn_real we_rps;        /**< Earth rate (rad/s) */
  bn_real tol_f_mps2;    /**< allowed | |f| - g | from accel bias (m/s^2) */
  bn_real tol_w_rps;     /**< allowed | |w| - We | from gyro bias (rad/s) */
  bn_real z_margin;      /**< threshold margin in standard deviations (default 5) */
} bn_zupt_cfg;

/** Forced decision modes. */
enum { BN_ZUPT_AUTO = 0, BN_ZUPT_FORCE_STATIONARY = 1, BN_ZUPT_FORCE_MOVING = 2 };

/** Detector instance. */
typedef struct {
  bn_zupt_cfg cfg;
  bn_real threshold;     /**< (nu + z sqrt(2 nu)) / W */
  /* current block */
  uint16_t k;
  bn_real f0[3], w0[3];  /**< block reference (first sample) */
  bn_real sdf[3], sdw[3], sdf2, sdw2;
  /* results of the last complete block */
  bn_real T;             /**< last test statistic */
  bn_real noise_f_mps2;  /**< last block's rms deviation of |f| about its straight-line
                              fit over the block (m/s^2; W - 2 degrees of freedom): the
                              measured noise, vibration included; the magnitude, so that
                              a turning tool (gravity turning in body axes) does not
                              count as noise, and about a line, so that a turn's ramp
                              (|w| rising 2.5 deg/s in a 0.25 s block at 10 deg/s^2)
                              does not either */
  bn_real noise_w_rps;   /**< the same for |w| (rad/s) */
  bn_real m0f, m0w, smf, smf2, smw, smw2; /**< block sums of |f|, |w| about the first sample's */
  bn_real sjf, sjw;      /**< block sums of j (|f| - m0f), j (|w| - m0w), j = 0..W-1 */
  bn_real f_mean[3];     /**< last block mean specific force (m/s^2) */
  bn_real w_mean[3];     /**< last block mean rate (rad/s) */
  bn_real block_s;       /**< length of the last block (s) */
  bn_real acc_s;         /**< running block length (s) */
  uint8_t run;           /**< consecutive stationary blocks */
  uint8_t stationary;    /**< current decision */
  uint8_t mode;          /**< BN_ZUPT_AUTO / FORCE_* */
} bn_zupt;

/** Defaults for an LN-200 at a given rate: W = 0.25 s worth of samples
 *  (at least 5), sf = VRW/sqrt(dt), sw = ARW/sqrt(dt) for VRW 0.07 m/s/sqrt(h),
 *  ARW 0.07 deg/sqrt(h); tolerances 3 x (300 ug, 1 deg/h); z = 5. */
bn_zupt_cfg bn_zupt_cfg_default(bn_real rate_hz, bn_real g_mps2);

/** @return BN_OK; BN_E_ARG for a block shorter than 3 samples (the noise has W - 2 degrees of freedom) or a non-positive sigma. */
bn_status bn_zupt_init(bn_zupt *z, const bn_zupt_cfg *cfg);

/**
 * Add one compensated, unfiltered sample.
 * @return 1 when this sample completed a block (the decision and the block
 *         means were just updated), 0 otherwise; BN_E_ARG / BN_E_NANINF for a
 *         bad sample (ignored).
 */
int bn_zupt_step(bn_zupt *z, const bn_sample *s);

/** Force or release the decision (BN_ZUPT_AUTO, BN_ZUPT_FORCE_*). */
void bn_zupt_force(bn_zupt *z, uint8_t mode);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_ZUPT_H */
