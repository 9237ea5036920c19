/*
 * test_flp.c: the LMS forward linear predictor (bn_flp.h) against closed
 * forms it did not compute:
 *  - a pure sinusoid obeys x(n) = 2 cos(w) x(n-1) - x(n-2) exactly, so the
 *    2-tap predictor's Wiener solution is [2 cos w, -1] with zero error; LMS
 *    with the thesis's mu = 1/(lambda_max + lambda_min) (eigenvalues of
 *    R = (A^2/2) [[1, cos w], [cos w, 1]]: (A^2/2)(1 +- cos w), so mu = 1/A^2)
 *    and NLMS must both converge to it;
 *  - white noise of variance s^2 about a mean c, without mean removal:
 *    R = s^2 I + c^2 1 1^T, p = c^2 1, so w_o = c^2/(s^2 + M c^2) 1 and the
 *    DC gain (weight sum) is M c^2/(s^2 + M c^2) < 1;
 *  - with the mean removed the DC gain is exactly 1 and the output of white
 *    noise is its mean (the optimal predictor of white noise is zero);
 *  - the stability check mu M P < 2 refuses the thesis's mu when it was
 *    estimated on mean-removed data and the filter runs on the biased
 *    channel, which then diverges, as the check predicts;
 *  - warm-up (BN_FLAGGED for the first M samples), bad input.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_flp.h"
#include "check.h"
#include "test_rng.h"

#define RL(x) ((bn_real)(x))

int main(void)
{
  char label[96];

  /* 1. sinusoid, 2 taps */
  {
    const double ws[3] = {0.1, 0.5, 2.0};
    int i, mode;
    for (mode = 0; mode < 2; ++mode)
      for (i = 0; i < 3; ++i) {
        bn_real w[BN_FLP_TAPS_LEN(2)], h[BN_FLP_HIST_LEN(2)];
        bn_flp f;
        bn_flp_cfg c = bn_flp_cfg_default(2);
        double om = ws[i], A = 1.5, lmax = A * A / 2 * (1 + fabs(cos(om))),
               lmin = A * A / 2 * (1 - fabs(cos(om)));
        long n, N;
        c.mean_mode = BN_FLP_MEAN_NONE;
        c.normalized = (uint8_t)mode;
        c.mu = mode ? RL(0.5) : RL(1.0 / (lmax + lmin));
        c.input_power = mode ? RL(0.0) : RL(A * A / 2);
        check_true("init", bn_flp_init(&f, &c, w, h) == BN_OK);
        /* slowest mode (1 - mu lambda_min)^n; 40 / (mu lambda_min) steps
         * leave e^-40 of the initial error (NLMS: lambda / |x|^2 ~ 1/2) */
        N = (long)(40.0 / ((mode ? 0.25 : 1.0 / (lmax + lmin)) * lmin) * (mode ? 1.0 / (A * A) : 1.0)) + 100;
        if (mode) N = (long)(40.0 / (0.5 * (1 - fabs(cos(om))) / 2)) + 100;
        for (n = 0; n < N; ++n) bn_flp_step(&f, RL(A * sin(om * (double)n + 0.2)), NULL, NULL);
        /* double: e^-40 of the start plus rounding, 1e-9; float: the
         * input itself is rounded to 6e-8 relative, so the error floor is
         * ~1e-7 / (1 - cos w) in the weights: 2e-4 at w = 0.1 */
        snprintf(label, sizeof label, "%s w1 = 2cos(w), w=%g", mode ? "NLMS" : "LMS", om);
        check_near(label, (double)w[0], 2 * cos(om), BN_REAL_IS_FLOAT ? 2e-4 : 1e-9, 0.0);
        snprintf(label, sizeof label, "%s w2 = -1, w=%g", mode ? "NLMS" : "LMS", om);
        check_near(label, (double)w[1], -1.0, BN_REAL_IS_FLOAT ? 2e-4 : 1e-9, 0.0);
      }
  }

  /* 2. white noise about a mean, no mean removal: Wiener taps and DC gain.
   * The weights are averaged over the last half of the run.  LMS sits off
   * the Wiener solution by O(mu M P) (the independence assumption fails
   * for a tap line; measured: 0.011 low at mu M P = 0.02, 0.0025 at 0.004),
   * so mu M P = 0.004 and tolerance 0.01 on the sum, 0.05 on one tap (its
   * weight noise is sqrt(mu J_min/2) = 0.01 with 1e6-sample averaging). */
  {
    enum { M = 10 };
    bn_real w[M], h[2 * M];
    bn_flp f;
    bn_flp_cfg c = bn_flp_cfg_default(M);
    test_rng r;
    double cm = 1.0, s = 1.0, sum = 0.0, want = M * cm * cm / (s * s + M * cm * cm);
    long n, N = 1000000, cnt = 0;
    test_rng_seed(&r, 7);
    c.mean_mode = BN_FLP_MEAN_NONE;
    c.normalized = 0;
    c.mu = RL(0.004 / (M * (s * s + cm * cm)));
    c.input_power = RL(s * s + cm * cm);
    bn_flp_init(&f, &c, w, h);
    for (n = 0; n < N; ++n) {
      bn_flp_step(&f, RL(cm + s * test_rng_normal(&r)), NULL, NULL);
      if (n >= N / 2) {
        sum += (double)bn_flp_weight_sum(&f);
        ++cnt;
      }
    }
    check_near("DC gain without mean removal = Mc^2/(s^2+Mc^2)", sum / (double)cnt, want, 0.01, 0.0);
    check_near("tap 1 = c^2/(s^2+Mc^2)", (double)w[0], cm * cm / (s * s + M * cm * cm), 0.05, 0.0);
  }

  /* 3. mean removed (running): the output of white noise about c has mean
   * c (DC gain 1) and its spread is far below the input's (the predictor
   * of white noise tends to zero; what is left is the running mean's and
   * the taps' noise).  Mean of 1e5 outputs: the running mean's error over
   * a 3600-sample window is s/sqrt(3600) = 0.017 with a long correlation;
   * tolerance 0.02 */
  {
    enum { M = 20 };
    bn_real w[M], h[2 * M];
    bn_flp f;
    bn_flp_cfg c = bn_flp_cfg_default(M);
    test_rng r;
    double cm = 5.0, s = 0.1, m1 = 0, m2 = 0;
    long n, N = 100000, cnt = 0;
    test_rng_seed(&r, 11);
    c.mu = RL(0.01);
    bn_flp_init(&f, &c, w, h);
    for (n = 0; n < N; ++n) {
      bn_real y;
      bn_status st = bn_flp_step(&f, RL(cm + s * test_rng_normal(&r)), &y, NULL);
      if (n < M && st != BN_FLAGGED) check_true("warm-up flagged", 0);
      if (n >= 10000) {
        m1 += (double)y;
        m2 += ((double)y - cm) * ((double)y - cm);
        ++cnt;
      }
    }
    check_near("mean-removed FLP: output mean = input mean", m1 / (double)cnt, cm, 0.02 * s / 0.1, 0.0);
    snprintf(label, sizeof label, "output sd %.4g < 0.3 input sd %.4g", sqrt(m2 / (double)cnt), s);
    check_true(label, sqrt(m2 / (double)cnt) < 0.3 * s);
  }

  /* 4. stability: mu estimated on mean-removed data (lambda = s^2 for white
   * noise: mu = 1/(2 s^2)) applied to the biased channel (c = 9.8, the
   * vertical accelerometer): mu M P = M (s^2 + c^2)/(2 s^2) >> 2 */
  {
    enum { M = 50 };
    bn_real w[M], h[2 * M];
    bn_flp f;
    bn_flp_cfg c = bn_flp_cfg_default(M);
    test_rng r;
    double s = 0.001, cm = 9.8;
    long n;
    int diverged = 0;
    test_rng_seed(&r, 3);
    c.mean_mode = BN_FLP_MEAN_NONE;
    c.normalized = 0;
    c.mu = RL(1.0 / (2 * s * s));
    c.input_power = RL(s * s + cm * cm);
    check_true("init refuses mu M P >= 2 (biased channel)", bn_flp_init(&f, &c, w, h) == BN_E_RANGE);
    check_true("check_mu refuses it", bn_flp_check_mu(c.mu, M, c.input_power) == BN_E_RANGE);
    check_true("check_mu accepts 1.9/(M P)",
               bn_flp_check_mu(RL(1.9 / (M * (s * s + cm * cm))), M, c.input_power) == BN_OK);
    c.input_power = RL(0.0); /* unchecked: it must diverge */
    bn_flp_init(&f, &c, w, h);
    for (n = 0; n < 2000 && !diverged; ++n)
      if (bn_flp_step(&f, RL(cm + s * test_rng_normal(&r)), NULL, NULL) == BN_E_STATE) diverged = 1;
    check_true("the unchecked thesis mu diverges on the biased channel (BN_E_STATE)", diverged);
    /* with the mean removed, 1/(lmax + lmin) = 1/(2 s^2) is the thesis's
     * own rule on white noise, and still fails the mean-square bound for
     * M > 4: mu M P = M/2 (the effective NLMS step mu |x|^2 ~ M/2 > 2) */
    c.mean_mode = BN_FLP_MEAN_RUNNING;
    c.input_power = RL(s * s);
    check_true("mean removed: the thesis mu 1/(2 s^2) still refused for M = 50",
               bn_flp_init(&f, &c, w, h) == BN_E_RANGE);
    c.input_power = RL(0.0);
    bn_flp_init(&f, &c, w, h);
    diverged = 0;
    for (n = 0; n < 5000 && !diverged; ++n)
      if (bn_flp_step(&f, RL(cm + s * test_rng_normal(&r)), NULL, NULL) == BN_E_STATE) diverged = 1;
    check_true("... and it diverges there too", diverged);
  }

  /* 5. bad input */
  {
    bn_real w[4], h[8];
    bn_flp f;
    bn_flp_cfg c = bn_flp_cfg_default(4);
    check_true("NLMS mu >= 2 refused", (c.mu = RL(2.0), bn_flp_init(&f, &c, w, h) == BN_E_ARG));
    c = bn_flp_cfg_default(0);
    check_true("order 0 refused", bn_flp_init(&f, &c, w, h) == BN_E_ARG);
    c = bn_flp_cfg_default(4);
    check_true("NULL taps refused", bn_flp_init(&f, &c, NULL, h) == BN_E_ARG);
    bn_flp_init(&f, &c, w, h);
    check_true("NaN refused", bn_flp_step(&f, RL(NAN), NULL, NULL) == BN_E_NANINF);
    check_true("state untouched after NaN", f.n == 0u);
  }
  return check_failures();
}
