/**
 * @file bn_flp.h
 * @brief LMS one-step forward linear predictor (FLP) of order M, one
 *        instance per sensor channel (thesis section 2.3.3, eq. 2.18-2.23;
 *        Haykin, Adaptive Filter Theory, 4th ed., ch. 3 and 5).
 *
 * @par Equations (x = u - m, the input less its mean m; see "Mean" below)
 *   x_hat(n) = sum_{k=1..M} w_k x(n-k) = w^T x(n-1)       (eq. 2.18)
 *   e(n)     = x(n) - x_hat(n)                            (eq. 2.19)
 *   w(n)     = w(n-1) + mu_n e(n) x(n-1)                  (eq. 2.22)
 * with the tap-input vector x(n-1) = [x(n-1) ... x(n-M)]^T (the thesis's
 * eq. 2.22 prints u(n); the gradient of e^2 is along the tap inputs).
 * mu_n = mu (LMS) or mu / (eps + |x(n-1)|^2) (normalised LMS, cfg.normalized).
 * The filtered output is u_hat(n) = x_hat(n) + m: the predictable part of
 * the signal; the unpredictable part e(n) (white sensor noise) is removed.
 *
 * @par Step size and stability
 * The thesis takes mu = 1/(lambda_max + lambda_min) of R = E[x(n-1) x(n-1)^T]
 * (eq. 2.23).  That bounds the mean weight error's modes (mu < 2/lambda_max)
 * but not the mean-square error: LMS is mean-square stable for roughly
 * mu < 2/(M r(0)) = 2/trace(R) (Haykin ch. 6; the sufficient bound is
 * 2/(3 trace R)).  On a channel with mean c, R = R_0 + c^2 1 1^T has
 * lambda_max ~ M c^2: for a vertical accelerometer (c = 9.8 m/s^2, M = 300)
 * that is 2.9e4, while the noise eigenvalues are ~1e-6, so the thesis's
 * mu adapts the noise modes 1e10 times slower than the mean mode.  Hence:
 *  - bn_flp_init() checks mu M P < 2 (P = cfg.input_power, the mean square
 *    of x, when the caller gives it) and returns BN_E_RANGE otherwise;
 *  - NLMS (0 < mu < 2) is stable for any input power;
 *  - the mean is removed before the filter (FIXED: a caller-given mean,
 *    e.g. the alignment window's; RUNNING: the cumulative average of the
 *    inputs seen, exponential with 1/mean_window after mean_window samples)
 *    and added back, so the DC gain is exactly 1 whatever the weights.
 *  Without mean removal (NONE, the thesis's form) the weight sum is the DC
 *  gain, sum w = M c^2/(sigma^2 + M c^2) < 1 for white noise of variance
 *  sigma^2 about c: it shrinks the Earth rate and biases gyrocompassing.
 *
 * @par Delay
 * The predictor needs M past samples: for n <= M (warm-up) it passes the
 * input through, does not adapt, and returns BN_FLAGGED (the thesis's delay
 * "equal to the number of weights").  Afterwards u_hat(n) is a causal FIR of
 * u(n-1)..u(n-M): for a stationary signal it refers to the window of the
 * last M samples (group delay (M+1)/2 samples for equal weights), so an
 * alignment from filtered samples refers to the stationary interval that
 * ends at the last sample used; replay discards the warm-up samples.
 *
 * Memory: the instance plus the caller-owned taps (M reals) and history
 * (BN_FLP_HIST_LEN(M) reals: every sample is stored twice so the tap-input
 * vector is contiguous, no modulo in the inner loop).
 */
#ifndef BORENAV_BN_FLP_H
#define BORENAV_BN_FLP_H

#include "bn_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Length of the caller-owned history buffer for order M (reals). */
#define BN_FLP_HIST_LEN(M) (2u * (unsigned)(M))
/** Length of the caller-owned tap-weight buffer for order M (reals). */
#define BN_FLP_TAPS_LEN(M) ((unsigned)(M))
/** Largest order accepted. */
#define BN_FLP_MAX_ORDER 4096u

/** How the channel mean is handled (file comment, "Mean"). */
enum {
  BN_FLP_MEAN_NONE = 0,    /**< the thesis's form: no mean removal */
  BN_FLP_MEAN_FIXED = 1,   /**< subtract cfg.mean */
  BN_FLP_MEAN_RUNNING = 2  /**< subtract the running mean (default) */
};

/** Configuration. */
typedef struct {
  uint16_t order;       /**< M, number of taps, 1..BN_FLP_MAX_ORDER */
  bn_real mu;           /**< LMS: step (1/unit^2); NLMS: 0 < mu < 2 (1) */
  uint8_t normalized;   /**< 1: normalised LMS (default 1) */
  bn_real nlms_eps;     /**< NLMS regulariser (unit^2), >= 0, guards |x|^2 = 0 */
  uint8_t mean_mode;    /**< BN_FLP_MEAN_* (default RUNNING) */
  bn_real mean;         /**< FIXED: the mean to remove (unit) */
  uint32_t mean_window; /**< RUNNING: samples of cumulative averaging (default 3600) */
  bn_real input_power;  /**< LMS only: mean square of x (unit^2) for the stability
                             check mu M P < 2; 0 = not checked */
} bn_flp_cfg;

/** One channel; w and hist are caller-owned. */
typedef struct {
  bn_flp_cfg cfg;
  bn_real *w;       /**< taps w_1..w_M (BN_FLP_TAPS_LEN(M)) */
  bn_real *hist;    /**< doubled history (BN_FLP_HIST_LEN(M)); hist[head + k - 1] = x(n-k) */
  bn_real mean;     /**< current mean estimate m (unit) */
  bn_real power;    /**< |x(n-1)|^2, kept incrementally, refreshed every M steps */
  uint32_t n;       /**< samples seen */
  uint16_t head;    /**< index of the newest sample in hist */
  uint16_t since_refresh; /**< steps since power was recomputed */
} bn_flp;

/** Defaults for order M: NLMS with mu = 0.05, eps = 0, running mean over
 *  3600 samples. */
bn_flp_cfg bn_flp_cfg_default(uint16_t order);

/**
 * Initialise: taps and history set to zero.
 * @param w     caller-owned, BN_FLP_TAPS_LEN(order) reals
 * @param hist  caller-owned, BN_FLP_HIST_LEN(order) reals
 * @return BN_OK; BN_E_ARG for NULL, order 0 or > BN_FLP_MAX_ORDER, an
 *         unknown mean mode, mu <= 0, NLMS mu >= 2 or eps < 0;
 *         BN_E_NANINF for non-finite configuration; BN_E_RANGE for LMS with
 *         input_power > 0 and mu order input_power >= 2 (unstable).
 */
bn_status bn_flp_init(bn_flp *f, const bn_flp_cfg *cfg, bn_real *w, bn_real *hist);

/**
 * One sample (equations in the file comment).
 * @param u      [in]  input sample (unit of the channel)
 * @param u_hat  [out] filtered output u_hat(n) (may be NULL)
 * @param err    [out] prediction error e(n) (may be NULL)
 * @return BN_OK; BN_FLAGGED during the M-sample warm-up (u_hat = u,
 *         e = 0); BN_E_ARG for NULL f; BN_E_NANINF for non-finite u (state
 *         unchanged); BN_E_STATE if the weights diverged (they are reset to
 *         zero, u_hat = u).
 */
bn_status bn_flp_step(bn_flp *f, bn_real u, bn_real *u_hat, bn_real *err);

/** Sum of the taps, the DC gain of the predictor on x (1). */
bn_real bn_flp_weight_sum(const bn_flp *f);

/**
 * The LMS stability check used by init: BN_OK when 0 < mu and
 * mu order power < 2 (mean-square bound 2/trace R); BN_E_RANGE otherwise.
 */
bn_status bn_flp_check_mu(bn_real mu, uint16_t order, bn_real power);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_FLP_H */
