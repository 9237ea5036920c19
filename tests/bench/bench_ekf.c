/*
 * bench_ekf: ns per filter prediction and per scalar update with 15 and 21
 * states and with the drilling states (19: 15 + the along-hole distance +
 * the hole line, what `replay --depth --hole-line` runs; 26: all of them), ns per bn_ekf_accumulate, ns per bn_nav_step (the whole per-sample
 * path at 400 Hz with a 10 Hz prediction and ZUPT/ZARU at rest), and the
 * struct sizes.  A benchmark program, not a test:
 * `build/default/tests/bench_ekf [reps]`; figures in docs/benchmarks.md.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "borenav/bn_math.h"
#include "borenav/bn_nav.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* mode 0: 15 states, 1: 21 (scale factors), 2: 19 (15 + along-hole 1 +
 * hole line 3), 3: 26 (21 + along-hole 2 + hole line 3) */
static void setup(bn_ekf *f, bn_nav_state *x, int mode)
{
  bn_ekf_cfg c = bn_ekf_cfg_default();
  bn_real v0[3] = {0, 0, 0};
  c.scale_states = (uint8_t)(mode == 1 || mode == 3);
  if (mode >= 2) {
    c.along_hole = (uint8_t)(mode == 3 ? 2 : 1);
    c.md_scale_sigma = BN_R(1e-4);
    c.hole_line = 1;
  }
  bn_ekf_init(f, &c);
  if (mode >= 2) {
    bn_ekf_along_hole_start(f, 100.0, BN_R(0.02));
    bn_ekf_hole_line_start(f, NULL, BN_R(0.01));
  }
  bn_nav_state_set(x, BN_R(0.8915), BN_R(-1.992), BN_R(1106.6), v0, BN_R(0.01), BN_R(0.02), BN_R(1.7));
}

int main(int argc, char **argv)
{
  long reps, k;
  static bn_ekf f;
  static bn_nav nav;
  bn_nav_state x;
  bn_sample s;
  const bn_earth *E = bn_earth_wgs84();
  double t0, t1, sink = 0.0;
  int scale, j;
#if BN_REAL_IS_FLOAT && defined(__SSE__)
  /* as the CLI does in the float build (cli/main.cpp): x86 handles
   * subnormals in microcode; FTZ|DAZ unless told "--subnormals" */
  if (!(argc > 2 && argv[2][0] == 's')) _mm_setcsr(_mm_getcsr() | 0x8040);
#endif
  reps = (argc > 1) ? atol(argv[1]) : 20000L;
  s.dt_s = BN_R(0.0025);
  bn_v3_set(s.dtheta_b, BN_R(1e-7), BN_R(1.2e-7), BN_R(0.5e-7));
  bn_v3_set(s.dv_b, BN_R(0.0001), BN_R(-0.0002), BN_R(9.81 * 0.0025));
  printf("bench_ekf: bn_real = %s\n", BN_REAL_IS_FLOAT ? "float" : "double");
  printf("  sizeof(bn_ekf) = %u bytes, sizeof(bn_nav) = %u bytes\n", (unsigned)sizeof(bn_ekf),
         (unsigned)sizeof(bn_nav));
  for (scale = 0; scale <= 3; ++scale) {
    setup(&f, &x, scale);
    t0 = now_s();
    for (k = 0; k < reps; ++k) {
      for (j = 0; j < 40; ++j) bn_ekf_accumulate(&f, &x, E, &s);
      bn_ekf_predict(&f, &x, E);
    }
    t1 = now_s();
    {
      double acc_ns, pred_ns;
      double ta0 = now_s();
      for (k = 0; k < reps * 40; ++k) bn_ekf_accumulate(&f, &x, E, &s);
      acc_ns = (now_s() - ta0) / (double)(reps * 40) * 1e9;
      pred_ns = (t1 - t0) / (double)reps * 1e9 - 40.0 * acc_ns;
      printf("  %d states: accumulate %.1f ns/sample, predict %.0f ns\n", (int)f.n, acc_ns,
             pred_ns);
    }
    {
      bn_real h[BN_EKF_NMAX] = {0};
      bn_ekf_innov inf;
      h[BN_EKF_VEL + 1] = BN_R(1.0);
      t0 = now_s();
      for (k = 0; k < reps * 10; ++k) {
        bn_ekf_update(&f, h, BN_R(1e-4), BN_R(1e-6), BN_R(1e9), &inf);
        sink += (double)inf.innov;
      }
      t1 = now_s();
      printf("  %d states: scalar update (Joseph, O(n^2)) %.0f ns\n", (int)f.n,
             (t1 - t0) / (double)(reps * 10) * 1e9);
    }
  }
  {
    bn_nav_cfg c = bn_nav_cfg_default(BN_R(400.0));
    bn_nav_state x0;
    bn_real C[3][3];
    double w_ie[3] = {0.0, 7.292115e-5 * cos(0.8915), 7.292115e-5 * sin(0.8915)};
    long n = reps * 40;
    int i;
    setup(&f, &x0, 0);
    c.zupt.g_mps2 = bn_earth_gravity(E, BN_R(0.8915), BN_R(1106.6));
    bn_nav_init(&nav, &c, &x0);
    bn_euler_to_dcm(BN_R(0.01), BN_R(0.02), BN_R(1.7), C);
    for (i = 0; i < 3; ++i) {
      s.dtheta_b[i] = (bn_real)(((double)C[1][i] * w_ie[1] + (double)C[2][i] * w_ie[2]) * 0.0025);
      s.dv_b[i] = (bn_real)((double)C[2][i] * (double)c.zupt.g_mps2 * 0.0025);
    }
    t0 = now_s();
    for (k = 0; k < n; ++k) bn_nav_step(&nav, &s);
    t1 = now_s();
    printf("  bn_nav_step at rest, 400 Hz, 10 Hz prediction + ZUPT + ZARU: %.0f ns/sample "
           "(%u ZUPT epochs)\n", (t1 - t0) / (double)n * 1e9, (unsigned)nav.n_zupt);
  }
  printf("  (checksum %g)\n", sink);
  return 0;
}
