// simulate.cpp: `borenav simulate`, the error-free IMU simulator
// (docs/simulator.md; formats in docs/formats.md).
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include <sys/stat.h>

#include "commands.h"
#include "imu_conditions.h"
#include "imu_model.h"
#include "option_check.h"
#include "rng.h"
#include "scenario.h"
#include "sim_sensor.h"
#include "table_io.h"

namespace bn {

namespace {

const double kPi = 3.14159265358979323846, kDeg = kPi / 180.0;
// the depth log's error stream of rng(seed, stream): apart from the IMU
// model's (100 * triad + term, 900, 901; imu_model.cpp)
const std::uint64_t kDepthStream = 950;

const char *kUsage =
    "usage: borenav simulate SCENARIO [options]\n"
    "       borenav simulate --preset NAME [options]\n"
    "Simulates an error-free IMU over a motion (a scenario file or a named preset):\n"
    "the LN-200 text log of exact angular and velocity increments, the true\n"
    "trajectory and the rig's depth log.  Deterministic; memory does not grow\n"
    "with the run's length.\n"
    "options:\n"
    "  --preset NAME       a built-in scenario (--list-presets lists them)\n"
    "  --list-presets      print the preset names and exit\n"
    "  --print-scenario    print the scenario text of --preset NAME and exit\n"
    "  --print-imu         print the IMU specification of --imu (as a file that\n"
    "                      --imu FILE reads back) and exit\n"
    "  --imu MODEL         ideal (exact increments, the default), ln200 (the\n"
    "                      thesis's LN-200 error model) or an IMU specification\n"
    "                      file (docs/formats.md; docs/imu_model.md); a model\n"
    "                      other than ideal runs at the sensor rate and the log\n"
    "                      sample is the sum of its sensor samples\n"
    "  --seed N            noise seed (unsigned integer, default 1): the same\n"
    "                      seed gives the same log\n"
    "  --conditions FILE   vibration levels and temperature over time for the\n"
    "                      error model (docs/formats.md, IMU conditions schedule)\n"
    "  -o LOG              the LN-200 log (default stdout)\n"
    "  --rate HZ           log rate (Hz), overriding the scenario's log_rate_hz;\n"
    "                      at most the sensor's rate_hz\n"
    "  --form F            increments (dtheta rad, dv m/s per sample) or rates\n"
    "                      (averaged rad/s and m/s^2, the thesis's six columns);\n"
    "                      default increments at the sensor rate, rates below it\n"
    "  --time-column       a leading t_s column (s, the end of each interval)\n"
    "  --truth FILE        true trajectory CSV at the log's rate: t_s, lat_deg,\n"
    "                      lon_deg, h_m, east_m, north_m, up_m (m from the start in\n"
    "                      its tangent plane), ve/vn/vu_mps, pitch/roll/azimuth_deg,\n"
    "                      md_m, inc_deg, azi_deg, gtf_deg, stationary (1 = at rest)\n"
    "  --truth-rate HZ     write the truth at this rate instead (divides the log rate)\n"
    "  --depth FILE        depth log CSV t_s,md_m (measured depth of the sensor)\n"
    "  --depth-rate HZ     depth log rate (default 1 Hz, or the log rate if lower)\n"
    "  --depth-noise M     the depth log's reading error: white, 1-sigma M (m),\n"
    "                      default 0 (exact readings)\n"
    "  --depth-scale-ppm P its scale error: drawn once from N(0, P^2) ppm per seed,\n"
    "                      md = (1 + k) MD + e; default 0\n"
    "A scenario that rotates the tool faster than 10 rpm is written at the sensor\n"
    "rate only: averaging a rotating tool to a lower rate destroys its signal.\n"
    "Exit codes: 0 ok, 1 bad scenario, 2 bad usage, 3 I/O error.\n";

struct output {
  std::string path;
  std::FILE *f = nullptr;
  bool direct = false;
  bool open(const std::string &p)
  {
    path = p;
    if (p.empty() || p == "-") {
      f = stdout;
      return true;
    }
    struct stat st;
    if (stat(p.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      direct = true;  // a device or pipe (/dev/null): no .part and rename
      f = std::fopen(p.c_str(), "wb");
      return f != nullptr;
    }
    f = std::fopen((p + ".part").c_str(), "wb");
    return f != nullptr;
  }
  bool close()
  {
    if (!f) return true;
    bool ok = std::fflush(f) == 0 && !std::ferror(f);
    if (f == stdout) return ok;
    ok = (std::fclose(f) == 0) && ok;
    f = nullptr;
    if (direct) return ok;
    if (ok) ok = std::rename((path + ".part").c_str(), path.c_str()) == 0;
    if (!ok) std::remove((path + ".part").c_str());
    return ok;
  }
  void abandon()
  {
    if (f && f != stdout) {
      std::fclose(f);
      if (!direct) std::remove((path + ".part").c_str());
    }
    f = nullptr;
  }
};

// n such that a / b = n (integer within 1e-9), or 0
long ratio(double a, double b)
{
  double r = a / b, n = std::round(r);
  return (n >= 1.0 && std::fabs(r - n) < 1e-9 * n) ? static_cast<long>(n) : 0;
}

}  // namespace

int cmd_simulate(int argc_in, char **argv_in)
{
  // --name=value as --name value (option_check.h)
  inline_args args(argc_in, argv_in, {"--help", "--list-presets", "--print-scenario", "--print-imu", "--time-column"});
  if (!args.ok()) return args.refuse("simulate");
  const int argc = args.argc();
  char **argv = args.argv();
  std::string scen_path, preset, imu = "ideal", log_path, truth_path, depth_path, form;
  std::string cond_path;
  unsigned long long seed = 1;
  double rate = 0, truth_rate = 0, depth_rate = 0, depth_noise = 0, depth_scale_ppm = 0;
  bool time_col = false, print = false, print_imu = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto val = [&](const char *opt) -> const char * {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "borenav simulate: %s needs a value\n", opt);
        return nullptr;
      }
      return argv[++i];
    };
    const char *v = nullptr;
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return EXIT_OK;
    } else if (a == "--list-presets") {
      for (const sim::preset_info &p : sim::presets())
        std::printf("%-10s %s\n", p.name, p.summary);
      return EXIT_OK;
    } else if (a == "--print-scenario") {
      print = true;
    } else if (a == "--print-imu") {
      print_imu = true;
    } else if (a == "--time-column") {
      time_col = true;
    } else if (a == "--preset" || a == "--imu" || a == "--seed" || a == "-o" || a == "--rate" ||
               a == "--form" || a == "--truth" || a == "--truth-rate" || a == "--depth" ||
               a == "--depth-rate" || a == "--conditions" || a == "--depth-noise" ||
               a == "--depth-scale-ppm") {
      if (!(v = val(a.c_str()))) return EXIT_USAGE;
      double x = 0;
      bool num = a == "--rate" || a == "--truth-rate" || a == "--depth-rate";
      std::string nerr;
      if (num && !number_in(a, v, 0, true, 1e5, false, "Hz", x, nerr)) {
        std::fprintf(stderr, "borenav simulate: %s\n", nerr.c_str());
        return EXIT_USAGE;
      }
      if ((a == "--depth-noise" && !number_in(a, v, 0, false, 100, false, "m", depth_noise, nerr)) ||
          (a == "--depth-scale-ppm" &&
           !number_in(a, v, 0, false, 1e5, false, "ppm", depth_scale_ppm, nerr))) {
        std::fprintf(stderr, "borenav simulate: %s\n", nerr.c_str());
        return EXIT_USAGE;
      }
      if (a == "--preset") preset = v;
      else if (a == "--imu") imu = v;
      else if (a == "--seed") {
        char *end = nullptr;
        errno = 0;
        seed = std::strtoull(v, &end, 10);
        if (!*v || *end || errno || v[0] == '-') {
          std::fprintf(stderr, "borenav simulate: --seed '%s': expected an unsigned integer\n", v);
          return EXIT_USAGE;
        }
      } else if (a == "-o") log_path = v;
      else if (a == "--rate") rate = x;
      else if (a == "--form") form = v;
      else if (a == "--truth") truth_path = v;
      else if (a == "--truth-rate") truth_rate = x;
      else if (a == "--depth") depth_path = v;
      else if (a == "--conditions") cond_path = v;
      else if (a == "--depth-rate") depth_rate = x;
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      std::fprintf(stderr, "borenav simulate: unknown option '%s' (see --help)\n", a.c_str());
      return EXIT_USAGE;
    } else if (scen_path.empty()) {
      scen_path = a;
    } else {
      std::fprintf(stderr, "borenav simulate: more than one scenario given\n");
      return EXIT_USAGE;
    }
  }
  if (print_imu) {
    imu_spec ps;
    std::string serr;
    if (!imu_spec_load(imu, ps, serr)) {
      std::fprintf(stderr, "%s\n", serr.c_str());
      return serr.find(":0: cannot open") != std::string::npos ? EXIT_IO : EXIT_DATA;
    }
    std::fputs(imu_spec_format(ps).c_str(), stdout);
    return EXIT_OK;
  }
  if (scen_path.empty() == preset.empty()) {
    std::fprintf(stderr, "borenav simulate: give a scenario file or --preset NAME "
                         "(borenav simulate --help)\n");
    return EXIT_USAGE;
  }
  const sim::preset_info *pi = nullptr;
  if (!preset.empty() && !(pi = sim::find_preset(preset))) {
    std::fprintf(stderr, "borenav simulate: unknown preset '%s' (--list-presets)\n",
                 preset.c_str());
    return EXIT_USAGE;
  }
  if (print) {
    if (!pi) {
      std::fprintf(stderr, "borenav simulate: --print-scenario needs --preset NAME\n");
      return EXIT_USAGE;
    }
    std::fputs(pi->text, stdout);
    return EXIT_OK;
  }
  imu_spec spec;
  {
    std::string serr;
    if (!imu_spec_load(imu, spec, serr)) {
      std::fprintf(stderr, "%s\n", serr.c_str());
      return serr.find(":0: cannot open") != std::string::npos ? EXIT_IO : EXIT_DATA;
    }
  }
  const bool with_errors = imu != "ideal";
  imu_schedule sched;
  if (!cond_path.empty()) {
    std::string cerr;
    if (!sched.load(cond_path, cerr)) {
      std::fprintf(stderr, "%s\n", cerr.c_str());
      return cerr.find(":0:") != std::string::npos ? EXIT_IO : EXIT_DATA;
    }
  }
  if (!form.empty() && form != "increments" && form != "rates") {
    std::fprintf(stderr, "borenav simulate: --form '%s': increments or rates\n", form.c_str());
    return EXIT_USAGE;
  }

  sim::scenario sc;
  std::string err;
  bool ok = pi ? sim::parse_scenario(pi->text, std::string("preset:") + pi->name, ".", sc, err)
               : sim::load_scenario(scen_path, sc, err);
  if (!ok) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return err.find(":0: cannot open") != std::string::npos ? EXIT_IO : EXIT_DATA;
  }
  if (rate > 0) {
    if (rate > sc.rate_hz * (1 + 1e-12)) {
      std::fprintf(stderr, "borenav simulate: --rate %g Hz is above the sensor rate %g Hz\n",
                   rate, sc.rate_hz);
      return EXIT_USAGE;
    }
    sc.log_rate_hz = rate;
  }
  const double lr = sc.log_rate_hz;
  const bool at_sensor_rate = std::fabs(lr - sc.rate_hz) <= 1e-12 * sc.rate_hz;
  if (sc.traj->has_rotary() && !at_sensor_rate) {
    std::fprintf(stderr,
                 "borenav simulate: %s rotates the tool (faster than 10 rpm): its log is "
                 "written at the sensor rate (%g Hz) only; averaging a rotating tool to %g Hz "
                 "would destroy the signal (the cross-axial gravity and the rates average "
                 "out)\n",
                 sc.name.c_str(), sc.rate_hz, lr);
    return EXIT_USAGE;
  }
  bool rates_form = form.empty() ? !at_sensor_rate : form == "rates";
  if (with_errors && spec.drop_on && at_sensor_rate && !time_col) {
    std::fprintf(stderr,
                 "borenav simulate: the IMU model drops samples (board.drop): at the sensor "
                 "rate a dropped line must leave a visible gap, give --time-column\n");
    return EXIT_USAGE;
  }
  // the error model runs at the sensor rate: sub samples per log sample
  long sub = 1;
  if (with_errors && !at_sensor_rate && !(sub = ratio(sc.rate_hz, lr))) {
    std::fprintf(stderr,
                 "borenav simulate: the log rate %g Hz does not divide the sensor rate %g Hz "
                 "(needed by --imu %s)\n", lr, sc.rate_hz, imu.c_str());
    return EXIT_USAGE;
  }
  long truth_every = 1, depth_every = 1;
  if (truth_rate > 0 && !(truth_every = ratio(lr, truth_rate))) {
    std::fprintf(stderr, "borenav simulate: --truth-rate %g Hz does not divide the log rate %g Hz\n",
                 truth_rate, lr);
    return EXIT_USAGE;
  }
  if (depth_rate <= 0) depth_rate = lr < 1.0 ? lr : 1.0;
  if (!(depth_every = ratio(lr, depth_rate))) {
    std::fprintf(stderr, "borenav simulate: --depth-rate %g Hz does not divide the log rate %g Hz\n",
                 depth_rate, lr);
    return EXIT_USAGE;
  }
  const long n = static_cast<long>(std::floor(sc.duration_s * lr + 1e-9));
  if (n < 1) {
    std::fprintf(stderr, "borenav simulate: %s is shorter than one sample\n", sc.name.c_str());
    return EXIT_DATA;
  }

  output olog, otruth, odepth;
  auto open_fail = [&](output &o, const std::string &p) {
    std::fprintf(stderr, "borenav simulate: cannot write '%s': %s\n", p.c_str(),
                 std::strerror(errno));
    olog.abandon();
    otruth.abandon();
    odepth.abandon();
    (void)o;
    return EXIT_IO;
  };
  if (!olog.open(log_path)) return open_fail(olog, log_path);
  if (!truth_path.empty() && !otruth.open(truth_path)) return open_fail(otruth, truth_path);
  if (!depth_path.empty() && !odepth.open(depth_path)) return open_fail(odepth, depth_path);
  if ((truth_path == "-" || depth_path == "-") && olog.f == stdout) {
    std::fprintf(stderr, "borenav simulate: only one output may go to stdout\n");
    olog.abandon(), otruth.abandon(), odepth.abandon();
    return EXIT_USAGE;
  }

  std::unique_ptr<sim::imu_model> model(new sim::ideal_imu);
  std::unique_ptr<imu_model> err_model(with_errors ? new imu_model(spec, seed) : nullptr);
  long n_drop = 0, n_spike = 0, n_sat = 0, n_stuck = 0;
  sim::sensor sn(*sc.traj, *bn_earth_wgs84(), sc.lat_rad, sc.lon_rad, sc.h_m);

  std::fprintf(olog.f,
               "# borenav simulate %s: %s, %ld samples at %.17g Hz (sensor %.17g Hz), imu %s, "
               "seed %llu\n"
               "# columns: %s%s\n",
               BORENAV_VERSION, sc.name.c_str(), n, lr, sc.rate_hz, imu.c_str(), seed,
               time_col ? "t_s " : "",
               rates_form ? "wx_radps wy_radps wz_radps fx_mps2 fy_mps2 fz_mps2"
                          : "dthx_rad dthy_rad dthz_rad dvx_mps dvy_mps dvz_mps");

  if (err_model) {
    // the values drawn for this run (SI converted to the spec's units), so
    // that a dataset carries its own truth; '#' lines are skipped by readers
    const imu_triad_truth &g = err_model->gyro_truth(), &a = err_model->accel_truth();
    const double dph = 180.0 / kPi * 3600.0, ug = 1e6 / imu_model::kG0;
    std::fprintf(olog.f,
                 "# imu drawn: gyro_bias_dph %.6g %.6g %.6g; accel_bias_ug %.6g %.6g %.6g; "
                 "gyro_scale_ppm %.6g %.6g %.6g; accel_scale_ppm %.6g %.6g %.6g\n",
                 g.bias[0] * dph, g.bias[1] * dph, g.bias[2] * dph, a.bias[0] * ug,
                 a.bias[1] * ug, a.bias[2] * ug, g.scale[0] * 1e6, g.scale[1] * 1e6,
                 g.scale[2] * 1e6, a.scale[0] * 1e6, a.scale[1] * 1e6, a.scale[2] * 1e6);
  }
  std::unique_ptr<table_writer> tw, dw;
  if (otruth.f) {
    tw.reset(new table_writer(
        otruth.f, {{"t_s", 6},        {"lat_deg", 10},   {"lon_deg", 10},    {"h_m", 4},
                   {"east_m", 4},     {"north_m", 4},    {"up_m", 4},        {"ve_mps", 6},
                   {"vn_mps", 6},     {"vu_mps", 6},     {"pitch_deg", 7},   {"roll_deg", 7},
                   {"azimuth_deg", 7}, {"md_m", 4},      {"inc_deg", 7},     {"azi_deg", 7},
                   {"gtf_deg", 7},    {"stationary", 0}}));
    tw->header();
  }
  if (odepth.f) {
    dw.reset(new table_writer(odepth.f, {{"t_s", 6}, {"md_m", 4}}));
    dw->header();
  }
  long flagged = 0;
  auto write_truth = [&](double t) {
    sim::truth tr;
    sn.state(t, tr);
    if (tw) {
      double p, r, a, inc, azi, gtf;
      if (sim::euler_from_dcm(tr.C_b2l, 0.06 * kDeg, p, r, a)) ++flagged;
      sim::drilling_angles(tr.C_b2l, sc.a_b, sc.r_b, inc, azi, gtf);
      double lon = tr.lon_rad / kDeg;
      if (lon <= -180.0) lon += 360.0;
      const double row[18] = {t,         tr.lat_rad / kDeg, lon,       tr.h_m,    tr.enu_m.x,
                              tr.enu_m.y, tr.enu_m.z,       tr.v_l.x,  tr.v_l.y,  tr.v_l.z,
                              p / kDeg,  r / kDeg,          a / kDeg,  tr.md_m,   inc / kDeg,
                              azi / kDeg, gtf / kDeg,       tr.stationary ? 1.0 : 0.0};
      tw->row(row);
    }
    return tr.md_m;
  };
  // the depth log's errors (docs/drilling.md, "The depth error model"): a
  // stream of their own, so that the IMU's noise does not change with them
  rng depth_rng(seed, kDepthStream);
  const double depth_k = depth_scale_ppm > 0.0 ? depth_scale_ppm * 1e-6 * depth_rng.normal() : 0.0;
  auto write_depth = [&](double t) {
    sim::truth tr;
    sn.state(t, tr);
    double md = (1.0 + depth_k) * tr.md_m;
    if (depth_noise > 0.0) md += depth_noise * depth_rng.normal();
    const double row[2] = {t, md};
    dw->row(row);
  };
  if (tw) write_truth(0.0);
  if (dw) write_depth(0.0);

  // shortest round-trip decimal form of each number (std::to_chars): the log
  // holds the simulator's doubles exactly, in as few digits as that takes
  char line[256];
  auto put = [&line](std::size_t pos, double v, char sep) {
    std::to_chars_result r = std::to_chars(line + pos, line + sizeof line - 2, v);
    *r.ptr = sep;
    return static_cast<std::size_t>(r.ptr - line) + 1;
  };
  for (long k = 1; k <= n; ++k) {
    double ta = static_cast<double>(k - 1) / lr, tb = static_cast<double>(k) / lr;
    sim::increments ex, me;
    if (!with_errors) {
      sn.integrate(ta, tb, ex);
      model->measure(ex, me);
    } else {
      // the sensor samples of this log sample, each through the error model;
      // a sample the board drops is lost from the sum (at the sensor rate:
      // the line is not written)
      me.t0_s = ta, me.t1_s = tb;
      me.dtheta_b = sim::vec3{0, 0, 0};
      me.dv_b = sim::vec3{0, 0, 0};
      bool kept = false;
      for (long j = 1; j <= sub; ++j) {
        const double sa = ta + (tb - ta) * static_cast<double>(j - 1) / static_cast<double>(sub);
        const double sb = j == sub ? tb : ta + (tb - ta) * static_cast<double>(j) / static_cast<double>(sub);
        sn.integrate(sa, sb, ex);
        const double xt[3] = {ex.dtheta_b.x, ex.dtheta_b.y, ex.dtheta_b.z};
        const double xv[3] = {ex.dv_b.x, ex.dv_b.y, ex.dv_b.z};
        const imu_output o = err_model->apply(xt, xv, sb - sa, sb, sched.at(sa, sb));
        n_spike += o.spike;
        n_sat += o.saturated;
        n_stuck += o.stuck_start;
        if (o.dropped) {
          ++n_drop;
          continue;
        }
        kept = true;
        me.dtheta_b.x += o.dtheta[0], me.dtheta_b.y += o.dtheta[1], me.dtheta_b.z += o.dtheta[2];
        me.dv_b.x += o.dv[0], me.dv_b.y += o.dv[1], me.dv_b.z += o.dv[2];
      }
      if (!kept) {  // every sensor sample of this line lost: no line
        if (tw && k % truth_every == 0) write_truth(tb);
        if (dw && k % depth_every == 0) write_depth(tb);
        continue;
      }
    }
    double s = rates_form ? 1.0 / (tb - ta) : 1.0;
    std::size_t len = 0;
    if (time_col) len = put(len, tb, ' ');
    len = put(len, me.dtheta_b.x * s, ' ');
    len = put(len, me.dtheta_b.y * s, ' ');
    len = put(len, me.dtheta_b.z * s, ' ');
    len = put(len, me.dv_b.x * s, ' ');
    len = put(len, me.dv_b.y * s, ' ');
    len = put(len, me.dv_b.z * s, '\n');
    std::fwrite(line, 1, len, olog.f);
    if (tw && k % truth_every == 0) write_truth(tb);
    if (dw && k % depth_every == 0) write_depth(tb);
  }
  bool wok = olog.close();
  wok = otruth.close() && wok;
  wok = odepth.close() && wok;
  if (!wok) {
    std::fprintf(stderr, "borenav simulate: write error: %s\n", std::strerror(errno));
    return EXIT_IO;
  }
  if (with_errors && (n_drop || n_spike || n_sat || n_stuck))
    std::fprintf(stderr,
                 "borenav simulate: IMU model: %ld sensor samples dropped, %ld spikes, %ld "
                 "saturated, %ld stuck episodes\n", n_drop, n_spike, n_sat, n_stuck);
  if (flagged)
    std::fprintf(stderr,
                 "borenav simulate: note: %ld truth rows have pitch within 0.06 deg of +-90 deg "
                 "(roll set to 0 there, azimuth carries the combined angle)\n",
                 flagged);
  return EXIT_OK;
}

}  // namespace bn
