// fuzz_table_io.cpp: the CSV table reader (cli/table_io) and the readers
// built on it (depth log, stationary schedule, height profile, IMU
// conditions schedule) on any bytes.  The first byte picks the reader.
// Checked: no crash or undefined behaviour; a table that reads has one
// finite number per column in every row; an error names "file:line: ".
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "aiding.h"
#include "fuzz_common.h"
#include "imu_conditions.h"
#include "table_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  if (size < 1) return 0;
  const std::string &path = bn_fuzz::write_scratch(data + 1, size - 1);
  std::string err;
  bool ok = false;
  switch (data[0] % 5) {
    case 0: {
      bn::table t;
      ok = bn::read_table(path, t, err);
      if (ok) {
        BN_FUZZ_CHECK(!t.cols.empty() && t.rows.size() == t.line_no.size());
        for (const auto &row : t.rows) {
          BN_FUZZ_CHECK(row.size() == t.cols.size());
          for (double v : row) BN_FUZZ_CHECK(std::isfinite(v));
        }
      }
      break;
    }
    case 1: {
      bn::depth_log d;
      ok = d.load(path, err);
      if (ok) {
        double md;
        (void)d.md_at(0.5, md);
        double t0, t1, dmd;
        while (d.next_interval(1e300, t0, t1, dmd))
          BN_FUZZ_CHECK(std::isfinite(dmd) && t1 > t0);
      }
      break;
    }
    case 2: {
      bn::stationary_schedule s;
      ok = s.load(path, err);
      if (ok)
        for (double t = -1.0; t < 100.0; t += 0.5) (void)s.stationary(t);
      break;
    }
    case 3: {
      bn::height_profile h;
      ok = h.load(path, err);
      if (ok) {
        double hm;
        for (double t = -1.0; t < 100.0; t += 0.5)
          if (h.at(t, hm)) BN_FUZZ_CHECK(std::isfinite(hm));
      }
      break;
    }
    default: {
      bn::imu_schedule s;
      ok = s.load(path, err);
      if (ok)
        for (double t = 0.0; t < 100.0; t += 0.5) (void)s.at(t, t + 0.5);
      break;
    }
  }
  BN_FUZZ_CHECK(ok || err.rfind(path + ":", 0) == 0);
  return 0;
}
