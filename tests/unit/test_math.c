/*
 * test_math.c: bn_math against oracles it did not compute.
 *
 *  - the body-to-local DCM R_b^l of docs/conventions.md, written out here
 *    from the text, and the product of the three elementary rotations
 *    Rz(-psi) Rx(theta) Ry(phi) computed here in double;
 *  - a quaternion built here from the three elementary half-angle
 *    quaternions with a Hamilton product written out here;
 *  - Rodrigues' closed form for the rotation-vector exponential;
 *  - hand-computed literals (a 90 deg turn, a 90 deg azimuth);
 *  - the stationary readings and the leveling / gyrocompassing formulas of
 *    docs/conventions.md.
 *
 * Every oracle is computed in double from the bn_real value actually passed
 * to the library, so the float build is judged on its arithmetic, not on the
 * rounding of its inputs.  Grids report their largest error in one check.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_math.h"
#include "check.h"

#define RL(x) ((bn_real)(x))
static double D(bn_real x) { return (double)x; }

static const double PI = 3.14159265358979323846;
static const double DEG = 3.14159265358979323846 / 180.0;

/*
 * Tolerances.  An element of a DCM or quaternion is a short sum of products
 * of O(1) sines and cosines: each operation rounds by eps/2, a few tens of
 * them stay below 20 eps.  Measured maxima (this file, both builds) are
 * printed by the checks; the bounds below sit a little above them.
 *   double: eps = 2.2e-16 -> 4e-15 (measured <= 1.4e-15);
 *   float:  eps = 1.2e-7  -> 1.5e-6 (measured <= 7.2e-7).
 * Angles from atan2 of such elements: 1e-14 / 4e-6 rad (measured <= 4.5e-16
 * / 5.9e-7 rad).
 */
#if BN_REAL_IS_FLOAT
#define TOL_ELEM 1.5e-6 /* DCM / quaternion elements, O(1) */
#define TOL_ANG 4e-6    /* an angle recovered by atan2 from O(1) elements (rad) */
#else
#define TOL_ELEM 4e-15
#define TOL_ANG 1e-14
#endif
#define EPS_R ((double)BN_EPS)

/* ---- oracles, double, written from docs/conventions.md -------------------- */

/* R_b^l as printed in conventions.md */
static void conv_dcm(double th, double ph, double ps, double C[3][3])
{
  double sth = sin(th), cth = cos(th), sph = sin(ph), cph = cos(ph);
  double sps = sin(ps), cps = cos(ps);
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

static void dmul(double A[3][3], double B[3][3], double out[3][3])
{
  int i, j;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) out[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
}

/* Rz(-psi) Rx(theta) Ry(phi) from the elementary right-handed rotations */
static void elem_dcm(double th, double ph, double ps, double C[3][3])
{
  double Rz[3][3] = {{0}}, Rx[3][3] = {{0}}, Ry[3][3] = {{0}}, T[3][3];
  double a = -ps;
  Rz[0][0] = cos(a); Rz[0][1] = -sin(a); Rz[1][0] = sin(a); Rz[1][1] = cos(a); Rz[2][2] = 1.0;
  Rx[0][0] = 1.0; Rx[1][1] = cos(th); Rx[1][2] = -sin(th); Rx[2][1] = sin(th); Rx[2][2] = cos(th);
  Ry[0][0] = cos(ph); Ry[0][2] = sin(ph); Ry[1][1] = 1.0; Ry[2][0] = -sin(ph); Ry[2][2] = cos(ph);
  dmul(Rz, Rx, T);
  dmul(T, Ry, C);
}

/* Hamilton product, scalar first, written out independently */
static void dqmul(const double p[4], const double q[4], double r[4])
{
  r[0] = p[0] * q[0] - (p[1] * q[1] + p[2] * q[2] + p[3] * q[3]);
  r[1] = p[0] * q[1] + q[0] * p[1] + (p[2] * q[3] - p[3] * q[2]);
  r[2] = p[0] * q[2] + q[0] * p[2] + (p[3] * q[1] - p[1] * q[3]);
  r[3] = p[0] * q[3] + q[0] * p[3] + (p[1] * q[2] - p[2] * q[1]);
}

/* q_b2l = q_z(-psi) * q_x(theta) * q_y(phi), each [cos(a/2), sin(a/2) axis] */
static void elem_quat(double th, double ph, double ps, double q[4])
{
  double qz[4], qx[4], qy[4], t[4];
  qz[0] = cos(-ps / 2); qz[1] = 0; qz[2] = 0; qz[3] = sin(-ps / 2);
  qx[0] = cos(th / 2); qx[1] = sin(th / 2); qx[2] = 0; qx[3] = 0;
  qy[0] = cos(ph / 2); qy[1] = 0; qy[2] = sin(ph / 2); qy[3] = 0;
  dqmul(qz, qx, t);
  dqmul(t, qy, q);
}

/* Rodrigues: R = I + sin(a) [k x] + (1 - cos a) [k x]^2 */
static void rodrigues(const double rv[3], double R[3][3])
{
  double a = sqrt(rv[0] * rv[0] + rv[1] * rv[1] + rv[2] * rv[2]);
  double k[3], K[3][3], K2[3][3];
  int i, j;
  if (a == 0.0) {
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j) R[i][j] = (i == j) ? 1.0 : 0.0;
    return;
  }
  for (i = 0; i < 3; ++i) k[i] = rv[i] / a;
  K[0][0] = 0; K[0][1] = -k[2]; K[0][2] = k[1];
  K[1][0] = k[2]; K[1][1] = 0; K[1][2] = -k[0];
  K[2][0] = -k[1]; K[2][1] = k[0]; K[2][2] = 0;
  dmul(K, K, K2);
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      R[i][j] = ((i == j) ? 1.0 : 0.0) + sin(a) * K[i][j] + (1.0 - cos(a)) * K2[i][j];
}

static double dwrap_pi(double a)
{
  double r = fmod(a + PI, 2.0 * PI);
  if (r < 0) r += 2.0 * PI;
  return r - PI;
}

static double max_elem_err(bn_real C[3][3], double W[3][3])
{
  double m = 0.0;
  int i, j;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      if (fabs(D(C[i][j]) - W[i][j]) > m) m = fabs(D(C[i][j]) - W[i][j]);
  return m;
}

/* a deterministic generator for "random" test values in [-1, 1) */
static unsigned long lcg_state = 12345UL;
static double urand(void)
{
  lcg_state = (lcg_state * 1103515245UL + 12345UL) & 0x7fffffffUL;
  return (double)lcg_state / 1073741824.0 - 1.0;
}

static void rand_quat(bn_real q[4])
{
  int i;
  for (i = 0; i < 4; ++i) q[i] = RL(urand());
  (void)bn_q_normalize(q);
}

/* ---- tests ---------------------------------------------------------------- */

static void test_literals(void)
{
  /* 90 deg about z (Hamilton, scalar first): x -> y, y -> -x */
  bn_real q[4], C[3][3], v[3], out[3];
  double W[3][3] = {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
  q[0] = RL(sqrt(0.5)); q[1] = RL(0.0); q[2] = RL(0.0); q[3] = RL(sqrt(0.5));
  bn_q_to_dcm(q, C);
  check_near("literal: q(90 deg about z) -> DCM", max_elem_err(C, W), 0.0, TOL_ELEM, 0);
  bn_v3_set(v, RL(1.0), RL(0.0), RL(0.0));
  bn_q_rotate(q, v, out);
  check_near("literal: rotate x by 90 deg about z: x", D(out[0]), 0.0, TOL_ELEM, 0);
  check_near("literal: rotate x by 90 deg about z: y", D(out[1]), 1.0, TOL_ELEM, 0);
  /* azimuth 90 deg, level: body y (forward) points East, body x South */
  bn_euler_to_dcm(RL(0.0), RL(0.0), RL(PI / 2), C);
  check_near("literal: az 90: body y -> East", D(C[0][1]), 1.0, TOL_ELEM, 0);
  check_near("literal: az 90: body x -> -North", D(C[1][0]), -1.0, TOL_ELEM, 0);
  /* pitch +30 deg: body y gets +Up component sin(30) = 0.5 (nose up) */
  bn_euler_to_dcm(RL(30 * DEG), RL(0.0), RL(0.0), C);
  check_near("literal: pitch 30: body y Up component", D(C[2][1]), 0.5, TOL_ELEM, 0);
  /* roll +30 deg: body x gets -Up component (right side down) */
  bn_euler_to_dcm(RL(0.0), RL(30 * DEG), RL(0.0), C);
  check_near("literal: roll 30: body x Up component", D(C[2][0]), -0.5, TOL_ELEM, 0);
}

static void test_vec_mat(void)
{
  bn_real a[3], b[3], c[3], A[3][3], B[3][3], P[3][3], S[3][3];
  double emax = 0.0;
  int i, j, k, n;
  bn_v3_set(a, RL(1.0), RL(2.0), RL(3.0));
  bn_v3_set(b, RL(-4.0), RL(0.5), RL(2.0));
  bn_v3_cross(a, b, c); /* (2*2-3*0.5, 3*-4-1*2, 1*0.5-2*-4) = (2.5, -14, 8.5) */
  check_near("cross x", D(c[0]), 2.5, 0, 0);
  check_near("cross y", D(c[1]), -14.0, 0, 0);
  check_near("cross z", D(c[2]), 8.5, 0, 0);
  check_near("dot", D(bn_v3_dot(a, b)), -4.0 + 1.0 + 6.0, 0, 0);
  check_near("norm", D(bn_v3_norm(a)), sqrt(14.0), 2 * EPS_R * sqrt(14.0), 0);
  bn_v3_cross(a, b, a); /* aliasing out = a */
  check_near("cross aliasing out=a", D(a[1]), -14.0, 0, 0);
  bn_v3_set(a, RL(1.0), RL(2.0), RL(3.0));
  bn_m3_skew(a, S);
  bn_m3_mulv((const bn_real(*)[3])S, b, c);
  check_near("skew(a) b = a x b (y)", D(c[1]), -14.0, 0, 0);
  bn_v3_axpy(a, RL(2.0), b, c);
  check_near("axpy", D(c[0]), 1.0 - 8.0, 0, 0);

  for (n = 0; n < 50; ++n) {
    double W[3][3];
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j) { A[i][j] = RL(urand()); B[i][j] = RL(urand()); }
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j) {
        W[i][j] = 0.0;
        for (k = 0; k < 3; ++k) W[i][j] += D(A[i][k]) * D(B[k][j]);
      }
    bn_m3_mul((const bn_real(*)[3])A, (const bn_real(*)[3])B, P);
    if (max_elem_err(P, W) > emax) emax = max_elem_err(P, W);
    bn_m3_mul((const bn_real(*)[3])A, (const bn_real(*)[3])B, A); /* alias out = A */
    if (max_elem_err(A, W) > emax) emax = max_elem_err(A, W);
  }
  /* three products of |x| < 1 summed: < 3 eps */
  check_near("m3_mul vs written-out product (50 random, incl. aliasing)", emax, 0, 3 * EPS_R, 0);

  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) A[i][j] = RL(i * 3 + j);
  bn_m3_transpose((const bn_real(*)[3])A, A);
  check_near("transpose in place [0][2]", D(A[0][2]), 6.0, 0, 0);
  bn_v3_set(b, RL(1.0), RL(-1.0), RL(2.0));
  bn_m3_tmulv((const bn_real(*)[3])A, b, c); /* = original A b: row 1 = 3 -4 +10 */
  check_near("tmulv(A^T) = A b (row 1)", D(c[1]), 9.0, 0, 0);
  bn_m3_mulv((const bn_real(*)[3])A, b, b); /* alias out = v: A^T b, row 0 = 0-3+12 */
  check_near("mulv aliasing out=v (row 0)", D(b[0]), 9.0, 0, 0);
}

/* the conventions' DCM against bn_euler_to_dcm, bn_dcm_to_q, bn_q_to_dcm */
static void test_dcm_conventions(void)
{
  double e_conv = 0, e_elem = 0, e_rt = 0, e_q = 0, e_orth = 0;
  int ith, iph, ips;
  for (ith = -8; ith <= 8; ++ith)
    for (iph = -17; iph <= 18; iph += 1)
      for (ips = 0; ips < 36; ips += 1) {
        bn_real th = RL(ith * 11.0 * DEG), ph = RL(iph * 10.0 * DEG + 0.3),
                ps = RL(ips * 10.0 * DEG + 0.1);
        double W[3][3], E[3][3], qw[4], e;
        bn_real C[3][3], q[4], C2[3][3], CCt[3][3], Ct[3][3];
        int i, j;
        conv_dcm(D(th), D(ph), D(ps), W);
        elem_dcm(D(th), D(ph), D(ps), E);
        for (i = 0; i < 3; ++i)
          for (j = 0; j < 3; ++j)
            if (fabs(E[i][j] - W[i][j]) > e_elem) e_elem = fabs(E[i][j] - W[i][j]);
        bn_euler_to_dcm(th, ph, ps, C);
        e = max_elem_err(C, W);
        if (e > e_conv) e_conv = e;
        /* DCM -> quaternion -> DCM, starting from the oracle's matrix */
        for (i = 0; i < 3; ++i)
          for (j = 0; j < 3; ++j) C[i][j] = RL(W[i][j]);
        bn_dcm_to_q((const bn_real(*)[3])C, q);
        bn_q_to_dcm(q, C2);
        e = max_elem_err(C2, W);
        if (e > e_rt) e_rt = e;
        /* the quaternion against the one built from half angles (q ~ -q) */
        elem_quat(D(th), D(ph), D(ps), qw);
        if (qw[0] < 0) for (i = 0; i < 4; ++i) qw[i] = -qw[i];
        for (i = 0; i < 4; ++i)
          if (fabs(D(q[i]) - qw[i]) > e_q) e_q = fabs(D(q[i]) - qw[i]);
        /* orthonormality of the quaternion's DCM */
        bn_m3_transpose((const bn_real(*)[3])C2, Ct);
        bn_m3_mul((const bn_real(*)[3])C2, (const bn_real(*)[3])Ct, CCt);
        {
          double I3[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
          e = max_elem_err(CCt, I3);
          if (e > e_orth) e_orth = e;
        }
      }
  check_near("conventions DCM = Rz(-psi)Rx(th)Ry(ph) (the text itself)", e_elem, 0, 1e-15, 0);
  check_near("bn_euler_to_dcm vs conventions DCM, max elem err", e_conv, 0, TOL_ELEM, 0);
  check_near("bn_q_to_dcm(bn_dcm_to_q(C)) vs C, max elem err", e_rt, 0, TOL_ELEM, 0);
  check_near("bn_dcm_to_q vs half-angle quaternion, max err", e_q, 0, TOL_ELEM, 0);
  check_near("C C^T - I, max elem", e_orth, 0, TOL_ELEM, 0);

  /* Shepperd's four branches: rotations of ~180 deg about x, y, z and a
   * diagonal make q1, q2, q3 the largest component in turn. */
  {
    const double axes[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.6, -0.48, 0.64}};
    double e_br = 0;
    int k, i, j;
    for (k = 0; k < 4; ++k) {
      double rv[3], W[3][3], qw[4], a = PI - 0.05;
      bn_real C[3][3], q[4];
      for (i = 0; i < 3; ++i) rv[i] = a * axes[k][i];
      rodrigues(rv, W);
      for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) C[i][j] = RL(W[i][j]);
      bn_dcm_to_q((const bn_real(*)[3])C, q);
      qw[0] = cos(a / 2);
      for (i = 0; i < 3; ++i) qw[i + 1] = sin(a / 2) * axes[k][i];
      for (i = 0; i < 4; ++i)
        if (fabs(D(q[i]) - qw[i]) > e_br) e_br = fabs(D(q[i]) - qw[i]);
    }
    check_near("bn_dcm_to_q near 180 deg (each Shepperd branch), max err", e_br, 0, TOL_ELEM, 0);
  }
}

static void test_quat_ops(void)
{
  double e_mul = 0, e_rot = 0, e_inv = 0;
  int n, i, j, k;
  for (n = 0; n < 200; ++n) {
    bn_real p[4], q[4], pq[4], Cp[3][3], Cq[3][3], Cpq[3][3], v[3], r[3], rC[3], pc[4];
    double W[3][3], e;
    rand_quat(p);
    rand_quat(q);
    bn_q_mul(p, q, pq);
    bn_q_to_dcm(p, Cp);
    bn_q_to_dcm(q, Cq);
    bn_q_to_dcm(pq, Cpq);
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j) {
        W[i][j] = 0;
        for (k = 0; k < 3; ++k) W[i][j] += D(Cp[i][k]) * D(Cq[k][j]);
      }
    e = max_elem_err(Cpq, W);
    if (e > e_mul) e_mul = e;
    bn_q_mul(p, q, p); /* aliasing */
    for (i = 0; i < 4; ++i)
      if (fabs(D(p[i]) - D(pq[i])) > e_mul) e_mul = fabs(D(p[i]) - D(pq[i]));
    /* rotate vs DCM multiply */
    for (i = 0; i < 3; ++i) v[i] = RL(10.0 * urand());
    bn_q_rotate(q, v, r);
    for (i = 0; i < 3; ++i) {
      double w = D(Cq[i][0]) * D(v[0]) + D(Cq[i][1]) * D(v[1]) + D(Cq[i][2]) * D(v[2]);
      if (fabs(D(r[i]) - w) / 10.0 > e_rot) e_rot = fabs(D(r[i]) - w) / 10.0;
    }
    bn_m3_mulv((const bn_real(*)[3])Cq, v, rC);
    for (i = 0; i < 3; ++i)
      if (fabs(D(r[i]) - D(rC[i])) / 10.0 > e_rot) e_rot = fabs(D(r[i]) - D(rC[i])) / 10.0;
    /* the conjugate undoes the rotation */
    bn_q_conj(q, pc);
    bn_q_rotate(pc, r, r);
    for (i = 0; i < 3; ++i)
      if (fabs(D(r[i]) - D(v[i])) / 10.0 > e_inv) e_inv = fabs(D(r[i]) - D(v[i])) / 10.0;
  }
  check_near("DCM(p*q) = DCM(p) DCM(q), max elem err (200 random)", e_mul, 0, TOL_ELEM, 0);
  check_near("q_rotate(q, v) = DCM(q) v, max err / |v|max", e_rot, 0, TOL_ELEM, 0);
  check_near("rotate(conj(q), rotate(q, v)) = v, max err / |v|max", e_inv, 0, TOL_ELEM, 0);

  {
    bn_real q[4], z[4] = {0, 0, 0, 0}, nanq[4];
    bn_status st;
    q[0] = RL(-2.0); q[1] = RL(0.0); q[2] = RL(0.0); q[3] = RL(2.0);
    st = bn_q_normalize(q);
    check_true("normalize returns BN_OK", st == BN_OK);
    check_near("normalize: sign flipped so q0 >= 0, q0", D(q[0]), sqrt(0.5), TOL_ELEM, 0);
    check_near("normalize: q3", D(q[3]), -sqrt(0.5), TOL_ELEM, 0);
    st = bn_q_normalize(z);
    check_true("normalize(0) returns BN_E_SINGULAR and leaves q", st == BN_E_SINGULAR && z[0] == RL(0.0));
    nanq[0] = RL(NAN); nanq[1] = RL(0.0); nanq[2] = RL(0.0); nanq[3] = RL(0.0);
    st = bn_q_normalize(nanq);
    check_true("normalize(NaN) returns BN_E_SINGULAR", st == BN_E_SINGULAR);
  }
  {
    /* a DCM with 1e-4 of skew and scale error comes back orthonormal and
     * within the size of the perturbation of the original rotation */
    double W[3][3], e, I3[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    bn_real C[3][3], Ct[3][3], CCt[3][3];
    int a, b;
    conv_dcm(0.3, -0.2, 2.0, W);
    for (a = 0; a < 3; ++a)
      for (b = 0; b < 3; ++b) C[a][b] = RL(W[a][b] + 1e-4 * urand());
    bn_dcm_orthonormalize(C);
    bn_m3_transpose((const bn_real(*)[3])C, Ct);
    bn_m3_mul((const bn_real(*)[3])C, (const bn_real(*)[3])Ct, CCt);
    e = max_elem_err(CCt, I3);
    check_near("orthonormalize: C C^T = I", e, 0, TOL_ELEM, 0);
    check_near("orthonormalize: stays within the 1e-4 perturbation", max_elem_err(C, W), 0, 3e-4, 0);
  }
}

/* rotation-vector exponential and logarithm */
static void test_rotvec(void)
{
  /* angles (rad): zero, tiny, both sides of the series switches (exp at
   * 1e-3, log at |q_v| = 1e-6, i.e. 2e-6 rad), medium, near and at pi */
  static const double angles[] = {0.0, 1e-12, 1e-9, 1.999e-6, 2.001e-6, 1e-4, 0.999e-3, 1.001e-3,
                                  0.01, 0.3, 1.0, 2.0, 3.0, 3.14159265358979323846 - 1e-6,
                                  3.14159265358979323846 - 1e-9};
  static const double axes[3][3] = {{0.48, 0.6, 0.64}, {0, 0, -1}, {-0.8, 0.0, 0.6}};
  double e_q = 0, e_rod = 0, e_log_rel = 0, e_log_abs = 0, e_norm = 0;
  size_t ia, ik;
  int i, j;
  for (ia = 0; ia < sizeof angles / sizeof angles[0]; ++ia)
    for (ik = 0; ik < 3; ++ik) {
      bn_real rv[3], q[4], C[3][3], rv2[3];
      double a, rvd[3], qw[4], W[3][3], e, nq, nerr;
      for (i = 0; i < 3; ++i) rv[i] = RL(angles[ia] * axes[ik][i]);
      for (i = 0; i < 3; ++i) rvd[i] = D(rv[i]);
      a = sqrt(rvd[0] * rvd[0] + rvd[1] * rvd[1] + rvd[2] * rvd[2]);
      bn_q_from_rotvec(rv, q);
      /* closed form q = [cos(a/2), sin(a/2) rv/a] */
      qw[0] = cos(a / 2);
      for (i = 0; i < 3; ++i) qw[i + 1] = (a > 0) ? sin(a / 2) * rvd[i] / a : 0.0;
      for (i = 0; i < 4; ++i) {
        /* relative for the small vector part so tiny angles are judged too */
        double den = (i == 0) ? 1.0 : ((a > 1.0) ? 1.0 : (a > 0 ? a : 1.0));
        e = fabs(D(q[i]) - qw[i]) / den;
        if (e > e_q) e_q = e;
      }
      nq = sqrt(D(q[0]) * D(q[0]) + D(q[1]) * D(q[1]) + D(q[2]) * D(q[2]) + D(q[3]) * D(q[3]));
      if (fabs(nq - 1.0) > e_norm) e_norm = fabs(nq - 1.0);
      /* Rodrigues */
      bn_q_to_dcm(q, C);
      rodrigues(rvd, W);
      e = max_elem_err(C, W);
      if (e > e_rod) e_rod = e;
      /* log(exp(rv)) = rv: relative below 1 rad, absolute (rad) above.
       * In float pi - 1e-9 rounds to 3.1415927 > pi: log then returns the
       * same rotation as angle 2 pi - a about -k. */
      bn_q_to_rotvec(q, rv2);
      for (j = 0; j < 3; ++j) {
        double want = (a > PI) ? rvd[j] * (a - 2 * PI) / a : rvd[j];
        e = fabs(D(rv2[j]) - want);
        if (a < 1.0) {
          nerr = e / ((a > 0) ? a : 1.0);
          if (nerr > e_log_rel) e_log_rel = nerr;
        } else if (e > e_log_abs) {
          e_log_abs = e;
        }
      }
    }
  check_near("exp(rv) vs [cos(a/2), sin(a/2) k] (vector part relative)", e_q, 0, TOL_ELEM, 0);
  check_near("exp(rv): | |q| - 1 |", e_norm, 0, TOL_ELEM, 0);
  check_near("DCM(exp(rv)) vs Rodrigues, max elem err", e_rod, 0, TOL_ELEM, 0);
  /* log: ang = 2 atan2(|qv|, q0) is accurate to a few eps relative */
  check_near("log(exp(rv)) = rv, |rv| < 1 (relative to |rv|)", e_log_rel, 0, 8 * EPS_R, 0);
  /* near pi: q0 = cos(a/2) ~ 1e-9 carries cos's absolute rounding, eps */
  check_near("log(exp(rv)) = rv, 1 <= |rv| < pi (rad)", e_log_abs, 0, TOL_ANG, 0);

  {
    /* exactly pi (as rounded) and beyond pi: log returns the equivalent
     * rotation of angle 2 pi - a about -k, |rv| <= pi */
    bn_real rv[3], q[4], rv2[3];
    double a = 4.0, k[3] = {0.48, 0.6, 0.64};
    for (i = 0; i < 3; ++i) rv[i] = RL(a * k[i]);
    a = sqrt(D(rv[0]) * D(rv[0]) + D(rv[1]) * D(rv[1]) + D(rv[2]) * D(rv[2]));
    bn_q_from_rotvec(rv, q);
    bn_q_to_rotvec(q, rv2);
    check_near("log(exp(4 rad k)): x = (4 - 2 pi) k_x", D(rv2[0]), (a - 2 * PI) * D(rv[0]) / a, TOL_ANG, 0);
    check_near("log(exp(4 rad k)): |rv| = 2 pi - 4", D(bn_v3_norm(rv2)), 2 * PI - a, TOL_ANG, 0);
    for (i = 0; i < 3; ++i) rv[i] = RL(PI * k[i]);
    bn_q_from_rotvec(rv, q);
    bn_q_to_rotvec(q, rv2);
    check_near("log(exp(pi k)): |rv| = pi", D(bn_v3_norm(rv2)), PI, TOL_ANG, 0);
    {
      /* rotation by pi about k and about -k are the same: compare DCMs */
      bn_real C1[3][3], q2[4], C2[3][3];
      double W[3][3];
      int a1, b1;
      bn_q_from_rotvec(rv2, q2);
      bn_q_to_dcm(q, C1);
      bn_q_to_dcm(q2, C2);
      for (a1 = 0; a1 < 3; ++a1)
        for (b1 = 0; b1 < 3; ++b1) W[a1][b1] = D(C1[a1][b1]);
      check_near("exp(log(q)) = q as a rotation at pi", max_elem_err(C2, W), 0, TOL_ELEM, 0);
    }
    /* -q gives the same rotation vector */
    {
      bn_real qn[4], rv3[3];
      for (i = 0; i < 3; ++i) rv[i] = RL(0.7 * k[i]);
      bn_q_from_rotvec(rv, q);
      for (i = 0; i < 4; ++i) qn[i] = -q[i];
      bn_q_to_rotvec(qn, rv3);
      check_near("log(-q) = log(q) (y)", D(rv3[1]), D(rv[1]), TOL_ANG, 0);
    }
  }
}

/* Euler angles: round trips away from and near pitch = +-90 deg */
static void test_euler(void)
{
  double e_ang = 0, e_dcm = 0;
  int n_flag = 0;
  int ith, iph, ips;
  const bn_real tol = RL(1e-3);
  for (ith = -89; ith <= 89; ith += 4)
    for (iph = -179; iph <= 179; iph += 7)
      for (ips = 0; ips < 360; ips += 11) {
        bn_real th = RL(ith * DEG), ph = RL(iph * DEG), ps = RL(ips * DEG);
        bn_real C[3][3], p2, r2, a2;
        double W[3][3], cth = cos(D(th)), e;
        bn_status st;
        int i, j;
        conv_dcm(D(th), D(ph), D(ps), W);
        for (i = 0; i < 3; ++i)
          for (j = 0; j < 3; ++j) C[i][j] = RL(W[i][j]);
        st = bn_dcm_to_euler((const bn_real(*)[3])C, tol, &p2, &r2, &a2);
        if (st != BN_OK) ++n_flag;
        /* roll and azimuth come from atan2 of elements scaled by cos(pitch):
         * their error grows as eps / cos(pitch) */
        e = fabs(D(p2) - D(th));
        if (e > e_ang) e_ang = e;
        e = fabs(dwrap_pi(D(r2) - D(ph))) * cth;
        if (e > e_ang) e_ang = e;
        e = fabs(dwrap_pi(D(a2) - D(ps))) * cth;
        if (e > e_ang) e_ang = e;
        if (!(a2 >= RL(0.0) && a2 < BN_TWO_PI)) ++n_flag;
        bn_euler_to_dcm(p2, r2, a2, C);
        e = max_elem_err(C, W);
        if (e > e_dcm) e_dcm = e;
      }
  check_true("Euler grid |pitch| <= 89 deg: all BN_OK, azimuth in [0, 2 pi)", n_flag == 0);
  check_near("Euler round trip, max angle err x cos(pitch) (rad)", e_ang, 0, TOL_ANG, 0);
  check_near("Euler round trip, DCM rebuilt from the angles", e_dcm, 0, TOL_ELEM, 0);

  /* near the singularity: distance d from +-90 deg, tolerance 1e-3 rad */
  {
    static const double dist[] = {0.1, 1e-2, 2e-3, 5e-4, 1e-5, 0.0};
    const double ph0 = 25 * DEG, ps0 = 140 * DEG;
    size_t k;
    int sgn;
    for (sgn = -1; sgn <= 1; sgn += 2)
      for (k = 0; k < sizeof dist / sizeof dist[0]; ++k) {
        bn_real th = RL(sgn * (PI / 2 - dist[k])), ph = RL(ph0), ps = RL(ps0);
        bn_real C[3][3], p2, r2, a2;
        double W[3][3], d = PI / 2 - fabs(D(th)), comb, want_comb;
        bn_status st;
        char label[96];
        int i, j;
        conv_dcm(D(th), D(ph), D(ps), W);
        for (i = 0; i < 3; ++i)
          for (j = 0; j < 3; ++j) C[i][j] = RL(W[i][j]);
        st = bn_dcm_to_euler((const bn_real(*)[3])C, tol, &p2, &r2, &a2);
        snprintf(label, sizeof label, "pitch %+d(90 deg - %g rad): pitch", sgn, dist[k]);
        check_near(label, D(p2), D(th), TOL_ANG, 0);
        if (d > D(tol)) {
          snprintf(label, sizeof label, "pitch %+d(90 deg - %g rad): BN_OK", sgn, dist[k]);
          check_true(label, st == BN_OK);
          /* element accuracy eps over cos(pitch) = sin(d) */
          snprintf(label, sizeof label, "pitch %+d(90 deg - %g rad): roll", sgn, dist[k]);
          check_near(label, D(r2), D(ph), 4 * EPS_R / sin(d), 0);
          snprintf(label, sizeof label, "pitch %+d(90 deg - %g rad): azimuth", sgn, dist[k]);
          check_near(label, D(a2), D(ps), 4 * EPS_R / sin(d), 0);
        } else {
          snprintf(label, sizeof label, "pitch %+d(90 deg - %g rad): BN_FLAGGED, roll 0", sgn, dist[k]);
          check_true(label, st == BN_FLAGGED && r2 == RL(0.0));
          /* only psi - phi (pitch +90) or psi + phi (pitch -90) is defined;
           * off the exact singularity the combined angle is off by O(d^2) */
          want_comb = (sgn > 0) ? D(ps) - D(ph) : D(ps) + D(ph);
          comb = dwrap_pi(D(a2) - want_comb);
          snprintf(label, sizeof label, "pitch %+d(90 deg - %g rad): azimuth = psi %s phi", sgn,
                   dist[k], sgn > 0 ? "-" : "+");
          check_near(label, comb, 0.0, d * d + TOL_ANG, 0);
          /* the flagged angles still give the same DCM to O(d) */
          bn_euler_to_dcm(p2, r2, a2, C);
          snprintf(label, sizeof label, "pitch %+d(90 deg - %g rad): DCM from flagged angles", sgn,
                   dist[k]);
          check_near(label, max_elem_err(C, W), 0, 2 * d + TOL_ELEM, 0);
        }
      }
  }
}

/* stationary readings -> leveling and gyrocompassing (conventions.md) */
static void test_stationary(void)
{
  static const double cases[][3] = {/* pitch, roll, azimuth (deg) */
                                    {0, 0, 0},      {0, 0, 37},     {0, 0, 250},  {2, -3, 125},
                                    {-10, 45, 300}, {60, 170, 10},  {-75, -120, 200},
                                    {85, 30, 95},   {-30, -175, 359.5}};
  const double lat = 51.0794278 * DEG, g = 9.8107, we = 7.292115e-5;
  double e_f = 0, e_w = 0, e_lev = 0, e_az = 0;
  size_t n;
  for (n = 0; n < sizeof cases / sizeof cases[0]; ++n) {
    bn_real th = RL(cases[n][0] * DEG), ph = RL(cases[n][1] * DEG), ps = RL(cases[n][2] * DEG);
    bn_real C[3][3], q[4], qc[4], up[3], wl[3], f[3], w[3];
    double sth = sin(D(th)), cth = cos(D(th)), sph = sin(D(ph)), cph = cos(D(ph));
    double sps = sin(D(ps)), cps = cos(D(ps));
    double fw[3], e, pitch, roll, wlev[3], az;
    int i;
    bn_euler_to_dcm(th, ph, ps, C);
    /* f_b = C_b2l^T [0, 0, g] (the IMU at rest reads minus gravity) */
    bn_v3_set(up, RL(0.0), RL(0.0), RL(g));
    bn_m3_tmulv((const bn_real(*)[3])C, up, f);
    fw[0] = -g * cth * sph; fw[1] = g * sth; fw[2] = g * cth * cph;
    for (i = 0; i < 3; ++i)
      if (fabs(D(f[i]) - fw[i]) / g > e_f) e_f = fabs(D(f[i]) - fw[i]) / g;
    /* w_b = q_b2l^-1 * w_ie_l * q_b2l */
    bn_dcm_to_q((const bn_real(*)[3])C, q);
    bn_q_conj(q, qc);
    bn_v3_set(wl, RL(0.0), RL(we * cos(lat)), RL(we * sin(lat)));
    bn_q_rotate(qc, wl, w);
    if (cases[n][0] == 0 && cases[n][1] == 0) {
      /* level: wx = -We cos(lat) sin(psi), wy = We cos(lat) cos(psi) */
      e = fabs(D(w[0]) + we * cos(lat) * sps) / we;
      if (e > e_w) e_w = e;
      e = fabs(D(w[1]) - we * cos(lat) * cps) / we;
      if (e > e_w) e_w = e;
    }
    /* leveling: pitch = atan(fy / sqrt(fx^2 + fz^2)), roll = atan2(-fx, fz) */
    pitch = atan(D(f[1]) / sqrt(D(f[0]) * D(f[0]) + D(f[2]) * D(f[2])));
    roll = atan2(-D(f[0]), D(f[2]));
    e = fabs(pitch - D(th));
    if (e > e_lev) e_lev = e;
    e = fabs(dwrap_pi(roll - D(ph))) * cos(pitch); /* roll is eps/cos(pitch) conditioned */
    if (e > e_lev) e_lev = e;
    /* gyrocompassing: level the gyro readings with Rx(pitch) Ry(roll), then
     * psi = atan2(-wx, wy) */
    {
      double cp = cos(pitch), sp = sin(pitch), cr = cos(roll), sr = sin(roll);
      double t0 = cr * D(w[0]) + sr * D(w[2]);   /* Ry(roll) w */
      double t2 = -sr * D(w[0]) + cr * D(w[2]);
      wlev[0] = t0;                               /* Rx(pitch) (Ry w) */
      wlev[1] = cp * D(w[1]) - sp * t2;
      wlev[2] = sp * D(w[1]) + cp * t2;
      az = atan2(-wlev[0], wlev[1]);
      if (az < 0) az += 2 * PI;
      e = fabs(dwrap_pi(az - D(ps)));
      if (e > e_az) e_az = e;
      e = fabs(wlev[2] - we * sin(lat)) / we; /* the leveled vertical is We sin(lat) */
      if (e > e_az) e_az = e;
    }
  }
  check_near("stationary f_b vs g [-cth sph, sth, cth cph] (relative)", e_f, 0, TOL_ELEM, 0);
  check_near("level gyro readings vs [-We cL sps, We cL cps] (relative)", e_w, 0, TOL_ELEM, 0);
  check_near("leveling gives back pitch, roll (rad)", e_lev, 0, TOL_ANG, 0);
  /* the horizontal Earth rate is We cos(51 deg) = 0.63 We: angle error
   * about the readings' relative error / 0.63 */
  check_near("gyrocompassing gives back azimuth (rad)", e_az, 0, 2 * TOL_ANG, 0);
}

static void test_wrap(void)
{
  /* a = r + 2 pi k: wrap_2pi(a) = r.  fmod is exact; the error comes from
   * the rounding of 2 pi (eps/2 per period, |a|/2 pi periods) and the final
   * add: below 4 eps (|a| + 2 pi). */
  static const double r_in[] = {0.0, 1e-9, 0.5, 3.0, 3.14159265358979323846, 6.0, 6.2831853};
  static const int k_in[] = {0, 1, -1, 3, -7, 15};
  double e2 = 0, ep = 0;
  int bad = 0;
  size_t i, j;
  for (i = 0; i < sizeof r_in / sizeof r_in[0]; ++i)
    for (j = 0; j < sizeof k_in / sizeof k_in[0]; ++j) {
      bn_real a = RL(r_in[i] + 2 * PI * k_in[j]);
      double tol = 4 * EPS_R * (fabs(D(a)) + 2 * PI);
      double want2 = fmod(D(a), 2 * PI), wantp, e;
      bn_real w2 = bn_wrap_2pi(a), wp = bn_wrap_pi(a);
      if (want2 < 0) want2 += 2 * PI;
      wantp = (want2 >= PI) ? want2 - 2 * PI : want2;
      if (!(w2 >= RL(0.0) && w2 < BN_TWO_PI)) ++bad;
      if (!(wp >= -BN_PI && wp < BN_PI)) ++bad;
      /* near the cut both ends are right: compare on the circle */
      e = fabs(dwrap_pi(D(w2) - want2)) / tol;
      if (e > e2) e2 = e;
      e = fabs(dwrap_pi(D(wp) - wantp)) / tol;
      if (e > ep) ep = e;
    }
  check_true("wrap_2pi in [0, 2 pi), wrap_pi in [-pi, pi)", bad == 0);
  check_near("wrap_2pi(r + 2 pi k) = r, max err / tol", e2, 0, 1.0, 0);
  check_near("wrap_pi(r + 2 pi k) = r (mod 2 pi), max err / tol", ep, 0, 1.0, 0);
  {
    bn_real w = bn_wrap_2pi(RL(-1e-30));
    check_true("wrap_2pi(-1e-30) in [0, 2 pi)", w >= RL(0.0) && w < BN_TWO_PI);
    check_near("wrap_2pi(-1.0)", D(bn_wrap_2pi(RL(-1.0))), 2 * PI - 1.0, 8 * EPS_R, 0);
    check_near("wrap_pi(3 pi / 2)", D(bn_wrap_pi(RL(1.5 * PI))), -0.5 * PI, 16 * EPS_R, 0);
    check_near("wrap_pi(pi) = -pi (half-open)", D(bn_wrap_pi(BN_PI)), -PI, 16 * EPS_R, 0);
  }
}

int main(void)
{
  test_literals();
  test_vec_mat();
  test_dcm_conventions();
  test_quat_ops();
  test_rotvec();
  test_euler();
  test_stationary();
  test_wrap();
  return check_failures();
}
