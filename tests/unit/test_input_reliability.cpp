// Input reliability (issue 11): the LN-200 log reader's accounting of every
// line with --on-bad-line skip (a generated log with a known number of bad
// lines of each class is the oracle), the time kept across skipped lines,
// CRLF and a missing final newline read to the same bits as LF, the line
// length limit at its edge, and the shared table, configuration-text and
// option checks.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "check.h"
#include "imu_spec.h"
#include "input_check.h"
#include "ln200_log.h"
#include "text_file.h"
#include "option_check.h"
#include "table_io.h"

namespace {

struct run {
  std::vector<bn::ln200_record> recs;
  long lines = 0, comments = 0, skipped = 0, rejected = 0, samples = 0;
  long per[bn::kBadLineClasses] = {};
  std::string summary, err;
  int rc = 0;
};

run read_log(const std::string &text, bool skip, bool time_col = false, double lim_w = 0,
             double lim_f = 0)
{
  bn::ln200_options o;
  o.rate_hz = 10.0;
  o.time_column = time_col;
  o.on_bad_skip = skip;
  o.max_rate_rps = lim_w;
  o.max_accel_mps2 = lim_f;
  std::FILE *f = file_with(text);
  bn::ln200_reader r(f, "log.txt", o);
  run out;
  bn::ln200_record rec;
  while ((out.rc = r.next(rec, out.err)) > 0)
    if (out.rc == 1) out.recs.push_back(rec);
  std::fclose(f);
  out.lines = r.lines();
  out.comments = r.comment_lines();
  out.skipped = r.skipped_total();
  out.rejected = r.rejected_line() ? 1 : 0;
  out.samples = r.samples();
  for (int k = 0; k < bn::kBadLineClasses; ++k) out.per[k] = r.skipped(static_cast<bn::bad_line>(k));
  out.summary = r.summary();
  return out;
}

// A log of n lines drawn at random: good samples, comments, blank lines and
// one bad line of each class; the generator counts what it wrote.
struct made {
  std::string text;
  long good = 0, comments = 0, lines = 0;
  long per[bn::kBadLineClasses] = {};
  std::vector<long> good_slot;  // data-line index (1-based) of each good line
};

made make_log(unsigned seed, int n, bool time_col)
{
  std::mt19937 rng(seed);
  made m;
  long slot = 0;
  double t = 0.0;
  for (int i = 0; i < n; ++i) {
    int kind = static_cast<int>(rng() % 12);
    std::string line;
    char g[128];
    const double t_next = t + 0.1;
    std::snprintf(g, sizeof g, "%s%.6g 1e-6 7.29e-5 0.1 -0.2 9.81", time_col ? (std::to_string(t_next) + " ").c_str() : "",
                  1e-5 * static_cast<double>(i));
    bn::bad_line bad = bn::bad_line::none;
    switch (kind) {
      case 0: line = "# comment " + std::to_string(i); ++m.comments; break;
      case 1: line = (i % 2) ? "" : "   \t"; ++m.comments; break;
      case 2: line = std::string(g) + " 5"; bad = bn::bad_line::columns; break;
      case 3: line = "1 2 3 4 x5 6"; bad = bn::bad_line::not_number; if (time_col) line = "1 " + line; break;
      case 4: line = "1 2 nan 4 5 6"; bad = bn::bad_line::not_finite; if (time_col) line = "1 " + line; break;
      case 5: line = std::string(g); line.replace(line.rfind(' ') + 1, std::string::npos, "1e3"); bad = bn::bad_line::too_large; break;
      case 6: line = std::string(g); line[2] = '\x01'; bad = bn::bad_line::control; break;
      case 7:
        if (i % 5 == 0) {
          line = std::string(bn::kMaxLineBytes + 3, '7');
          bad = bn::bad_line::too_long;
          break;
        }
        [[fallthrough]];
      default: line = g; break;
    }
    if (time_col && kind == 11 && m.good > 0) {
      line = std::to_string(t) + " 0 0 0 0 0 9.81";  // repeats the last good time
      bad = bn::bad_line::time_order;
    }
    if (bad != bn::bad_line::none) {
      ++m.per[static_cast<int>(bad)];
      ++slot;
    } else if (kind >= 2) {
      ++slot;
      ++m.good;
      m.good_slot.push_back(slot);
      t = t_next;
    }
    m.text += line;
    ++m.lines;
    if (i + 1 < n) m.text += (i % 3 == 0) ? "\r\n" : "\n";  // mixed line ends, no final newline
  }
  return m;
}

void accounting(unsigned seed, bool time_col)
{
  made m = make_log(seed, 400, time_col);
  // limits: 100 rad/s, 100 m/s^2 (the good lines are far inside, "1e3" far out)
  run r = read_log(m.text, true, time_col, 100.0, 100.0);
  const std::string tag = std::string(time_col ? "time column" : "no time column") + ", seed " +
                          std::to_string(seed) + ": ";
  check_true((tag + "read to the end").c_str(), r.rc == 0);
  check_true((tag + "lines = what was written").c_str(), r.lines == m.lines);
  check_true((tag + "samples = the good lines").c_str(), r.samples == m.good);
  check_true((tag + "comment/blank = written").c_str(), r.comments == m.comments);
  for (int k = 1; k < bn::kBadLineClasses; ++k) {
    std::string l = tag + "skipped " + bn::bad_line_name(static_cast<bn::bad_line>(k)) + " = " +
                    std::to_string(m.per[k]);
    check_true(l.c_str(), r.per[k] == m.per[k]);
  }
  check_true((tag + "total = used + comment/blank + skipped + rejected").c_str(),
             r.lines == r.samples + r.comments + r.skipped + r.rejected);
  std::printf("     %s\n", r.summary.c_str());
  if (!time_col) {
    // the time of each sample is its data-line index / rate: skipped lines
    // keep their interval (exact: the slot count times 1/rate)
    bool times = r.recs.size() == m.good_slot.size();
    for (std::size_t i = 0; times && i < r.recs.size(); ++i) {
      times = same_bits(r.recs[i].t_s, static_cast<double>(m.good_slot[i]) / 10.0);
      long span = m.good_slot[i] - (i ? m.good_slot[i - 1] : 0);
      times = times && std::fabs(r.recs[i].dt_s - 0.1 * static_cast<double>(span)) < 1e-15 &&
              r.recs[i].gap == (span > 1);
    }
    check_true((tag + "sample times = data-line index / rate, gaps where lines were skipped").c_str(), times);
  }
}

}  // namespace

int main()
{
  // 1. accounting with skip, against a generated log's own counts
  for (unsigned seed : {1u, 2u, 3u}) {
    accounting(seed, false);
    accounting(seed, true);
  }

  // 2. the same log in error mode stops at its first bad line
  {
    run r = read_log("1 2 3 4 5 6\n# c\n1 2 x 4 5 6\n1 2 3 4 5 6\n", false);
    check_true("error mode: -1 at the first bad line", r.rc == -1 && r.err.rfind("log.txt:3: ", 0) == 0);
    check_true("error mode: 3 lines = 1 + 1 + 0 + 1 rejected",
               r.lines == 3 && r.samples == 1 && r.comments == 1 && r.skipped == 0 && r.rejected == 1);
    check_true("error mode: summary says the rest was not read",
               r.summary.find("+ 1 rejected; lines after line 3 not read") != std::string::npos);
  }

  // 3. CRLF and a missing final newline give the same samples, bit for bit
  {
    const std::string lf = "# c\n0.1 -2e-5 7.29e-5 0.25 0.34 9.79\n1e-3 2 3 4 5 6\n";
    const std::string crlf = "# c\r\n0.1 -2e-5 7.29e-5 0.25 0.34 9.79\r\n1e-3 2 3 4 5 6";
    run a = read_log(lf, false), b = read_log(crlf, false);
    bool same = a.rc == 0 && b.rc == 0 && a.recs.size() == 2 && b.recs.size() == 2;
    for (std::size_t i = 0; same && i < 2; ++i)
      for (int k = 0; k < 6; ++k) same = same && same_bits(a.recs[i].raw[k], b.recs[i].raw[k]);
    check_true("CRLF without a final newline = LF, bit for bit", same && b.lines == 3);
    run c = read_log("1 2 3 4 5 6\r\r\n", false);
    check_true("a CR inside a line is a control character", c.rc == -1 && c.err.find("control character 0x0d") != std::string::npos);
  }

  // 4. the line length limit at its edge
  {
    std::string at = "1 2 3 4 5 6" + std::string(bn::kMaxLineBytes - 11, ' ');
    run a = read_log(at + "\n1 2 3 4 5 6\n", false);
    check_true("a line of exactly kMaxLineBytes is read", a.rc == 0 && a.samples == 2);
    run b = read_log(at + " \n1 2 3 4 5 6\n", false);
    check_true("one byte more is refused at its line", b.rc == -1 && b.err.rfind("log.txt:1: line longer than 65535 bytes", 0) == 0);
    run c = read_log("1 2 3 4 5 6\n" + at + "  \n# c\n1 2 3 4 5 6", true);
    check_true("skip: the overlong line is dropped whole, the next read at its line number",
               c.rc == 0 && c.samples == 2 && c.comments == 1 && c.per[static_cast<int>(bn::bad_line::too_long)] == 1 &&
                   c.lines == 4 && c.recs.size() == 2 && c.recs[1].line_no == 4);
  }

  // 5. magnitude limits (increment form: the increment over its interval)
  {
    bn::imu_spec s;
    bn::imu_spec_builtin("ln200", s);
    bn::ln200_options o;
    bn::imu_spec_log_limits(s, "ln200", o);
    const double d2r = 3.14159265358979323846 / 180.0;
    // 2 x 1000 deg/s and 2 x 40 g0 (the LN-200's range, docs/imu_model.md)
    check_near("ln200 rate limit (rad/s)", o.max_rate_rps, 2000.0 * d2r, 1e-12, 0.0);
    check_near("ln200 accel limit (m/s^2)", o.max_accel_mps2, 80.0 * 9.80665, 1e-12, 0.0);
    bn::imu_spec_builtin("ideal", s);
    bn::imu_spec_log_limits(s, "ideal", o);
    check_true("ideal: no limits", o.max_rate_rps == 0.0 && o.max_accel_mps2 == 0.0);
    run a = read_log("0 0 34 0 0 9.81\n0 0 36 0 0 9.81\n", false, false, 35.0, 800.0);
    check_true("rate 34 passes a 35 rad/s limit, 36 does not",
               a.rc == -1 && a.samples == 1 && a.err.find("log.txt:2: column 3 (wz): 36 rad/s is beyond") == 0);
  }

  // 6. tables: CRLF/no final newline, control bytes, overlong, duplicate names, order, range
  {
    auto table_of = [](const std::string &text, bn::table &t, std::string &err) {
      std::string path = "/tmp/bn_test_input_reliability.csv";
      std::FILE *f = std::fopen(path.c_str(), "wb");
      std::fwrite(text.data(), 1, text.size(), f);
      std::fclose(f);
      bool ok = bn::read_table(path, t, err);
      std::remove(path.c_str());
      if (!ok) err = err.substr(err.find(".csv:") + 4);
      return ok;
    };
    bn::table t;
    std::string err;
    check_true("table: CRLF, no final newline",
               table_of("t_s,md_m\r\n0,1\r\n1,2", t, err) && t.rows.size() == 2 && t.rows[1][1] == 2.0);
    check_true("table: NUL byte refused at its line",
               !table_of(std::string("t_s,md_m\n0,1\n1,\0\n", 17), t, err) && err.rfind(":3: control character 0x00 at byte 3", 0) == 0);
    check_true("table: ESC refused", !table_of("t_s,md_m\n0,1\n\x1b" "1,2\n", t, err) && err.rfind(":3: control character 0x1b", 0) == 0);
    check_true("table: overlong refused",
               !table_of("t_s\n" + std::string(bn::kMaxLineBytes + 1, '1') + "\n", t, err) && err.rfind(":2: line longer", 0) == 0);
    check_true("table: nan named as such", !table_of("a,b\n1,nan\n", t, err) && err.find("'nan' is not finite (NaN or Inf)") != std::string::npos);
    check_true("table: duplicate column", !table_of("a,b,a\n1,2,3\n", t, err) && err.rfind(":1: column 'a' appears twice", 0) == 0);
    table_of("t_s,md_m\n0,1\n# c\n1,5\n1,6\n", t, err);
    check_true("column_increases: repeats", !bn::column_increases(t, 0, err) && err.find(":5: t_s = 1 does not increase (repeats line 4)") != std::string::npos);
    check_true("column_in_range", !bn::column_in_range(t, 1, 0, 5.5, "m", err) && err.find(":5: md_m = 6 is outside the valid range [0, 5.5] m") != std::string::npos);
    check_true("column_in_range: inside", bn::column_in_range(t, 1, 0, 6, "m", err));
  }

  // 7. configuration text and option values
  {
    std::string err;
    check_true("config: CRLF ok", bn::check_config_text("a = 1\r\nb = 2", "x.cfg", err));
    check_true("config: BEL refused", !bn::check_config_text("a = 1\nb = \a2\n", "x.cfg", err) && err == "x.cfg:2: control character 0x07 at byte 5 (binary data?)");
    double v;
    check_true("number_in: out of range message",
               !bn::number_in("--lat", "91", -90, true, 90, true, "deg", v, err) && err == "--lat: 91 is out of the valid range (-90, 90) deg");
    check_true("number_in: text", !bn::number_in("--rate", "1O", 0, true, 1e5, false, "Hz", v, err) && err == "--rate: '1O' is not a finite number");
    const char *argv0[] = {"allan", "x.log", "--rate=10", "--time-column", "a=b", nullptr};
    bn::inline_args a(5, const_cast<char **>(argv0), {"--time-column"});
    check_true("inline_args: --rate=10 split", a.ok() && a.argc() == 6 && std::strcmp(a.argv()[2], "--rate") == 0 &&
                                                   std::strcmp(a.argv()[3], "10") == 0 && std::strcmp(a.argv()[5], "a=b") == 0);
    const char *argv1[] = {"allan", "--time-column=1", nullptr};
    bn::inline_args b(2, const_cast<char **>(argv1), {"--time-column"});
    check_true("inline_args: a flag with a value refused", !b.ok() && b.error() == "--time-column: takes no value");
  }
  return check_failures();
}
