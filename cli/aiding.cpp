// aiding.cpp: see aiding.h.
#include "aiding.h"

#include <cmath>
#include <cstdio>

#include "table_io.h"

namespace bn {


static bool need_cols(const table &t, const char *a, const char *b, int &ia, int &ib,
                      std::string &err)
{
  ia = t.col(a);
  ib = t.col(b);
  if (ia < 0 || ib < 0) {
    err = t.path + ":" + std::to_string(t.header_line) + ": needs the columns " + a + "," + b;
    return false;
  }
  return true;
}

bool stationary_schedule::load(const std::string &path, std::string &err)
{
  table t;
  if (!read_table(path, t, err)) return false;
  int a, b;
  if (!need_cols(t, "t_start_s", "t_end_s", a, b, err)) return false;
  if (!column_in_range(t, a, -kMaxAbsTime_s, kMaxAbsTime_s, "s", err) ||
      !column_in_range(t, b, -kMaxAbsTime_s, kMaxAbsTime_s, "s", err))
    return false;
  iv_.clear();
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    double s = t.rows[i][a], e = t.rows[i][b];
    std::string where = path + ":" + std::to_string(t.line_no[i]) + ": ";
    if (!(e > s)) {
      err = where + "t_end_s must be after t_start_s";
      return false;
    }
    if (!iv_.empty() && s < iv_.back().second) {
      err = where + "intervals must be sorted and must not overlap";
      return false;
    }
    iv_.emplace_back(s, e);
  }
  if (iv_.empty()) {
    err = row_where(t, 0) + "no intervals in the schedule (no data rows)";
    return false;
  }
  cur_ = 0;
  return true;
}

bool stationary_schedule::stationary(double t)
{
  while (cur_ < iv_.size() && t > iv_[cur_].second) ++cur_;
  return cur_ < iv_.size() && t >= iv_[cur_].first;
}

bool height_profile::load(const std::string &text, std::string &err)
{
  double v;
  if (parse_double(text.data(), text.data() + text.size(), v)) {
    constant_ = true;
    h_const_ = v;
    return true;
  }
  table t;
  if (!read_table(text, t, err)) return false;
  int a, b;
  if (!need_cols(t, "t_s", "h_m", a, b, err)) return false;
  if (!column_in_range(t, a, -kMaxAbsTime_s, kMaxAbsTime_s, "s", err) ||
      !column_in_range(t, b, kMinH_m, kMaxH_m, "m", err) || !column_increases(t, a, err))
    return false;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    t_.push_back(t.rows[i][a]);
    h_.push_back(t.rows[i][b]);
  }
  if (t_.empty()) {
    err = row_where(t, 0) + "no rows in the height profile";
    return false;
  }
  return true;
}

bool height_profile::at(double t, double &h)
{
  if (constant_) {
    h = h_const_;
    return true;
  }
  if (t < t_.front() || t > t_.back()) return false;
  while (cur_ + 1 < t_.size() && t > t_[cur_ + 1]) ++cur_;
  if (cur_ + 1 >= t_.size()) {
    h = h_.back();
    return true;
  }
  double f = (t - t_[cur_]) / (t_[cur_ + 1] - t_[cur_]);
  h = h_[cur_] + f * (h_[cur_ + 1] - h_[cur_]);
  return true;
}

bool depth_log::load(const std::string &path, std::string &err)
{
  table t;
  if (!read_table(path, t, err)) return false;
  int a, b;
  if (!need_cols(t, "t_s", "md_m", a, b, err)) return false;
  // time must increase; measured depth may go back (reaming, tripping out)
  if (!column_in_range(t, a, -kMaxAbsTime_s, kMaxAbsTime_s, "s", err) ||
      !column_in_range(t, b, kMinMd_m, kMaxMd_m, "m", err) || !column_increases(t, a, err))
    return false;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (i > 0) {
      const double v = (t.rows[i][b] - t.rows[i - 1][b]) / (t.rows[i][a] - t.rows[i - 1][a]);
      if (std::fabs(v) > kMaxDepthSpeed_mps) {
        char m[160];
        std::snprintf(m, sizeof m,
                      "md_m changes at %.4g m/s since line %ld: beyond the limit of %g m/s "
                      "(a corrupt row?)",
                      v, t.line_no[i - 1], kMaxDepthSpeed_mps);
        err = row_where(t, i) + m;
        return false;
      }
    }
    t_.push_back(t.rows[i][a]);
    md_.push_back(t.rows[i][b]);
  }
  if (t_.size() < 2) {
    err = row_where(t, 0) + "a depth log needs at least two rows";
    return false;
  }
  return true;
}

bool depth_log::md_at(double t, double &md) const
{
  if (t < t_.front() || t > t_.back()) return false;
  std::size_t lo = 0, hi = t_.size() - 1;
  while (hi - lo > 1) {
    std::size_t mid = (lo + hi) / 2;
    if (t_[mid] <= t)
      lo = mid;
    else
      hi = mid;
  }
  double f = (t - t_[lo]) / (t_[hi] - t_[lo]);
  md = md_[lo] + f * (md_[hi] - md_[lo]);
  return true;
}

bool depth_log::next_interval(double t, double &t0, double &t1, double &dmd)
{
  if (next_ >= t_.size() || t_[next_] > t) return false;
  t0 = t_[next_ - 1];
  t1 = t_[next_];
  dmd = md_[next_] - md_[next_ - 1];
  ++next_;
  return true;
}

}  // namespace bn
