/**
 * @file bn_align.h
 * @brief Stationary coarse alignment (leveling and gyrocompassing) in any
 *        orientation, its expected accuracy from the sensor specifications,
 *        and two-position (indexed) alignment.
 *
 * @par Single position (analytic / TRIAD construction; Titterton & Weston,
 *      Strapdown Inertial Navigation Technology, 2nd ed., sec. 10.2; Groves,
 *      Principles of GNSS, Inertial and Multisensor Navigation, 2nd ed.,
 *      sec. 5.6)
 * At rest in ENU the accelerometers sense f_l = [0, 0, g] (up) and the gyros
 * w_l = We [0, cos lat, sin lat].  Since w_l x f_l = We g cos(lat) [1, 0, 0]
 * points East, in body axes, from the mean readings f_b and w_b:
 *   u_b = f_b / |f_b|                      (Up)
 *   e_b = (w_b x f_b) / |w_b x f_b|        (East)
 *   n_b = u_b x e_b                        (North)
 *   C_b2l = [e_b^T; n_b^T; u_b^T]          (rows; v_l = C_b2l v_b)
 * Gravity is used exactly and the Earth rate only through its component
 * perpendicular to gravity, so the result is orthonormal by construction
 * and valid for any attitude, including pitch +-90 deg.  For a level IMU
 * (f_b = [0, 0, g]) it reduces to the thesis's eq. 2.15-2.17:
 * pitch = atan(fy / sqrt(fx^2 + fz^2)), roll = atan2(-fx, fz),
 * azimuth = atan2(-wx, wy) (conventions.md).
 *
 * @par Accuracy (1 sigma, small errors; Titterton & Weston sec. 10.2.2)
 * Over an averaging time T, with accelerometer bias b_a (m/s^2), velocity
 * random walk VRW (m/s/sqrt(s)), gyro bias b_g (rad/s), angle random walk
 * ARW (rad/sqrt(s)):
 *   tilt    = sqrt(b_a^2 + VRW^2 / T) / g           (each horizontal axis)
 *   azimuth = sqrt((b_g^2 + ARW^2 / T) / (We cos lat)^2 + (tilt tan lat)^2)
 * The second azimuth term is the vertical Earth rate We sin lat leaking into
 * the horizontal through the tilt error (1.2 deg of azimuth per deg of tilt
 * at 51 deg N).  Biases here are the residuals after calibration.
 *
 * @par Two positions (indexed alignment)
 * Stationary at toolface positions 1 and 2, the tool turned by beta about
 * its axis a_b (unit, body coordinates) in between: with R = Rot(a_b, beta)
 * (v_b1 = R v_b2) the true readings satisfy W_b1 = R W_b2.  The readings
 * w_k = W_bk + b_g give
 *   w_1 - R w_2 = (I - R) b_g,
 * which determines the cross-axial bias b_perp = (I - a a^T) b_g exactly
 * (I - R is invertible on the plane normal to a for beta != 0; for
 * beta = pi, b_perp = (w_1 - R w_2)/2).  The accelerometer bias is treated
 * the same way.  Position 1 is aligned from w_1 - b_perp, f_1 - b_a,perp;
 * position 2's attitude is C_b2l,1 R.  Only the axial biases remain: for a
 * near-vertical tool the axial gyro sees the vertical Earth rate only, so
 * the azimuth loses its first-order gyro-bias error.
 */
#ifndef BORENAV_BN_ALIGN_H
#define BORENAV_BN_ALIGN_H

#include "bn_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Sensor specifications for the accuracy prediction (1 sigma, SI). */
typedef struct {
  bn_real accel_bias_mps2; /**< residual accelerometer bias (m/s^2) */
  bn_real vrw_mps_rs;      /**< velocity random walk (m/s/sqrt(s)) */
  bn_real gyro_bias_rps;   /**< residual gyro bias (rad/s) */
  bn_real arw_rad_rs;      /**< angle random walk (rad/sqrt(s)) */
} bn_align_spec;

/** Predicted 1-sigma alignment errors. */
typedef struct {
  bn_real tilt_rad;     /**< each horizontal tilt axis (rad) */
  bn_real azimuth_rad;  /**< azimuth (rad) */
} bn_align_accuracy;

/**
 * Single-position coarse alignment from mean readings (file comment).
 * @param f_b       [in]  mean specific force (m/s^2), |f_b| > 0.5 m/s^2
 * @param w_b       [in]  mean angular rate w_ib_b (rad/s)
 * @param C_b2l     [out] body-to-ENU DCM
 * @return BN_OK; BN_E_ARG for NULL; BN_E_NANINF for non-finite input;
 *         BN_E_SINGULAR when |f_b| < 0.5 m/s^2 (not at rest in gravity) or
 *         the Earth rate perpendicular to gravity is below 1e-3 of |w_b|
 *         or zero (at a pole, or no usable gyro signal).
 */
bn_status bn_align_coarse(const bn_real f_b[3], const bn_real w_b[3], bn_real C_b2l[3][3]);

/**
 * Expected 1-sigma accuracy (file comment, "Accuracy").
 * @param spec     [in] sensor specifications
 * @param T_s      averaging time (s), > 0
 * @param lat_rad  latitude (rad), |lat| < 89 deg
 * @param g_mps2   local gravity (m/s^2), > 0
 * @param we_rps   Earth rate (rad/s), > 0
 * @return BN_OK; BN_E_ARG for NULL or out-of-range arguments.
 */
bn_status bn_align_predict(const bn_align_spec *spec, bn_real T_s, bn_real lat_rad,
                           bn_real g_mps2, bn_real we_rps, bn_align_accuracy *out);

/**
 * Two-position (indexed) alignment (file comment, "Two positions").
 * @param f1_b, w1_b  [in] mean readings at position 1 (m/s^2, rad/s)
 * @param f2_b, w2_b  [in] mean readings at position 2
 * @param a_b         [in] tool axis in body coordinates (normalised here)
 * @param beta_rad    rotation from position 1 to 2 about a_b (rad), right-
 *                    handed, |sin(beta/2)| > 0.1 (nominally pi)
 * @param C1_b2l      [out] attitude at position 1
 * @param C2_b2l      [out] attitude at position 2 (may be NULL)
 * @param bg_perp_b   [out] estimated cross-axial gyro bias in position-1
 *                    body axes (rad/s) (may be NULL)
 * @param ba_perp_b   [out] estimated cross-axial accelerometer bias (m/s^2)
 *                    (may be NULL)
 * @return BN_OK; BN_E_ARG for NULL or |sin(beta/2)| <= 0.1; BN_E_NANINF;
 *         BN_E_SINGULAR for a zero axis or as bn_align_coarse().
 */
bn_status bn_align_two_position(const bn_real f1_b[3], const bn_real w1_b[3],
                                const bn_real f2_b[3], const bn_real w2_b[3],
                                const bn_real a_b[3], bn_real beta_rad,
                                bn_real C1_b2l[3][3], bn_real C2_b2l[3][3],
                                bn_real bg_perp_b[3], bn_real ba_perp_b[3]);

/** Rotation matrix by angle beta about unit axis a (Rodrigues):
 *  R = cos(b) I + sin(b) [a x] + (1 - cos b) a a^T. */
void bn_align_axis_rotation(const bn_real a[3], bn_real beta_rad, bn_real R[3][3]);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_ALIGN_H */
