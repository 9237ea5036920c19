// fuzz_ln200_log.cpp: the LN-200 text log reader (cli/ln200_log) on any bytes.
// The first byte picks the options (time column, increment form, rate), the
// rest is the log.  Checked: no crash or undefined behaviour, every returned
// sample is finite with dt > 0, an error always has a "file:line: " message.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_common.h"
#include "ln200_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  if (size < 1) return 0;
  static const double rates[] = {400.0, 1.0, 100.0, 1e-3};
  bn::ln200_options opt;
  opt.time_column = (data[0] & 1) != 0;
  opt.increments = (data[0] & 2) != 0;
  opt.rate_hz = rates[(data[0] >> 2) & 3];
  // fmemopen needs a size >= 1: an empty log is the one byte, consumed
  std::FILE *f = fmemopen(const_cast<uint8_t *>(size > 1 ? data + 1 : data),
                          size > 1 ? size - 1 : 1, "rb");
  BN_FUZZ_CHECK(f != nullptr);
  if (size == 1) std::fgetc(f);
  bn::ln200_reader rd(f, "fuzz.log", opt);
  bn::ln200_record r;
  std::string err;
  int rc;
  long n = 0;
  while ((rc = rd.next(r, err)) == 1) {
    ++n;
    BN_FUZZ_CHECK(r.dt_s > 0.0 && std::isfinite(r.t_s) && std::isfinite(r.dt_s));
    for (double v : r.raw) BN_FUZZ_CHECK(std::isfinite(v));
    BN_FUZZ_CHECK(r.line_no >= 1);
  }
  BN_FUZZ_CHECK(rc == 0 || rc == -1);
  BN_FUZZ_CHECK(rc == 0 || err.rfind("fuzz.log:", 0) == 0);
  BN_FUZZ_CHECK(rc == -1 || err.empty());
  BN_FUZZ_CHECK(rd.samples() == n);
  std::fclose(f);
  return 0;
}
