/**
 * @file bn_lpf.h
 * @brief The thesis's adaptive noise canceller with reference input 1, used
 *        as a first-order low-pass (section 2.5.4, Fig. 2.11 b; results in
 *        3.3.1): one LMS weight.
 *
 * @par Recursion (thesis 2.5.4; Widrow and Stearns, Adaptive Signal
 *      Processing, 1985, ch. 12, the single-weight canceller with a DC
 *      reference)
 *   e(n) = u(n) - w(n-1)          (error: the high-pass output)
 *   w(n) = w(n-1) + mu e(n)       (weight: the low-pass output)
 * i.e. w(n) = (1 - mu) w(n-1) + mu u(n), H_lp(z) = mu / (1 - (1-mu) z^-1),
 * and e(n) = u(n) - w(n-1).
 *
 * @par Cut-off to step size, exact
 * With theta_c = omega_c dt and k = 1 - cos(theta_c), the -3 dB condition
 * |H_lp(e^{j theta_c})|^2 = mu^2 / (1 - 2(1-mu) cos theta_c + (1-mu)^2) = 1/2
 * is the quadratic mu^2 + 2k mu - 2k = 0, whose positive root is
 *   mu = sqrt(k^2 + 2k) - k.
 * For small theta_c, k = theta_c^2/2 - ..., so mu = theta_c - theta_c^2/2
 * + O(theta_c^3): the thesis's mu ~ omega_c T is the first-order term.  At
 * the thesis's 0.02 rad/s and 1 Hz the two differ by 1 %; at 400 Hz by
 * 2.5e-5 relative.  omega_c dt must be below pi (the Nyquist frequency).
 *
 * @par Step response, time constant
 * For a unit step from rest (w(0) = 0) w(n) = 1 - (1-mu)^n: it reaches
 * 1 - 1/e = 63.2 % after tau = -dt / ln(1 - mu) seconds (the discrete time
 * constant).  With the exact mu above,
 *   tau = (1/omega_c) (1 + (omega_c dt)^2 / 12 + O((omega_c dt)^4)):
 * the continuous RC filter's time constant 1/omega_c, plus 3.3e-5 relative
 * at the thesis's 0.02 rad/s and 1 Hz (tested).
 *
 * The filter acts on body-frame signals: valid only while the tool does not
 * rotate fast (a rotating string would average the cross-axial gravity and
 * Earth rate away).  The stationary detector must see the unfiltered signal.
 */
#ifndef BORENAV_BN_LPF_H
#define BORENAV_BN_LPF_H

#include "bn_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Configuration. */
typedef struct {
  bn_real omega_c_rps; /**< -3 dB cut-off (rad/s), > 0, omega_c dt < pi (thesis: 0.02) */
  bn_real dt_s;        /**< nominal sample interval (s), > 0 */
  uint8_t start_at_first; /**< 1: w(0) = the first input (no start-up transient);
                               0: w(0) = 0 as in the thesis (default 1) */
} bn_lpf_cfg;

/** One channel. */
typedef struct {
  bn_real mu;     /**< step size from bn_lpf_mu() */
  bn_real w;      /**< the weight: current low-pass output */
  uint8_t start_at_first;
  uint8_t started;
} bn_lpf;

/** Six channels: the rates and specific forces of a bn_sample. */
typedef struct {
  bn_lpf ch[6];   /**< 0..2 gyro x,y,z; 3..5 accelerometer x,y,z */
} bn_lpf_imu;

/** Defaults: omega_c = 0.02 rad/s (thesis 3.3.1), dt = 1 s, start_at_first = 1. */
bn_lpf_cfg bn_lpf_cfg_default(void);

/**
 * The exact step size for a -3 dB cut-off omega_c at sample interval dt:
 * mu = sqrt(k^2 + 2k) - k, k = 1 - cos(omega_c dt) (derivation in the file
 * comment).  k is computed as 2 sin^2(omega_c dt / 2) (no cancellation).
 * @return mu in (0, 1), or 0 for invalid input (omega_c <= 0, dt <= 0,
 *         omega_c dt >= pi, non-finite)
 */
bn_real bn_lpf_mu(bn_real omega_c_rps, bn_real dt_s);

/**
 * Initialise one channel.
 * @return BN_OK; BN_E_ARG for NULL or a cut-off outside (0, pi/dt);
 *         BN_E_NANINF for non-finite configuration.
 */
bn_status bn_lpf_init(bn_lpf *f, const bn_lpf_cfg *cfg);

/**
 * One sample: e = u - w(n-1), w(n) = w(n-1) + mu e (file comment).
 * @param f   [in,out] channel
 * @param u   [in]  input sample (any unit)
 * @param lo  [out] low-pass output w(n) (may be NULL)
 * @param hi  [out] high-pass output e(n) (may be NULL)
 * @return BN_OK; BN_E_ARG for NULL f; BN_E_NANINF for non-finite u (state
 *         unchanged).
 */
bn_status bn_lpf_step(bn_lpf *f, bn_real u, bn_real *lo, bn_real *hi);

/** Initialise six channels with the same configuration (bn_lpf_init codes). */
bn_status bn_lpf_imu_init(bn_lpf_imu *f, const bn_lpf_cfg *cfg);

/**
 * Low-pass a sample: the rates dtheta/dt and dv/dt are filtered (so a
 * varying dt keeps the DC gain 1), the output increments are the filtered
 * rates times dt.  mu is the one set at init for the nominal dt.
 * @param out  [out] filtered sample; may alias in
 * @return BN_OK; BN_E_ARG for NULL or dt <= 0; BN_E_NANINF for a non-finite
 *         input (state and out unchanged).
 */
bn_status bn_lpf_imu_step(bn_lpf_imu *f, const bn_sample *in, bn_sample *out);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_LPF_H */
