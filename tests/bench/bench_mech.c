/*
 * bench_mech: ns per mechanization step (exact update with and without
 * coning/sculling, the thesis's first-order update), on a 400 Hz rotating
 * and moving input, and the state struct sizes.  A benchmark program, not a
 * test: run it with `cmake --build build/default --target bench` or directly,
 * `build/default/tests/bench_mech [steps]`; docs/benchmarks.md has the
 * figures and the machine.
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "borenav/bn_mech.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double run(long n, int coning, int first_order, int fast_rotation, double *sink)
{
  bn_mech m;
  bn_mech_cfg cfg = bn_mech_cfg_default();
  bn_nav_state x0;
  bn_real v0[3] = {BN_R(0.1), BN_R(0.2), BN_R(0.0)};
  bn_sample s[64];
  double t0, t1;
  long k;
  int i;
  cfg.coning = cfg.sculling = (uint8_t)coning;
  cfg.first_order = (uint8_t)first_order;
  bn_nav_state_set(&x0, BN_R(0.8915), BN_R(-1.992), BN_R(1106.6), v0, BN_R(0.01), BN_R(0.02),
                   BN_R(1.7));
  bn_mech_init(&m, &cfg, &x0);
  /* a varying input so nothing is constant-folded: gravity plus a small
   * oscillation, rates of 1 deg/s or (fast) 720 deg/s, 120 rpm string rotation */
  for (i = 0; i < 64; ++i) {
    double ph = 0.1 * i, w = fast_rotation ? 12.566 : 0.01745;
    s[i].dt_s = BN_R(0.0025);
    s[i].dtheta_b[0] = (bn_real)(1e-6 * sin(ph));
    s[i].dtheta_b[1] = (bn_real)(1e-6 * cos(ph));
    s[i].dtheta_b[2] = (bn_real)(w * 0.0025);
    s[i].dv_b[0] = (bn_real)(0.0002 * sin(ph));
    s[i].dv_b[1] = (bn_real)(0.0003 * cos(ph));
    s[i].dv_b[2] = (bn_real)(9.81 * 0.0025);
  }
  t0 = now_s();
  for (k = 0; k < n; ++k) bn_mech_step(&m, &s[k & 63]);
  t1 = now_s();
  *sink += (double)m.x.v_l[0];
  return (t1 - t0) / (double)n * 1e9;
}

int main(int argc, char **argv)
{
  long n = (argc > 1) ? atol(argv[1]) : 4000000L;
  double sink = 0.0;
  printf("bench_mech: bn_real = %s, %ld steps per case\n", BN_REAL_IS_FLOAT ? "float" : "double", n);
  printf("  sizeof(bn_nav_state) = %u bytes, sizeof(bn_mech) = %u bytes\n",
         (unsigned)sizeof(bn_nav_state), (unsigned)sizeof(bn_mech));
  run(n / 10, 1, 0, 0, &sink); /* warm-up */
  printf("  exact update, coning+sculling, slow rotation (residual path): %6.1f ns/step\n",
         run(n, 1, 0, 0, &sink));
  printf("  exact update, coning+sculling, 120 rpm (direct path):        %6.1f ns/step\n",
         run(n, 1, 0, 1, &sink));
  printf("  exact update, no coning/sculling, 120 rpm:                   %6.1f ns/step\n",
         run(n, 0, 0, 1, &sink));
  printf("  thesis first-order update:                                   %6.1f ns/step\n",
         run(n, 0, 1, 0, &sink));
  printf("  (checksum %g)\n", sink);
  return 0;
}
