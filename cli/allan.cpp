// allan.cpp: `borenav allan`, the overlapping Allan deviation of each channel
// of a static LN-200 log (allan.h for the equations; docs/cli.md).
#include "allan.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "commands.h"
#include "imu_spec.h"
#include "ln200_log.h"
#include "option_check.h"
#include "svg.h"
#include "table_io.h"

namespace bn {

std::vector<allan_point> allan_overlapping(std::vector<double> &y, double dt)
{
  std::vector<allan_point> out;
  const long n = static_cast<long>(y.size());
  if (n < 3 || !(dt > 0.0)) return out;
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(n);
  // theta_j, j = 0..N, stored with theta_0 = 0 implied: y becomes theta_1..N
  // (the mean removed first: it cancels in the second difference, and
  // keeping it would cost precision in the cumulative sum)
  double acc = 0.0;
  for (double &v : y) {
    acc += (v - mean) * dt;
    v = acc;
  }
  auto theta = [&](long j) { return j == 0 ? 0.0 : y[static_cast<std::size_t>(j - 1)]; };
  std::set<long> ms;
  for (long m = 1; m <= (n - 1) / 2; m *= 2) ms.insert(m);
  for (double tau : {1.0, 3.0}) {
    double m = tau / dt;
    long mi = std::lround(m);
    if (mi >= 1 && std::fabs(m - static_cast<double>(mi)) < 1e-9 * m && mi <= (n - 1) / 2)
      ms.insert(mi);
  }
  for (long m : ms) {
    double s = 0.0;
    const long terms = n - 2 * m + 1;
    for (long j = 0; j < terms; ++j) {
      const double d = theta(j + 2 * m) - 2.0 * theta(j + m) + theta(j);
      s += d * d;
    }
    const double tau = static_cast<double>(m) * dt;
    const double avar = s / (2.0 * tau * tau * static_cast<double>(terms));
    out.push_back({tau, m, std::sqrt(avar), n / m});
  }
  return out;
}

allan_readings allan_read(const std::vector<allan_point> &c)
{
  allan_readings r;
  r.rrw = std::numeric_limits<double>::quiet_NaN();
  if (c.empty()) return r;
  const allan_point *w = &c.front();
  for (const allan_point &p : c)
    if (std::fabs(p.tau_s - 1.0) < 1e-9) w = &p;
  r.white = w->adev * std::sqrt(w->tau_s);
  r.white_tau_s = w->tau_s;
  // the flat part of the curve, over the well-determined taus (>= 8
  // clusters: the ADEV's relative uncertainty there is below about 25 %):
  // the first local minimum (white + flicker floor, white + rate random
  // walk, white + the rising side of a Gauss-Markov hump); without one, the
  // point of smallest |log-log slope| (a pure Gauss-Markov hump's top,
  // 0.6174 sigma at tau = 1.89 T; docs/imu_model.md)
  std::size_t last = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].clusters >= 8) last = i;
  std::size_t imin = 0;
  bool local = false;
  for (std::size_t i = 1; i + 1 <= last && !local; ++i)
    if (c[i].adev <= c[i - 1].adev && c[i].adev <= c[i + 1].adev) {
      imin = i;
      local = true;
    }
  if (!local) {
    double best = HUGE_VAL;
    for (std::size_t i = 1; i + 1 <= last; ++i) {
      const double sl = std::log(c[i + 1].adev / c[i - 1].adev) /
                        std::log(c[i + 1].tau_s / c[i - 1].tau_s);
      if (std::fabs(sl) < best) {
        best = std::fabs(sl);
        imin = i;
      }
    }
  }
  r.bias = c[imin].adev / 0.664;
  r.bias_tau_s = c[imin].tau_s;
  // resolved: above the white line by more than 15 % and by more than 2
  // standard errors of the estimate (about 1/sqrt(2 (K - 1)) relative for K
  // clusters, the non-overlapping estimator's: conservative)
  const double k = static_cast<double>(std::max(2L, c[imin].clusters));
  const double margin = std::max(0.15, 2.0 / std::sqrt(2.0 * (k - 1.0)));
  r.bias_resolved = c[imin].adev > (1.0 + margin) * r.white / std::sqrt(c[imin].tau_s);
  // +1/2 slope past the minimum, on octave neighbours
  double ksum = 0.0;
  int kn = 0;
  for (std::size_t i = imin + 1; i < c.size(); ++i) {
    const double slope = std::log(c[i].adev / c[i - 1].adev) / std::log(c[i].tau_s / c[i - 1].tau_s);
    if (slope >= 0.3 && slope <= 0.7 && c[i].clusters >= 4) {
      ksum += c[i].adev * std::sqrt(3.0 / c[i].tau_s);
      ++kn;
    }
  }
  if (kn > 0) r.rrw = ksum / kn;
  return r;
}

namespace {

const double kRadToDeg = 180.0 / 3.14159265358979323846;
const double kG0 = 9.80665;
const char *kChan[6] = {"wx", "wy", "wz", "fx", "fy", "fz"};

// The SVG plot: two log-log panels (gyros in deg/h, accelerometers in ug)
// with decade ticks and grid, a legend, axis titles with units; drawn by
// the plotting library (cli/svg.h, docs/cli.md "SVG conventions"), which
// also escapes the title.
std::string svg_plot(const std::vector<std::vector<allan_point>> &curves, const std::string &title)
{
  svg::figure fig;
  fig.width = 1100;
  fig.height = 520;
  fig.cols = 2;
  fig.title = "Overlapping Allan deviation: " + title;
  for (int panel = 0; panel < 2; ++panel) {
    const double scale = panel == 0 ? kRadToDeg * 3600.0 : 1e6 / kG0;  // deg/h | ug
    svg::panel p;
    p.title = panel == 0 ? "gyros" : "accelerometers";
    p.x.log = p.y.log = true;
    p.x.label = "averaging time tau (s)";
    p.y.label = panel == 0 ? "Allan deviation (deg/h)" : "Allan deviation (ug)";
    for (int k = 0; k < 3; ++k) {
      svg::series s;
      s.label = kChan[3 * panel + k];
      s.st.color = svg::palette(k);
      s.st.marker = 'o';
      s.st.marker_size = 2;
      for (const allan_point &a : curves[static_cast<std::size_t>(3 * panel + k)]) {
        s.x.push_back(a.tau_s);
        s.y.push_back(a.adev * scale);  // not > 0: skipped by the log axis
      }
      p.lines.push_back(s);
    }
    fig.panels.push_back(p);
  }
  return fig.render();
}

void usage(std::FILE *f)
{
  std::fprintf(
      f,
      "usage: borenav allan LOG --rate HZ [--increments] [--time-column]\n"
      "                     [--imu NAME|FILE] [--on-bad-line error|skip]\n"
      "                     [-o TABLE.csv] [--svg PLOT.svg]\n"
      "Overlapping Allan deviation of the six channels of a static LN-200 log\n"
      "(docs/formats.md; '-' reads stdin) at octave-spaced tau, plus tau = 1 s and 3 s.\n"
      "  --rate HZ       the log's sample rate (Hz), required\n"
      "  --increments    the log holds increments (rad, m/s) instead of rates\n"
      "  --time-column   a leading t_s column; samples are treated as uniform at\n"
      "                  --rate (gaps are counted and reported)\n"
      "  --imu NAME|FILE IMU specification whose ranges bound the log's values\n"
      "                  (2 x range, as in borenav replay), default ln200; ideal:\n"
      "                  no limit\n"
      "  --on-bad-line error|skip  a bad log line stops the run (default) or is\n"
      "                  skipped and counted (the summary on stderr; the samples\n"
      "                  after it are treated as uniform, like a gap)\n"
      "  -o TABLE.csv    the curve: tau_s, m, clusters, adev_wx_dph..adev_wz_dph,\n"
      "                  adev_fx_ug..adev_fz_ug\n"
      "  --svg PLOT.svg  log-log plot of the curves\n"
      "Prints per channel: the mean (deg/h, m/s^2), the white noise read at\n"
      "tau = 1 s (ARW deg/sqrt(h), VRW m/s/sqrt(h)), the bias instability\n"
      "(ADEV / 0.664 at the flat part; deg/h, ug) with its tau, '<' when no flat\n"
      "part stands above the white noise (an upper bound), and the rate random walk on a\n"
      "+1/2 slope (deg/h/sqrt(h), ug/sqrt(h); '-' when there is none).\n");
}

}  // namespace

int cmd_allan(int argc_in, char **argv_in)
{
  // --name=value as --name value (option_check.h)
  inline_args args(argc_in, argv_in, {"--help", "--increments", "--time-column"});
  if (!args.ok()) return args.refuse("allan");
  const int argc = args.argc();
  char **argv = args.argv();
  std::string log, out_csv, out_svg, imu = "ln200";
  ln200_options opt;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto need = [&](const char *what) -> const char * {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "borenav allan: %s needs %s\n", a.c_str(), what);
        return nullptr;
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return EXIT_OK;
    } else if (a == "--rate") {
      const char *v = need("a rate in Hz");
      if (!v) return EXIT_USAGE;
      double r;
      std::string err;
      if (!number_in("--rate", v, 0, true, 1e5, false, "Hz", r, err)) {
        std::fprintf(stderr, "borenav allan: %s\n", err.c_str());
        return EXIT_USAGE;
      }
      opt.rate_hz = r;
    } else if (a == "--increments") {
      opt.increments = true;
    } else if (a == "--time-column") {
      opt.time_column = true;
    } else if (a == "--imu") {
      const char *v = need("an IMU specification (name or file)");
      if (!v) return EXIT_USAGE;
      imu = v;
    } else if (a == "--on-bad-line") {
      const char *v = need("error or skip");
      if (!v) return EXIT_USAGE;
      std::string err;
      if (!on_bad_line_value(v, opt.on_bad_skip, err)) {
        std::fprintf(stderr, "borenav allan: %s\n", err.c_str());
        return EXIT_USAGE;
      }
    } else if (a == "-o") {
      const char *v = need("a file name");
      if (!v) return EXIT_USAGE;
      out_csv = v;
    } else if (a == "--svg") {
      const char *v = need("a file name");
      if (!v) return EXIT_USAGE;
      out_svg = v;
    } else if (log.empty() && (a == "-" || a[0] != '-')) {
      log = a;
    } else {
      std::fprintf(stderr, "borenav allan: unknown option '%s'\n", a.c_str());
      usage(stderr);
      return EXIT_USAGE;
    }
  }
  if (log.empty() || !(opt.rate_hz > 0)) {
    std::fprintf(stderr, "borenav allan: %s\n", log.empty() ? "no LOG given" : "--rate is required");
    usage(stderr);
    return EXIT_USAGE;
  }
  {
    std::string ierr;
    if (!imu_spec_set_log_limits(imu, opt, ierr)) {
      std::fprintf(stderr, "%s\n", ierr.c_str());
      return data_or_io(ierr);
    }
  }
  std::FILE *f = log == "-" ? stdin : std::fopen(log.c_str(), "rb");
  if (!f) {
    std::fprintf(stderr, "%s:0: cannot open: %s\n", log.c_str(), std::strerror(errno));
    return EXIT_IO;
  }
  const double dt = 1.0 / opt.rate_hz;
  std::vector<std::vector<double>> ch(6);
  {
    ln200_reader rd(f, log, opt);
    ln200_record r;
    std::string err;
    int st;
    while ((st = next_reporting_skips(rd, r, err, stderr)) == 1) {
      for (int k = 0; k < 6; ++k)
        ch[static_cast<std::size_t>(k)].push_back(opt.increments ? r.raw[k] / r.dt_s : r.raw[k]);
    }
    if (f != stdin) std::fclose(f);
    if (st < 0) std::fprintf(stderr, "%s\n", err.c_str());
    // every line accounted for when one was skipped or rejected (replay's
    // summary, docs/cli.md)
    if (rd.skipped_total() > 0 || st < 0)
      std::fprintf(stderr, "borenav allan: input %s\n", rd.summary().c_str());
    if (st < 0) return EXIT_DATA;
    if (rd.gaps() > 0)
      std::fprintf(stderr, "borenav allan: %ld time gaps; samples treated as uniform at %g Hz\n",
                   rd.gaps(), opt.rate_hz);
  }
  const std::size_t n = ch[0].size();
  if (n < 9) {
    std::fprintf(stderr, "%s: %zu samples: too few for an Allan deviation (at least 9)\n",
                 log.c_str(), n);
    return EXIT_DATA;
  }
  std::vector<double> means(6, 0.0);
  for (int k = 0; k < 6; ++k) {
    for (double v : ch[static_cast<std::size_t>(k)]) means[static_cast<std::size_t>(k)] += v;
    means[static_cast<std::size_t>(k)] /= static_cast<double>(n);
  }
  std::vector<std::vector<allan_point>> curves(6);
  for (int k = 0; k < 6; ++k) {
    curves[static_cast<std::size_t>(k)] = allan_overlapping(ch[static_cast<std::size_t>(k)], dt);
    std::vector<double>().swap(ch[static_cast<std::size_t>(k)]);
  }
  const double dph = kRadToDeg * 3600.0, ug = 1e6 / kG0;
  if (!out_csv.empty()) {
    std::FILE *o = std::fopen(out_csv.c_str(), "wb");
    if (!o) {
      std::fprintf(stderr, "%s:0: cannot write: %s\n", out_csv.c_str(), std::strerror(errno));
      return EXIT_IO;
    }
    table_writer w(o, {{"tau_s", 6}, {"m", 0}, {"clusters", 0}, {"adev_wx_dph", 9},
                       {"adev_wy_dph", 9}, {"adev_wz_dph", 9}, {"adev_fx_ug", 6},
                       {"adev_fy_ug", 6}, {"adev_fz_ug", 6}});
    w.header();
    for (std::size_t i = 0; i < curves[0].size(); ++i) {
      const allan_point &p = curves[0][i];
      double row[9] = {p.tau_s, static_cast<double>(p.m), static_cast<double>(p.clusters)};
      for (int k = 0; k < 6; ++k)
        row[3 + k] = curves[static_cast<std::size_t>(k)][i].adev * (k < 3 ? dph : ug);
      w.row(row);
    }
    if (std::fclose(o) != 0) {
      std::fprintf(stderr, "%s:0: write failed\n", out_csv.c_str());
      return EXIT_IO;
    }
  }
  if (!out_svg.empty()) {
    std::FILE *o = std::fopen(out_svg.c_str(), "wb");
    if (!o) {
      std::fprintf(stderr, "%s:0: cannot write: %s\n", out_svg.c_str(), std::strerror(errno));
      return EXIT_IO;
    }
    const std::string svg = svg_plot(curves, log == "-" ? std::string("stdin") : log);
    std::fwrite(svg.data(), 1, svg.size(), o);
    if (std::fclose(o) != 0) {
      std::fprintf(stderr, "%s:0: write failed\n", out_svg.c_str());
      return EXIT_IO;
    }
  }
  std::printf("# borenav allan %s: %zu samples at %g Hz (%.1f s)\n", log.c_str(), n, opt.rate_hz,
              static_cast<double>(n) * dt);
  std::printf("%-3s %16s %24s %26s %12s %22s\n", "ch", "mean", "white (tau)", "bias instability",
              "at tau", "rate random walk");
  for (int k = 0; k < 6; ++k) {
    const allan_readings r = allan_read(curves[static_cast<std::size_t>(k)]);
    char rrw[64];
    if (k < 3) {
      // ARW deg/sqrt(h) = N [deg/h sqrt(s)] / 60; K deg/h/sqrt(h) = K [deg/h/sqrt(s)] * 60
      if (std::isnan(r.rrw)) std::snprintf(rrw, sizeof rrw, "-");
      else std::snprintf(rrw, sizeof rrw, "%.4g deg/h/sqrt(h)", r.rrw * dph * 60.0);
      std::printf("%-3s %10.5g deg/h %9.5g deg/sqrt(h) (%gs) %s%13.5g deg/h %10g s %22s\n",
                  kChan[k], means[static_cast<std::size_t>(k)] * dph, r.white * dph / 60.0,
                  r.white_tau_s, r.bias_resolved ? "  " : "< ", r.bias * dph, r.bias_tau_s, rrw);
    } else {
      if (std::isnan(r.rrw)) std::snprintf(rrw, sizeof rrw, "-");
      else std::snprintf(rrw, sizeof rrw, "%.4g ug/sqrt(h)", r.rrw * ug * 60.0);
      std::printf("%-3s %10.7g m/s^2 %9.5g m/s/sqrt(h) (%gs) %s%13.5g ug    %10g s %22s\n",
                  kChan[k], means[static_cast<std::size_t>(k)], r.white * 60.0, r.white_tau_s,
                  r.bias_resolved ? "  " : "< ", r.bias * ug, r.bias_tau_s, rrw);
    }
  }
  return EXIT_OK;
}

}  // namespace bn
