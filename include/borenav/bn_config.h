/**
 * @file bn_config.h
 * @brief The real type, literals, math wrappers, status codes and the
 *        per-sample input shared by every borenav module.
 *
 * One compile-time switch selects the real type: define BORENAV_REAL_FLOAT
 * (CMake option of the same name; it is a PUBLIC definition of the target,
 * so users see the same type) for `bn_real` = float, otherwise double.
 * Literals go through BN_R() and math calls through bn_sqrt() etc. so the
 * float build stays free of double promotion.
 */
#ifndef BORENAV_BN_CONFIG_H
#define BORENAV_BN_CONFIG_H

#include <math.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifdef BORENAV_REAL_FLOAT
typedef float bn_real;
#define BN_R(x) (x##f)
#define BN_REAL_IS_FLOAT 1
#define BN_EPS 1.1920929e-07f /* FLT_EPSILON */
#define bn_sqrt  sqrtf
#define bn_sin   sinf
#define bn_cos   cosf
#define bn_tan   tanf
#define bn_asin  asinf
#define bn_acos  acosf
#define bn_atan  atanf
#define bn_atan2 atan2f
#define bn_fabs  fabsf
#define bn_exp   expf
#define bn_log   logf
#define bn_floor floorf
#define bn_fmod  fmodf
#else
typedef double bn_real;
#define BN_R(x) (x)
#define BN_REAL_IS_FLOAT 0
#define BN_EPS 2.220446049250313e-16 /* DBL_EPSILON */
#define bn_sqrt  sqrt
#define bn_sin   sin
#define bn_cos   cos
#define bn_tan   tan
#define bn_asin  asin
#define bn_acos  acos
#define bn_atan  atan
#define bn_atan2 atan2
#define bn_fabs  fabs
#define bn_exp   exp
#define bn_log   log
#define bn_floor floor
#define bn_fmod  fmod
#endif

#define BN_PI     BN_R(3.14159265358979323846)
#define BN_TWO_PI BN_R(6.28318530717958647692)
#define BN_DEG    (BN_PI / BN_R(180.0)) /**< radians per degree */

/** 1 when x is neither NaN nor infinite (C99 isfinite on bn_real). */
#define bn_isfinite(x) (isfinite(x))

/**
 * Status codes, zlib style: zero is success, positive values are
 * information, negative values are errors.  Every function documents the
 * codes it can return.
 */
typedef enum {
  BN_OK = 0,             /**< success */
  BN_REJECTED = 1,       /**< a measurement failed its gate (information) */
  BN_FLAGGED = 2,        /**< result produced but flagged (e.g. near a singularity) */
  BN_E_ARG = -1,         /**< invalid argument (NULL, out of range, dt <= 0) */
  BN_E_NANINF = -2,      /**< a NaN or infinite input */
  BN_E_SINGULAR = -3,    /**< singular geometry or matrix */
  BN_E_NOT_ALIGNED = -4, /**< needs an initial attitude first */
  BN_E_RANGE = -5,       /**< input beyond the sensor's or model's range */
  BN_E_STATE = -6        /**< internal state not finite or not consistent */
} bn_status;

/**
 * One IMU sample, as the sensor driver or a log reader delivers it: the
 * angular and velocity increments over the sample interval, and its length.
 * A rate log (rad/s, m/s^2 averaged over the interval) becomes increments
 * by multiplying with dt (exact for interval averages).
 */
typedef struct {
  bn_real dt_s;        /**< length of the sample interval (s), > 0 */
  bn_real dtheta_b[3]; /**< angular increment, integral of w_ib_b over dt (rad) */
  bn_real dv_b[3];     /**< velocity increment, integral of f_b over dt (m/s) */
} bn_sample;

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_CONFIG_H */
