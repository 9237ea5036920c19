// imu_conditions.h: the conditions schedule of a simulated run, the
// vibration levels and the temperature the IMU model needs per sample
// (docs/formats.md "IMU conditions schedule"; docs/imu_model.md).
//
// A CSV table (cli/table_io.h) of breakpoints, t_s strictly increasing:
//   t_s, vib_x_gpp, vib_y_gpp, vib_z_gpp, temp_degc
// Vibration levels (g p-p along body x, y, z) hold from a row's t_s to the
// next row's (piecewise constant; the last row's hold to the end, before the
// first row there is none); the tool vibrates where any level is > 0.
// Temperature is linear between rows (its rate, deg C/min, is the slope) and
// constant before the first and after the last row.  Columns other than t_s
// may be left out: vibration 0, temperature 22 deg C.
#ifndef BN_CLI_IMU_CONDITIONS_H
#define BN_CLI_IMU_CONDITIONS_H

#include <string>
#include <vector>

#include "imu_model.h"

namespace bn {

class imu_schedule {
 public:
  // false with err = "file:line: reason" (a missing t_s column, a time that
  // does not increase, a negative level, an unknown column).
  bool load(const std::string &path, std::string &err);
  // The conditions of the sample (ta, tb], evaluated at its midpoint.
  imu_conditions at(double ta, double tb) const;

  struct row {
    double t, vib[3], temp;
  };
  // rows in increasing t (what load() fills)
  void set(std::vector<row> rows) { rows_ = std::move(rows); }
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<row> rows_;
  mutable std::size_t hint_ = 0;  // streaming: samples come in time order
};

}  // namespace bn
#endif
