/*
 * bench_survey: ns per call of the survey functions (minimum curvature in
 * double and in bn_real, interpolation, drilling angles from the DCM and from
 * sensor triads) and the sizes of the survey structs.  A benchmark program,
 * not a test: run it with `cmake --build build/default --target bench` or
 * directly, `build/default/tests/bench_survey [calls]`; docs/survey.md has
 * the figures and the machine.
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "borenav/bn_math.h"
#include "borenav/bn_survey.h"

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#define NS 64

int main(int argc, char **argv)
{
  long n = (argc > 1) ? atol(argv[1]) : 2000000L, k;
  double t0, sink = 0.0;
  double inc[NS], azi[NS];
  bn_real C[NS][3][3], f[NS][3], v[NS][3];
  bn_survey_tool_cfg cfg = bn_survey_tool_cfg_default();
  bn_survey_tool tool;
  int i;
  if (n <= 0) n = 2000000L;
  bn_survey_tool_init(&tool, &cfg);
  /* varying stations and attitudes so nothing is constant-folded */
  for (i = 0; i < NS; ++i) {
    bn_real q[4];
    inc[i] = 0.02 * i + 0.1;
    azi[i] = 0.09 * i;
    q[0] = (bn_real)(0.3 + 0.01 * i); q[1] = BN_R(-0.5); q[2] = (bn_real)(0.7 - 0.02 * i); q[3] = BN_R(0.2);
    bn_q_normalize(q);
    bn_q_to_dcm(q, C[i]);
    bn_v3_set(f[i], C[i][2][0] * BN_R(9.8), C[i][2][1] * BN_R(9.8), C[i][2][2] * BN_R(9.8));
    bn_v3_set(v[i], C[i][1][0], C[i][1][1], C[i][1][2]);
  }
  {
    bn_survey_station_d s1 = {0.0, 0.1, 0.2, 0.0, 0.0, 0.0}, s2;
    t0 = now_s();
    for (k = 0; k < n; ++k) {
      int j = (int)(k & (NS - 1));
      s2.md_m = s1.md_m + 30.0;
      s2.inc_rad = inc[j];
      s2.azi_rad = azi[j];
      bn_survey_next_d(&s1, &s2, NULL);
      s1 = s2;
    }
    printf("bn_survey_next_d          %7.1f ns/call\n", (now_s() - t0) / (double)n * 1e9);
    sink += s1.tvd_m;
  }
  {
    bn_survey_station s1, s2;
    bn_survey_station_init(&s1, BN_R(0.0), BN_R(0.1), BN_R(0.2), BN_R(0.0), BN_R(0.0), BN_R(0.0));
    t0 = now_s();
    for (k = 0; k < n; ++k) {
      int j = (int)(k & (NS - 1));
      s2 = s1;
      s2.md_m = s1.md_m + BN_R(30.0);
      if (s2.md_m > BN_R(1e6)) s2.md_m = BN_R(30.0), s1.md_m = BN_R(0.0);
      s2.inc_rad = (bn_real)inc[j];
      s2.azi_rad = (bn_real)azi[j];
      bn_survey_next(&s1, &s2, NULL);
      s1 = s2;
    }
    printf("bn_survey_next (bn_real)  %7.1f ns/call\n", (now_s() - t0) / (double)n * 1e9);
    sink += (double)s1.tvd_m;
  }
  {
    bn_survey_station_d s1 = {1000.0, 0.3, 1.0, 900.0, 10.0, 20.0}, s2 = {1030.0, 0.4, 1.1, 0, 0, 0}, p;
    t0 = now_s();
    for (k = 0; k < n; ++k) {
      bn_survey_interp_d(&s1, &s2, 1000.0 + 30.0 * (double)(k & 1023) / 1024.0, &p);
      sink += p.tvd_m;
    }
    printf("bn_survey_interp_d        %7.1f ns/call\n", (now_s() - t0) / (double)n * 1e9);
  }
  {
    bn_survey_angles a;
    t0 = now_s();
    for (k = 0; k < n; ++k) {
      bn_survey_angles_from_dcm(&tool, (const bn_real(*)[3])C[k & (NS - 1)], &a);
      sink += (double)a.gtf_rad;
    }
    printf("bn_survey_angles_from_dcm %7.1f ns/call\n", (now_s() - t0) / (double)n * 1e9);
    t0 = now_s();
    for (k = 0; k < n; ++k) {
      bn_survey_angles_from_sensors(&tool, f[k & (NS - 1)], v[k & (NS - 1)], &a);
      sink += (double)a.azi_rad;
    }
    printf("bn_survey_angles_from_sensors %5.1f ns/call\n", (now_s() - t0) / (double)n * 1e9);
  }
  printf("sizeof: bn_survey_tool %u, bn_survey_station %u, bn_survey_station_d %u bytes (bn_real %u)\n",
         (unsigned)sizeof(bn_survey_tool), (unsigned)sizeof(bn_survey_station),
         (unsigned)sizeof(bn_survey_station_d), (unsigned)sizeof(bn_real));
  printf("(checksum %g)\n", sink);
  return 0;
}
