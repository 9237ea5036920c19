// calibrate.cpp: `borenav calibrate`, sensor calibration from a static
// multi-position log (docs/calibration.md, docs/cli.md).  The static
// windows and their orientations are found from the data (calib_fit.h);
// the result is written as a calibration file (docs/formats.md) that
// `borenav replay --calibration` applies.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "borenav/bn_earth.h"
#include "calib_file.h"
#include "calib_fit.h"
#include "commands.h"
#include "imu_spec.h"
#include "ln200_log.h"
#include "option_check.h"
#include "table_io.h"

namespace bn {

namespace {

const char *const kUsage =
    "usage: borenav calibrate LOG --rate HZ --lat DEG --height M -o CAL.cfg [options]\n";

const char *const kHelp =
    "Calibrate the accelerometers (bias, scale factor, misalignment: 12 parameters)\n"
    "and the gyro biases from a static log taken in six or more orientations.\n"
    "The static windows and their orientations are found from the data.\n"
    "\n"
    "  LOG                  LN-200 text log (docs/formats.md); '-' reads stdin\n"
    "Required:\n"
    "  --rate HZ            sample rate (Hz), 0 < HZ <= 100000\n"
    "  --lat DEG            latitude (deg), -90 < DEG < 90 (gravity, Earth rate)\n"
    "  --height M           ellipsoidal height (m), -20000 <= M <= 100000 (gravity)\n"
    "  -o FILE              the calibration file to write (docs/formats.md)\n"
    "Options:\n"
    "  --method lsq|updown  lsq (default): least squares over all windows, 12 accel\n"
    "                       parameters; updown: the thesis's eq. 2.9, 2.10, 2.14\n"
    "                       (bias and scale factor per axis from its up and down\n"
    "                       windows; no misalignment)\n"
    "  --min-static S       shortest static window used (s), default 60\n"
    "  --block S            block length for the static test (s), default 1\n"
    "  --accel-tol MPS2     a block is static if its mean specific force is within\n"
    "                       this of the window mean (m/s^2), default 0.02\n"
    "  --rate-tol DEG_S     ... and its mean rate below this (deg/s), default 0.5\n"
    "  --max-tilt DEG       largest angle of a window's gravity from its nominal\n"
    "                       cube orientation (deg), default 5\n"
    "  --time-column, --increments   log forms as in borenav replay\n"
    "  --imu NAME|FILE      IMU specification whose ranges bound the log's values\n"
    "                       (2 x range, as in borenav replay), default ln200;\n"
    "                       ideal: no limit\n"
    "  --on-bad-line error|skip  a bad log line stops the run (default) or is\n"
    "                       skipped and counted (the summary on stderr)\n"
    "  -h, --help           this text\n"
    "Output: a report on stdout (windows, both methods, residuals, standard\n"
    "deviations) and the calibration file.  Exit: 0 ok, 1 bad log or a log that\n"
    "cannot be calibrated (not stationary, unobservable), 2 bad usage, 3 I/O.\n";

struct options {
  std::string log, out, method = "lsq";
  double rate_hz = 0, lat_deg = 0, h_m = 0;
  bool have_rate = false, have_lat = false, have_h = false;
  bool time_column = false, increments = false, skip_bad = false;
  std::string imu = "ln200";
  double block_s = 1.0;
  segment_options seg;
};

int usage_error(const std::string &msg)
{
  std::fprintf(stderr, "borenav calibrate: %s\n%s(borenav calibrate --help for the options)\n",
               msg.c_str(), kUsage);
  return EXIT_USAGE;
}

// a value in (lo, hi] (option_check.h's message)
bool number(const std::string &opt, const std::string &t, double lo, double hi, double &v,
            std::string &err)
{
  return number_in(opt, t, lo, true, hi, false, "", v, err);
}

int parse(int argc, char **argv, options &o)
{
  std::string err;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i], v;
    auto value = [&]() -> bool {
      if (i + 1 >= argc) {
        err = a + ": needs a value";
        return false;
      }
      v = argv[++i];
      return true;
    };
    bool ok = true;
    double x = 0;
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      std::fputs(kHelp, stdout);
      return EXIT_OK;
    } else if (a == "--rate") {
      ok = value() && number(a, v, 0, 1e5, o.rate_hz, err);
      o.have_rate = ok;
    } else if (a == "--lat") {
      ok = value() && number(a, v, -90, 90, o.lat_deg, err);
      if (ok && o.lat_deg >= 90) {
        err = "--lat: must be below 90 deg";
        ok = false;
      }
      o.have_lat = ok;
    } else if (a == "--height") {
      ok = value() && number(a, v, -2e4 - 1e-9, 1e5, o.h_m, err);
      o.have_h = ok;
    } else if (a == "-o" || a == "--output") {
      ok = value();
      o.out = v;
    } else if (a == "--method") {
      ok = value();
      o.method = v;
      if (ok && v != "lsq" && v != "updown") {
        err = "--method: '" + v + "' is not lsq or updown";
        ok = false;
      }
    } else if (a == "--min-static") {
      ok = value() && number(a, v, 0, 1e6, o.seg.min_static_s, err);
    } else if (a == "--block") {
      ok = value() && number(a, v, 0, 3600, o.block_s, err);
    } else if (a == "--accel-tol") {
      ok = value() && number(a, v, 0, 10, o.seg.accel_tol_mps2, err);
    } else if (a == "--rate-tol") {
      ok = value() && number(a, v, 0, 100, x, err);
      o.seg.rate_tol_rps = x * 3.14159265358979323846 / 180.0;
    } else if (a == "--max-tilt") {
      ok = value() && number(a, v, 0, 45, o.seg.max_tilt_deg, err);
    } else if (a == "--time-column") {
      o.time_column = true;
    } else if (a == "--increments") {
      o.increments = true;
    } else if (a == "--imu") {
      ok = value();
      o.imu = v;
    } else if (a == "--on-bad-line") {
      ok = value() && on_bad_line_value(v, o.skip_bad, err);
    } else if (a == "-" || a[0] != '-') {
      if (!o.log.empty()) {
        err = "more than one LOG given";
        ok = false;
      }
      o.log = a;
    } else {
      err = "unknown option '" + a + "'";
      ok = false;
    }
    if (!ok) return usage_error(err);
  }
  if (o.log.empty()) return usage_error("no LOG given");
  if (!o.have_rate) return usage_error("--rate is required");
  if (!o.have_lat) return usage_error("--lat is required");
  if (!o.have_h) return usage_error("--height is required");
  if (o.out.empty()) return usage_error("-o FILE is required");
  return -1;
}

// normal gravity from the Earth model's coefficients in double (bn_earth.h)
double gravity(const bn_earth *E, double lat, double h)
{
  double s2 = std::sin(lat) * std::sin(lat);
  return E->g_a[0] * (1.0 + E->g_a[1] * s2 + E->g_a[2] * s2 * s2) + (E->g_a[3] + E->g_a[4] * s2) * h +
         E->g_a[5] * h * h;
}

const double kDph = 3.14159265358979323846 / 180.0 / 3600.0;

}  // namespace

int cmd_calibrate(int argc_in, char **argv_in)
{
  // --name=value as --name value (option_check.h)
  inline_args args(argc_in, argv_in, {"--help", "--increments", "--time-column"});
  if (!args.ok()) return args.refuse("calibrate");
  const int argc = args.argc();
  char **argv = args.argv();
  options o;
  int rc = parse(argc, argv, o);
  if (rc >= 0) return rc;
  const bn_earth *E = bn_earth_wgs84();
  const double lat = o.lat_deg * 3.14159265358979323846 / 180.0;
  const double g = gravity(E, lat, o.h_m), we = E->we_rps;

  ln200_options lo;
  lo.rate_hz = o.rate_hz;
  lo.time_column = o.time_column;
  lo.increments = o.increments;
  lo.on_bad_skip = o.skip_bad;
  {
    std::string ierr;
    if (!imu_spec_set_log_limits(o.imu, lo, ierr)) {
      std::fprintf(stderr, "%s\n", ierr.c_str());
      return data_or_io(ierr);
    }
  }
  std::FILE *in = (o.log == "-") ? stdin : std::fopen(o.log.c_str(), "rb");
  if (!in) {
    std::fprintf(stderr, "borenav calibrate: cannot open '%s': %s\n", o.log.c_str(),
                 std::strerror(errno));
    return EXIT_IO;
  }
  ln200_reader reader(in, o.log, lo);
  block_builder bb(std::lround(o.block_s * o.rate_hz));
  ln200_record rec;
  std::string err;
  int got;
  while ((got = next_reporting_skips(reader, rec, err, stderr)) > 0) {
    double w[3], f[3];
    for (int i = 0; i < 3; ++i) {
      w[i] = o.increments ? rec.raw[i] / rec.dt_s : rec.raw[i];
      f[i] = o.increments ? rec.raw[3 + i] / rec.dt_s : rec.raw[3 + i];
    }
    bb.add(rec.t_s, rec.dt_s, rec.line_no, w, f);
  }
  if (in != stdin) std::fclose(in);
  if (got < 0) std::fprintf(stderr, "%s\n", err.c_str());
  // every line accounted for when one was skipped or rejected (replay's
  // summary, docs/cli.md)
  if (reader.skipped_total() > 0 || got < 0)
    std::fprintf(stderr, "borenav calibrate: input %s\n", reader.summary().c_str());
  if (got < 0) return EXIT_DATA;
  bb.finish();
  std::vector<static_window> win;
  if (!find_static_windows(bb.blocks(), o.seg, win, err)) {
    std::fprintf(stderr, "%s: %s\n", reader.name().c_str(), err.c_str());
    return EXIT_DATA;
  }

  std::printf("# borenav calibrate: %s, %ld samples at %g Hz, lat %.7f deg, h %.1f m, g %.7f m/s^2\n",
              reader.name().c_str(), reader.samples(), o.rate_hz, o.lat_deg, o.h_m, g);
  std::printf("# %zu static windows\n", win.size());
  std::printf("window,line0,line1,t0_s,t1_s,T_s,orientation,tilt_deg,fx_mps2,fy_mps2,fz_mps2,"
              "wx_dph,wy_dph,wz_dph,sd_fx_mps2,sd_fy_mps2,sd_fz_mps2\n");
  for (std::size_t k = 0; k < win.size(); ++k) {
    const static_window &w = win[k];
    std::string d;
    const char *ax[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
      if (w.nominal[i]) d += std::string(w.nominal[i] > 0 ? "+" : "-") + ax[i];
    std::printf("%zu,%ld,%ld,%.3f,%.3f,%.1f,%s,%.3f,%.6f,%.6f,%.6f,%.4f,%.4f,%.4f,%.6f,%.6f,%.6f\n",
                k + 1, w.s.line0, w.s.line1, w.s.t0, w.s.t1, w.s.T, d.c_str(), w.tilt_deg, w.s.f[0],
                w.s.f[1], w.s.f[2], w.s.w[0] / kDph, w.s.w[1] / kDph, w.s.w[2] / kDph, w.sd_f[0],
                w.sd_f[1], w.sd_f[2]);
  }

  calib_values ud;
  std::string ud_err;
  bool have_ud = fit_updown(win, g, ud, ud_err);
  if (have_ud) {
    std::printf("# up/down (thesis eq. 2.9, 2.10, 2.14)\n");
    std::printf("axis,accel_bias_mps2,accel_scale,gyro_drift_dph\n");
    for (int i = 0; i < 3; ++i)
      std::printf("%c,%.6f,%.6f,%.4f\n", "xyz"[i], ud.accel_bias_mps2[i], ud.accel_sm[i][i],
                  ud.gyro_bias_rps[i] / kDph);
  } else {
    std::printf("# up/down not available: %s\n", ud_err.c_str());
  }

  calib_fit_result fr;
  std::string fit_err;
  bool have_fit = fit_multi_position(win, g, we, lat, fr, fit_err);
  if (have_fit) {
    std::printf("# least squares, %d windows, %d degrees of freedom per axis\n", fr.windows, fr.dof);
    std::printf("# accelerometer model l = (I + S) f + b; sd_noise from the within-window noise, "
                "sd_resid from the residuals\n");
    std::printf("param,value,sd_noise,sd_resid\n");
    for (int i = 0; i < 3; ++i)
      std::printf("b_%c_mps2,%.7f,%.2g,%.2g\n", "xyz"[i], fr.cal.accel_bias_mps2[i], fr.accel_bias_sd[i],
                  fr.accel_bias_sd_resid[i]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        std::printf("S_%c%c,%.7f,%.2g,%.2g\n", "xyz"[i], "xyz"[j], fr.cal.accel_sm[i][j],
                    fr.accel_sm_sd[i][j], fr.accel_sm_sd_resid[i][j]);
    for (int i = 0; i < 3; ++i)
      std::printf("bg_%c_dph,%.4f,%.2g,\n", "xyz"[i], fr.cal.gyro_bias_rps[i] / kDph,
                  fr.gyro_bias_sd[i] / kDph);
    std::printf("# RMS residual of the window means: accel %.3g %.3g %.3g m/s^2, gyro %.3g %.3g %.3g deg/h\n",
                fr.accel_rms_resid[0], fr.accel_rms_resid[1], fr.accel_rms_resid[2],
                fr.gyro_rms_resid[0] / kDph, fr.gyro_rms_resid[1] / kDph, fr.gyro_rms_resid[2] / kDph);
    for (const std::string &n : fr.notes) std::printf("# note: %s\n", n.c_str());
    for (int i = 0; i < 3; ++i)
      if (fr.dof > 0 && fr.accel_bias_sd_resid[i] > 3.0 * fr.accel_bias_sd[i] + 1e-9)
        std::printf("# warning: axis %c residuals exceed the noise 3x: the positions are not on their "
                    "nominal orientations or the bias drifted; trust sd_resid\n", "xyz"[i]);
  } else {
    std::printf("# least squares not available: %s\n", fit_err.c_str());
  }

  const bool lsq = o.method == "lsq";
  if ((lsq && !have_fit) || (!lsq && !have_ud)) {
    std::fprintf(stderr, "%s: %s\n", reader.name().c_str(), (lsq ? fit_err : ud_err).c_str());
    return EXIT_DATA;
  }
  calib_values cal = lsq ? fr.cal : ud;
  calib_info info;
  info.header_comments.push_back("from " + reader.name() + " by borenav calibrate --method " + o.method);
  char line[512];
  std::snprintf(line, sizeof line, "latitude %.7f deg, height %.1f m, gravity %.7f m/s^2, %zu static windows",
                o.lat_deg, o.h_m, g, win.size());
  info.header_comments.push_back(line);
  info.header_comments.push_back("model: l_a = (I + accel_sm) f + accel_bias, l_w = (I + gyro_sm) w + gyro_bias");
  if (lsq) {
    // the larger of the two estimates: the white-noise one misses bias
    // instability, the residual one needs redundancy (docs/frontend.md)
    auto mx = [](double a, double b) { return a > b ? a : b; };
    info.extra_lines.push_back("# standard deviations: the larger of the noise- and residual-based estimates");
    std::snprintf(line, sizeof line, "accel_bias_sd_mps2 = %.3g %.3g %.3g",
                  mx(fr.accel_bias_sd[0], fr.accel_bias_sd_resid[0]),
                  mx(fr.accel_bias_sd[1], fr.accel_bias_sd_resid[1]),
                  mx(fr.accel_bias_sd[2], fr.accel_bias_sd_resid[2]));
    info.extra_lines.push_back(line);
    std::string s = "accel_sm_sd =";
    for (int i = 0; i < 9; ++i) {
      std::snprintf(line, sizeof line, " %.3g",
                    mx(fr.accel_sm_sd[i / 3][i % 3], fr.accel_sm_sd_resid[i / 3][i % 3]));
      s += line;
    }
    info.extra_lines.push_back(s);
    std::snprintf(line, sizeof line, "gyro_bias_sd_dph = %.3g %.3g %.3g", fr.gyro_bias_sd[0] / kDph,
                  fr.gyro_bias_sd[1] / kDph, fr.gyro_bias_sd[2] / kDph);
    info.extra_lines.push_back(line);
    std::snprintf(line, sizeof line, "accel_rms_resid_mps2 = %.3g %.3g %.3g", fr.accel_rms_resid[0],
                  fr.accel_rms_resid[1], fr.accel_rms_resid[2]);
    info.extra_lines.push_back(line);
  }
  const std::string part = o.out + ".part";
  std::FILE *out = std::fopen(part.c_str(), "wb");
  if (!out) {
    std::fprintf(stderr, "borenav calibrate: cannot write '%s': %s\n", part.c_str(), std::strerror(errno));
    return EXIT_IO;
  }
  if (!write_calib_file(out, cal, info, err) || std::fclose(out) != 0 ||
      std::rename(part.c_str(), o.out.c_str()) != 0) {
    std::fprintf(stderr, "borenav calibrate: cannot write '%s': %s\n", o.out.c_str(), err.c_str());
    std::remove(part.c_str());
    return EXIT_IO;
  }
  std::fprintf(stderr, "borenav calibrate: %s calibration written to %s\n", o.method.c_str(),
               o.out.c_str());
  return EXIT_OK;
}

}  // namespace bn
