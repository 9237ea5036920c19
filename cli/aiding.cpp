// aiding.cpp: see aiding.h.
#include "aiding.h"

#include "table_io.h"

namespace bn {

static bool need_cols(const table &t, const char *a, const char *b, int &ia, int &ib,
                      std::string &err)
{
  ia = t.col(a);
  ib = t.col(b);
  if (ia < 0 || ib < 0) {
    err = t.path + ":1: needs the columns " + a + "," + b;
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
    err = path + ":0: no intervals in the schedule";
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
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (!t_.empty() && !(t.rows[i][a] > t_.back())) {
      err = text + ":" + std::to_string(t.line_no[i]) + ": t_s must increase";
      return false;
    }
    t_.push_back(t.rows[i][a]);
    h_.push_back(t.rows[i][b]);
  }
  if (t_.empty()) {
    err = text + ":0: no rows in the height profile";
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

}  // namespace bn
