/*
 * testrng.h: a small deterministic Gaussian source for C tests (splitmix64
 * for the integers, the Marsaglia polar method for normals).  Test-only: the
 * simulator has its own documented generator (cli/rng.h).
 */
#ifndef BN_TEST_RNG_H
#define BN_TEST_RNG_H
#include <math.h>
#include <stdint.h>

typedef struct { uint64_t s; int have; double spare; } bn_test_rng;

static inline uint64_t bn_test_u64(bn_test_rng *r)
{
  uint64_t z = (r->s += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/* uniform in (-1, 1) */
static inline double bn_test_unif(bn_test_rng *r)
{
  return ((double)(bn_test_u64(r) >> 11) + 0.5) / 9007199254740992.0 * 2.0 - 1.0;
}

static inline double bn_test_randn(bn_test_rng *r)
{
  double u, v, s;
  if (r->have) {
    r->have = 0;
    return r->spare;
  }
  do {
    u = bn_test_unif(r);
    v = bn_test_unif(r);
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  s = sqrt(-2.0 * log(s) / s);
  r->spare = v * s;
  r->have = 1;
  return u * s;
}
#endif
