/* bench_clock.h: the benchmark programs' clocks: monotonic (wall) seconds,
 * and the process's CPU seconds, which leave out the time other jobs on a
 * shared machine hold the core (not the slowdown of sharing it). */
#ifndef BN_BENCH_CLOCK_H
#define BN_BENCH_CLOCK_H
#include <time.h>

static double bench_now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double bench_cpu_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
#endif
