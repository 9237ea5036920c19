// ln200_log.cpp: see ln200_log.h.
#include "ln200_log.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace bn {

namespace {

const char *const kRateNames[6] = {"wx", "wy", "wz", "fx", "fy", "fz"};
const char *const kIncNames[6] = {"dthx", "dthy", "dthz", "dvx", "dvy", "dvz"};

// Separators: space and TAB only (a CR only as the line's end; any other
// control byte fails its token and is then reported as a control character).
inline bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Shown in messages: the token, shortened when it is long.
std::string quote(const char *b, const char *e)
{
  std::string s(b, e);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return "'" + s + "'";
}

// The shortest text that reads back as v (std::to_chars).
std::string shortest(double v)
{
  char tmp[64];
  auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
  return std::string(tmp, r.ptr);
}

// A limit for messages: 4 significant digits.
std::string four_digits(double v)
{
  char tmp[32];
  std::snprintf(tmp, sizeof tmp, "%.4g", v);
  return tmp;
}

// Exact parse of [b, e) (a whole token).  0 = ok, 1 = not a number,
// 2 = NaN or Inf, 3 = beyond double range.
int parse_number(const char *b, const char *e, double &v)
{
  const char *p = b;
  // from_chars takes no leading '+'; accept one before a digit or '.'
  if (p < e && *p == '+' && p + 1 < e && *(p + 1) != '+' && *(p + 1) != '-') ++p;
  auto r = std::from_chars(p, e, v, std::chars_format::general);
  if (r.ptr != e || r.ec == std::errc::invalid_argument) return 1;
  if (r.ec == std::errc::result_out_of_range) {
    // overflow is an error; underflow (|v| below the smallest subnormal) is a
    // legitimate zero: strtod tells the two apart on a bounded copy
    char tmp[128];
    std::size_t n = static_cast<std::size_t>(e - b);
    if (n >= sizeof tmp) return 3;
    std::memcpy(tmp, b, n);
    tmp[n] = '\0';
    errno = 0;
    v = std::strtod(tmp, nullptr);
    if (std::isinf(v)) return 3;
    return 0;
  }
  if (r.ec != std::errc()) return 1;
  if (!std::isfinite(v)) return 2;
  return 0;
}

}  // namespace

ln200_reader::ln200_reader(std::FILE *f, const std::string &name, const ln200_options &opt)
    : f_(f), name_(name == "-" ? "stdin" : name), opt_(opt),
      dt_nom_(opt.rate_hz > 0.0 ? 1.0 / opt.rate_hz : 0.0), buf_(kBufferBytes)
{
}

std::string ln200_reader::where(long line) const
{
  return name_ + ":" + std::to_string(line) + ": ";
}

const char *bad_line_name(bad_line k)
{
  switch (k) {
    case bad_line::none: return "none";
    case bad_line::columns: return "wrong column count";
    case bad_line::not_number: return "not a number";
    case bad_line::not_finite: return "NaN or Inf";
    case bad_line::too_large: return "absurd magnitude";
    case bad_line::too_long: return "line too long";
    case bad_line::control: return "control character";
    case bad_line::time_order: return "time not increasing";
    case bad_line::read_error: return "read error";
  }
  return "?";
}

long ln200_reader::skipped_total() const
{
  long n = 0;
  for (long k : n_skipped_) n += k;
  return n;
}

// A bad line of class k (err already set): skipped and counted (2) or the
// end of the read (-1).
int ln200_reader::bad(bad_line k)
{
  last_bad_ = k;
  if (opt_.on_bad_skip && k != bad_line::read_error) {
    const int i = static_cast<int>(k);
    if (n_skipped_[i]++ == 0) first_skip_[i] = line_;
    ++slots_;
    return 2;
  }
  if (k == bad_line::read_error)
    read_failed_ = true;
  else
    rejected_line_ = line_;
  return -1;
}

std::string ln200_reader::summary() const
{
  const long skip = skipped_total();
  std::string s = name_ + ": " + std::to_string(line_) + " lines = " +
                  std::to_string(n_samples_) + " samples used + " + std::to_string(n_comment_) +
                  " comment/blank + " + std::to_string(skip) + " skipped";
  if (skip) {
    s += " (";
    bool first = true;
    for (int k = 1; k < kBadLineClasses; ++k) {
      if (!n_skipped_[k]) continue;
      if (!first) s += ", ";
      first = false;
      s += std::to_string(n_skipped_[k]) + " " + bad_line_name(static_cast<bad_line>(k)) +
           " from line " + std::to_string(first_skip_[k]);
    }
    s += ")";
  }
  s += " + " + std::string(rejected_line_ ? "1" : "0") + " rejected";
  if (read_failed_)
    s += "; read error after line " + std::to_string(line_);
  else if (!done_)
    s += "; lines after line " + std::to_string(line_) + " not read";
  return s;
}

// The next raw line [b, e) without its '\n'.  False at the end of input or
// on error (err set; last_bad_ says which).  Lines live in buf_ until the
// next call.  A line longer than kMaxLineBytes is an error; its rest is
// dropped up to its '\n', so a skipping caller reads on after it.
bool ln200_reader::next_line(const char *&b, const char *&e, std::string &err)
{
  for (;;) {
    if (discard_ && pos_ < end_) {
      const void *nl = std::memchr(buf_.data() + pos_, '\n', end_ - pos_);
      if (nl) {
        pos_ = static_cast<std::size_t>(static_cast<const char *>(nl) - buf_.data()) + 1;
        discard_ = false;
      } else {
        pos_ = end_;
      }
    }
    if (!discard_ && pos_ < end_) {
      const char *s = buf_.data() + pos_;
      const void *nl = std::memchr(s, '\n', end_ - pos_);
      if (nl) {
        b = s;
        e = static_cast<const char *>(nl);
        pos_ = static_cast<std::size_t>(e - buf_.data()) + 1;
        ++line_;
        return true;
      }
      if (eof_) {  // last line without '\n'
        b = s;
        e = buf_.data() + end_;
        pos_ = end_;
        ++line_;
        return true;
      }
    } else if (eof_) {
      return false;
    }
    // need more input: move the partial line to the front and refill
    std::size_t keep = discard_ ? 0 : end_ - pos_;
    if (keep == buf_.size()) {
      ++line_;
      err = where(line_) + "line longer than " + std::to_string(kMaxLineBytes) +
            " bytes (the limit; not cut, not read)";
      last_bad_ = bad_line::too_long;
      discard_ = true;
      pos_ = end_ = 0;
      return false;
    }
    if (keep && pos_) std::memmove(buf_.data(), buf_.data() + pos_, keep);
    pos_ = 0;
    end_ = keep;
    long some = opt_.read_some ? opt_.read_some(buf_.data() + end_, buf_.size() - end_) : 0;
    std::size_t got = opt_.read_some ? static_cast<std::size_t>(some > 0 ? some : 0)
                                     : std::fread(buf_.data() + end_, 1, buf_.size() - end_, f_);
    end_ += got;
    if (got == 0) {
      if (opt_.read_some ? some < 0 : std::ferror(f_) != 0) {
        err = where(line_ + 1) + "read error: " + std::strerror(errno);
        last_bad_ = bad_line::read_error;
        return false;
      }
      eof_ = true;
    }
  }
}

int ln200_reader::next(ln200_record &r, std::string &err)
{
  const char *b, *e;
  const int ncol = opt_.time_column ? 7 : 6;
  const char *const *names = opt_.increments ? kIncNames : kRateNames;
  auto col_name = [&](int n) -> std::string {
    return "column " + std::to_string(n + 1) + " (" +
           ((opt_.time_column && n == 0) ? "t_s" : names[n - (opt_.time_column ? 1 : 0)]) + ")";
  };
  for (;;) {
    err.clear();
    last_bad_ = bad_line::none;
    if (!next_line(b, e, err)) {
      if (err.empty()) {
        done_ = true;
        return 0;
      }
      return bad(last_bad_);
    }
    // Control bytes: a good data line cannot hold one (it is no separator
    // and no part of a number), so the scan runs only for comment lines and
    // on the way to an error: the good path pays nothing for it.
    const char *const line_end = e;
    auto control = [&]() -> bool {
      const char *c = find_control(b, line_end);
      if (c) err = where(line_) + control_reason(b, c);
      return c != nullptr;
    };
    if (e > b && e[-1] == '\r') --e;  // CRLF
    const char *p = b;
    while (p < e && is_blank(*p)) ++p;
    if (p == e || *p == '#') {  // blank or comment line
      if (control()) return bad(bad_line::control);
      ++n_comment_;
      continue;
    }

    double v[7];
    int n = 0;
    int kind = 0, which = 0;  // the first bad number: parse_number's code, column
    const char *bad_b = nullptr, *bad_e = nullptr;
    while (p < e) {
      const char *t = p;
      while (p < e && !is_blank(*p)) ++p;
      if (n < ncol && !kind) {
        kind = parse_number(t, p, v[n]);
        if (kind) {
          bad_b = t;
          bad_e = p;
          which = n;
        }
      }
      ++n;
      while (p < e && is_blank(*p)) ++p;
    }
    if ((kind || n != ncol) && control()) return bad(bad_line::control);
    if (kind) {
      err = where(line_) + col_name(which) + ": " + quote(bad_b, bad_e) +
            (kind == 1   ? " is not a number"
             : kind == 2 ? " is not finite (NaN or Inf)"
                         : " is beyond the range of a double");
      return bad(kind == 1 ? bad_line::not_number
                 : kind == 2 ? bad_line::not_finite
                             : bad_line::too_large);
    }
    if (n != ncol) {
      err = where(line_) + "expected " + std::to_string(ncol) + " numbers (" +
            (opt_.time_column ? "t_s " : "") + names[0] + " " + names[1] + " " + names[2] + " " +
            names[3] + " " + names[4] + " " + names[5] + "), found " + std::to_string(n);
      return bad(bad_line::columns);
    }

    const double *x = v;
    double dt = dt_nom_;
    double t;
    const long slot = slots_ + 1;
    if (opt_.time_column) {
      t = v[0];
      x = v + 1;
      if (std::fabs(t) > kMaxAbsTime_s) {
        err = where(line_) + "column 1 (t_s): " + shortest(t) + " s is beyond the limit of " +
              four_digits(kMaxAbsTime_s) + " s";
        return bad(bad_line::too_large);
      }
      if (n_samples_ > 0) {
        if (!(t > t_prev_)) {
          std::string m = "time t_s = " + shortest(t) + " does not increase (" +
                          (t == t_prev_ ? "repeats line " + std::to_string(line_prev_)
                                        : "line " + std::to_string(line_prev_) + " has " +
                                              shortest(t_prev_)) +
                          ")";
          err = where(line_) + m;
          return bad(bad_line::time_order);
        }
        dt = t - t_prev_;
      }
    } else {
      // line k of data covers ((k-1)/rate, k/rate]; a skipped line's
      // interval joins the next sample's (slot - slot_prev intervals)
      t = static_cast<double>(slot) / opt_.rate_hz;
      if (slot - slot_prev_ > 1) dt = static_cast<double>(slot - slot_prev_) * dt_nom_;
    }

    // the sensor's limits, on the rate (the increment over its interval)
    for (int i = 0; i < 6; ++i) {
      const double lim = i < 3 ? opt_.max_rate_rps : opt_.max_accel_mps2;
      if (!(lim > 0.0)) continue;
      const double rate = opt_.increments ? x[i] / dt : x[i];
      if (std::fabs(rate) > lim) {
        err = where(line_) + col_name(i + (opt_.time_column ? 1 : 0)) + ": " + shortest(x[i]) +
              (opt_.increments ? " over " + shortest(dt) + " s is " + shortest(rate) : std::string()) +
              (i < 3 ? " rad/s" : " m/s^2") + " is beyond the sensor's limit of " + four_digits(lim) +
              (i < 3 ? " rad/s" : " m/s^2") +
              (opt_.limit_note.empty() ? std::string() : " (" + opt_.limit_note + ")");
        return bad(bad_line::too_large);
      }
    }

    if (opt_.time_column && n_samples_ == 0) t_start_ = t - dt_nom_;
    r.line_no = line_;
    r.t_s = t;
    r.dt_s = dt;
    r.gap = n_samples_ > 0 ? dt > 1.5 * dt_nom_ : (!opt_.time_column && slot > 1);
    for (int i = 0; i < 6; ++i) r.raw[i] = x[i];
    // rate form: the interval average times the interval is the exact increment
    const double scale = opt_.increments ? 1.0 : dt;
    r.s.dt_s = static_cast<bn_real>(dt);
    for (int i = 0; i < 3; ++i) {
      r.s.dtheta_b[i] = static_cast<bn_real>(x[i] * scale);
      r.s.dv_b[i] = static_cast<bn_real>(x[i + 3] * scale);
    }
    t_prev_ = t;
    line_prev_ = line_;
    slots_ = slot;
    slot_prev_ = slot;
    ++n_samples_;
    if (r.gap) ++n_gaps_;
    return 1;
  }
}

int next_reporting_skips(ln200_reader &r, ln200_record &rec, std::string &err, std::FILE *f)
{
  int g;
  while ((g = r.next(rec, err)) == 2)
    if (r.skipped_total() <= kSkipWarnings) std::fprintf(f, "%s (line skipped)\n", err.c_str());
  return g;
}

}  // namespace bn
