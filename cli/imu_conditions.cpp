// imu_conditions.cpp: see imu_conditions.h.
#include "imu_conditions.h"

#include <algorithm>

#include "table_io.h"

namespace bn {

bool imu_schedule::load(const std::string &path, std::string &err)
{
  table t;
  if (!read_table(path, t, err)) return false;
  const char *known[] = {"t_s", "vib_x_gpp", "vib_y_gpp", "vib_z_gpp", "temp_degc"};
  for (const std::string &c : t.cols)
    if (std::find_if(std::begin(known), std::end(known), [&](const char *k) { return c == k; }) ==
        std::end(known)) {
      err = path + ":1: unknown column '" + c +
            "' (t_s, vib_x_gpp, vib_y_gpp, vib_z_gpp, temp_degc)";
      return false;
    }
  const int it = t.col("t_s"), ix = t.col("vib_x_gpp"), iy = t.col("vib_y_gpp"),
            iz = t.col("vib_z_gpp"), iT = t.col("temp_degc");
  if (it < 0) {
    err = path + ":1: no t_s column";
    return false;
  }
  if (t.rows.empty()) {
    err = path + ":1: no rows";
    return false;
  }
  std::vector<row> rows;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::vector<double> &v = t.rows[r];
    const std::string where = path + ":" + std::to_string(t.line_no[r]) + ": ";
    row w;
    w.t = v[static_cast<std::size_t>(it)];
    const int iv[3] = {ix, iy, iz};
    for (int k = 0; k < 3; ++k) {
      w.vib[k] = iv[k] < 0 ? 0.0 : v[static_cast<std::size_t>(iv[k])];
      if (w.vib[k] < 0) {
        err = where + "a vibration level is negative";
        return false;
      }
    }
    w.temp = iT < 0 ? 22.0 : v[static_cast<std::size_t>(iT)];
    if (w.temp < -273.15) {
      err = where + "temperature below absolute zero";
      return false;
    }
    if (!rows.empty() && !(w.t > rows.back().t)) {
      err = where + "t_s does not increase";
      return false;
    }
    rows.push_back(w);
  }
  set(std::move(rows));
  return true;
}

imu_conditions imu_schedule::at(double ta, double tb) const
{
  imu_conditions c;
  if (rows_.empty()) return c;
  const double tm = 0.5 * (ta + tb);
  // the last row with t <= tm (hint: samples arrive in time order)
  std::size_t i = hint_ < rows_.size() ? hint_ : 0;
  if (rows_[i].t > tm) i = 0;
  while (i + 1 < rows_.size() && rows_[i + 1].t <= tm) ++i;
  hint_ = i;
  const bool before = tm < rows_[0].t;
  if (!before) {
    for (int k = 0; k < 3; ++k) c.vib_g_pp[k] = rows_[i].vib[k];
    c.vibrating = c.vib_g_pp[0] > 0 || c.vib_g_pp[1] > 0 || c.vib_g_pp[2] > 0;
  }
  if (before) {
    c.temp_degC = rows_[0].temp;
  } else if (i + 1 < rows_.size()) {
    const row &a = rows_[i], &b = rows_[i + 1];
    const double slope = (b.temp - a.temp) / (b.t - a.t);  // deg C/s
    c.temp_degC = a.temp + slope * (tm - a.t);
    c.temp_rate_degC_per_min = slope * 60.0;
  } else {
    c.temp_degC = rows_[i].temp;
  }
  return c;
}

}  // namespace bn
