/* bn_math: vectors, matrices, quaternions, Euler angles (see bn_math.h). */
#include "borenav/bn_math.h"

void bn_zero_bytes(void *p, unsigned long n)
{
  unsigned char *b = (unsigned char *)p;
  while (n--) *b++ = 0;
}










void bn_m3_identity(bn_real C[3][3])
{
  int i, j;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) C[i][j] = (i == j) ? BN_R(1.0) : BN_R(0.0);
}

void bn_m3_copy(bn_real out[3][3], const bn_real A[3][3])
{
  int i, j;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) out[i][j] = A[i][j];
}

void bn_m3_mul(const bn_real A[3][3], const bn_real B[3][3], bn_real out[3][3])
{
  bn_real t[3][3];
  int i, j;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      t[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
  bn_m3_copy(out, (const bn_real(*)[3])t);
}

void bn_m3_transpose(const bn_real A[3][3], bn_real out[3][3])
{
  bn_real t[3][3];
  int i, j;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) t[i][j] = A[j][i];
  bn_m3_copy(out, (const bn_real(*)[3])t);
}



void bn_m3_skew(const bn_real v[3], bn_real out[3][3])
{
  out[0][0] = BN_R(0.0); out[0][1] = -v[2];     out[0][2] = v[1];
  out[1][0] = v[2];      out[1][1] = BN_R(0.0); out[1][2] = -v[0];
  out[2][0] = -v[1];     out[2][1] = v[0];      out[2][2] = BN_R(0.0);
}

void bn_q_identity(bn_real q[4])
{
  q[0] = BN_R(1.0); q[1] = BN_R(0.0); q[2] = BN_R(0.0); q[3] = BN_R(0.0);
}


void bn_q_conj(const bn_real q[4], bn_real out[4])
{
  out[0] = q[0]; out[1] = -q[1]; out[2] = -q[2]; out[3] = -q[3];
}

bn_status bn_q_normalize(bn_real q[4])
{
  bn_real n = bn_sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  bn_real s;
  int i;
  if (!(n > BN_R(0.0)) || !bn_isfinite(n)) return BN_E_SINGULAR;
  s = (q[0] < BN_R(0.0)) ? -BN_R(1.0) / n : BN_R(1.0) / n;
  for (i = 0; i < 4; ++i) q[i] *= s;
  return BN_OK;
}

void bn_q_rotate(const bn_real q[4], const bn_real v[3], bn_real out[3])
{
  /* v' = v + 2 q0 (u x v) + 2 u x (u x v), u = vector part */
  bn_real u[3], t[3], t2[3];
  u[0] = q[1]; u[1] = q[2]; u[2] = q[3];
  bn_v3_cross(u, v, t);
  bn_v3_scale(t, BN_R(2.0), t);
  bn_v3_cross(u, t, t2);
  out[0] = v[0] + q[0] * t[0] + t2[0];
  out[1] = v[1] + q[0] * t[1] + t2[1];
  out[2] = v[2] + q[0] * t[2] + t2[2];
}

void bn_q_from_rotvec(const bn_real rv[3], bn_real q[4])
{
  bn_real a2 = bn_v3_dot(rv, rv);
  bn_real c, s; /* s = sin(a/2)/a */
  if (a2 < BN_R(2.5e-3)) { /* a < 0.05; the square root only where needed */
    /* Taylor series to a^6: the first omitted terms, a^8/10321920 and
     * a^8/185794560, are below 4e-17 relative for a < 0.05 (a 400 Hz
     * sample at 1000 deg/s is 0.044 rad), and cheaper than sin and cos.
     * Horner form: no a^4 or a^6 is formed.  Written as a sum of powers it
     * underflowed in float: the per-step Earth-rate turn (a ~ 2e-7 rad at
     * 400 Hz) gives a^6 ~ 4e-41, a subnormal, which x86 handles in
     * microcode; that made the float bn_mech_step slower than the double
     * one (docs/benchmarks.md). */
    c = BN_R(1.0) - a2 * (BN_R(1.0) / BN_R(8.0) -
                          a2 * (BN_R(1.0) / BN_R(384.0) - a2 * (BN_R(1.0) / BN_R(46080.0))));
    s = BN_R(0.5) - a2 * (BN_R(1.0) / BN_R(48.0) -
                          a2 * (BN_R(1.0) / BN_R(3840.0) - a2 * (BN_R(1.0) / BN_R(645120.0))));
  } else {
    bn_real a = bn_sqrt(a2);
    c = bn_cos(BN_R(0.5) * a);
    s = bn_sin(BN_R(0.5) * a) / a;
  }
  q[0] = c; q[1] = s * rv[0]; q[2] = s * rv[1]; q[3] = s * rv[2];
}

void bn_q_to_rotvec(const bn_real q[4], bn_real rv[3])
{
  bn_real w = q[0], x = q[1], y = q[2], z = q[3];
  bn_real vn, ang, k;
  if (w < BN_R(0.0)) { w = -w; x = -x; y = -y; z = -z; }
  vn = bn_sqrt(x * x + y * y + z * z);
  ang = BN_R(2.0) * bn_atan2(vn, w); /* in [0, pi] */
  if (vn < BN_R(1e-6)) {
    /* 2 atan(vn/w)/vn ~ (2/w)(1 - vn^2/(3 w^2)) */
    k = (BN_R(2.0) / w) * (BN_R(1.0) - vn * vn / (BN_R(3.0) * w * w));
  } else {
    k = ang / vn;
  }
  rv[0] = k * x; rv[1] = k * y; rv[2] = k * z;
}

void bn_q_to_dcm(const bn_real q[4], bn_real C[3][3])
{
  bn_real w = q[0], x = q[1], y = q[2], z = q[3];
  C[0][0] = w * w + x * x - y * y - z * z;
  C[0][1] = BN_R(2.0) * (x * y - w * z);
  C[0][2] = BN_R(2.0) * (x * z + w * y);
  C[1][0] = BN_R(2.0) * (x * y + w * z);
  C[1][1] = w * w - x * x + y * y - z * z;
  C[1][2] = BN_R(2.0) * (y * z - w * x);
  C[2][0] = BN_R(2.0) * (x * z - w * y);
  C[2][1] = BN_R(2.0) * (y * z + w * x);
  C[2][2] = w * w - x * x - y * y + z * z;
}

void bn_dcm_to_q(const bn_real C[3][3], bn_real q[4])
{
  /* Shepperd: pick the largest of 4 q_i^2 to avoid cancellation. */
  bn_real tr = C[0][0] + C[1][1] + C[2][2];
  bn_real d[4];
  bn_real s;
  int i, imax = 0;
  d[0] = BN_R(1.0) + tr;
  d[1] = BN_R(1.0) + C[0][0] - C[1][1] - C[2][2];
  d[2] = BN_R(1.0) - C[0][0] + C[1][1] - C[2][2];
  d[3] = BN_R(1.0) - C[0][0] - C[1][1] + C[2][2];
  for (i = 1; i < 4; ++i)
    if (d[i] > d[imax]) imax = i;
  s = BN_R(0.5) * bn_sqrt(d[imax]); /* = |q_imax| */
  switch (imax) {
  case 0:
    q[0] = s;
    q[1] = (C[2][1] - C[1][2]) / (BN_R(4.0) * s);
    q[2] = (C[0][2] - C[2][0]) / (BN_R(4.0) * s);
    q[3] = (C[1][0] - C[0][1]) / (BN_R(4.0) * s);
    break;
  case 1:
    q[1] = s;
    q[0] = (C[2][1] - C[1][2]) / (BN_R(4.0) * s);
    q[2] = (C[0][1] + C[1][0]) / (BN_R(4.0) * s);
    q[3] = (C[0][2] + C[2][0]) / (BN_R(4.0) * s);
    break;
  case 2:
    q[2] = s;
    q[0] = (C[0][2] - C[2][0]) / (BN_R(4.0) * s);
    q[1] = (C[0][1] + C[1][0]) / (BN_R(4.0) * s);
    q[3] = (C[1][2] + C[2][1]) / (BN_R(4.0) * s);
    break;
  default:
    q[3] = s;
    q[0] = (C[1][0] - C[0][1]) / (BN_R(4.0) * s);
    q[1] = (C[0][2] + C[2][0]) / (BN_R(4.0) * s);
    q[2] = (C[1][2] + C[2][1]) / (BN_R(4.0) * s);
    break;
  }
  (void)bn_q_normalize(q);
}

void bn_dcm_orthonormalize(bn_real C[3][3])
{
  bn_real q[4];
  bn_dcm_to_q((const bn_real(*)[3])C, q);
  bn_q_to_dcm(q, C);
}

void bn_euler_to_dcm(bn_real pitch_rad, bn_real roll_rad, bn_real azimuth_rad,
                     bn_real C[3][3])
{
  bn_real sth = bn_sin(pitch_rad), cth = bn_cos(pitch_rad);
  bn_real sph = bn_sin(roll_rad), cph = bn_cos(roll_rad);
  bn_real sps = bn_sin(azimuth_rad), cps = bn_cos(azimuth_rad);
  /* R_b^l = Rz(-psi) Rx(theta) Ry(phi), written out as in conventions.md */
  C[0][0] = cps * cph + sps * sth * sph;
  C[0][1] = sps * cth;
  C[0][2] = cps * sph - sps * sth * cph;
  C[1][0] = -sps * cph + cps * sth * sph;
  C[1][1] = cps * cth;
  C[1][2] = -sps * sph - cps * sth * cph;
  C[2][0] = -cth * sph;
  C[2][1] = sth;
  C[2][2] = cth * cph;
}

bn_status bn_dcm_to_euler(const bn_real C[3][3], bn_real tol_rad, bn_real *pitch_rad,
                          bn_real *roll_rad, bn_real *azimuth_rad)
{
  bn_real s = C[2][1];
  bn_real c = bn_sqrt(C[2][0] * C[2][0] + C[2][2] * C[2][2]); /* cos(pitch) >= 0 */
  bn_real pitch = bn_atan2(s, c); /* better conditioned than asin near +-90 */
  if (c < bn_sin(tol_rad)) {
    /* gimbal lock: only azimuth - roll (pitch +90) or azimuth + roll
     * (pitch -90) is defined; report roll = 0 and that combined angle. */
    *pitch_rad = pitch;
    *roll_rad = BN_R(0.0);
    *azimuth_rad = bn_wrap_2pi(bn_atan2(-C[1][0], C[0][0]));
    return BN_FLAGGED;
  }
  *pitch_rad = pitch;
  *roll_rad = bn_atan2(-C[2][0], C[2][2]);
  *azimuth_rad = bn_wrap_2pi(bn_atan2(C[0][1], C[1][1]));
  return BN_OK;
}

bn_real bn_wrap_2pi(bn_real a)
{
  bn_real r = bn_fmod(a, BN_TWO_PI);
  if (r < BN_R(0.0)) r += BN_TWO_PI;
  if (r >= BN_TWO_PI) r -= BN_TWO_PI; /* r = -tiny + 2 pi rounds to 2 pi */
  return r;
}

bn_real bn_wrap_pi(bn_real a)
{
  bn_real r = bn_wrap_2pi(a + BN_PI) - BN_PI;
  return r;
}
