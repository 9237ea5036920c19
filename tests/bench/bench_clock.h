/* bench_clock.h: the benchmark programs' clock (monotonic seconds). */
#ifndef BN_BENCH_CLOCK_H
#define BN_BENCH_CLOCK_H
#include <time.h>

static double bench_now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
#endif
