// fuzz_common.h: helpers shared by the libFuzzer targets of tests/fuzz.
#ifndef BN_FUZZ_COMMON_H
#define BN_FUZZ_COMMON_H

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <unistd.h>

// A failed check prints itself and aborts (libFuzzer then saves the input).
#define BN_FUZZ_CHECK(cond)                                                          \
  do {                                                                               \
    if (!(cond)) {                                                                   \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                  \
    }                                                                                \
  } while (0)

namespace bn_fuzz {

// The readers under test take a path: the input is written to one scratch
// file per process (in $TMPDIR, else /tmp) and read back from there.
inline const std::string &scratch_path()
{
  static const std::string p = [] {
    const char *d = std::getenv("TMPDIR");
    return std::string(d && *d ? d : "/tmp") + "/bn_fuzz_" + std::to_string(getpid()) + ".txt";
  }();
  return p;
}

inline const std::string &write_scratch(const uint8_t *data, size_t size)
{
  const std::string &p = scratch_path();
  std::FILE *f = std::fopen(p.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
  return p;
}

// Reads fields from the input bytes; past the end every read gives 0.
class bytes {
 public:
  bytes(const uint8_t *d, size_t n) : d_(d), n_(n) {}
  bool empty() const { return i_ >= n_; }
  uint8_t u8() { return i_ < n_ ? d_[i_++] : 0; }
  double raw_double()
  {
    unsigned char b[sizeof(double)] = {};
    for (unsigned char &c : b) c = u8();
    double v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }
  // A value near `nominal` most of the time, a special value (0, -0, NaN,
  // +-Inf, huge, tiny, denormal, negative) or any 8-byte double otherwise.
  double value(double nominal)
  {
    const uint8_t k = u8();
    static const double special[] = {0.0, -0.0, NAN, INFINITY, -INFINITY, 1e300, -1e300,
                                     3.4e38, 1e-300, 4.9e-324, 1e-45, -1.0, 1e6, 1e-9,
                                     2.0e9, 1.0};
    if (k < 16) return special[k];
    if (k < 32) return raw_double();
    // nominal * (1 + (k2 - 128) / 64) + small absolute term
    const uint8_t k2 = u8();
    return nominal * (1.0 + (static_cast<int>(k) - 144) / 112.0) +
           (static_cast<int>(k2) - 128) * 1e-6;
  }

 private:
  const uint8_t *d_;
  size_t n_;
  size_t i_ = 0;
};

}  // namespace bn_fuzz
#endif
