// replay.cpp: `borenav replay`, navigation of an LN-200 text log
// (docs/cli.md).  Each log line becomes one bn_sample and one bn_nav_step
// call, exactly as firmware drives the core; rows of the
// trajectory CSV (docs/formats.md) are written as the log streams by, so
// memory does not grow with the log.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "borenav/bn_math.h"
#include "borenav/bn_mech.h"
#include "borenav/bn_nav.h"
#include "aiding.h"
#include "imu_spec.h"
#include "stream_guard.h"
#include "commands.h"
#include "csv_out.h"
#include "frontend.h"
#include "ln200_log.h"
#include "local_frame.h"
#include "option_check.h"
#include "postprocess.h"
#include "follow_input.h"
#include "progress.h"
#include "stations.h"
#include "table_io.h"

namespace bn {

namespace {

const char *const kUsage =
    "usage: borenav replay LOG --rate HZ --lat DEG --lon DEG --height M\n"
    "                      --attitude PITCH,ROLL,AZIMUTH [options]\n";

const char *const kHelp =
    "Navigation of an LN-200 text log: one step of the firmware's per-sample\n"
    "path (bn_nav_step) per log line, the trajectory written as CSV.  Free-\n"
    "inertial unless aiding is asked for (--zupt, --height-aid).\n"
    "\n"
    "  LOG                 the log file (docs/formats.md); '-' reads stdin\n"
    "Required:\n"
    "  --rate HZ           sample rate of the log (Hz), 0 < HZ <= 100000\n"
    "  --lat DEG           start geodetic latitude (deg), -90 < DEG < 90\n"
    "  --lon DEG           start longitude (deg, east positive), -180 <= DEG <= 180\n"
    "  --height M          start ellipsoidal height (m), -20000 <= M <= 100000\n"
    "  --attitude P,R,A    start pitch, roll, azimuth (deg; conventions.md):\n"
    "                      -90 <= P <= 90, -180 <= R <= 180, 0 <= A < 360\n"
    "Options:\n"
    "  --start-sigma M     1-sigma of the start position given by --lat, --lon,\n"
    "                      --height (m, each axis; default 0.01): the filter's\n"
    "                      position prior, which nothing inertial observes\n"
    "  --time-column       each line starts with t_s (s), the END of its interval;\n"
    "                      times must increase; a gap > 1.5/rate is warned about\n"
    "                      and bridged: the lost motion is estimated from the\n"
    "                      rates at its two ends and the filter's covariance is\n"
    "                      inflated (docs/reliability.md); a gap longer than 1000\n"
    "                      intervals, or an interval under half of one, is refused\n"
    "  --increments        the six numbers are increments (rad, m/s per sample),\n"
    "                      not interval-averaged rates (rad/s, m/s^2)\n"
    "  --on-bad-line error|skip  a bad log line (docs/formats.md) stops the run\n"
    "                      (error, the default) or is skipped, warned about (the\n"
    "                      first 10) and counted by its class; a skipped line's\n"
    "                      interval joins the next sample's (a gap).  At the end\n"
    "                      a summary on stderr accounts for every line of the log\n"
    "                      (with --quiet only when a line was skipped or rejected)\n"
    "  --hold-height       hold the height at --height and the up velocity at 0\n"
    "                      (the thesis's pipe-length aiding; keeps the unstable\n"
    "                      vertical channel bounded)\n"
    "  --first-order       the thesis's first-order quaternion update instead of\n"
    "                      the exact rotation-vector update\n"
    "  --no-coning         no two-sample coning correction\n"
    "  --no-sculling       no two-sample sculling correction\n"
    "  --no-spike-filter   spikes (docs/reliability.md) are flagged and counted,\n"
    "                      not removed\n"
    "  --no-gap-fill       gaps are flagged and counted, the lost motion not\n"
    "                      estimated, the covariance not inflated\n"
    "Front end (docs/frontend.md):\n"
    "  --calibration FILE  compensate every sample with the calibration FILE\n"
    "                      written by borenav calibrate (docs/formats.md)\n"
    "  --align-seconds N   instead of --attitude: coarse alignment (leveling and\n"
    "                      gyrocompassing, any orientation) on the mean of the\n"
    "                      first N s, 0 < N <= 1e6; navigation starts at the end\n"
    "                      of that window (the first row is at its end time)\n"
    "  --flp-order M       with --align-seconds: a forward linear predictor of\n"
    "                      order M (1..4096) per channel filters the window\n"
    "                      before averaging (thesis 2.3.3); its first M samples\n"
    "                      are warm-up and not averaged\n"
    "  --flp-mu MU         the predictor's normalised-LMS step, 0 < MU < 2\n"
    "                      (default 0.01)\n"
    "  --lowpass-cutoff W  the thesis's adaptive low-pass (one LMS weight) on\n"
    "                      every sample, -3 dB at W rad/s (thesis: 0.02); valid\n"
    "                      only while the tool turns slower than W: replay warns\n"
    "                      where it does not\n"
    "Aided navigation (the error-state Kalman filter, docs/filter.md); the filter\n"
    "runs when --zupt is not off or --height-aid is given:\n"
    "  --imu ln200|FILE    the filter's noise model: the built-in ln200 (ARW 0.07\n"
    "                      deg/sqrt(h), VRW 0.07 m/s/sqrt(h), gyro bias 1 deg/h,\n"
    "                      accel bias 300 ug) or an IMU specification file, the\n"
    "                      simulator's format (docs/formats.md)\n"
    "  --zupt auto|FILE|off  zero-velocity (and zero-rate) updates while the tool\n"
    "                      is stationary: auto = the detector decides from the\n"
    "                      IMU; FILE = a schedule CSV t_start_s,t_end_s of known\n"
    "                      stationary intervals (stationary inside, moving\n"
    "                      outside); off (default) = none\n"
    "  --zupt-sigma MPS    ZUPT pseudo-measurement sigma (m/s), default 0.001\n"
    "  --height-aid H|FILE height aiding at every prediction (10 Hz): a constant\n"
    "                      ellipsoidal height H (m), or a CSV t_s,h_m\n"
    "                      interpolated linearly (the pipe tally)\n"
    "  --height-sigma M    height aid sigma (m), default 0.05\n"
    "  --predict-rate HZ   filter prediction rate (Hz), default 10\n"
    "Drilling aids and survey output (docs/drilling.md):\n"
    "  --depth FILE        depth log CSV t_s,md_m (the sensor's measured depth):\n"
    "                      its readings aid the filter's along-hole distance\n"
    "  --depth-sigma M     1-sigma of one depth reading (m), default 0.02\n"
    "  --depth-scale-ppm P 1-sigma of the depth scale error (ppm), default 0\n"
    "  --depth-still-m M   with --zupt auto, no ZUPT while the depth changes by more\n"
    "                      than M (m) within 1 s either side, default 0.002\n"
    "  --depth-window S    one depth reading per S s of depth rows (readings closer\n"
    "                      together share their errors), default 10\n"
    "  --borehole SIGMA    the borehole constraint: no velocity across the tool\n"
    "                      axis, 1-sigma SIGMA (m/s) for vibration and hole\n"
    "                      clearance, at every prediction\n"
    "  --hole-line M       the borehole constraint as position: the sensor stays\n"
    "                      within M (m, 1-sigma) of the line its own tool axis\n"
    "                      traces; one update a second (docs/drilling.md)\n"
    "  --lever-arm X,Y,Z   the sensor's offset from the spin axis (m, body axes),\n"
    "                      at most 1 m long\n"
    "  --stations auto|FILE  survey stations: one per stationary period (auto),\n"
    "                      or where MD first reaches each md_m of FILE\n"
    "  --survey-out FILE   the station listing CSV (formats.md)\n"
    "  --witsml FILE       the stations as a WITSML 1.4.1.1 trajectory\n"
    "  --tie-on MD,INC,AZI,TVD,N,E  tie-on (m, deg, deg, m, m, m); default: the\n"
    "                      first station at the origin\n"
    "  --bit-offset M      sensor-to-bit distance (m): a last row projects the\n"
    "                      survey to the bit\n"
    "  --min-station-s S   shortest stationary period that makes a station (s),\n"
    "                      default 10\n"
    "  --survey-noise      the bias model for stations (docs/drilling.md, \"The\n"
    "                      filter's 1-sigma\"): turn-on biases kept, scale-factor\n"
    "                      states, and after --align-seconds the gyrocompass's\n"
    "                      azimuth prior, correlated with the gyro biases\n"
    "  --no-noise-adaptation  keep the --imu noise model fixed (by default the\n"
    "                      process noise follows the noise the IMU measures, and\n"
    "                      a vibrating tool's gyro bias may wander: docs/filter.md)\n"
    "  --smooth            fixed-interval RTS smoother over the whole run after the\n"
    "                      forward filter; rows and sigmas are the smoothed ones\n"
    "                      (temporary disk: about 5.5 kB per prediction epoch)\n"
    "  --backward-correction  the thesis's backward velocity-error correction\n"
    "                      between consecutive ZUPT stations (docs/filter.md)\n"
    "  --output-rate HZ    rows per second written (Hz), 0 < HZ <= --rate, and\n"
    "                      --rate / HZ a whole number (default: every sample);\n"
    "                      navigation always runs at the log's rate\n"
    "  -o FILE             write the CSV to FILE (default stdout).  FILE is\n"
    "                      written as FILE.part and renamed when the run\n"
    "                      succeeds, so a failed run leaves no partial FILE\n"
    "  --follow            the log is still being written: wait for new lines and\n"
    "                      write rows (and --survey-out stations) as they arrive;\n"
    "                      -o FILE is written in place and flushed whenever the\n"
    "                      input is caught up with; ends on SIGINT/SIGTERM, at the\n"
    "                      end of a pipe, or after --follow-idle S s without new\n"
    "                      data (docs/cli.md)\n"
    "  --follow-idle S     with --follow: end after S s without new data (default:\n"
    "                      never), 0 < S <= 1e6\n"
    "  --quiet             no progress display (shown on stderr only when it is a\n"
    "                      terminal: samples, rate, percent, elapsed)\n"
    "  -h, --help          this text\n"
    "Output: t_s,lat_deg,lon_deg,h_m,east_m,north_m,up_m,ve_mps,vn_mps,vu_mps,\n"
    "pitch_deg,roll_deg,azimuth_deg: one header line, the initial state at the\n"
    "start time (0 without a time column), then one row per output epoch.\n"
    "east/north/up: metres from the start point in its local tangent plane.\n"
    "With the filter, more columns follow: sigma_e_m,sigma_n_m,sigma_u_m,\n"
    "sigma_ve_mps,sigma_vn_mps,sigma_vu_mps,sigma_tilt_e_deg,sigma_tilt_n_deg,\n"
    "sigma_azimuth_deg (1-sigma from the filter covariance), stationary (0/1),\n"
    "zupt_ratio,zaru_ratio,height_ratio (the largest normalised test ratio of\n"
    "the last update of each kind; > 1 was rejected by its gate), flags (the\n"
    "bn_nav_solution flag bits, docs/formats.md: 64 gap, 128 spike, 256\n"
    "saturated, 512 stuck, 1024 attitude lost, 2048 re-aligned, ...).  At the\n"
    "end a line on stderr counts the sensor-stream faults and the attitude\n"
    "losses.\n"
    "Exit: 0 ok, 1 bad log line, 2 bad usage or option value, 3 I/O error,\n"
    "4 navigation failure (docs/cli.md).\n";

struct options {
  std::string log;
  double rate_hz = 0, lat_deg = 0, lon_deg = 0, h_m = 0;
  double pitch_deg = 0, roll_deg = 0, azimuth_deg = 0;
  double output_rate_hz = 0;  // 0: every sample
  bool have_rate = false, have_lat = false, have_lon = false, have_h = false, have_att = false;
  bool hold_height = false, first_order = false, no_coning = false, no_sculling = false;
  bool time_column = false, increments = false;
  bool skip_bad = false;  // --on-bad-line skip
  bool no_spike_filter = false, no_gap_fill = false;
  std::string out;  // empty or "-": stdout
  frontend_options fe;  // calibration, low-pass, alignment, FLP (frontend.h)
  bool have_flp_mu = false;
  // aided navigation
  std::string imu = "ln200";
  std::string zupt = "off";        // auto | FILE | off
  std::string height_aid;          // "" | number | FILE
  double zupt_sigma = 0.001, height_sigma = 0.05, predict_hz = 10.0;
  bool smooth = false, backward = false, no_adapt = false, survey_noise = false;
  bool quiet = false;  // no progress display
  bool follow = false;      // --follow: a growing log (follow_input.h)
  double follow_idle_s = 0;  // 0: never end for idleness
  // drilling aids and survey output
  std::string depth, stations, survey_out, witsml;
  double depth_sigma = 0.02, depth_scale_ppm = 0.0, borehole_sigma = 0.0, bit_offset = 0.0;
  double hole_line_m = 0.0, start_sigma_m = 0.01;
  double depth_window_s = 10.0, depth_still_m = 0.002;
  double lever[3] = {0, 0, 0}, min_station_s = 10.0;
  tie_on tie;
  bool filter() const
  {
    return zupt != "off" || !height_aid.empty() || !depth.empty() || borehole_sigma > 0.0 ||
           hole_line_m > 0.0;
  }
};

int usage_error(const std::string &msg)
{
  std::fprintf(stderr, "borenav replay: %s\n%s(borenav replay --help for the options)\n",
               msg.c_str(), kUsage);
  return EXIT_USAGE;
}

// A comma-separated list of exactly n finite numbers.
bool number_list(const std::string &opt, const std::string &text, std::size_t n, double *out,
                 std::string &err)
{
  std::vector<std::string> parts;
  std::size_t s0 = 0;
  for (;;) {
    std::size_t c = text.find(',', s0);
    parts.push_back(text.substr(s0, c == std::string::npos ? std::string::npos : c - s0));
    if (c == std::string::npos) break;
    s0 = c + 1;
  }
  if (parts.size() != n) {
    err = opt + ": '" + text + "' is not " + std::to_string(n) + " comma-separated numbers";
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!parse_double(parts[i].data(), parts[i].data() + parts[i].size(), out[i])) {
      err = opt + ": '" + parts[i] + "' is not a finite number";
      return false;
    }
  return true;
}

// Returns -1 when the options are good, else the exit code (after printing).
int parse_options(int argc, char **argv, options &o)
{
  std::string err;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    std::string val;
    bool has_inline = false;
    if (a.size() > 2 && a[0] == '-' && a[1] == '-') {
      std::size_t eq = a.find('=');
      if (eq != std::string::npos) {
        val = a.substr(eq + 1);
        a = a.substr(0, eq);
        has_inline = true;
      }
    }
    auto value = [&](std::string &out) -> bool {
      if (has_inline) {
        out = val;
        return true;
      }
      if (i + 1 >= argc) {
        err = a + ": needs a value";
        return false;
      }
      out = argv[++i];
      return true;
    };
    auto flag = [&](bool &f) -> bool {
      if (has_inline) {
        err = a + ": takes no value";
        return false;
      }
      f = true;
      return true;
    };
    std::string v;
    bool ok = true;
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      std::fputs(kHelp, stdout);
      return EXIT_OK;
    } else if (a == "--rate") {
      ok = value(v) && number_in(a, v, 0, true, 1e5, false, "Hz", o.rate_hz, err);
      o.have_rate = ok;
    } else if (a == "--lat") {
      ok = value(v) && number_in(a, v, -90, true, 90, true, "deg", o.lat_deg, err);
      o.have_lat = ok;
    } else if (a == "--lon") {
      ok = value(v) && number_in(a, v, -180, false, 180, false, "deg", o.lon_deg, err);
      o.have_lon = ok;
    } else if (a == "--height") {
      ok = value(v) && number_in(a, v, -2e4, false, 1e5, false, "m", o.h_m, err);
      o.have_h = ok;
    } else if (a == "--start-sigma") {
      ok = value(v) && number_in(a, v, 0, true, 1e4, false, "m", o.start_sigma_m, err);
    } else if (a == "--attitude") {
      ok = value(v);
      if (ok) {
        std::vector<std::string> parts;
        std::size_t s = 0;
        for (;;) {
          std::size_t c = v.find(',', s);
          parts.push_back(v.substr(s, c == std::string::npos ? std::string::npos : c - s));
          if (c == std::string::npos) break;
          s = c + 1;
        }
        if (parts.size() != 3) {
          err = "--attitude: '" + v + "' is not PITCH,ROLL,AZIMUTH (three numbers in deg)";
          ok = false;
        } else {
          ok = number_in("--attitude pitch", parts[0], -90, false, 90, false, "deg",
                         o.pitch_deg, err) &&
               number_in("--attitude roll", parts[1], -180, false, 180, false, "deg",
                         o.roll_deg, err) &&
               number_in("--attitude azimuth", parts[2], 0, false, 360, true, "deg",
                         o.azimuth_deg, err);
        }
      }
      o.have_att = ok;
    } else if (a == "--imu") {
      ok = value(o.imu) && !o.imu.empty();
    } else if (a == "--zupt") {
      ok = value(o.zupt) && !o.zupt.empty();
    } else if (a == "--zupt-sigma") {
      ok = value(v) && number_in(a, v, 0, true, 10, false, "m/s", o.zupt_sigma, err);
    } else if (a == "--height-aid") {
      ok = value(o.height_aid) && !o.height_aid.empty();
    } else if (a == "--height-sigma") {
      ok = value(v) && number_in(a, v, 0, true, 1e4, false, "m", o.height_sigma, err);
    } else if (a == "--depth") {
      ok = value(o.depth) && !o.depth.empty();
    } else if (a == "--depth-sigma") {
      ok = value(v) && number_in(a, v, 0, true, 100, false, "m", o.depth_sigma, err);
    } else if (a == "--depth-still-m") {
      ok = value(v) && number_in(a, v, 0, false, 10, false, "m", o.depth_still_m, err);
    } else if (a == "--depth-window") {
      ok = value(v) && number_in(a, v, 0, true, 3600, false, "s", o.depth_window_s, err);
    } else if (a == "--depth-scale-ppm") {
      ok = value(v) && number_in(a, v, 0, false, 1e5, false, "ppm", o.depth_scale_ppm, err);
    } else if (a == "--hole-line") {
      ok = value(v) && number_in(a, v, 0, true, 10, false, "m", o.hole_line_m, err);
    } else if (a == "--borehole") {
      ok = value(v) && number_in(a, v, 0, true, 10, false, "m/s", o.borehole_sigma, err);
    } else if (a == "--lever-arm") {
      ok = value(v) && number_list(a, v, 3, o.lever, err);
      // the offset from the spin axis inside a tool is centimetres; the
      // scenario's limit (1 m) applies
      const double r = std::sqrt(o.lever[0] * o.lever[0] + o.lever[1] * o.lever[1] + o.lever[2] * o.lever[2]);
      if (ok && r > 1.0) {
        err = "--lever-arm: |" + v + "| = " + std::to_string(r) + " m is out of the valid range [0, 1] m";
        ok = false;
      }
    } else if (a == "--stations") {
      ok = value(o.stations) && !o.stations.empty();
    } else if (a == "--survey-out") {
      ok = value(o.survey_out) && !o.survey_out.empty();
    } else if (a == "--witsml") {
      ok = value(o.witsml) && !o.witsml.empty();
    } else if (a == "--min-station-s") {
      ok = value(v) && number_in(a, v, 0, true, 1e6, false, "s", o.min_station_s, err);
    } else if (a == "--bit-offset") {
      ok = value(v) && number_in(a, v, 0, false, 1e4, false, "m", o.bit_offset, err);
    } else if (a == "--tie-on") {
      double t6[6];
      ok = value(v) && number_list(a, v, 6, t6, err);
      if (ok) {
        o.tie.md_m = t6[0];
        o.tie.inc_deg = t6[1];
        o.tie.azi_deg = t6[2];
        o.tie.tvd_m = t6[3];
        o.tie.north_m = t6[4];
        o.tie.east_m = t6[5];
        o.tie.given = true;
        if (t6[1] < 0 || t6[1] > 180 || t6[2] < 0 || t6[2] >= 360) {
          err = "--tie-on: inclination must be in [0, 180] deg and azimuth in [0, 360) deg";
          ok = false;
        }
      }
    } else if (a == "--survey-noise") {
      o.survey_noise = true;
    } else if (a == "--no-noise-adaptation") {
      ok = flag(o.no_adapt);
    } else if (a == "--smooth") {
      ok = flag(o.smooth);
    } else if (a == "--backward-correction") {
      ok = flag(o.backward);
    } else if (a == "--predict-rate") {
      ok = value(v) && number_in(a, v, 0, true, 1e5, false, "Hz", o.predict_hz, err);
    } else if (a == "--output-rate") {
      ok = value(v) && number_in(a, v, 0, true, 1e5, false, "Hz", o.output_rate_hz, err);
    } else if (a == "-o" || a == "--output") {
      ok = value(o.out);
      if (ok && o.out.empty()) {
        err = a + ": needs a file name";
        ok = false;
      }
    } else if (a == "--calibration") {
      ok = value(o.fe.calibration);
      if (ok && o.fe.calibration.empty()) {
        err = a + ": needs a file name";
        ok = false;
      }
    } else if (a == "--align-seconds") {
      ok = value(v) && number_in(a, v, 0, true, 1e6, false, "s", o.fe.align_seconds, err);
    } else if (a == "--flp-order") {
      double m = 0;
      ok = value(v) && number_in(a, v, 1, false, 4096, false, "", m, err);
      if (ok && m != std::floor(m)) {
        err = a + ": " + v + " is not a whole number";
        ok = false;
      }
      o.fe.flp_order = static_cast<int>(m);
    } else if (a == "--flp-mu") {
      ok = value(v) && number_in(a, v, 0, true, 2, true, "", o.fe.flp_mu, err);
      o.have_flp_mu = ok;
    } else if (a == "--lowpass-cutoff") {
      ok = value(v) && number_in(a, v, 0, true, 1e6, false, "rad/s", o.fe.lowpass_cutoff, err);
    } else if (a == "--hold-height") {
      ok = flag(o.hold_height);
    } else if (a == "--first-order") {
      ok = flag(o.first_order);
    } else if (a == "--no-coning") {
      ok = flag(o.no_coning);
    } else if (a == "--no-sculling") {
      ok = flag(o.no_sculling);
    } else if (a == "--no-spike-filter") {
      ok = flag(o.no_spike_filter);
    } else if (a == "--no-gap-fill") {
      ok = flag(o.no_gap_fill);
    } else if (a == "--time-column") {
      ok = flag(o.time_column);
    } else if (a == "--increments") {
      ok = flag(o.increments);
    } else if (a == "--on-bad-line") {
      ok = value(v) && on_bad_line_value(v, o.skip_bad, err);
    } else if (a == "--quiet") {
      ok = flag(o.quiet);
    } else if (a == "--follow") {
      ok = flag(o.follow);
    } else if (a == "--follow-idle") {
      ok = value(v) && number_in(a, v, 0, true, 1e6, false, "s", o.follow_idle_s, err);
    } else if (a == "-" || a[0] != '-') {
      if (!o.log.empty()) {
        err = "more than one LOG given ('" + o.log + "', '" + a + "')";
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
  const char *missing = !o.have_rate ? "--rate"
                        : !o.have_lat ? "--lat"
                        : !o.have_lon ? "--lon"
                        : !o.have_h   ? "--height"
                        : (!o.have_att && o.fe.align_seconds <= 0) ? "--attitude"
                                      : nullptr;
  if (missing)
    return usage_error(std::string(missing) + " is required" +
                       (std::strcmp(missing, "--attitude") ? "" : " (or --align-seconds N)"));
  if (o.have_att && o.fe.align_seconds > 0)
    return usage_error("--attitude and --align-seconds exclude each other");
  if ((o.fe.flp_order > 0 || o.have_flp_mu) && o.fe.align_seconds <= 0)
    return usage_error("--flp-order and --flp-mu filter the alignment window: they need --align-seconds");
  if (o.hold_height && !o.height_aid.empty())
    return usage_error("--hold-height and --height-aid both fix the height: give one");
  if (o.smooth && !o.filter())
    return usage_error("--smooth needs the filter: give --zupt auto|FILE and/or --height-aid");
  if (o.backward && o.zupt == "off")
    return usage_error("--backward-correction needs ZUPT stations: give --zupt auto|FILE");
  if (o.follow && (o.smooth || o.backward))
    return usage_error("--follow writes rows as samples arrive: --smooth and --backward-correction "
                       "need the whole run first");
  if (o.follow_idle_s > 0 && !o.follow) return usage_error("--follow-idle needs --follow");
  if (o.smooth && o.backward)
    return usage_error("--smooth and --backward-correction are alternatives: give one");
  if (!o.stations.empty() && (o.depth.empty() || o.survey_out.empty()))
    return usage_error("--stations needs --depth FILE (measured depth comes from the pipe tally, "
                       "never from the IMU) and --survey-out FILE");
  if (o.stations.empty() && (!o.survey_out.empty() || !o.witsml.empty()))
    return usage_error("--survey-out and --witsml need --stations auto|FILE");
  if (!o.stations.empty() && o.stations == "auto" && o.zupt == "off")
    return usage_error("--stations auto takes one station per stationary period: give --zupt auto|FILE");
  if (o.output_rate_hz > 0) {
    double ratio = o.rate_hz / o.output_rate_hz;
    double n = std::round(ratio);
    if (o.output_rate_hz > o.rate_hz || n < 1 || std::fabs(ratio - n) > 1e-9 * n) {
      char m[200];
      std::snprintf(m, sizeof m,
                    "--output-rate: %g Hz is out of the valid range: (0, %g] Hz with %g / HZ "
                    "a whole number",
                    o.output_rate_hz, o.rate_hz, o.rate_hz);
      return usage_error(m);
    }
  }
  return -1;
}


const char *status_name(bn_status s)
{
  switch (s) {
    case BN_OK: return "BN_OK";
    case BN_REJECTED: return "BN_REJECTED";
    case BN_FLAGGED: return "BN_FLAGGED";
    case BN_E_ARG: return "BN_E_ARG";
    case BN_E_NANINF: return "BN_E_NANINF";
    case BN_E_SINGULAR: return "BN_E_SINGULAR";
    case BN_E_NOT_ALIGNED: return "BN_E_NOT_ALIGNED";
    case BN_E_RANGE: return "BN_E_RANGE";
    case BN_E_STATE: return "BN_E_STATE";
  }
  return "unknown status";
}

// Trajectory CSV columns (docs/formats.md) and their decimals: lat/lon 1e-10
// deg (11 um), metres 0.1 mm, velocity 1 um/s, angles 1e-7 deg (1.7 nrad),
// time 1 us (a 400 Hz interval is 2500 us).  Each is finer than the double
// mechanization's own error on the sample log (data/README.md).
std::vector<column> trajectory_columns()
{
  return {{"t_s", 6},      {"lat_deg", 10}, {"lon_deg", 10},     {"h_m", 4},
          {"east_m", 4},   {"north_m", 4},  {"up_m", 4},         {"ve_mps", 6},
          {"vn_mps", 6},   {"vu_mps", 6},   {"pitch_deg", 7},    {"roll_deg", 7},
          {"azimuth_deg", 7}};
}

std::vector<column> filter_columns()
{
  return {{"sigma_e_m", 4},        {"sigma_n_m", 4},        {"sigma_u_m", 4},
          {"sigma_ve_mps", 6},     {"sigma_vn_mps", 6},     {"sigma_vu_mps", 6},
          {"sigma_tilt_e_deg", 7}, {"sigma_tilt_n_deg", 7}, {"sigma_azimuth_deg", 7},
          {"stationary", 0},       {"zupt_ratio", 4},       {"zaru_ratio", 4},
          {"height_ratio", 4},     {"flags", 0}};
}

constexpr int kBaseCols = 13, kFilterCols = 14, kMaxCols = kBaseCols + kFilterCols;

double max_ratio(const bn_ekf_innov *inf, int n)
{
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = std::fmax(m, static_cast<double>(inf[i].test_ratio));
  return m;
}

// The row of the forward run in full precision (postprocess.h's nav_row).
nav_row capture(double t_s, const bn_nav &nav, std::int64_t epoch)
{
  nav_row r;
  bn_nav_solution sol;
  bn_nav_get_solution(&nav, &sol);
  r.t_s = t_s;
  r.lat_rad = sol.lat_rad;
  r.lon_rad = sol.lon_rad;
  r.h_m = sol.h_m;
  for (int i = 0; i < 3; ++i) {
    r.v[i] = static_cast<double>(sol.v_l[i]);
    r.sigma[i] = static_cast<double>(sol.sigma_pos_m[i]);
    r.sigma[3 + i] = static_cast<double>(sol.sigma_vel_mps[i]);
    r.sigma[6 + i] = static_cast<double>(sol.sigma_att_rad[i]);
    r.zupt_innov[i] = (nav.flags & BN_NAV_ZUPT_DONE) ? static_cast<double>(nav.last_zupt[i].innov) : 0.0;
  }
  for (int i = 0; i < 4; ++i) r.q[i] = static_cast<double>(sol.q_b2l[i]);
  r.stationary = (sol.flags & BN_NAV_STATIONARY) ? 1.0 : 0.0;
  r.flags = static_cast<double>(sol.flags);
  r.ratio[0] = max_ratio(nav.last_zupt, 3);
  r.ratio[1] = max_ratio(nav.last_zaru, 3);
  r.ratio[2] = max_ratio(&nav.last_height, 1);
  r.epoch = epoch;
  return r;
}

struct row_maker {
  const local_frame &lf;
  long flagged = 0;  // rows with pitch within kPitchTol of +-90 deg
  static constexpr double kPitchTol = 1e-3;  // rad: roll/azimuth not separable closer

  void make(const nav_row &rw, bool filter, double out[kMaxCols])
  {
    const double r2d = 180.0 / 3.14159265358979323846;
    double lat = rw.lat_rad * r2d, lon = rw.lon_rad * r2d;
    if (lon > 180.0) lon -= 360.0;
    if (lon <= -180.0) lon += 360.0;
    double e, n, u;
    lf.enu(lat, lon, rw.h_m, e, n, u);
    bn_real q[4], C[3][3], p, r, a;
    for (int i = 0; i < 4; ++i) q[i] = static_cast<bn_real>(rw.q[i]);
    bn_q_to_dcm(q, C);
    if (bn_dcm_to_euler(C, static_cast<bn_real>(kPitchTol), &p, &r, &a) == BN_FLAGGED) ++flagged;
    double v[kBaseCols] = {rw.t_s, lat, lon, rw.h_m, e, n, u, rw.v[0], rw.v[1], rw.v[2],
                           static_cast<double>(p) * r2d, static_cast<double>(r) * r2d,
                           static_cast<double>(a) * r2d};
    std::memcpy(out, v, sizeof v);
    if (!filter) return;
    double *f = out + kBaseCols;
    for (int i = 0; i < 6; ++i) f[i] = rw.sigma[i];
    for (int i = 6; i < 9; ++i) f[i] = rw.sigma[i] * r2d;
    f[9] = rw.stationary;
    f[10] = rw.ratio[0];
    f[11] = rw.ratio[1];
    f[12] = rw.ratio[2];
    f[13] = rw.flags;
  }
};

}  // namespace

int cmd_replay(int argc, char **argv)
{
  options o;
  int rc = parse_options(argc, argv, o);
  if (rc >= 0) return rc;

  const double d2r = 3.14159265358979323846 / 180.0;
  bn_mech_cfg cfg = bn_mech_cfg_default();
  cfg.coning = o.no_coning ? 0 : 1;
  cfg.sculling = o.no_sculling ? 0 : 1;
  cfg.first_order = o.first_order ? 1 : 0;
  cfg.hold_height = o.hold_height ? 1 : 0;
  cfg.hold_height_m = static_cast<bn_real>(o.h_m);

  const double lat0 = o.lat_deg * d2r, lon0 = o.lon_deg * d2r;
  bn_nav_state x0;
  const bn_real v0[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};
  bn_nav_state_set(&x0, static_cast<bn_real>(lat0), static_cast<bn_real>(lon0),
                   static_cast<bn_real>(o.h_m), v0, static_cast<bn_real>(o.pitch_deg * d2r),
                   static_cast<bn_real>(o.roll_deg * d2r),
                   static_cast<bn_real>(o.azimuth_deg * d2r));
  // The position is the compensated pair (value + lo): keep the part of the
  // start position a float cannot hold (0.4 m of latitude) in the lo terms.
  bn_nav_state_set_position(&x0, lat0, lon0, o.h_m);

  bn_nav_cfg ncfg = bn_nav_cfg_default(static_cast<bn_real>(o.rate_hz));
  ncfg.mech = cfg;
  imu_spec spec;  // --imu: the filter's noise model and the log's limits
  {
    // The filter's noise model from the IMU specification (the simulator's
    // file format, docs/formats.md): white noise as given; each bias is one
    // first-order Gauss-Markov state whose sigma covers the turn-on bias and
    // the in-run instability together (root sum of squares, s^2 = s_on^2 +
    // s_in^2); with --survey-noise its driving noise is the instability's
    // alone, 2 s_in^2 / tau_in: tau = tau_in s^2 / s_in^2 (docs/drilling.md,
    // "The filter's 1-sigma"). Giving the sum the instability's tau (the
    // default, kept for the figures of docs/tutorial.md) tells the filter
    // the turn-on bias was forgotten every tau_in (5 min for the LN-200's
    // gyros), so that stations far apart looked like independent looks at
    // the azimuth and its sigma shrank 2-5x below the error. A spec without
    // an instability makes the bias a constant (tau 1e7 s); with neither
    // term the old 1 h stays.
    std::string ierr;
    if (!imu_spec_load(o.imu, spec, ierr)) {
      std::fprintf(stderr, "%s\n", ierr.c_str());
      return data_or_io(ierr);
    }
    imu_noise_si ns = imu_spec_noise_si(spec);
    bn_ekf_cfg &e = ncfg.ekf;
    for (int i = 0; i < 3; ++i) {
      auto pos = [](double v, double dflt) { return v > 0.0 ? v : dflt; };
      e.arw_rad_rts[i] = static_cast<bn_real>(pos(ns.arw_rad_rts[i], 1e-9));
      e.vrw_mps_rts[i] = static_cast<bn_real>(pos(ns.vrw_mps_rts[i], 1e-9));
      e.bg_sigma_rps[i] = static_cast<bn_real>(
          pos(std::hypot(ns.bg_turn_on_rps[i], ns.bg_sigma_rps[i]), 1e-9));
      e.ba_sigma_mps2[i] = static_cast<bn_real>(
          pos(std::hypot(ns.ba_turn_on_mps2[i], ns.ba_sigma_mps2[i]), 1e-9));
      auto tau = [](double on, double in, double tau_in) {
        if (in > 0.0 && tau_in > 0.0) return std::fmin(tau_in * (1.0 + (on / in) * (on / in)), 1e7);
        return on > 0.0 ? 1e7 : 3600.0;
      };
      if (o.survey_noise) {
        e.bg_tau_s[i] = static_cast<bn_real>(tau(ns.bg_turn_on_rps[i], ns.bg_sigma_rps[i], ns.bg_tau_s[i]));
        e.ba_tau_s[i] = static_cast<bn_real>(tau(ns.ba_turn_on_mps2[i], ns.ba_sigma_mps2[i], ns.ba_tau_s[i]));
      } else {  // the first model (the instability's tau for the sum; 1 h if none)
        e.bg_tau_s[i] = static_cast<bn_real>(pos(ns.bg_tau_s[i], 3600.0));
        e.ba_tau_s[i] = static_cast<bn_real>(pos(ns.ba_tau_s[i], 3600.0));
      }
      if (ns.sg_sigma[i] > 0.0) e.sg_sigma[i] = static_cast<bn_real>(ns.sg_sigma[i]);
      if (ns.sa_sigma[i] > 0.0) e.sa_sigma[i] = static_cast<bn_real>(ns.sa_sigma[i]);
      // scale-factor states (21) when the spec has scale errors: every
      // toolface turn otherwise adds an unmodelled scale x angle to the
      // azimuth (150 ppm x 180 deg = 0.03 deg per two-position station)
      if (o.survey_noise && (ns.sg_sigma[i] > 0.0 || ns.sa_sigma[i] > 0.0)) e.scale_states = 1;
    }
    // The detector's per-sample noise follows the same model: white noise
    // VRW^2/dt, plus the output quantization, whose carried residual makes
    // each sample's error a difference of two uniform errors, variance
    // 2 LSB^2 / 12 per increment (at 400 Hz the LN-200's quantization is a
    // third of the gyro's white noise: without it the detector saw a still
    // tool as moving in 98 % of the blocks).
    double dt = 1.0 / o.rate_hz;
    auto per_sample = [&](double rw, const imu_triad_spec &t) {
      double q = t.quant_on ? t.lsb[0] / dt : 0.0;
      return std::sqrt(rw * rw / dt + 2.0 * q * q / 12.0);
    };
    ncfg.zupt.sf_mps2 = static_cast<bn_real>(std::fmax(per_sample(ns.vrw_mps_rts[0], spec.accel), 1e-9));
    ncfg.zupt.sw_rps = static_cast<bn_real>(std::fmax(per_sample(ns.arw_rad_rts[0], spec.gyro), 1e-12));
    ncfg.guard = guard_cfg_from_spec(spec, o.rate_hz, o.increments,
                                     per_sample(ns.arw_rad_rts[0], spec.gyro),
                                     per_sample(ns.vrw_mps_rts[0], spec.accel), !o.no_spike_filter,
                                     !o.no_gap_fill);
  }
  ncfg.filter = o.filter() ? 1 : 0;
  ncfg.zupt_on = (o.zupt != "off") ? 1 : 0;
  ncfg.zupt_sigma_mps = static_cast<bn_real>(o.zupt_sigma);
  ncfg.adapt_noise = o.no_adapt ? 0 : 1;
  ncfg.zupt.g_mps2 = bn_earth_gravity(&cfg.earth, static_cast<bn_real>(lat0),
                                      static_cast<bn_real>(o.h_m));
  {
    long pn = std::lround(o.rate_hz / o.predict_hz);
    ncfg.predict_n = static_cast<uint16_t>(pn < 1 ? 1 : (pn > 65535 ? 65535 : pn));
  }
  stationary_schedule schedule;
  const bool use_schedule = o.zupt != "off" && o.zupt != "auto";
  height_profile height;
  std::string aid_err;
  if (use_schedule && !schedule.load(o.zupt, aid_err)) {
    std::fprintf(stderr, "%s\n", aid_err.c_str());
    return data_or_io(aid_err);
  }
  if (!o.height_aid.empty() && !height.load(o.height_aid, aid_err)) {
    std::fprintf(stderr, "%s\n", aid_err.c_str());
    return data_or_io(aid_err);
  }

  depth_log depth;
  if (!o.depth.empty() && !depth.load(o.depth, aid_err)) {
    std::fprintf(stderr, "%s\n", aid_err.c_str());
    return data_or_io(aid_err);
  }
  std::vector<double> station_md;  // --stations FILE
  if (!o.stations.empty() && o.stations != "auto") {
    table t;
    if (!read_table(o.stations, t, aid_err)) {
      std::fprintf(stderr, "%s\n", aid_err.c_str());
      return data_or_io(aid_err);
    }
    int c = t.col("md_m");
    if (c < 0) {
      std::fprintf(stderr, "%s:%ld: needs the column md_m\n", o.stations.c_str(), t.header_line);
      return EXIT_DATA;
    }
    // the depth log's limits (aiding.h); station depths must increase
    if (t.rows.empty()) {
      std::fprintf(stderr, "%s:%ld: no station depths (no data rows)\n", o.stations.c_str(), t.header_line);
      return EXIT_DATA;
    }
    if (!column_in_range(t, c, kMinMd_m, kMaxMd_m, "m", aid_err) || !column_increases(t, c, aid_err)) {
      std::fprintf(stderr, "%s\n", aid_err.c_str());
      return EXIT_DATA;
    }
    for (std::size_t i = 0; i < t.rows.size(); ++i) station_md.push_back(t.rows[i][static_cast<std::size_t>(c)]);
  }
  bn_survey_tool tool;
  {
    bn_survey_tool_cfg tc = bn_survey_tool_cfg_default();
    bn_survey_tool_init(&tool, &tc);
  }
  bn_real a_b[3], x_t[3], y_t[3], lever[3];
  for (int i = 0; i < 3; ++i) {
    x_t[i] = tool.C_t2b[i][0];
    y_t[i] = tool.C_t2b[i][1];
    a_b[i] = tool.C_t2b[i][2];
    lever[i] = static_cast<bn_real>(o.lever[i]);
  }

  std::FILE *in = (o.log == "-") ? stdin : std::fopen(o.log.c_str(), "rb");
  if (!in) {
    std::fprintf(stderr, "borenav replay: cannot open '%s': %s\n", o.log.c_str(),
                 std::strerror(errno));
    return EXIT_IO;
  }
  ln200_options lo;
  lo.rate_hz = o.rate_hz;
  lo.time_column = o.time_column;
  lo.increments = o.increments;
  follow_options fo;
  fo.idle_s = o.follow_idle_s;
  follow_input follow(in, fo);
  if (o.follow) {
    follow_input::install_stop_signals();
    lo.read_some = [&follow](char *b, std::size_t n) { return follow.read_some(b, n); };
  }
  lo.on_bad_skip = o.skip_bad;
  imu_spec_log_limits(spec, o.imu, lo);
  ln200_reader reader(in, o.log, lo);

  // Read the first sample before creating the output: a log that is bad
  // from its first line leaves no output behind.
  ln200_record rec;
  std::string err;
  auto read_next = [&]() -> int { return next_reporting_skips(reader, rec, err, stderr); };
  int got = read_next();
  bool summarised = false;
  auto close_in = [&] {
    if (summarised) return;
    summarised = true;
    if (in != stdin) std::fclose(in);
    // every line of the log accounted for; with --quiet only when a line
    // was skipped or rejected
    if (!o.quiet || reader.skipped_total() > 0 || reader.rejected_line() > 0)
      std::fprintf(stderr, "borenav replay: input %s%s\n", reader.summary().c_str(),
                   reader.skipped_total() > kSkipWarnings ? " (the first 10 skipped lines shown)" : "");
  };
  if (got < 0) {
    std::fprintf(stderr, "%s\n", err.c_str());
    close_in();
    return EXIT_DATA;
  }
  if (got == 0) {
    std::fprintf(stderr, "%s: no samples in the log\n", reader.name().c_str());
    close_in();
    return EXIT_DATA;
  }

  // Front end: calibration and low-pass on every sample; with
  // --align-seconds the first N s are consumed for the alignment and
  // navigation starts at the end of that window.
  frontend fe;
  if (!fe.setup(o.fe, o.rate_hz, err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    close_in();
    return err.rfind("--", 0) == 0                     ? EXIT_USAGE
           : err.find("cannot open") != std::string::npos ? EXIT_IO
                                                          : EXIT_DATA;
  }
  long n_fast = 0;
  // Before the navigation starts (the alignment window) the low-pass runs
  // here; after it, inside bn_nav_step behind the stationary detector.
  bool lowpass_in_nav = false;
  auto front_step = [&](ln200_record &r) -> bool {
    bool fast = false;
    if (!fe.process(r.s, fast, err, !lowpass_in_nav)) {
      std::fprintf(stderr, "%s:%ld: %s\n", reader.name().c_str(), r.line_no, err.c_str());
      return false;
    }
    if (fast && n_fast++ == 0)
      std::fprintf(stderr,
                   "%s:%ld: warning: the tool turns faster than the low-pass cut-off (%g rad/s): "
                   "the filter erases body-frame signals there (cross-axial gravity and Earth "
                   "rate); results are not valid while it turns\n",
                   reader.name().c_str(), r.line_no, o.fe.lowpass_cutoff);
    return true;
  };
  double t_first = reader.t_start();
  bn_real C_align[3][3];
  if (fe.aligning()) {
    while (got > 0) {
      if (!front_step(rec)) {
        close_in();
        return EXIT_DATA;
      }
      fe.add_alignment_sample(rec.s);
      t_first = rec.t_s;
      got = read_next();
      if (fe.alignment_window_full()) break;
    }
    if (got < 0) {
      std::fprintf(stderr, "%s\n", err.c_str());
      close_in();
      return EXIT_DATA;
    }
    if (!fe.alignment_window_full()) {
      std::fprintf(stderr, "%s: the log ends (%ld samples) before the --align-seconds window of %g s\n",
                   reader.name().c_str(), fe.alignment_samples(), o.fe.align_seconds);
      close_in();
      return EXIT_DATA;
    }
    if (!fe.align(C_align, err)) {
      std::fprintf(stderr, "%s: %s\n", reader.name().c_str(), err.c_str());
      close_in();
      return EXIT_NAV;
    }
    if (got == 0) {
      std::fprintf(stderr, "%s: no samples after the --align-seconds window\n", reader.name().c_str());
      close_in();
      return EXIT_DATA;
    }
  }

  if (o.fe.align_seconds > 0) bn_dcm_to_q(C_align, x0.q_b2l);  // replaces --attitude
  if (!o.depth.empty()) {
    // measured depth as the along-hole distance (bn_ekf.h, "The along-hole
    // states"): one state, two with a depth scale error
    ncfg.ekf.along_hole = o.depth_scale_ppm > 0.0 ? 2 : 1;
    ncfg.ekf.md_scale_sigma = static_cast<bn_real>(o.depth_scale_ppm * 1e-6);
  }
  // the borehole constraint as position (bn_ekf.h, "The hole-line states")
  if (o.hole_line_m > 0.0) ncfg.ekf.hole_line = 1;
  for (int i = 0; i < 3; ++i) {
    ncfg.ekf.tool_axis_b[i] = a_b[i];
    ncfg.ekf.p0_pos_m[i] = static_cast<bn_real>(o.start_sigma_m);
  }
  bn_nav nav;
  bn_status st = bn_nav_init(&nav, &ncfg, &x0);
  if (st != BN_OK) {
    std::fprintf(stderr, "borenav replay: the start state is not valid (bn_nav_init: %s)\n",
                 status_name(st));
    close_in();
    return EXIT_USAGE;
  }
  nav.lpf = fe.lowpass();  // the detector sees the unfiltered sample
  if (o.survey_noise && o.fe.align_seconds > 0) {
    // After a coarse alignment the azimuth is a single-position gyrocompass:
    // it makes the east gyro read zero, so its error is the bias along east
    // (e_b = C_b2l^T e_E in body axes) plus that gyro's white noise averaged
    // over T, over the Earth rate's horizontal part. In the filter's terms
    // (its ZARU row along east, bn_ekf_update_zaru: We cos lat phi_U = e_b .
    // x_bg):  phi_U = e_b . x_bg / (We cos lat) + n,
    //   var phi_U = (sum e_i^2 P_bg,i + ARW^2 / T) / (We cos lat)^2,
    //   cov(phi_U, x_bg,i) = e_i P_bg,i / (We cos lat)
    // (docs/drilling.md, "What bounds azimuth"). The default (0.57 deg, no
    // correlation) claimed 10x what a 1 deg/h gyro can gyrocompass.
    const double wc = static_cast<double>(cfg.earth.we_rps) * std::cos(lat0);
    double var = 0.0, eb[3];
    for (int i = 0; i < 3; ++i) {
      eb[i] = static_cast<double>(C_align[0][i]);
      var += eb[i] * eb[i] * static_cast<double>(nav.ekf.P[BN_EKF_BG + i][BN_EKF_BG + i]);
    }
    const double arw = static_cast<double>(ncfg.ekf.arw_rad_rts[0]);
    var = (var + arw * arw / o.fe.align_seconds) / (wc * wc);
    if (var > static_cast<double>(nav.ekf.P[BN_EKF_ATT + 2][BN_EKF_ATT + 2])) {
      nav.ekf.P[BN_EKF_ATT + 2][BN_EKF_ATT + 2] = static_cast<bn_real>(var);
      for (int i = 0; i < 3; ++i) {
        const bn_real c = static_cast<bn_real>(
            eb[i] * static_cast<double>(nav.ekf.P[BN_EKF_BG + i][BN_EKF_BG + i]) / wc);
        nav.ekf.P[BN_EKF_ATT + 2][BN_EKF_BG + i] = c;
        nav.ekf.P[BN_EKF_BG + i][BN_EKF_ATT + 2] = c;
      }
    }
  }
  lowpass_in_nav = true;

  const bool to_stdout = o.out.empty() || o.out == "-";
  // --follow: FILE in place (a reader watches it grow), not FILE.part
  const std::string part = to_stdout ? std::string() : o.follow ? o.out : o.out + ".part";
  std::FILE *out = to_stdout ? stdout : std::fopen(part.c_str(), "wb");
  if (!out) {
    std::fprintf(stderr, "borenav replay: cannot write '%s': %s\n", part.c_str(),
                 std::strerror(errno));
    close_in();
    return EXIT_IO;
  }
  auto fail = [&](int code) {
    close_in();
    if (!to_stdout) {
      std::fclose(out);
      if (!o.follow) std::remove(part.c_str());  // what was followed stays
    } else {
      std::fflush(out);
    }
    return code;
  };

  local_frame lf(o.lat_deg, o.lon_deg, o.h_m);
  row_maker rows{lf};
  std::vector<column> cols = trajectory_columns();
  if (o.filter()) {
    std::vector<column> fc = filter_columns();
    cols.insert(cols.end(), fc.begin(), fc.end());
  }
  csv_writer w(out, cols);  // table_writer's bytes, faster (csv_out.h)
  w.header();
  double row[kMaxCols];
  // Post-processing keeps the forward rows in a spool for a second pass.
  const bool post = o.smooth || o.backward;
  row_spool spool;
  rts_smoother smoother;
  station_tracker stations;
  std::vector<double> epoch_t;  // time of each filter epoch (smoother; only with post)
  std::int64_t epoch_k = 0;     // filter epochs ended so far: the epoch index of a row
  if (post) {
    std::string perr;
    if (!spool.open(perr) || (o.smooth && !smoother.open(nav.ekf.n, perr))) {
      std::fprintf(stderr, "borenav replay: %s\n", perr.c_str());
      return fail(EXIT_IO);
    }
    if (o.smooth) smoother.attach(&nav.ekf);
  }
  // only the post-processing needs every epoch's time: without it nothing may
  // grow with the log (the soak test holds memory flat over 10 h at 400 Hz)
  if (post) epoch_t.push_back(t_first);
  station_builder builder(tool, o.tie, lat0, o.h_m);
  builder.min_epochs = static_cast<std::size_t>(std::ceil(o.min_station_s * o.rate_hz / ncfg.predict_n));
  std::size_t next_station = 0;
  double f_acc[3] = {0, 0, 0}, w_acc[3] = {0, 0, 0}, dt_acc = 0;
  double win_T = 0;  // depth-log time since the last depth update
  double t_hole_line = 0;  // time of the last hole-line update
  auto emit = [&](const nav_row &rw) -> bool {
    if (post) return spool.put(rw);
    rows.make(rw, o.filter(), row);
    w.row(row);
    return true;
  };
  emit(capture(t_first, nav, 0));

  auto write_file = [&](const std::string &path, bool xml) -> bool {
    std::string tmp = path + ".part";
    std::FILE *sf = std::fopen(tmp.c_str(), "wb");
    if (!sf) return false;
    if (xml)
      write_witsml(sf, builder.stations(), o.tie, o.log);
    else
      write_station_listing(sf, builder.stations());
    bool ok = std::fflush(sf) == 0 && !std::ferror(sf);
    ok = (std::fclose(sf) == 0) && ok;
    if (ok) ok = std::rename(tmp.c_str(), path.c_str()) == 0;
    if (!ok) std::remove(tmp.c_str());
    return ok;
  };
  // --follow: whenever the input is caught up with, everything read so far
  // is made visible: the rows flushed, the station listing rewritten (whole,
  // renamed into place, so a reader never sees half of one)
  std::size_t n_written_st = 0;
  double t_written_st = 0.0;
  follow.on_wait = [&] {
    std::fflush(out);
    const auto &sv = builder.stations();
    if (o.survey_out.empty() || sv.empty() ||
        (sv.size() == n_written_st && sv.back().t_s == t_written_st))
      return;
    if (write_file(o.survey_out, false) && (o.witsml.empty() || write_file(o.witsml, true))) {
      n_written_st = sv.size();
      t_written_st = sv.back().t_s;
    }
  };

  const long every = o.output_rate_hz > 0 ? std::lround(o.rate_hz / o.output_rate_hz) : 1;
  long k = 0, n_rows = 1;
  unsigned long n_vib = 0;
  const int kMaxGapWarnings = 5;
  progress prog("borenav replay", in, "samples", o.quiet);
  while (got > 0) {
    prog.tick(reader.samples());
    if (rec.gap && reader.gaps() <= kMaxGapWarnings)
      std::fprintf(stderr, "%s:%ld: warning: time gap of %.6g s (%.3g nominal intervals), bridged "
                   "(docs/reliability.md)\n",
                   reader.name().c_str(), rec.line_no, rec.dt_s, rec.dt_s * o.rate_hz);
    if (use_schedule) {
      double t_mid = rec.t_s - 0.5 * rec.dt_s;
      bn_nav_force_stationary(&nav, schedule.stationary(t_mid) ? BN_ZUPT_FORCE_STATIONARY
                                                               : BN_ZUPT_FORCE_MOVING);
    } else if (!o.depth.empty() && o.zupt == "auto") {
      // The rig's depth vetoes a ZUPT while the pipe moves: a tool sliding
      // at constant speed without vibration looks stationary to an IMU.
      // The window looks 1 s ahead (replay reads the whole depth log), so the
      // first second of a start is not taken for rest.
      double m1, m0, tq = rec.t_s;
      bool have1 = depth.md_at(tq + 1.0, m1) || depth.md_at(tq, m1);
      bool have0 = depth.md_at(tq - 1.0, m0) || depth.md_at(tq, m0);
      bool moving = have1 && have0 && std::fabs(m1 - m0) > o.depth_still_m;
      bn_nav_force_stationary(&nav, moving ? BN_ZUPT_FORCE_MOVING : BN_ZUPT_AUTO);
    }
    if (!o.stations.empty()) {
      bn_sample cs;
      bn_ekf_compensate(&nav.ekf, &rec.s, &cs);
      for (int i = 0; i < 3; ++i) {
        f_acc[i] += static_cast<double>(cs.dv_b[i]);
        w_acc[i] += static_cast<double>(cs.dtheta_b[i]);
      }
      dt_acc += static_cast<double>(cs.dt_s);
    }
    if (!front_step(rec)) return fail(EXIT_DATA);
    const std::uint32_t guarded = nav.guard.n_samples;
    st = bn_nav_step(&nav, &rec.s);
    if (nav.flags & BN_NAV_VIBRATING) ++n_vib;
    if (st < 0 && nav.guard.n_samples == guarded) {  // the guard refused the sample
      std::fprintf(stderr, "%s:%ld: %s\n", reader.name().c_str(), rec.line_no,
                   guard_refusal(st, rec.dt_s, rec.s, nav.guard.cfg).c_str());
      return fail(EXIT_DATA);
    }
    if (st < 0) {
      std::fprintf(stderr, "%s:%ld: navigation failed at t_s = %.6f (bn_nav_step: %s)\n",
                   reader.name().c_str(), rec.line_no, rec.t_s, status_name(st));
      return fail(EXIT_NAV);
    }
    if (ncfg.filter && nav.since_predict == 0 && !o.height_aid.empty()) {
      double h_aid;
      if (height.at(rec.t_s, h_aid)) {
        bn_status hs = bn_nav_aid_height(&nav, h_aid, static_cast<bn_real>(o.height_sigma));
        if (hs < 0) {
          std::fprintf(stderr, "%s:%ld: height update failed at t_s = %.6f (%s)\n",
                       reader.name().c_str(), rec.line_no, rec.t_s, status_name(hs));
          return fail(EXIT_NAV);
        }
      }
    }
    if (!o.depth.empty()) {
      // measured depth as the along-hole distance: the reading at this
      // sample (linear between rows), at the first depth row and then once
      // the log has covered --depth-window s since the last update (one
      // reading per window: readings closer together share their errors)
      double t0, t1, dmd, md;
      bool due = nav.ekf.ah_started == 0;
      while (depth.next_interval(rec.t_s, t0, t1, dmd)) {
        win_T += t1 - t0;
        if (win_T >= o.depth_window_s) due = true;
      }
      if (due && depth.md_at(rec.t_s, md)) {
        win_T = 0.0;
        bn_status as = bn_nav_aid_depth(&nav, md, static_cast<bn_real>(o.depth_sigma));
        if (as < 0) {
          std::fprintf(stderr, "%s:%ld: depth update failed at t_s = %.6f (%s)\n",
                       reader.name().c_str(), rec.line_no, rec.t_s, status_name(as));
          return fail(EXIT_NAV);
        }
      }
    }
    if (ncfg.filter && nav.since_predict == 0 && o.hole_line_m > 0.0 &&
        (nav.ekf.hl_started == 0 || rec.t_s - t_hole_line >= 1.0 - 1e-9)) {
      t_hole_line = rec.t_s;
      bn_status hs = bn_nav_aid_hole_line(&nav, lever, static_cast<bn_real>(o.hole_line_m));
      if (hs < 0) {
        std::fprintf(stderr, "%s:%ld: hole-line update failed at t_s = %.6f (%s)\n",
                     reader.name().c_str(), rec.line_no, rec.t_s, status_name(hs));
        return fail(EXIT_NAV);
      }
    }
    if (ncfg.filter && nav.since_predict == 0 && o.borehole_sigma > 0.0) {
      bn_status bs = bn_nav_aid_borehole(&nav, x_t, y_t, lever, static_cast<bn_real>(o.borehole_sigma));
      if (bs < 0) {
        std::fprintf(stderr, "%s:%ld: borehole update failed at t_s = %.6f (%s)\n",
                     reader.name().c_str(), rec.line_no, rec.t_s, status_name(bs));
        return fail(EXIT_NAV);
      }
    }
    if (ncfg.filter && nav.since_predict == 0 && !o.stations.empty()) {
      double md = 0.0, ins[3];
      bool have_md = depth.md_at(rec.t_s, md);
      nav_row cur = capture(rec.t_s, nav, 0);
      lf.enu(cur.lat_rad * 180.0 / 3.14159265358979323846, cur.lon_rad * 180.0 / 3.14159265358979323846,
             cur.h_m, ins[0], ins[1], ins[2]);
      if (have_md) {
        if (o.stations == "auto") {
          builder.epoch(rec.t_s, (nav.flags & BN_NAV_STATIONARY) != 0, nav, md, ins, f_acc, w_acc, dt_acc);
        } else if (next_station < station_md.size() && md >= station_md[next_station]) {
          double fm[3], wm[3];
          for (int i = 0; i < 3; ++i) {
            fm[i] = f_acc[i] / dt_acc;
            wm[i] = w_acc[i] / dt_acc;
          }
          builder.station_now(rec.t_s, nav, md, ins, fm, wm);
          while (next_station < station_md.size() && md >= station_md[next_station]) ++next_station;
        }
      }
      for (int i = 0; i < 3; ++i) f_acc[i] = w_acc[i] = 0.0;
      dt_acc = 0.0;
    }
    if (ncfg.filter && nav.since_predict == 0) {  // a filter epoch ended here
      ++epoch_k;
      if (post) epoch_t.push_back(rec.t_s);
      if (o.backward)
        stations.epoch(rec.t_s, (nav.flags & BN_NAV_ZUPT_DONE) != 0, capture(rec.t_s, nav, 0).zupt_innov);
    }
    ++k;
    if (k % every == 0) {
      if (!emit(capture(rec.t_s, nav, epoch_k))) {
        std::fprintf(stderr, "borenav replay: write error on the temporary row file\n");
        return fail(EXIT_IO);
      }
      ++n_rows;
    }
    got = read_next();
  }
  if (got < 0) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return fail(EXIT_DATA);
  }
  prog.finish(reader.samples());
  if (o.follow)
    std::fprintf(stderr, "borenav replay: --follow: the input ended (%s) after %ld waits for data\n",
                 follow.ended_by_signal() ? "signal"
                 : follow.ended_by_idle() ? "idle"
                                          : "end of the input",
                 follow.waits());
  close_in();

  if (post) {
    std::string perr;
    if (o.smooth && (!smoother.finish(&nav.ekf, perr) || !smoother.run(perr))) {
      std::fprintf(stderr, "borenav replay: %s\n", perr.c_str());
      return fail(EXIT_NAV);
    }
    if (o.smooth && smoother.epochs() != epoch_t.size()) {
      std::fprintf(stderr, "borenav replay: smoother: %zu epochs recorded, %zu expected\n",
                   smoother.epochs(), epoch_t.size());
      return fail(EXIT_NAV);
    }
    if (!spool.rewind()) {
      std::fprintf(stderr, "borenav replay: cannot read back the temporary row file\n");
      return fail(EXIT_IO);
    }
    nav_row rw;
    std::size_t cursor = 0;
    const int ns = nav.ekf.n;
    std::vector<double> e(static_cast<std::size_t>(ns));
    while (spool.get(rw)) {
      if (o.smooth) {
        // the smoothed error at the row's time: at an epoch, e_s(k); between
        // epochs k and k+1, linear from e_s(k) to e_s(k+1) + dx(k+1) (the
        // smoothed error of the prediction just before the update at k+1)
        std::size_t kk = static_cast<std::size_t>(rw.epoch);
        const double *a = smoother.err_s(kk);
        double tau = 0.0;
        if (kk + 1 < epoch_t.size() && rw.t_s > epoch_t[kk])
          tau = (rw.t_s - epoch_t[kk]) / (epoch_t[kk + 1] - epoch_t[kk]);
        const double *b = (kk + 1 < epoch_t.size()) ? smoother.err_s_before(kk + 1) : a;
        for (int i = 0; i < ns; ++i)
          e[static_cast<std::size_t>(i)] = (1.0 - tau) * a[i] + tau * b[i];
        apply_error(e.data(), ns, rw);
        const double *sg = smoother.sigma_s(kk);
        for (int i = 0; i < 9; ++i) rw.sigma[i] = sg[i];
      } else {
        backward_correct(stations.intervals(), cursor, rw);
      }
      rows.make(rw, o.filter(), row);
      w.row(row);
    }
    if (o.smooth)
      std::fprintf(stderr, "borenav replay: smoothed over %zu filter epochs\n", smoother.epochs());
    else
      std::fprintf(stderr, "borenav replay: backward correction over %zu station intervals\n",
                   stations.intervals().size());
  }

  if (!o.stations.empty()) {
    if (o.stations == "auto") {
      double z3[3] = {0, 0, 0};
      builder.epoch(0.0, false, nav, 0.0, z3, z3, z3, 0.0);  // close an open station
    }
    builder.finish(o.bit_offset);
    if (!write_file(o.survey_out, false) || (!o.witsml.empty() && !write_file(o.witsml, true))) {
      std::fprintf(stderr, "borenav replay: cannot write the survey output: %s\n", std::strerror(errno));
      return fail(EXIT_IO);
    }
    std::fprintf(stderr, "borenav replay: %zu survey stations written to %s%s%s\n",
                 builder.stations().size(), o.survey_out.c_str(), o.witsml.empty() ? "" : " and ",
                 o.witsml.c_str());
  }
  if (reader.gaps() > kMaxGapWarnings)
    std::fprintf(stderr, "%s: warning: %ld time gaps in all (first %d shown)\n",
                 reader.name().c_str(), reader.gaps(), kMaxGapWarnings);
  print_stream_faults(stderr, reader.name(), nav.guard);
  if (n_fast > 1)
    std::fprintf(stderr, "%s: warning: %ld samples in all turned faster than the low-pass cut-off\n",
                 reader.name().c_str(), n_fast);
  if (o.fe.align_seconds > 0)
    std::fprintf(stderr, "borenav replay: aligned on the first %ld samples (%ld averaged%s)\n",
                 fe.alignment_samples(), fe.averaged_samples(),
                 o.fe.flp_order > 0 ? " after the FLP warm-up" : "");
  if (rows.flagged)
    std::fprintf(stderr,
                 "borenav replay: warning: %ld rows have pitch within 0.06 deg of +-90 deg, "
                 "where roll and azimuth are not separable (roll set to 0 there)\n",
                 rows.flagged);
  if (std::fflush(out) != 0 || std::ferror(out)) {
    std::fprintf(stderr, "borenav replay: write error on '%s': %s\n",
                 to_stdout ? "stdout" : part.c_str(), std::strerror(errno));
    return to_stdout ? EXIT_IO : (std::fclose(out), std::remove(part.c_str()), EXIT_IO);
  }
  if (!to_stdout) {
    if (std::fclose(out) != 0 || std::rename(part.c_str(), o.out.c_str()) != 0) {
      std::fprintf(stderr, "borenav replay: cannot write '%s': %s\n", o.out.c_str(),
                   std::strerror(errno));
      std::remove(part.c_str());
      return EXIT_IO;
    }
    std::fprintf(stderr, "borenav replay: %ld samples, %ld rows written to %s\n",
                 reader.samples(), n_rows, o.out.c_str());
  }
  if (o.filter())
    std::fprintf(stderr,
                 "borenav replay: filter: %u predictions, %u ZUPT epochs, %u ZARU, %u height "
                 "updates, %u depth, %u borehole, %u hole-line, %u scalar updates rejected by their gate, "
                 "%u velocity resets, %u samples vibrating\n",
                 static_cast<unsigned>(nav.ekf.n_predict), static_cast<unsigned>(nav.n_zupt),
                 static_cast<unsigned>(nav.n_zaru), static_cast<unsigned>(nav.n_height),
                 static_cast<unsigned>(nav.n_axial), static_cast<unsigned>(nav.n_borehole),
                 static_cast<unsigned>(nav.n_hole_line), static_cast<unsigned>(nav.ekf.n_reject), static_cast<unsigned>(nav.n_resets),
                 static_cast<unsigned>(n_vib));
  if (o.filter() && nav.n_lost)
    std::fprintf(stderr,
                 "borenav replay: attitude losses: %u (a clip or gap beyond the filter's "
                 "small-angle model; rows flagged 1024), re-alignments at rest: %u (flag 2048)%s\n",
                 static_cast<unsigned>(nav.n_lost), static_cast<unsigned>(nav.n_realign),
                 nav.att_lost ? "; still lost at the end: its azimuth is a single-position "
                                "gyrocompass's, not yet within 5 deg"
                              : "");
  return EXIT_OK;
}

}  // namespace bn
