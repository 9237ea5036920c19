/*
 * test_rng.h: a seeded, portable Gaussian generator for tests (the same numbers
 * on every platform and compiler, unlike std::normal_distribution):
 * SplitMix64 for the uniform stream, Box-Muller for the normal deviates.
 * Header-only, C99 and C++.
 */
#ifndef BN_TEST_RNG_H
#define BN_TEST_RNG_H
#include <math.h>
#include <stdint.h>

typedef struct {
  uint64_t s;
  int have;
  double spare;
} test_rng;

static inline void test_rng_seed(test_rng *r, uint64_t seed)
{
  r->s = seed;
  r->have = 0;
  r->spare = 0.0;
}

static inline uint64_t test_rng_u64(test_rng *r)
{
  uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/* uniform in (0, 1) */
static inline double test_rng_uniform(test_rng *r)
{
  return ((double)(test_rng_u64(r) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/* standard normal */
static inline double test_rng_normal(test_rng *r)
{
  double u1, u2, m;
  if (r->have) {
    r->have = 0;
    return r->spare;
  }
  u1 = test_rng_uniform(r);
  u2 = test_rng_uniform(r);
  m = sqrt(-2.0 * log(u1));
  r->spare = m * sin(6.283185307179586 * u2);
  r->have = 1;
  return m * cos(6.283185307179586 * u2);
}
#endif
