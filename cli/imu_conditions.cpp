// imu_conditions.cpp: see imu_conditions.h.
#include "imu_conditions.h"

#include <algorithm>

#include "input_check.h"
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
      err = path + ":" + std::to_string(t.header_line) + ": unknown column '" + c +
            "' (t_s, vib_x_gpp, vib_y_gpp, vib_z_gpp, temp_degc)";
      return false;
    }
  const int it = t.col("t_s"), ix = t.col("vib_x_gpp"), iy = t.col("vib_y_gpp"),
            iz = t.col("vib_z_gpp"), iT = t.col("temp_degc");
  if (it < 0) {
    err = path + ":" + std::to_string(t.header_line) + ": no t_s column";
    return false;
  }
  // plausibility (docs/formats.md, "What the readers accept and refuse"):
  // time within kMaxAbsTime_s, vibration up to 1000 g peak-to-peak (beyond any
  // shock the sensor survives), temperature from -100 to 300 deg C (beyond
  // any well or test chamber)
  if (t.rows.empty()) {
    err = path + ":" + std::to_string(t.header_line) + ": no rows";
    return false;
  }
  if (!column_in_range(t, it, -kMaxAbsTime_s, kMaxAbsTime_s, "s", err) || !column_increases(t, it, err))
    return false;
  for (int c : {ix, iy, iz})
    if (c >= 0 && !column_in_range(t, c, 0.0, 1000.0, "g peak-to-peak", err)) return false;
  if (iT >= 0 && !column_in_range(t, iT, -100.0, 300.0, "deg C", err)) return false;
  std::vector<row> rows;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::vector<double> &v = t.rows[r];
    row w;
    w.t = v[static_cast<std::size_t>(it)];
    const int iv[3] = {ix, iy, iz};
    for (int k = 0; k < 3; ++k) w.vib[k] = iv[k] < 0 ? 0.0 : v[static_cast<std::size_t>(iv[k])];
    w.temp = iT < 0 ? 22.0 : v[static_cast<std::size_t>(iT)];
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
