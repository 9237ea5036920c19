// calib_file.h: the calibration file (docs/formats.md, "Calibration file"),
// written by `borenav calibrate` and read by `borenav replay --calibration`.
// `key = value` text, '#' comments.  Keys and units:
//   accel_bias_mps2 = bx by bz          b_a (m/s^2)
//   accel_sm        = 9 numbers         S_a row-major (1): scale factors on
//                                       the diagonal, misalignment off it
//   gyro_bias_dph   = dx dy dz          b_g (deg/h)
//   gyro_sm         = 9 numbers         S_g row-major (1), optional
// Model (bn_calib.h): l_a = (I + S_a) f + b_a, l_w = (I + S_g) w + b_g.
// Other keys (standard deviations, residuals, provenance) are informational:
// any key ending in _sd_*, _rms_* or starting with info_ is accepted and
// ignored; an unknown key is an error.
#ifndef BN_CLI_CALIB_FILE_H
#define BN_CLI_CALIB_FILE_H

#include <cstdio>
#include <string>
#include <vector>

namespace bn {

struct calib_values {
  double accel_bias_mps2[3] = {0, 0, 0};
  double accel_sm[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double gyro_bias_rps[3] = {0, 0, 0};
  double gyro_sm[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

// Read a calibration file; false with err = "file:line: reason".  The
// four parameter keys are all required except gyro_sm (zero if absent);
// a key given twice is an error.
bool read_calib_file(const std::string &path, calib_values &c, std::string &err);

// Informational lines written after the parameters ("key = value" each,
// without the newline), e.g. standard deviations.
struct calib_info {
  std::vector<std::string> header_comments;  // written as "# ..." lines first
  std::vector<std::string> extra_lines;      // written after the parameters
};

// Write the file (17 significant digits: the values read back exactly).
// false with err on a write error.
bool write_calib_file(std::FILE *f, const calib_values &c, const calib_info &info,
                      std::string &err);

}  // namespace bn
#endif
