/*
 * bench_frontend: ns per step of the front-end core modules and their
 * memory per instance (docs/frontend.md):
 *  - bn_flp_step for M = 50 and 300, LMS and NLMS (the inner loops are two
 *    M-long dot/axpy passes);
 *  - bn_lpf_imu_step (six channels), bn_calib_apply, bn_align_coarse;
 *  - bytes: sizeof the instance structs, and for the FLP the caller-owned
 *    taps and history, (BN_FLP_TAPS_LEN(M) + BN_FLP_HIST_LEN(M)) reals.
 * A benchmark program, not a test: `cmake --build build/dbl --target bench`
 * or `build/dbl/tests/bench_frontend [steps]`.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "borenav/bn_align.h"
#include "borenav/bn_calib.h"
#include "borenav/bn_flp.h"
#include "borenav/bn_lpf.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static bn_real g_in[1024];

static double bench_flp(unsigned M, int normalized, long n, double *sink)
{
  static bn_real w[300], h[600];
  bn_flp f;
  bn_flp_cfg c = bn_flp_cfg_default((uint16_t)M);
  double t0, t1;
  long k;
  bn_real y = BN_R(0.0), acc = BN_R(0.0);
  c.normalized = (uint8_t)normalized;
  c.mu = normalized ? BN_R(0.01) : BN_R(1e-4);
  bn_flp_init(&f, &c, w, h);
  t0 = now_s();
  for (k = 0; k < n; ++k) {
    bn_flp_step(&f, g_in[k & 1023], &y, NULL);
    acc += y;
  }
  t1 = now_s();
  *sink += (double)acc;
  return (t1 - t0) / (double)n * 1e9;
}

int main(int argc, char **argv)
{
  long n = (argc > 1) ? atol(argv[1]) : 400000L;
  double sink = 0.0, t0, t1;
  long k;
  int i;
  unsigned Ms[2] = {50u, 300u};
  srand(1);
  for (i = 0; i < 1024; ++i) g_in[i] = (bn_real)(1e-5 + 2e-5 * ((double)rand() / RAND_MAX - 0.5));
  printf("bench_frontend (%s build), %ld steps each\n", BN_REAL_IS_FLOAT ? "float" : "double", n);
  for (i = 0; i < 2; ++i) {
    unsigned M = Ms[i];
    double lms = bench_flp(M, 0, n, &sink), nlms = bench_flp(M, 1, n, &sink);
    printf("bn_flp_step M = %3u: LMS %.1f ns, NLMS %.1f ns per step; memory per channel %u B "
           "(instance %u B + taps %u B + history %u B)\n",
           M, lms, nlms,
           (unsigned)(sizeof(bn_flp) + (BN_FLP_TAPS_LEN(M) + BN_FLP_HIST_LEN(M)) * sizeof(bn_real)),
           (unsigned)sizeof(bn_flp), (unsigned)(BN_FLP_TAPS_LEN(M) * sizeof(bn_real)),
           (unsigned)(BN_FLP_HIST_LEN(M) * sizeof(bn_real)));
  }
  {
    bn_lpf_imu f;
    bn_lpf_cfg c = bn_lpf_cfg_default();
    bn_sample s;
    c.dt_s = BN_R(0.0025);
    bn_lpf_imu_init(&f, &c);
    s.dt_s = BN_R(0.0025);
    t0 = now_s();
    for (k = 0; k < n; ++k) {
      for (i = 0; i < 3; ++i) {
        s.dtheta_b[i] = g_in[(k + i) & 1023] * BN_R(0.0025);
        s.dv_b[i] = (g_in[(k + 3 + i) & 1023] + BN_R(9.8)) * BN_R(0.0025);
      }
      bn_lpf_imu_step(&f, &s, &s);
      sink += (double)s.dv_b[2];
    }
    t1 = now_s();
    printf("bn_lpf_imu_step (6 channels): %.1f ns per sample; instance %u B\n",
           (t1 - t0) / (double)n * 1e9, (unsigned)sizeof(bn_lpf_imu));
  }
  {
    bn_calib c;
    bn_calib_params p = bn_calib_params_zero();
    bn_sample s, o;
    p.accel_bias_mps2[0] = BN_R(0.001);
    p.accel_sm[0][1] = BN_R(1e-4);
    bn_calib_init(&c, &p);
    s.dt_s = BN_R(0.0025);
    t0 = now_s();
    for (k = 0; k < n; ++k) {
      for (i = 0; i < 3; ++i) {
        s.dtheta_b[i] = g_in[(k + i) & 1023];
        s.dv_b[i] = g_in[(k + 3 + i) & 1023];
      }
      bn_calib_apply(&c, &s, &o);
      sink += (double)o.dv_b[1];
    }
    t1 = now_s();
    printf("bn_calib_apply: %.1f ns per sample; instance %u B\n", (t1 - t0) / (double)n * 1e9,
           (unsigned)sizeof(bn_calib));
  }
  {
    bn_real f[3] = {BN_R(0.1), BN_R(0.2), BN_R(9.8)}, w[3], C[3][3];
    t0 = now_s();
    for (k = 0; k < n; ++k) {
      w[0] = g_in[k & 1023];
      w[1] = BN_R(4.5e-5);
      w[2] = BN_R(5.6e-5);
      bn_align_coarse(f, w, C);
      sink += (double)C[0][0];
    }
    t1 = now_s();
    printf("bn_align_coarse: %.1f ns per call\n", (t1 - t0) / (double)n * 1e9);
  }
  printf("(sink %g)\n", sink);
  return 0;
}
