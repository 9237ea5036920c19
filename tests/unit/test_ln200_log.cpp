// cli/ln200_log: exact number parsing (bit-for-bit round trip of random
// doubles printed by printf and to_chars), the three forms of the format,
// comments/blank/CRLF/tab handling, line numbers across buffer refills,
// and every class of bad line with its "file:line: reason" message.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "check.h"
#include "ln200_log.h"
#include "text_file.h"

namespace {

struct outcome {
  std::vector<bn::ln200_record> recs;
  std::string err;
  int rc = 0;  // last return of next()
};

outcome read_all(const std::string &text, double rate, bool time_col = false, bool inc = false)
{
  bn::ln200_options o;
  o.rate_hz = rate;
  o.time_column = time_col;
  o.increments = inc;
  std::FILE *f = file_with(text);
  bn::ln200_reader r(f, "log.txt", o);
  outcome out;
  bn::ln200_record rec;
  while ((out.rc = r.next(rec, out.err)) > 0) out.recs.push_back(rec);
  std::fclose(f);
  return out;
}

// a bad line: the read stops with rc -1 and a message that starts with
// "log.txt:LINE: " and contains what
void expect_error(const char *label, const std::string &text, long line, const char *what,
                  bool time_col = false)
{
  outcome o = read_all(text, 1.0, time_col);
  std::string prefix = "log.txt:" + std::to_string(line) + ": ";
  bool ok = o.rc == -1 && o.err.compare(0, prefix.size(), prefix) == 0 &&
            o.err.find(what) != std::string::npos;
  std::printf("     %s -> [%s]\n", label, o.err.c_str());
  check_true(label, ok);
}

}  // namespace

int main()
{
  // 1. exact parsing: 20000 lines of random doubles (all exponents), printed
  // with %.17g and with to_chars' shortest form, read back bit for bit.  The
  // file is 5 MB, so the 64 KiB buffer is refilled many times across lines.
  {
    std::mt19937_64 rng(12345);
    std::vector<double> want;
    std::string text;
    char tmp[64];
    for (int i = 0; i < 20000; ++i) {
      for (int c = 0; c < 6; ++c) {
        double v;
        do {
          std::uint64_t bits = rng();
          std::memcpy(&v, &bits, sizeof v);
        } while (!std::isfinite(v));
        want.push_back(v);
        if (c) text += (i % 3 == 0) ? "\t" : "  ";
        if (i % 2) {
          std::snprintf(tmp, sizeof tmp, "%.17g", v);
          text += tmp;
        } else {
          auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
          text.append(tmp, r.ptr);
        }
      }
      text += (i % 5 == 0) ? "\r\n" : "\n";
    }
    outcome o = read_all(text, 1.0);
    check_true("random doubles: all 20000 lines read", o.rc == 0 && o.recs.size() == 20000);
    long bad = 0;
    for (std::size_t i = 0; i < o.recs.size(); ++i)
      for (int c = 0; c < 6; ++c)
        if (!same_bits(o.recs[i].raw[c], want[6 * i + static_cast<std::size_t>(c)])) ++bad;
    check_near("random doubles: values not bit-identical", static_cast<double>(bad), 0, 0, 0);
    check_true("random doubles: last line number 20000",
               !o.recs.empty() && o.recs.back().line_no == 20000);
  }

  // 2. rate form at 400 Hz: t = k/rate, dt = 1/rate, increments = rate x dt
  {
    outcome o = read_all("# header comment\n\n  \t\n1 2 3 4 5 6\n# c\n-1e-3 +2.5 0 0 0 9.8\n", 400.0);
    check_true("rate form: 2 samples", o.rc == 0 && o.recs.size() == 2);
    if (o.recs.size() == 2) {
      const bn::ln200_record &a = o.recs[0], &b = o.recs[1];
      check_near("rate form: line of sample 1", static_cast<double>(a.line_no), 4, 0, 0);
      check_near("rate form: line of sample 2", static_cast<double>(b.line_no), 6, 0, 0);
      check_near("rate form: t_s of sample 2", b.t_s, 2.0 / 400.0, 0, 0);
      check_near("rate form: dt", b.dt_s, 1.0 / 400.0, 0, 0);
      check_near("rate form: dtheta_y = 2.5 rad/s * dt", static_cast<double>(b.s.dtheta_b[1]),
                 2.5 / 400.0, 0, BN_EPS);
      check_near("rate form: dv_z = 9.8 m/s^2 * dt", static_cast<double>(b.s.dv_b[2]),
                 9.8 / 400.0, 0, BN_EPS);
      check_near("rate form: dtheta_x of sample 1", static_cast<double>(a.s.dtheta_b[0]),
                 1.0 / 400.0, 0, BN_EPS);
      check_true("rate form: no gap flagged", !a.gap && !b.gap);
    }
  }

  // 3. increment form: the numbers are the increments themselves
  {
    outcome o = read_all("1e-5 2e-5 3e-5 0.1 0.2 0.3", 200.0, false, true);
    check_true("increment form: 1 sample (no final newline)", o.rc == 0 && o.recs.size() == 1);
    if (!o.recs.empty()) {
      check_near("increment form: dtheta_z", static_cast<double>(o.recs[0].s.dtheta_b[2]), 3e-5,
                 0, BN_EPS);
      check_near("increment form: dv_x", static_cast<double>(o.recs[0].s.dv_b[0]), 0.1, 0, BN_EPS);
      check_near("increment form: dt = 1/rate", static_cast<double>(o.recs[0].s.dt_s), 0.005, 0,
                 BN_EPS);
    }
  }

  // 4. time column: the first interval is nominal, later ones are the time
  // differences; a gap > 1.5 intervals is flagged, not an error
  {
    outcome o = read_all("10.0 1 0 0 0 0 1\n11.0 1 0 0 0 0 1\n14.0 1 0 0 0 0 1\n", 1.0, true);
    check_true("time column: 3 samples, gap is not an error", o.rc == 0 && o.recs.size() == 3);
    if (o.recs.size() == 3) {
      check_near("time column: first dt nominal", o.recs[0].dt_s, 1.0, 0, 0);
      check_near("time column: t_s of sample 3", o.recs[2].t_s, 14.0, 0, 0);
      check_near("time column: dt across the gap", o.recs[2].dt_s, 3.0, 0, 0);
      check_near("time column: rate x gap dt", static_cast<double>(o.recs[2].s.dtheta_b[0]), 3.0,
                 0, 0);
      check_true("time column: gap flagged on sample 3 only",
                 !o.recs[0].gap && !o.recs[1].gap && o.recs[2].gap);
    }
  }

  // 5. every bad-line class, with its line number and reason
  expect_error("5 columns", "1 2 3 4 5 6\n1 2 3 4 5\n", 2, "expected 6 numbers");
  expect_error("7 columns", "1 2 3 4 5 6 7\n", 1, "found 7");
  expect_error("time column missing", "1 2 3 4 5 6\n", 1, "expected 7 numbers (t_s wx", true);
  expect_error("text", "\n1 2 3 4 abc 6\n", 2, "column 5 (fy): 'abc' is not a number");
  expect_error("trailing text", "1 2 3.5x 4 5 6\n", 1, "column 3 (wz): '3.5x' is not a number");
  expect_error("comma separated", "1,2,3,4,5,6\n", 1, "is not a number");
  expect_error("nan", "1 2 nan 4 5 6\n", 1, "'nan' is not finite");
  expect_error("inf", "1 2 3 4 5 -inf\n", 1, "'-inf' is not finite");
  expect_error("overflow", "1 2 3 1e400 5 6\n", 1, "'1e400' is beyond the range");
  expect_error("repeated time", "1 0 0 0 0 0 1\n2 0 0 0 0 0 1\n2 0 0 0 0 0 1\n", 3,
               "time t_s = 2 does not increase (repeats line 2)", true);
  expect_error("time backwards", "1 0 0 0 0 0 1\n# c\n0.5 0 0 0 0 0 1\n", 3,
               "time t_s = 0.5 does not increase (line 1 has 1)", true);
  expect_error("time nan", "1 0 0 0 0 0 1\nnan 0 0 0 0 0 1\n", 2, "column 1 (t_s)", true);
  expect_error("line too long", std::string(bn::ln200_reader::kBufferBytes + 10, '1'), 1,
               "line longer than");
  {
    outcome o = read_all("1 2 3 4 5 1e-400\n", 1.0);
    check_true("underflow reads as zero, not an error",
               o.rc == 0 && o.recs.size() == 1 && o.recs[0].raw[5] == 0.0);
  }
  return check_failures();
}
