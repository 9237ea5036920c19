// ln200_log.h: streaming reader of the LN-200 text log (docs/formats.md,
// conventions.md "LN-200 text log").
//
// One sample per line, whitespace separated (spaces or tabs):
//   wx wy wz fx fy fz        rates (rad/s) and specific force (m/s^2), each
//                            the average over the sample's interval
// options (they extend the format, never change its meaning):
//   time_column: a leading t_s (s) marking the END of the sample's interval;
//                the interval starts at the previous line's t_s (the first
//                line's at t_s - 1/rate)
//   increments:  dthx dthy dthz dvx dvy dvz, angular (rad) and velocity (m/s)
//                increments over the interval, the LN-200's own output form
// Blank lines and lines whose first non-blank character is '#' are skipped;
// a trailing '\r' (CRLF files) is accepted.
//
// The reader holds one fixed buffer (kBufferBytes), so memory is constant for
// any log length.  Each number is parsed exactly (std::from_chars, correctly
// rounded).  A line that is not a valid sample stops the read with
// "file:line: reason": wrong column count, text where a number belongs, NaN
// or Inf, a number out of double range, a time that does not increase.  A
// time gap (longer than 1.5 nominal intervals) is not an error: the sample is
// returned with gap set (the reliability layer decides what to do with it).
#ifndef BN_CLI_LN200_LOG_H
#define BN_CLI_LN200_LOG_H

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "borenav/bn_config.h"

namespace bn {

struct ln200_options {
  double rate_hz = 0.0;      // nominal sample rate (Hz), > 0
  bool time_column = false;  // a leading t_s column
  bool increments = false;   // increment form instead of averaged rates
  // When set, the reader takes its bytes from here instead of fread: up to
  // n bytes into buf, returning how many (> 0), 0 at the end, -1 on error
  // (errno set).  A source may return fewer bytes than asked for at once
  // (a growing log: follow_input.h), where fread would wait to fill them.
  std::function<long(char *buf, std::size_t n)> read_some;
};

struct ln200_record {
  bn_sample s;          // what bn_mech_step consumes (dt_s, dtheta_b, dv_b)
  double t_s = 0.0;     // end of this sample's interval (s)
  double dt_s = 0.0;    // interval length in double (s); s.dt_s is its bn_real copy
  double raw[6] = {};   // the six sensor numbers as read (after the time column)
  long line_no = 0;     // 1-based line of the log
  bool gap = false;     // interval longer than 1.5 nominal intervals
};

class ln200_reader {
 public:
  static constexpr std::size_t kBufferBytes = 1 << 16;  // also the longest line

  // f: an open stream the caller owns (and closes); name: for messages
  // ("-" is shown as "stdin").
  ln200_reader(std::FILE *f, const std::string &name, const ln200_options &opt);

  // Next sample.  Returns 1 with r filled, 0 at the end of the log, -1 on a
  // bad line or read error with err = "file:line: reason".
  int next(ln200_record &r, std::string &err);

  long samples() const { return n_samples_; }  // samples returned so far
  long gaps() const { return n_gaps_; }        // of which flagged as gaps
  const std::string &name() const { return name_; }
  // Start of the first interval: 0 without a time column, else first t_s - 1/rate
  // (valid after the first successful next()).
  double t_start() const { return t_start_; }

 private:
  bool next_line(const char *&b, const char *&e, std::string &err);
  std::string where(long line) const;

  std::FILE *f_;
  std::string name_;
  ln200_options opt_;
  double dt_nom_;
  std::vector<char> buf_;
  std::size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
  long line_ = 0;
  long n_samples_ = 0, n_gaps_ = 0;
  double t_prev_ = 0.0;
  long line_prev_ = 0;
  double t_start_ = 0.0;
};

}  // namespace bn
#endif
