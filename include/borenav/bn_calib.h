/**
 * @file bn_calib.h
 * @brief Sensor compensation: accelerometer bias, scale factor and axis
 *        misalignment; gyro bias, optionally scale factor and misalignment.
 *
 * @par Sensor model (thesis eq. 2.4-2.6 and 2.11, extended by the
 *      off-diagonal misalignment terms of the multi-position calibration)
 *   l_a = (I + S_a) f_b + b_a,     l_w = (I + S_g) w_ib_b + b_g,
 * l = what the sensor reads, f_b and w_ib_b = the true specific force and
 * rate in the body (IMU case) frame.  The diagonal of S is the scale-factor
 * error s_k of eq. 2.5 (dimensionless, 0 = perfect); S_ij (i != j) is the
 * sensitivity of sensor i to the input along body axis j (misalignment, rad
 * for small angles).  S_a = S_g = 0 and b_g = d is the thesis's model.
 *
 * @par Compensation (the inverse of the model)
 *   f_b = (I + S_a)^-1 (l_a - b_a),   w_ib_b = (I + S_g)^-1 (l_w - b_g).
 * On a bn_sample (increments over dt): dv_b = K_a (dv_meas - b_a dt),
 * dtheta_b = K_g (dtheta_meas - b_g dt), K = (I + S)^-1 computed once by
 * bn_calib_init().  Exact for interval averages (the model is linear).
 *
 * bn_calib_params is what `borenav calibrate` writes and
 * `borenav replay --calibration FILE` reads (docs/formats.md).
 */
#ifndef BORENAV_BN_CALIB_H
#define BORENAV_BN_CALIB_H

#include "bn_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Calibration parameters (the model above); all zero = no compensation. */
typedef struct {
  bn_real accel_bias_mps2[3]; /**< b_a (m/s^2) */
  bn_real accel_sm[3][3];     /**< S_a: scale factors on the diagonal, misalignment off it (1) */
  bn_real gyro_bias_rps[3];   /**< b_g (rad/s) */
  bn_real gyro_sm[3][3];      /**< S_g (1); zero when only the gyro bias is calibrated */
} bn_calib_params;

/** A compensation instance: the parameters and the inverted matrices. */
typedef struct {
  bn_calib_params p;   /**< copy of the parameters */
  bn_real K_a[3][3];   /**< (I + S_a)^-1 */
  bn_real K_g[3][3];   /**< (I + S_g)^-1 */
} bn_calib;

/** All-zero parameters: bn_calib_apply() then copies its input. */
bn_calib_params bn_calib_params_zero(void);

/**
 * Validate the parameters and invert I + S_a and I + S_g.
 * @param c  [out] instance
 * @param p  [in]  parameters
 * @return BN_OK; BN_E_ARG for NULL; BN_E_NANINF for a non-finite parameter;
 *         BN_E_RANGE when an element of S_a or S_g exceeds 0.5 in magnitude
 *         (not a small error: a wrong file or a wrong axis order);
 *         BN_E_SINGULAR when |det(I + S)| < 1e-3.
 */
bn_status bn_calib_init(bn_calib *c, const bn_calib_params *p);

/**
 * Compensate one sample: dv_b = K_a (dv - b_a dt), dtheta_b = K_g (dtheta -
 * b_g dt) (model in the file comment; thesis eq. 2.4 and 2.11 inverted).
 * @param c    [in]  instance from bn_calib_init()
 * @param in   [in]  raw sample (increments over in->dt_s)
 * @param out  [out] compensated sample, same dt; may alias in
 * @return BN_OK; BN_E_ARG for NULL or dt <= 0 (out untouched); BN_E_NANINF
 *         for a non-finite input (out untouched).
 */
bn_status bn_calib_apply(const bn_calib *c, const bn_sample *in, bn_sample *out);

/**
 * Compensate averaged rates and specific forces (the inverse model on
 * rad/s and m/s^2 directly); used on window means.  Arguments may alias.
 * @return BN_OK; BN_E_ARG for NULL.
 */
bn_status bn_calib_apply_rates(const bn_calib *c, const bn_real w_meas_rps[3],
                               const bn_real f_meas_mps2[3], bn_real w_rps[3],
                               bn_real f_mps2[3]);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_CALIB_H */
