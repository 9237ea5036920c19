// rng.cpp: see rng.h.
#include "rng.h"

#include <cmath>
#include <cstring>

// Bit-reproducibility needs every operation rounded on its own: no fused
// multiply-add contraction (GCC's default for GNU C++ on targets with FMA,
// e.g. aarch64, and clang's default within expressions).
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

namespace bn {

std::uint64_t splitmix64_next(std::uint64_t &state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

static inline std::uint64_t rotl(std::uint64_t x, int k)
{
  return (x << k) | (x >> (64 - k));
}

rng::rng(std::uint64_t seed, std::uint64_t stream)
{
  std::uint64_t sm = seed ^ (stream * 0xD1B54A32D192ED03ULL);
  for (std::uint64_t &w : s_) w = splitmix64_next(sm);
  // SplitMix64 is a bijection of its counter, so four consecutive outputs
  // are never all zero; guard anyway (xoshiro's one forbidden state).
  if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = 1;
}

rng::rng(std::uint64_t s0, std::uint64_t s1, std::uint64_t s2, std::uint64_t s3)
    : s_{s0, s1, s2, s3}
{
  if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = 1;
}

std::uint64_t rng::next_u64()
{
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double rng::uniform()
{
  return static_cast<double>(next_u64() >> 11) * 0x1.0p-53;
}

double rng::uniform_pm1()
{
  // 2u - 1 with u a multiple of 2^-53 in [0, 1): exact in double.
  return 2.0 * uniform() - 1.0;
}

double rng::normal()
{
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = uniform_pm1();
    v = uniform_pm1();
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * portable_log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

double portable_log(double x)
{
  // x = m * 2^e with m in [sqrt(1/2), sqrt(2)): the exponent is taken from
  // the bits (exact), subnormals are scaled up first (exact, a power of 2).
  int bias = 0;
  if (x < 0x1.0p-1022) {
    x *= 0x1.0p54;
    bias = -54;
  }
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  int e = static_cast<int>((bits >> 52) & 0x7FF) - 1023;
  bits = (bits & 0x000FFFFFFFFFFFFFULL) | 0x3FF0000000000000ULL;  // m in [1, 2)
  double m;
  std::memcpy(&m, &bits, sizeof m);
  if (m > 1.4142135623730951) {
    m *= 0.5;  // exact
    ++e;
  }
  // ln(m) = 2 atanh(z), z = (m - 1)/(m + 1), |z| <= 0.1716, z^2 <= 0.02944:
  // the series sum z^(2k+1)/(2k+1) to k = 11 leaves a term below 0.0295^12/25
  // ~ 1e-20 relative, far under double rounding.
  const double z = (m - 1.0) / (m + 1.0);
  const double z2 = z * z;
  double p = 1.0 / 23.0;
  p = p * z2 + 1.0 / 21.0;
  p = p * z2 + 1.0 / 19.0;
  p = p * z2 + 1.0 / 17.0;
  p = p * z2 + 1.0 / 15.0;
  p = p * z2 + 1.0 / 13.0;
  p = p * z2 + 1.0 / 11.0;
  p = p * z2 + 1.0 / 9.0;
  p = p * z2 + 1.0 / 7.0;
  p = p * z2 + 1.0 / 5.0;
  p = p * z2 + 1.0 / 3.0;
  const double lnm = 2.0 * z + 2.0 * z * z2 * p;
  // ln 2 split in a high part with trailing zeros (exact times any e up to
  // 2^11) and a low part, so e * ln2 adds no rounding of its own.
  const double ln2_hi = 6.93147180369123816490e-01;
  const double ln2_lo = 1.90821492927058770002e-10;
  const double de = static_cast<double>(e + bias);
  return de * ln2_hi + (lnm + de * ln2_lo);
}

}  // namespace bn
