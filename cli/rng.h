// rng.h: the portable seeded random generator of the simulator
// (docs/imu_model.md, "Random numbers").
//
// Uniform integers: xoshiro256** (Blackman and Vigna, "Scrambled linear
// pseudorandom number generators", ACM TOMS 47(4), 2021; written here from the
// paper's description), its 256-bit state filled from the 64-bit seed by
// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014), as the xoshiro authors recommend.  Integer
// arithmetic only, so the sequence is the same on every machine.
//
// Gaussians: the Marsaglia polar method (Marsaglia and Bray, SIAM Review 6,
// 1964).  It needs ln(s); libm's log is not required to be correctly
// rounded and differs between C libraries in the last bit, so the logarithm
// here is computed with +, -, *, / only (exponent split, then the atanh
// series), and the square root with sqrt, which IEEE 754 requires to be
// correctly rounded.  With floating-point contraction (FMA) switched off in
// rng.cpp, every operation is then correctly rounded IEEE double arithmetic
// and the normal sequence is bit-identical across machines and compilers.
//
// Streams: rng(seed, stream) gives an independent sequence per (seed,
// stream) pair, so that each error term of the IMU model draws from its own
// stream and switching one term off does not change the noise of another.
#ifndef BN_CLI_RNG_H
#define BN_CLI_RNG_H

#include <cstdint>

namespace bn {

// SplitMix64 step: advances *state and returns the next output.
std::uint64_t splitmix64_next(std::uint64_t &state);

class rng {
 public:
  // State from SplitMix64 seeded with seed ^ (stream * 0xD1B54A32D192ED03):
  // four consecutive SplitMix64 outputs.
  explicit rng(std::uint64_t seed, std::uint64_t stream = 0);
  // State given directly (for the known-answer tests); not all zero.
  rng(std::uint64_t s0, std::uint64_t s1, std::uint64_t s2, std::uint64_t s3);

  std::uint64_t next_u64();  // xoshiro256**
  double uniform();          // [0, 1): the top 53 bits times 2^-53
  double uniform_pm1();      // (-1, 1): 2 * uniform() - 1, exact
  double normal();           // N(0, 1), Marsaglia polar (pairs cached)

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// ln(x) for finite x > 0 with only +, -, *, / (bit-reproducible); relative
// error below 2e-16 (tests/unit/test_rng.cpp checks it against libm).
double portable_log(double x);

}  // namespace bn
#endif
