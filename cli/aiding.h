// aiding.h: external aiding inputs of `borenav replay` (docs/formats.md):
// a stationary schedule (CSV t_start_s,t_end_s) and a height profile (a
// constant, or CSV t_s,h_m interpolated linearly).
#ifndef BN_CLI_AIDING_H
#define BN_CLI_AIDING_H

#include <string>
#include <vector>

#include "input_check.h"

namespace bn {

// Plausibility limits of the aiding tables (docs/formats.md, "What the
// readers accept and refuse"): a value outside is a corrupt file, not a
// measurement.  Time: kMaxAbsTime_s (input_check.h).  Measured depth (depth log, station depths): the longest wells are about
// 12.3 km MD; 100 km is 8 times that, -1 km allows a datum above the rig
// floor.  Height: the range of --height.  Depth speed: tripping runs below
// 1 m/s and a falling string stays far below 20 m/s; a faster change of MD
// between two rows is a corrupt row.
constexpr double kMinMd_m = -1e3, kMaxMd_m = 1e5;
constexpr double kMinH_m = -2e4, kMaxH_m = 1e5;
constexpr double kMaxDepthSpeed_mps = 20.0;

// Known stationary intervals [t_start, t_end], sorted and not overlapping.
class stationary_schedule {
 public:
  // false with err = "file:line: reason" for a bad file (unsorted,
  // overlapping, t_end <= t_start, missing columns)
  bool load(const std::string &path, std::string &err);
  // true when t lies in an interval; queries must not go back in time
  bool stationary(double t_s);
  std::size_t size() const { return iv_.size(); }

 private:
  std::vector<std::pair<double, double>> iv_;
  std::size_t cur_ = 0;
};

// Height as a function of time: a constant, or a table interpolated
// linearly between its rows (no value outside the table's time span).
class height_profile {
 public:
  // text is a number (a constant height, m) or a file name
  bool load(const std::string &text, std::string &err);
  // false outside the table
  bool at(double t_s, double &h_m);
  bool constant() const { return constant_; }

 private:
  bool constant_ = false;
  double h_const_ = 0.0;
  std::vector<double> t_, h_;
  std::size_t cur_ = 0;
};

// A depth log (CSV t_s,md_m): the measured depth of the sensor from the
// rig's depth tracking or the pipe tally (docs/formats.md).  Times must
// increase; depth may go back (reaming, tripping).
class depth_log {
 public:
  bool load(const std::string &path, std::string &err);
  // measured depth at t (linear between rows); false outside the log
  bool md_at(double t_s, double &md_m) const;
  // the next depth interval whose end is at or before t: consumes it
  bool next_interval(double t_s, double &t0, double &t1, double &dmd);
  std::size_t rows() const { return t_.size(); }

 private:
  std::vector<double> t_, md_;
  std::size_t next_ = 1;
};

}  // namespace bn
#endif
