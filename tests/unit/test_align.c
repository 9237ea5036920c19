/*
 * test_align.c: coarse alignment (bn_align.h) against oracles it did not
 * compute:
 *  - exact static readings made here from a true attitude (the DCM of
 *    docs/conventions.md, written out here) and the Earth vectors
 *    g = [0, 0, g], We [0, cos lat, sin lat]: the true attitude must come
 *    back to 1e-6 rad (double; in practice 1e-15) for any orientation on a
 *    grid that includes pitch +-90 deg;
 *  - the thesis's level formulas eq. 2.15-2.17 (conventions.md) for a
 *    level IMU;
 *  - LN-200-like static data (biases drawn per trial, white noise at the
 *    LN-200's ARW 0.07 deg/sqrt(h) and a VRW of 0.07 m/s/sqrt(h)): the RMS
 *    errors over 400 trials must match the 1-sigma prediction of
 *    bn_align_predict within 15 %;
 *  - two-position alignment on biased exact data: the cross-axial gyro
 *    bias comes back exactly, and the azimuth errors of one and two
 *    positions are the closed forms (e_b . b_g)/(We cos lat) and
 *    (e_b . a)(a . b_g)/(We cos lat), so two positions beat one by the
 *    factor these give.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_align.h"
#include "borenav/bn_earth.h"
#include "check.h"
#include "test_rng.h"

#define RL(x) ((bn_real)(x))
static const double PI = 3.14159265358979323846;
static const double DEG = 3.14159265358979323846 / 180.0;
static const double WE = 7.292115e-5;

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

/* readings v_b = C^T v_l */
static void to_body(double C[3][3], const double vl[3], double vb[3])
{
  int j;
  for (j = 0; j < 3; ++j) vb[j] = C[0][j] * vl[0] + C[1][j] * vl[1] + C[2][j] * vl[2];
}

/* error rotation E = C_est C_true^T = I + [eps x] (small); eps in l (ENU):
 * eps[0], eps[1] tilts about East and North, eps[2] azimuth (about Up).
 * The angle is from the skew part, exact to rounding near zero. */
static void err_vec(bn_real Ce[3][3], double Ct[3][3], double eps[3])
{
  double E[3][3];
  int i, j;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      E[i][j] = (double)Ce[i][0] * Ct[j][0] + (double)Ce[i][1] * Ct[j][1] + (double)Ce[i][2] * Ct[j][2];
  eps[0] = 0.5 * (E[2][1] - E[1][2]);
  eps[1] = 0.5 * (E[0][2] - E[2][0]);
  eps[2] = 0.5 * (E[1][0] - E[0][1]);
}

static double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* azimuth error atan2(R12, R22) estimated minus true, wrapped (rad) */
static double az_err(bn_real Ce[3][3], double Ct[3][3])
{
  double d = atan2((double)Ce[0][1], (double)Ce[1][1]) - atan2(Ct[0][1], Ct[1][1]);
  while (d > PI) d -= 2 * PI;
  while (d < -PI) d += 2 * PI;
  return d;
}

int main(void)
{
  const double lat = 51.0794278 * DEG;
  const double g = (double)bn_earth_gravity(bn_earth_wgs84(), RL(lat), RL(1106.6));
  const double fl[3] = {0.0, 0.0, g};
  const double wl[3] = {0.0, WE * cos(lat), WE * sin(lat)};
  char label[128];

  /* 1. exact readings, any orientation.  double: the construction is a
   * few cross products and normalisations of exact inputs, 1e-6 rad is the
   * issue's bound (measured ~1e-15).  float: the gyro readings are rounded
   * to 6e-8 relative of |w| ~ 7e-5 rad/s, the horizontal Earth rate is
   * 4.6e-5: azimuth to a few 1e-7 rad; bound 5e-6 rad. */
  {
    const double pitches[] = {-90.0, -89.9, -60.0, -5.0, 0.0, 3.0, 45.0, 89.99, 90.0};
    const double rolls[] = {-179.0, -90.0, -30.0, 0.0, 10.0, 120.0, 180.0};
    const double azis[] = {0.0, 45.0, 97.675, 180.0, 271.0, 359.0};
    double maxerr = 0.0;
    unsigned a, b, c;
    int bad = 0;
    for (a = 0; a < sizeof pitches / sizeof pitches[0]; ++a)
      for (b = 0; b < sizeof rolls / sizeof rolls[0]; ++b)
        for (c = 0; c < sizeof azis / sizeof azis[0]; ++c) {
          double Ct[3][3], fb[3], wb[3], eps[3];
          bn_real f[3], w[3], Ce[3][3];
          int j;
          conv_dcm(pitches[a] * DEG, rolls[b] * DEG, azis[c] * DEG, Ct);
          to_body(Ct, fl, fb);
          to_body(Ct, wl, wb);
          for (j = 0; j < 3; ++j) { f[j] = RL(fb[j]); w[j] = RL(wb[j]); }
          if (bn_align_coarse(f, w, Ce) != BN_OK) { bad = 1; continue; }
          err_vec(Ce, Ct, eps);
          maxerr = fmax(maxerr, sqrt(eps[0] * eps[0] + eps[1] * eps[1] + eps[2] * eps[2]));
        }
    check_true("aligned every orientation (incl. pitch +-90)", !bad);
    check_near("max attitude error, exact readings (rad)", maxerr, 0.0,
               BN_REAL_IS_FLOAT ? 5e-6 : 1e-6, 0.0);
  }

  /* 2. level IMU: the thesis's eq. 2.15-2.17 (conventions.md):
   * pitch = atan(fy/sqrt(fx^2+fz^2)), roll = atan2(-fx, fz),
   * azimuth = atan2(-wx, wy) for zero tilt; bn's DCM must have the same
   * azimuth R12/R22 */
  {
    const double azis[] = {10.0, 97.675, 200.0, 330.0};
    unsigned c;
    for (c = 0; c < 4; ++c) {
      double Ct[3][3], fb[3], wb[3], az;
      bn_real f[3], w[3], Ce[3][3];
      int j;
      conv_dcm(0.0, 0.0, azis[c] * DEG, Ct);
      to_body(Ct, fl, fb);
      to_body(Ct, wl, wb);
      for (j = 0; j < 3; ++j) { f[j] = RL(fb[j]); w[j] = RL(wb[j]); }
      bn_align_coarse(f, w, Ce);
      az = atan2(-(double)w[0], (double)w[1]);
      if (az < 0) az += 2 * PI;
      {
        double got = atan2((double)Ce[0][1], (double)Ce[1][1]);
        if (got < 0) got += 2 * PI;
        snprintf(label, sizeof label, "level: azimuth = eq. 2.17 atan2(-wx, wy), psi=%g", azis[c]);
        check_near(label, got, az, BN_REAL_IS_FLOAT ? 5e-6 : 1e-12, 0.0);
      }
      snprintf(label, sizeof label, "level: pitch = eq. 2.15 (R32), psi=%g", azis[c]);
      check_near(label, asin((double)Ce[2][1]),
                 atan((double)f[1] / sqrt((double)f[0] * (double)f[0] + (double)f[2] * (double)f[2])),
                 BN_REAL_IS_FLOAT ? 5e-7 : 1e-14, 0.0);
    }
  }

  /* 3. LN-200-like data vs the prediction.  Per trial: accelerometer and
   * gyro biases drawn N(0, b) per axis, 600 s of 1 Hz samples with white
   * noise, a random attitude (pitch up to +-80 deg).  The prediction's
   * terms are all first order; the RMS of 400 trials has a relative
   * standard deviation of 1/sqrt(800) = 3.5 %: tolerance 15 %. */
  {
    bn_align_spec sp;
    bn_align_accuracy acc;
    const double ba = 0.002, bg = 0.5 * DEG / 3600.0;           /* residual biases */
    const double vrw = 0.07 / 60.0, arw = 0.07 * DEG / 60.0;    /* per sqrt(s) */
    const int trials = 400, T = 600;
    double s_tilt = 0, s_az = 0;
    test_rng r;
    int k;
    test_rng_seed(&r, 2024);
    sp.accel_bias_mps2 = RL(ba);
    sp.vrw_mps_rs = RL(vrw);
    sp.gyro_bias_rps = RL(bg);
    sp.arw_rad_rs = RL(arw);
    check_true("predict", bn_align_predict(&sp, RL(T), RL(lat), RL(g), RL(WE), &acc) == BN_OK);
    for (k = 0; k < trials; ++k) {
      double Ct[3][3], fb[3], wb[3], bA[3], bG[3], sf[3] = {0, 0, 0}, sw[3] = {0, 0, 0}, eps[3];
      bn_real f[3], w[3], Ce[3][3];
      int j, n;
      conv_dcm((test_rng_uniform(&r) - 0.5) * 160 * DEG, (test_rng_uniform(&r) - 0.5) * 360 * DEG,
               test_rng_uniform(&r) * 360 * DEG, Ct);
      to_body(Ct, fl, fb);
      to_body(Ct, wl, wb);
      for (j = 0; j < 3; ++j) {
        bA[j] = ba * test_rng_normal(&r);
        bG[j] = bg * test_rng_normal(&r);
      }
      for (n = 0; n < T; ++n)
        for (j = 0; j < 3; ++j) {
          sf[j] += fb[j] + bA[j] + vrw * test_rng_normal(&r); /* 1 s mean: sd = VRW/sqrt(1 s) */
          sw[j] += wb[j] + bG[j] + arw * test_rng_normal(&r);
        }
      for (j = 0; j < 3; ++j) { f[j] = RL(sf[j] / T); w[j] = RL(sw[j] / T); }
      bn_align_coarse(f, w, Ce);
      err_vec(Ce, Ct, eps);
      s_tilt += 0.5 * (eps[0] * eps[0] + eps[1] * eps[1]);
      s_az += eps[2] * eps[2];
    }
    printf("LN-200-like 600 s alignment: predicted tilt %.3g mrad azimuth %.3g deg\n",
           1e3 * (double)acc.tilt_rad, (double)acc.azimuth_rad / DEG);
    check_near("RMS tilt error per axis vs prediction (rad)", sqrt(s_tilt / trials),
               (double)acc.tilt_rad, 0.0, 0.15);
    check_near("RMS azimuth error vs prediction (rad)", sqrt(s_az / trials),
               (double)acc.azimuth_rad, 0.0, 0.15);
  }

  /* 4. two positions, tool axis a_b = -z (default mounting), 180 deg apart
   * (and 150 deg), inclination 3 and 60 deg, exact readings with biases */
  {
    const double incs[2] = {3.0, 60.0}, betas[2] = {PI, 150.0 * DEG};
    const double bgv[3] = {0.8 * DEG / 3600, -0.6 * DEG / 3600, 0.9 * DEG / 3600};
    const double bav[3] = {0.002, -0.0015, 0.001};
    const double ab[3] = {0.0, 0.0, -1.0};
    int i, m;
    for (i = 0; i < 2; ++i)
      for (m = 0; m < 2; ++m) {
        double C1[3][3], C2[3][3], R[3][3], f1[3], w1[3], f2[3], w2[3], eps1[3], eps2[3];
        double e1[3], n1[3], pred1, pred2, cb = cos(betas[m]), sb = sin(betas[m]);
        bn_real F1[3], W1[3], F2[3], W2[3], A[3], Ce1[3][3], Ce2[3][3], Cs[3][3], bgp[3];
        int j, k;
        /* inclination I of a_b = -z: the tool's z axis is tilted I from
         * Up; pitch = 90 - I would put y along the hole; use roll instead:
         * z_b at angle I from Up through roll */
        conv_dcm(0.0, incs[i] * DEG, 37.0 * DEG, C1);
        /* R = Rot(a, beta) (v_b1 = R v_b2), C2 = C1 R */
        for (j = 0; j < 3; ++j)
          for (k = 0; k < 3; ++k)
            R[j][k] = cb * (j == k) + (1 - cb) * ab[j] * ab[k];
        R[0][1] -= sb * ab[2]; R[1][0] += sb * ab[2];
        R[0][2] += sb * ab[1]; R[2][0] -= sb * ab[1];
        R[1][2] -= sb * ab[0]; R[2][1] += sb * ab[0];
        for (j = 0; j < 3; ++j)
          for (k = 0; k < 3; ++k) C2[j][k] = C1[j][0] * R[0][k] + C1[j][1] * R[1][k] + C1[j][2] * R[2][k];
        to_body(C1, fl, f1); to_body(C1, wl, w1);
        to_body(C2, fl, f2); to_body(C2, wl, w2);
        for (j = 0; j < 3; ++j) {
          F1[j] = RL(f1[j] + bav[j]); W1[j] = RL(w1[j] + bgv[j]);
          F2[j] = RL(f2[j] + bav[j]); W2[j] = RL(w2[j] + bgv[j]);
          A[j] = RL(ab[j]);
        }
        check_true("two-position returns OK",
                   bn_align_two_position(F1, W1, F2, W2, A, RL(betas[m]), Ce1, Ce2, bgp, NULL) == BN_OK);
        bn_align_coarse(F1, W1, Cs);
        eps1[2] = az_err(Cs, C1);
        eps2[2] = az_err(Ce1, C1);
        /* closed forms.  With exact gravity the gyro part is exact: the
         * estimated East is w_l' x u_l = [We cos lat + b_N, -b_E, 0] (b_E,
         * b_N the bias's East and North components), an azimuth error of
         * atan2(-b_E, We cos lat + b_N) (b_N is 6 % of the horizontal Earth
         * rate here, so the first-order -b_E/(We cos lat) would be 6 % off).
         * The accelerometer bias's East component tilts Up toward East by
         * b_aE/g and leaks We sin lat: + tan(lat) b_aE/g (first order; the
         * neglected products, tilt times bias/Earth rate, are ~2e-4 x 0.1 =
         * 2e-5 rad here: tolerance 5e-5 rad).  Two positions leave
         * only the axial parts a (a . b). */
        for (j = 0; j < 3; ++j) { e1[j] = C1[0][j]; n1[j] = C1[1][j]; }
        {
          double bE = dot3(e1, bgv), bN = dot3(n1, bgv), baE = dot3(e1, bav);
          double ea = dot3(e1, ab), na = dot3(n1, ab), abg = dot3(ab, bgv), abA = dot3(ab, bav);
          pred1 = atan2(-bE, WE * cos(lat) + bN) + tan(lat) * baE / g;
          pred2 = atan2(-ea * abg, WE * cos(lat) + na * abg) + tan(lat) * ea * abA / g;
        }
        snprintf(label, sizeof label, "1-pos azimuth err = closed form (rad) I=%g beta=%.0f", incs[i],
                 betas[m] / DEG);
        check_near(label, eps1[2], pred1, 5e-5, 0.0);
        snprintf(label, sizeof label, "2-pos azimuth err = closed form (rad) I=%g beta=%.0f", incs[i],
                 betas[m] / DEG);
        check_near(label, eps2[2], pred2, 5e-5, 0.0);
        for (j = 0; j < 3; ++j) {
          double perp = bgv[j] - ab[j] * (ab[0] * bgv[0] + ab[1] * bgv[1] + ab[2] * bgv[2]);
          snprintf(label, sizeof label, "cross-axial gyro bias[%d] (rad/s) I=%g beta=%.0f", j, incs[i],
                   betas[m] / DEG);
          check_near(label, (double)bgp[j], perp, BN_REAL_IS_FLOAT ? 2e-10 : 1e-17, 0.0);
        }
        snprintf(label, sizeof label, "improvement factor 1-pos/2-pos = predicted, I=%g beta=%.0f",
                 incs[i], betas[m] / DEG);
        check_near(label, eps1[2] / eps2[2], pred1 / pred2, 0.0, 0.02);
        {
          double e2b[3];
          err_vec(Ce2, C2, e2b);
          err_vec(Ce1, C1, eps1);
          snprintf(label, sizeof label, "position-2 attitude error = position 1's (rad) I=%g", incs[i]);
          check_near(label, e2b[2], eps1[2], BN_REAL_IS_FLOAT ? 2e-6 : 1e-12, 0.0);
        }
      }
  }

  /* 5. refusals */
  {
    bn_real f[3] = {RL(0.0), RL(0.0), RL(0.1)}, w[3] = {RL(0.0), RL(1e-5), RL(1e-5)}, C[3][3];
    check_true("free fall refused (BN_E_SINGULAR)", bn_align_coarse(f, w, C) == BN_E_SINGULAR);
    f[2] = RL(9.8);
    w[1] = RL(0.0);
    check_true("Earth rate parallel to gravity refused (pole)", bn_align_coarse(f, w, C) == BN_E_SINGULAR);
    w[0] = RL(NAN);
    check_true("NaN refused", bn_align_coarse(f, w, C) == BN_E_NANINF);
  }
  return check_failures();
}
