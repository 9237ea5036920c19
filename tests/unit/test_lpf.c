/*
 * test_lpf.c: the one-weight LMS canceller as a low-pass (bn_lpf.h) against
 * closed forms it did not compute:
 *  - |H(e^{j w dt})|^2 = mu^2 / (1 - 2(1-mu) cos(w dt) + (1-mu)^2), the
 *    transfer function of w(n) = (1-mu) w(n-1) + mu u(n), evaluated here in
 *    double: it must be 1/2 at the cut-off for the mu the library returns;
 *  - the step response: it must cross 1 - 1/e at t = 1/omega_c (the RC time
 *    constant; the discrete filter's -dt/ln(1-mu) equals it to second order);
 *  - the -3 dB point measured by driving sinusoids through bn_lpf_step and
 *    fitting amplitude and phase by least squares: the gain at 0.98 omega_c
 *    must exceed 1/sqrt(2) and the gain at 1.02 omega_c must be below it;
 *  - vibration suppression (thesis 3.3.1, Fig. 3.10): a 100 Hz vibration at
 *    400 Hz is attenuated by |H| of the closed form, 10x more at 0.02 rad/s
 *    than at 0.2 rad/s.
 */
#include <math.h>
#include <stdio.h>

#include "borenav/bn_lpf.h"
#include "check.h"

#define RL(x) ((bn_real)(x))
static const double PI = 3.14159265358979323846;

/* the denominator 1 - 2a cos th + a^2 written as mu^2 + 4a sin^2(th/2)
 * (identical algebra, no cancellation for small mu and th) */
static double H2(double mu, double th)
{
  double a = 1.0 - mu, s = sin(0.5 * th);
  return mu * mu / (mu * mu + 4.0 * a * s * s);
}

/* steady-state gain of the filter at omega (rad/s), measured: run 12 time
 * constants of transient, then fit y = A sin + B cos over >= 8 periods */
static double measured_gain(bn_real wc, bn_real dt, double omega)
{
  bn_lpf f;
  bn_lpf_cfg c = bn_lpf_cfg_default();
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0, det, A, B;
  long n, n0, n1;
  c.omega_c_rps = wc;
  c.dt_s = dt;
  c.start_at_first = 0;
  if (bn_lpf_init(&f, &c) != BN_OK) return -1.0;
  n0 = (long)(12.0 / ((double)wc * (double)dt));
  n1 = n0 + (long)(8.0 * 2.0 * PI / (omega * (double)dt)) + 1;
  for (n = 0; n < n1; ++n) {
    double t = (double)n * (double)dt;
    bn_real y;
    bn_lpf_step(&f, RL(sin(omega * t)), &y, NULL);
    if (n >= n0) {
      double s = sin(omega * t), co = cos(omega * t);
      ss += s * s; cc += co * co; sc += s * co;
      ys += (double)y * s; yc += (double)y * co;
    }
  }
  det = ss * cc - sc * sc;
  A = (ys * cc - yc * sc) / det;
  B = (yc * ss - ys * sc) / det;
  return sqrt(A * A + B * B);
}

int main(void)
{
  /* (omega_c, dt): the thesis's 0.02 rad/s at its 1 Hz and at the LN-200's
   * 400 Hz, its rejected 0.2 rad/s, and cut-offs up to 0.8 of Nyquist */
  const double cases[][2] = {{0.02, 1.0}, {0.02, 0.0025}, {0.2, 1.0}, {0.2, 0.0025},
                             {1.0, 0.5}, {2.5, 1.0}};
  char label[96];
  unsigned i;

  /* 1. the mu mapping puts |H|^2 = 1/2 exactly at the cut-off.  The mu the
   * library returns is a bn_real: |H|^2 moves by ~(d|H|^2/dmu) eps mu, so
   * 1e-13 in double; float rounds mu to 6e-8 relative and the sin() of a
   * small angle to 1 ulp: 2e-6 */
#if BN_REAL_IS_FLOAT
  const double tol_h2 = 2e-6, tol_tau = 1e-2;
#else
  const double tol_h2 = 1e-13, tol_tau = 1e-2;
#endif
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    double wc = cases[i][0], dt = cases[i][1];
    double mu = (double)bn_lpf_mu(RL(wc), RL(dt));
    snprintf(label, sizeof label, "|H|^2 at cut-off, wc=%g dt=%g", wc, dt);
    check_near(label, H2(mu, (double)RL(wc) * (double)RL(dt)), 0.5, tol_h2, 0.0);
    /* small-angle limit: mu = th - th^2/2 + O(th^3); the thesis's mu ~ wc T */
    if (wc * dt < 0.05) {
      double th = wc * dt;
      snprintf(label, sizeof label, "mu vs th - th^2/2, wc=%g dt=%g", wc, dt);
      check_near(label, mu, th - th * th / 2.0, 0.0, th * th + 1e-6);
    }
  }
  check_true("mu = 0 for omega_c dt >= pi", bn_lpf_mu(RL(4.0), RL(1.0)) == RL(0.0));
  check_true("mu = 0 for omega_c <= 0", bn_lpf_mu(RL(0.0), RL(1.0)) == RL(0.0));
  {
    bn_lpf f;
    bn_lpf_cfg c = bn_lpf_cfg_default();
    c.omega_c_rps = RL(-1.0);
    check_true("init refuses a negative cut-off", bn_lpf_init(&f, &c) == BN_E_ARG);
    c = bn_lpf_cfg_default();
    bn_lpf_init(&f, &c);
    check_true("step refuses NaN", bn_lpf_step(&f, RL(NAN), NULL, NULL) == BN_E_NANINF);
  }

  /* 2. step response from rest: crossing of 1 - 1/e (linear interpolation
   * between samples; 5 to 20000 samples per time constant) at
   * tau = (1/omega_c)(1 + (omega_c dt)^2/12): the RC time constant plus
   * the discrete filter's second-order term (series of -dt/ln(1-mu) with
   * the exact mu; 3.3e-3 relative at 0.2 rad/s and 1 Hz, 3.3e-5 at 0.02).
   * The linear interpolation of an exponential over a fifth of its time
   * constant errs by < 5e-4 relative: tolerance 1e-3.  The closed form
   * -dt/ln(1-mu) itself must match the series to 1e-4 (next term
   * O((omega_c dt)^4)).  Float accumulates w += mu e with mu = 5e-5 over
   * 2e4 steps: 1e-2 (tol_tau). */
  for (i = 0; i < 4; ++i) {
    double wc = cases[i][0], dt = cases[i][1], prev = 0.0, tcross = -1.0;
    double target = 1.0 - exp(-1.0);
    bn_lpf f;
    bn_lpf_cfg c = bn_lpf_cfg_default();
    long n;
    c.omega_c_rps = RL(wc);
    c.dt_s = RL(dt);
    c.start_at_first = 0;
    bn_lpf_init(&f, &c);
    for (n = 1; n < (long)(5.0 / (wc * dt)); ++n) {
      bn_real y;
      bn_lpf_step(&f, RL(1.0), &y, NULL);
      if ((double)y >= target && tcross < 0.0) {
        tcross = ((double)(n - 1) + (target - prev) / ((double)y - prev)) * dt;
        break;
      }
      prev = (double)y;
    }
    snprintf(label, sizeof label, "63%% time = (1+(wc dt)^2/12)/wc (s), wc=%g dt=%g", wc, dt);
    check_near(label, tcross, (1.0 + wc * wc * dt * dt / 12.0) / wc, 0.0,
               BN_REAL_IS_FLOAT ? tol_tau : 1e-3);
    snprintf(label, sizeof label, "discrete tau -dt/ln(1-mu) (s), wc=%g dt=%g", wc, dt);
    check_near(label, -dt / log(1.0 - (double)f.mu), (1.0 + wc * wc * dt * dt / 12.0) / wc, 0.0,
               BN_REAL_IS_FLOAT ? 1e-3 : 1e-4);
  }

  /* 3. -3 dB point measured with sinusoids, within 2 %: gain(0.98 wc) >
   * 1/sqrt 2 > gain(1.02 wc); and the gain at wc itself within 0.3 %
   * (the slope of |H| at the cut-off is -0.35 per unit relative frequency,
   * so 2 % in frequency is 0.7 % in gain) */
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    double wc = cases[i][0], dt = cases[i][1];
    double g0, glo, ghi;
    if (dt < 0.01 && wc < 0.1) continue; /* 0.02 rad/s at 400 Hz: 1.3e6 samples; covered by 1. */
    g0 = measured_gain(RL(wc), RL(dt), wc);
    glo = measured_gain(RL(wc), RL(dt), 0.98 * wc);
    ghi = measured_gain(RL(wc), RL(dt), 1.02 * wc);
    snprintf(label, sizeof label, "measured gain at cut-off, wc=%g dt=%g", wc, dt);
    check_near(label, g0, sqrt(0.5), 0.003, 0.0);
    snprintf(label, sizeof label, "-3 dB within 2%%: gain(0.98wc)>0.7071>gain(1.02wc) wc=%g", wc);
    check_true(label, glo > sqrt(0.5) && ghi < sqrt(0.5));
  }

  /* 4. the high-pass output is e(n) = u(n) - w(n-1) */
  {
    bn_lpf f;
    bn_lpf_cfg c = bn_lpf_cfg_default();
    bn_real lo_prev = RL(0.0), lo, hi;
    double maxd = 0.0;
    int n;
    c.start_at_first = 0;
    bn_lpf_init(&f, &c);
    for (n = 0; n < 200; ++n) {
      bn_real u = RL(sin(0.3 * n) + 0.01 * n);
      bn_lpf_step(&f, u, &lo, &hi);
      maxd = fmax(maxd, fabs((double)hi - ((double)u - (double)lo_prev)));
      lo_prev = lo;
    }
    check_near("high-pass = u - previous low-pass", maxd, 0.0, 4.0 * (double)BN_EPS * 10.0, 0.0);
  }

  /* 5. vibration (thesis 3.3.1): 400 Hz samples of a slow orientation rate
   * (0.5 deg/s ramp-free constant) plus 100 Hz vibration of amplitude
   * 1 rad/s; the residual 100 Hz amplitude after the filter must be the
   * closed-form |H(e^{j 2 pi 100 dt})| within 2 %, and 10x smaller at
   * 0.02 rad/s than at 0.2 rad/s (|H| ~ omega_c/omega far above the cut-off,
   * but aliased at Nyquist/2: the exact ratio is computed here). */
  {
    double wcs[2] = {0.02, 0.2}, amp[2], dt = 0.0025, wv = 2.0 * PI * 100.0;
    int j;
    for (j = 0; j < 2; ++j) {
      bn_lpf f;
      bn_lpf_cfg c = bn_lpf_cfg_default();
      long n, n0 = 100000, n1 = 140000;
      double ss = 0, cc = 0, ys = 0, yc = 0, want;
      c.omega_c_rps = RL(wcs[j]);
      c.dt_s = RL(dt);
      bn_lpf_init(&f, &c);
      for (n = 0; n < n1; ++n) {
        double t = (double)n * dt;
        bn_real y;
        bn_lpf_step(&f, RL(0.5 * PI / 180.0 + sin(wv * t + 0.3)), &y, NULL);
        if (n >= n0) {
          /* at 100 Hz and 400 Hz sin and cos are orthogonal over whole periods */
          ss += sin(wv * t) * sin(wv * t); cc += cos(wv * t) * cos(wv * t);
          ys += ((double)y - 0.5 * PI / 180.0) * sin(wv * t);
          yc += ((double)y - 0.5 * PI / 180.0) * cos(wv * t);
        }
      }
      amp[j] = sqrt((ys / ss) * (ys / ss) + (yc / cc) * (yc / cc));
      want = sqrt(H2((double)f.mu, wv * dt));
      snprintf(label, sizeof label, "100 Hz residual amplitude, wc=%g", wcs[j]);
      check_near(label, amp[j], want, 0.0, BN_REAL_IS_FLOAT ? 0.1 : 0.02);
    }
    check_near("vibration suppression ratio 0.2 vs 0.02 rad/s", amp[1] / amp[0],
               sqrt(H2((double)bn_lpf_mu(RL(0.2), RL(dt)), wv * dt) /
                    H2((double)bn_lpf_mu(RL(0.02), RL(dt)), wv * dt)),
               0.0, BN_REAL_IS_FLOAT ? 0.1 : 0.02);
  }
  /* 6. six channels on a bn_sample: the rates are filtered, so constant
   * rates pass unchanged whatever dt (DC gain 1, start at the first sample),
   * and a step in f_z after 50 s of 1 Hz samples reaches 63 %; NaN and
   * dt <= 0 are refused with the state unchanged */
  {
    bn_lpf_imu f;
    bn_lpf_cfg c = bn_lpf_cfg_default();
    bn_sample s, o;
    int n, j;
    double worst = 0.0;
    bn_lpf_imu_init(&f, &c);
    for (n = 0; n < 20; ++n) {
      double dt = (n % 3 == 0) ? 1.5 : 1.0;
      s.dt_s = RL(dt);
      for (j = 0; j < 3; ++j) {
        s.dtheta_b[j] = RL(1e-4 * (j + 1) * dt);
        s.dv_b[j] = RL((j == 2 ? 9.8 : 0.1 * j) * dt);
      }
      bn_lpf_imu_step(&f, &s, &o);
      for (j = 0; j < 3; ++j) {
        worst = fmax(worst, fabs((double)o.dtheta_b[j] / dt - 1e-4 * (j + 1)) / 1e-4);
        worst = fmax(worst, fabs((double)o.dv_b[j] / dt - (j == 2 ? 9.8 : 0.1 * j)) / 9.8);
      }
    }
    check_near("imu: constant rates pass with varying dt (relative)", worst, 0.0,
               BN_REAL_IS_FLOAT ? 1e-6 : 1e-14, 0.0);
    {
      bn_real y0 = RL(0.0);
      s.dt_s = RL(1.0);
      for (j = 0; j < 3; ++j) { s.dtheta_b[j] = RL(0.0); s.dv_b[j] = RL(0.0); }
      s.dv_b[2] = RL(10.8);
      for (n = 0; n < 50; ++n) bn_lpf_imu_step(&f, &s, &o);
      y0 = o.dv_b[2];
      /* from 9.8 toward 10.8: after 50 samples 1 - (1-mu)^50 of the step
       * (63.2 % at tau = 50.0017 s, so 63.21 % minus a hair) */
      check_near("imu: step in f_z after 50 s at 0.02 rad/s (fraction)", (double)y0 - 9.8,
                 1.0 - pow(1.0 - (double)f.ch[5].mu, 50.0), BN_REAL_IS_FLOAT ? 2e-5 : 1e-12, 0.0);
      check_near("... which is 1 - 1/e to 3e-5", (double)y0 - 9.8, 1.0 - exp(-1.0), 3e-5 + (BN_REAL_IS_FLOAT ? 2e-5 : 0.0), 0.0);
      s.dv_b[0] = RL(NAN);
      check_true("imu: NaN refused", bn_lpf_imu_step(&f, &s, &o) == BN_E_NANINF);
      check_true("imu: state unchanged after NaN", f.ch[5].w == y0);
      s.dv_b[0] = RL(0.0);
      s.dt_s = RL(0.0);
      check_true("imu: dt = 0 refused", bn_lpf_imu_step(&f, &s, &o) == BN_E_ARG);
    }
  }
  return check_failures();
}
