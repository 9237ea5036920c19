// ln200_log.cpp: see ln200_log.h.
#include "ln200_log.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace bn {

namespace {

const char *const kRateNames[6] = {"wx", "wy", "wz", "fx", "fy", "fz"};
const char *const kIncNames[6] = {"dthx", "dthy", "dthz", "dvx", "dvy", "dvz"};

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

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

// The next raw line [b, e) without its '\n'.  False at the end of input or
// on error (err set).  Lines live in buf_ until the next call.
bool ln200_reader::next_line(const char *&b, const char *&e, std::string &err)
{
  for (;;) {
    if (pos_ < end_) {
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
    std::size_t keep = end_ - pos_;
    if (keep == buf_.size()) {
      err = where(line_ + 1) + "line longer than " + std::to_string(buf_.size()) + " characters";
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
  for (;;) {
    if (!next_line(b, e, err)) return err.empty() ? 0 : -1;
    const char *p = b;
    while (p < e && is_blank(*p)) ++p;
    if (p == e || *p == '#') continue;  // blank or comment line

    double v[7];
    int n = 0;
    while (p < e) {
      const char *t = p;
      while (p < e && !is_blank(*p)) ++p;
      if (n < ncol) {
        int rc = parse_number(t, p, v[n]);
        if (rc) {
          std::string col = "column " + std::to_string(n + 1) + " (";
          col += (opt_.time_column && n == 0) ? "t_s" : names[n - (opt_.time_column ? 1 : 0)];
          col += "): ";
          err = where(line_) + col + quote(t, p) +
                (rc == 1   ? " is not a number"
                 : rc == 2 ? " is not finite (NaN or Inf)"
                           : " is beyond the range of a double");
          return -1;
        }
      }
      ++n;
      while (p < e && is_blank(*p)) ++p;
    }
    if (n != ncol) {
      err = where(line_) + "expected " + std::to_string(ncol) + " numbers (" +
            (opt_.time_column ? "t_s " : "") + names[0] + " " + names[1] + " " + names[2] + " " +
            names[3] + " " + names[4] + " " + names[5] + "), found " + std::to_string(n);
      return -1;
    }

    const double *x = v;
    double dt = dt_nom_;
    double t;
    if (opt_.time_column) {
      t = v[0];
      x = v + 1;
      if (n_samples_ == 0) {
        t_start_ = t - dt_nom_;
      } else {
        if (!(t > t_prev_)) {
          std::string m = "time t_s = " + shortest(t) + " does not increase (" +
                          (t == t_prev_ ? "repeats line " + std::to_string(line_prev_)
                                        : "line " + std::to_string(line_prev_) + " has " +
                                              shortest(t_prev_)) +
                          ")";
          err = where(line_) + m;
          return -1;
        }
        dt = t - t_prev_;
      }
    } else {
      t = static_cast<double>(n_samples_ + 1) / opt_.rate_hz;
    }

    r.line_no = line_;
    r.t_s = t;
    r.dt_s = dt;
    r.gap = opt_.time_column && n_samples_ > 0 && dt > 1.5 * dt_nom_;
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
    ++n_samples_;
    if (r.gap) ++n_gaps_;
    return 1;
  }
}

}  // namespace bn
