// fuzz_keyvalue.cpp: the `key = value` readers of cli/ on any bytes: the
// scenario (cli/scenario), the IMU specification (cli/imu_spec) and the
// calibration file (cli/calib_file).  Built three times, once per reader
// (BN_FUZZ_READER 0, 1, 2).  Checked: no crash or undefined behaviour, an
// error names "file:line: ", a spec that reads formats and reads back to
// the same text (imu_spec_format's contract).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "calib_file.h"
#include "fuzz_common.h"
#include "imu_spec.h"
#include "scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const std::string text(reinterpret_cast<const char *>(data), size);
  std::string err;
  bool ok;
  std::string where = "fuzz.txt";
#if BN_FUZZ_READER == 0
  bn::sim::scenario sc;
  // plan = FILE is looked up under a directory that does not exist
  ok = bn::sim::parse_scenario(text, where, "/nonexistent-bn-fuzz", sc, err);
  if (ok) BN_FUZZ_CHECK(sc.duration_s >= 0.0);
#elif BN_FUZZ_READER == 1
  bn::imu_spec spec;
  ok = bn::imu_spec_parse(text, where, spec, err);
  if (ok) {
    const std::string out = bn::imu_spec_format(spec);
    bn::imu_spec back;
    std::string err2;
    if (!bn::imu_spec_parse(out, "formatted", back, err2))
      std::fprintf(stderr, "formatted spec does not read back: %s\n%s", err2.c_str(), out.c_str());
    BN_FUZZ_CHECK(err2.empty());
    back.name = spec.name;
    BN_FUZZ_CHECK(bn::imu_spec_format(back) == out);
  }
#else
  where = bn_fuzz::write_scratch(data, size);
  bn::calib_values c;
  ok = bn::read_calib_file(where, c, err);
  if (ok)
    for (int i = 0; i < 3; ++i)
      BN_FUZZ_CHECK(std::isfinite(c.accel_bias_mps2[i]) && std::isfinite(c.gyro_bias_rps[i]));
#endif
  if (!ok) {
    if (err.rfind(where + ":", 0) != 0) std::fprintf(stderr, "message: %s\n", err.c_str());
    BN_FUZZ_CHECK(err.rfind(where + ":", 0) == 0);
  }
  return 0;
}
