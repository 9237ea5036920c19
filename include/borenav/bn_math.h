/**
 * @file bn_math.h
 * @brief 3-vectors, 3x3 matrices, unit quaternions, Euler angles and
 *        rotation vectors.
 *
 * Storage: a vector is `bn_real v[3]`; a matrix is `bn_real C[3][3]`,
 * row-major, `C[i][j]` = row i, column j (R11 = C[0][0]); a quaternion is
 * `bn_real q[4]` stored SCALAR FIRST, q = [q0, q1, q2, q3] = q0 + q1 i +
 * q2 j + q3 k, Hamilton product (i j = k).
 *
 * Rotations are named a2b: `q_b2l` maps body coordinates to local-level
 * coordinates, v_l = q_b2l * v_b * q_b2l^-1, and `C_b2l` is the matching DCM
 * R_b^l, v_l = C_b2l v_b.  Compositions: C_a2c = C_b2c C_a2b and
 * q_a2c = q_b2c * q_a2b.
 *
 * Euler angles follow ../conventions (docs/conventions.md): azimuth psi
 * (heading of body y from true North, positive East), pitch theta (about
 * body x, nose up), roll phi (about body y, right side down);
 * R_b^l = Rz(-psi) Rx(theta) Ry(phi).
 *
 * Output arguments may alias inputs unless a function says otherwise.
 *
 * C99 note: a non-const `bn_real C[3][3]` does not convert implicitly to the
 * `const bn_real C[3][3]` parameters below (C2X fixes this); pass it as
 * `(const bn_real(*)[3])C`, as src/ does.
 */
#ifndef BORENAV_BN_MATH_H
#define BORENAV_BN_MATH_H

#include "bn_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Set n bytes at p to zero (the core has no string.h).  The configuration
 * defaults and bn_nav_init start from zeroed bytes, so that the padding of
 * an instance is defined: bn_checkpoint_save copies and checksums its raw
 * bytes (valgrind reported the uninitialised padding; docs/reliability.md).
 */
void bn_zero_bytes(void *p, unsigned long n);

/* ---- 3x3 matrices (row-major) --------------------------------------------- */
void bn_m3_identity(bn_real C[3][3]);
void bn_m3_copy(bn_real out[3][3], const bn_real A[3][3]);
/** out = A B (out may alias A or B) */
void bn_m3_mul(const bn_real A[3][3], const bn_real B[3][3], bn_real out[3][3]);
/** out = A^T (out may alias A) */
void bn_m3_transpose(const bn_real A[3][3], bn_real out[3][3]);
/** skew-symmetric cross-product matrix: [v x] w = v x w */
void bn_m3_skew(const bn_real v[3], bn_real out[3][3]);

/* ---- unit quaternions (scalar first) -------------------------------------- */
void bn_q_identity(bn_real q[4]);
/** conjugate (the inverse of a unit quaternion) */
void bn_q_conj(const bn_real q[4], bn_real out[4]);
/**
 * Normalise to unit length, sign chosen so q0 >= 0.
 * @return BN_OK; BN_E_SINGULAR if |q| is zero or not finite (q untouched).
 */
bn_status bn_q_normalize(bn_real q[4]);
/** out = q * [0, v] * q^-1 : with q = q_a2b, maps v_a to v_b */
void bn_q_rotate(const bn_real q[4], const bn_real v[3], bn_real out[3]);
/**
 * Rotation-vector exponential: the quaternion of a rotation by |rv| about
 * rv/|rv|, q = [cos(|rv|/2), sin(|rv|/2) rv/|rv|]; series near zero so the
 * result is exact to rounding for any |rv| (including 0).
 */
void bn_q_from_rotvec(const bn_real rv[3], bn_real q[4]);
/**
 * Rotation-vector logarithm, the inverse of bn_q_from_rotvec: |rv| in
 * [0, pi] (q and -q give the same rotation vector).
 */
void bn_q_to_rotvec(const bn_real q[4], bn_real rv[3]);
/** DCM of q = q_a2b: C_a2b, v_b = C v_a */
void bn_q_to_dcm(const bn_real q[4], bn_real C[3][3]);
/** Quaternion of an orthonormal DCM (Shepperd's method; q0 >= 0). */
void bn_dcm_to_q(const bn_real C[3][3], bn_real q[4]);
/** Re-orthonormalise a DCM that drifted (via its quaternion). */
void bn_dcm_orthonormalize(bn_real C[3][3]);

/* ---- Euler angles (conventions.md) ---------------------------------------- */
/**
 * C_b2l = R_b^l = Rz(-psi) Rx(theta) Ry(phi) from pitch theta, roll phi,
 * azimuth psi (rad).
 */
void bn_euler_to_dcm(bn_real pitch_rad, bn_real roll_rad, bn_real azimuth_rad,
                     bn_real C_b2l[3][3]);
/**
 * pitch = asin(R32), roll = atan2(-R31, R33), azimuth = atan2(R12, R22) in
 * [0, 2 pi).  Near pitch = +-90 deg roll and azimuth are not separable:
 * there the function splits the combined angle with roll = 0 and returns
 * BN_FLAGGED.
 * @param tol_rad  distance of pitch from +-90 deg below which the result is
 *                 flagged (e.g. 1e-3 rad)
 * @return BN_OK, or BN_FLAGGED near the singularity
 */
bn_status bn_dcm_to_euler(const bn_real C_b2l[3][3], bn_real tol_rad,
                          bn_real *pitch_rad, bn_real *roll_rad,
                          bn_real *azimuth_rad);

/* ---- angles ----------------------------------------------------------------- */
/** wrap to [0, 2 pi) */
bn_real bn_wrap_2pi(bn_real a_rad);
/** wrap to [-pi, pi) */
bn_real bn_wrap_pi(bn_real a_rad);


/* ---- small vector and quaternion operations ---------------------------------
 * static inline: they sit on every per-sample path, where a call costs more
 * than the arithmetic.  Output arguments may alias inputs. */
static inline void bn_v3_set(bn_real out[3], bn_real x, bn_real y, bn_real z)
{
  out[0] = x; out[1] = y; out[2] = z;
}

static inline void bn_v3_copy(bn_real out[3], const bn_real a[3])
{
  out[0] = a[0]; out[1] = a[1]; out[2] = a[2];
}

static inline void bn_v3_add(const bn_real a[3], const bn_real b[3], bn_real out[3])
{
  out[0] = a[0] + b[0]; out[1] = a[1] + b[1]; out[2] = a[2] + b[2];
}

static inline void bn_v3_sub(const bn_real a[3], const bn_real b[3], bn_real out[3])
{
  out[0] = a[0] - b[0]; out[1] = a[1] - b[1]; out[2] = a[2] - b[2];
}

static inline void bn_v3_scale(const bn_real a[3], bn_real s, bn_real out[3])
{
  out[0] = a[0] * s; out[1] = a[1] * s; out[2] = a[2] * s;
}

/** out = a + s b */
static inline void bn_v3_axpy(const bn_real a[3], bn_real s, const bn_real b[3], bn_real out[3])
{
  out[0] = a[0] + s * b[0]; out[1] = a[1] + s * b[1]; out[2] = a[2] + s * b[2];
}

static inline bn_real bn_v3_dot(const bn_real a[3], const bn_real b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** out = a x b */
static inline void bn_v3_cross(const bn_real a[3], const bn_real b[3], bn_real out[3])
{
  bn_real x = a[1] * b[2] - a[2] * b[1];
  bn_real y = a[2] * b[0] - a[0] * b[2];
  bn_real z = a[0] * b[1] - a[1] * b[0];
  out[0] = x; out[1] = y; out[2] = z;
}

static inline bn_real bn_v3_norm(const bn_real a[3])
{
  return bn_sqrt(bn_v3_dot(a, a));
}

/** out = A v */
static inline void bn_m3_mulv(const bn_real A[3][3], const bn_real v[3], bn_real out[3])
{
  bn_real x = A[0][0] * v[0] + A[0][1] * v[1] + A[0][2] * v[2];
  bn_real y = A[1][0] * v[0] + A[1][1] * v[1] + A[1][2] * v[2];
  bn_real z = A[2][0] * v[0] + A[2][1] * v[1] + A[2][2] * v[2];
  out[0] = x; out[1] = y; out[2] = z;
}

/** out = A^T v */
static inline void bn_m3_tmulv(const bn_real A[3][3], const bn_real v[3], bn_real out[3])
{
  bn_real x = A[0][0] * v[0] + A[1][0] * v[1] + A[2][0] * v[2];
  bn_real y = A[0][1] * v[0] + A[1][1] * v[1] + A[2][1] * v[2];
  bn_real z = A[0][2] * v[0] + A[1][2] * v[1] + A[2][2] * v[2];
  out[0] = x; out[1] = y; out[2] = z;
}

/** Hamilton product out = p * q */
static inline void bn_q_mul(const bn_real p[4], const bn_real q[4], bn_real out[4])
{
  bn_real w = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
  bn_real x = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
  bn_real y = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
  bn_real z = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
  out[0] = w; out[1] = x; out[2] = y; out[3] = z;
}

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_MATH_H */
