// calib_file.cpp: the calibration file reader and writer (calib_file.h).
#include "calib_file.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <set>

#include "input_check.h"
#include "table_io.h"

namespace bn {

namespace {

const double kDegPerHourInRps = 3.14159265358979323846 / 180.0 / 3600.0;

std::string trim(const std::string &s)
{
  std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return std::string();
  std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool numbers(const std::string &v, std::size_t want, std::vector<double> &out, std::string &why)
{
  out.clear();
  std::size_t i = 0;
  while (i < v.size()) {
    while (i < v.size() && (v[i] == ' ' || v[i] == '\t')) ++i;
    if (i >= v.size()) break;
    std::size_t j = i;
    while (j < v.size() && v[j] != ' ' && v[j] != '\t') ++j;
    double x;
    if (!parse_double(v.data() + i, v.data() + j, x)) {
      why = "'" + v.substr(i, j - i) + "' is not a finite number";
      return false;
    }
    out.push_back(x);
    i = j;
  }
  if (out.size() != want) {
    why = "expected " + std::to_string(want) + " numbers, found " + std::to_string(out.size());
    return false;
  }
  return true;
}

bool ends_with(const std::string &s, const std::string &t)
{
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

bool informational(const std::string &k)
{
  return k.rfind("info_", 0) == 0 || k.find("_sd_") != std::string::npos ||
         k.find("_rms_") != std::string::npos || ends_with(k, "_sd") ||
         ends_with(k, "_rms");
}

}  // namespace

bool read_calib_file(const std::string &path, calib_values &c, std::string &err)
{
  std::string text;
  if (!read_config_file(path, text, err) || !check_config_text(text, path, err)) return false;
  c = calib_values();
  std::set<std::string> seen;
  std::string line;
  long line_no = 0;
  bool ok = true;
  auto fail = [&](const std::string &why) {
    err = path + ":" + std::to_string(line_no) + ": " + why;
    ok = false;
  };
  std::size_t pos = 0;
  for (;;) {
    if (pos >= text.size()) break;
    std::size_t nl = text.find('\n', pos);
    line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    ++line_no;
    std::size_t hash = line.find('#');
    std::string body = trim(hash == std::string::npos ? line : line.substr(0, hash));
    if (!body.empty()) {
      std::size_t eq = body.find('=');
      if (eq == std::string::npos) {
        fail("expected 'key = value', found '" + body + "'");
        break;
      }
      std::string key = trim(body.substr(0, eq)), val = trim(body.substr(eq + 1));
      if (seen.count(key)) {
        fail("key '" + key + "' given twice");
        break;
      }
      seen.insert(key);
      std::vector<double> v;
      std::string why;
      if (key == "accel_bias_mps2" || key == "gyro_bias_dph") {
        if (!numbers(val, 3, v, why)) {
          fail(key + ": " + why);
          break;
        }
        // plausibility: a bias beyond 1 g or 3600 deg/h (1 deg/s) is not a
        // calibration of a navigation-grade IMU (the LN-200's are 300 ug
        // and 1 deg/h): a unit mix-up or a corrupt file
        const double lim = key == "accel_bias_mps2" ? 9.80665 : 3600.0;
        for (int i = 0; i < 3; ++i)
          if (std::fabs(v[i]) > lim) {
            fail(key + ": element " + std::to_string(i + 1) + " = " + std::to_string(v[i]) +
                 " is outside the valid range [-" + std::to_string(lim) + ", " +
                 std::to_string(lim) + "]");
            break;
          }
        if (!ok) break;
        for (int i = 0; i < 3; ++i) {
          if (key == "accel_bias_mps2")
            c.accel_bias_mps2[i] = v[i];
          else
            c.gyro_bias_rps[i] = v[i] * kDegPerHourInRps;
        }
      } else if (key == "accel_sm" || key == "gyro_sm") {
        if (!numbers(val, 9, v, why)) {
          fail(key + ": " + why);
          break;
        }
        for (int i = 0; i < 9; ++i) {
          if (std::fabs(v[i]) > 0.5) {
            fail(key + ": element " + std::to_string(i + 1) + " = " + std::to_string(v[i]) +
                 " is not a small error (|S_ij| <= 0.5)");
            break;
          }
          (key == "accel_sm" ? c.accel_sm : c.gyro_sm)[i / 3][i % 3] = v[i];
        }
        if (!ok) break;
      } else if (key == "format") {
        if (val != "borenav-calibration-1") {
          fail("format '" + val + "' is not borenav-calibration-1");
          break;
        }
      } else if (!informational(key)) {
        fail("unknown key '" + key + "' (valid: format, accel_bias_mps2, accel_sm, gyro_bias_dph, "
             "gyro_sm, and informational keys info_*, *_sd, *_rms)");
        break;
      }
    }
  }
  if (!ok) return false;
  for (const char *k : {"accel_bias_mps2", "accel_sm", "gyro_bias_dph"})
    if (!seen.count(k)) {
      err = path + ":" + std::to_string(line_no) + ": required key '" + k + "' is missing";
      return false;
    }
  return true;
}

bool write_calib_file(std::FILE *f, const calib_values &c, const calib_info &info,
                      std::string &err)
{
  std::fprintf(f, "# borenav calibration file (docs/formats.md)\n");
  for (const std::string &s : info.header_comments) std::fprintf(f, "# %s\n", s.c_str());
  std::fprintf(f, "format = borenav-calibration-1\n");
  std::fprintf(f, "accel_bias_mps2 = %.17g %.17g %.17g\n", c.accel_bias_mps2[0],
               c.accel_bias_mps2[1], c.accel_bias_mps2[2]);
  std::fprintf(f, "accel_sm =");
  for (int i = 0; i < 9; ++i) std::fprintf(f, " %.17g", c.accel_sm[i / 3][i % 3]);
  std::fprintf(f, "\n");
  std::fprintf(f, "gyro_bias_dph = %.17g %.17g %.17g\n", c.gyro_bias_rps[0] / kDegPerHourInRps,
               c.gyro_bias_rps[1] / kDegPerHourInRps, c.gyro_bias_rps[2] / kDegPerHourInRps);
  std::fprintf(f, "gyro_sm =");
  for (int i = 0; i < 9; ++i) std::fprintf(f, " %.17g", c.gyro_sm[i / 3][i % 3]);
  std::fprintf(f, "\n");
  for (const std::string &s : info.extra_lines) std::fprintf(f, "%s\n", s.c_str());
  if (std::fflush(f) != 0 || std::ferror(f)) {
    err = std::string("write error: ") + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace bn
