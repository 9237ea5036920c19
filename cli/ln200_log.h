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
// rounded).  A line that is not a valid sample (the classes of bad_line:
// wrong column count, text where a number belongs, NaN or Inf, a number out
// of double range or beyond the sensor's limit, a line longer than
// kMaxLineBytes, a control character, a time that does not increase) stops
// the read with "file:line: reason", or with on_bad_skip is skipped and
// counted per class.  A time gap (longer than 1.5 nominal intervals) is not
// an error: the sample is returned with gap set.  Every line read is counted
// (samples, comment/blank lines, skipped, rejected) for the run's summary.
#ifndef BN_CLI_LN200_LOG_H
#define BN_CLI_LN200_LOG_H

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "borenav/bn_config.h"
#include "input_check.h"

namespace bn {

// The classes of bad line (docs/formats.md, "What the readers accept and
// refuse"); the replay summary counts skipped lines per class.
enum class bad_line {
  none = 0,
  columns,     // another number of columns
  not_number,  // text where a number belongs
  not_finite,  // nan or inf
  too_large,   // beyond double range, or beyond the sensor's limit
  too_long,    // longer than kMaxLineBytes
  control,     // a control character (binary data)
  time_order,  // t_s not above the previous sample's
  read_error,  // the stream failed (never skipped)
};
constexpr int kBadLineClasses = 9;  // bad_line values, none included

// Short name of a class for messages and the summary ("not a number").
const char *bad_line_name(bad_line k);

struct ln200_options {
  double rate_hz = 0.0;      // nominal sample rate (Hz), > 0
  bool time_column = false;  // a leading t_s column
  bool increments = false;   // increment form instead of averaged rates
  // Magnitude limits: |rate| (rad/s) and |specific force| (m/s^2), in the
  // increment form the increment over its interval; 0 = no limit (double
  // range only).  limit_note says where they come from, for messages.
  double max_rate_rps = 0.0;
  double max_accel_mps2 = 0.0;
  std::string limit_note;
  // A bad line (except a read error) is skipped and counted instead of
  // stopping the read: next() returns 2 for it.  A skipped line still
  // takes its interval: without a time column the next sample's interval
  // spans it (and is flagged as a gap), so time is not shifted.
  bool on_bad_skip = false;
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
  static constexpr std::size_t kBufferBytes = kMaxLineBytes + 1;  // a longest line and its '\n'

  // f: an open stream the caller owns (and closes); name: for messages
  // ("-" is shown as "stdin").
  ln200_reader(std::FILE *f, const std::string &name, const ln200_options &opt);

  // Next sample.  Returns 1 with r filled, 0 at the end of the log, -1 on a
  // bad line or read error with err = "file:line: reason", 2 (only with
  // on_bad_skip) for a bad line that was skipped, err its reason.  After -1
  // the read is over; last_bad() tells the class of the -1 or the 2.
  int next(ln200_record &r, std::string &err);

  long samples() const { return n_samples_; }  // samples returned so far
  long gaps() const { return n_gaps_; }        // of which flagged as gaps
  long lines() const { return line_; }         // lines read so far
  long comment_lines() const { return n_comment_; }  // '#' and blank lines
  long skipped(bad_line k) const { return n_skipped_[static_cast<int>(k)]; }
  long skipped_total() const;
  long first_skipped_line(bad_line k) const { return first_skip_[static_cast<int>(k)]; }
  bad_line last_bad() const { return last_bad_; }
  // The line that stopped the read (-1 return on a bad line), 0 when none did.
  long rejected_line() const { return rejected_line_; }
  bool at_end() const { return done_; }  // next() has returned 0

  // One line that accounts for every line read so far, for the end of a
  // run (docs/cli.md, "The input summary"):
  //   "NAME: L lines = S samples used + C comment/blank + K skipped
  //    (n1 CLASS1 from line a, ...) + R rejected[; lines after line N not read]"
  // L = S + C + K + R always (a test checks it).
  std::string summary() const;
  const std::string &name() const { return name_; }
  // Start of the first interval: 0 without a time column, else first t_s - 1/rate
  // (valid after the first successful next()).
  double t_start() const { return t_start_; }

 private:
  bool next_line(const char *&b, const char *&e, std::string &err);
  std::string where(long line) const;
  int bad(bad_line k);

  std::FILE *f_;
  std::string name_;
  ln200_options opt_;
  double dt_nom_;
  std::vector<char> buf_;
  std::size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
  long line_ = 0;
  long n_samples_ = 0, n_gaps_ = 0, n_comment_ = 0;
  long n_skipped_[kBadLineClasses] = {};
  long first_skip_[kBadLineClasses] = {};
  bad_line last_bad_ = bad_line::none;
  long rejected_line_ = 0;
  bool done_ = false, read_failed_ = false;
  bool discard_ = false;  // dropping the rest of an overlong line
  long slots_ = 0;        // data lines seen (samples and skipped ones)
  long slot_prev_ = 0;    // slots_ at the previous sample
  double t_prev_ = 0.0;
  long line_prev_ = 0;
  double t_start_ = 0.0;
};

// The first kSkipWarnings skipped lines are reported one by one; the rest
// only in the summary.
constexpr long kSkipWarnings = 10;

// r.next() for a command: each skipped line's reason ("... (line skipped)")
// on f for the first kSkipWarnings of them, then the next line.  Returns
// what next() returns, never 2.
int next_reporting_skips(ln200_reader &r, ln200_record &rec, std::string &err, std::FILE *f);

}  // namespace bn
#endif
