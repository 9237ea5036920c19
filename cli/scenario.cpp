// scenario.cpp: scenario file parser and presets (scenario.h).
#include "scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "input_check.h"
#include "table_io.h"

namespace bn {
namespace sim {

namespace {

const double kPi = 3.14159265358979323846, kDeg = kPi / 180.0;
const double kGyroRange_rps = 1000.0 * kDeg;  // LN-200 gyro range (thesis, section 2.2)
const double kAccelRange_mps2 = 40.0 * 9.80665;

struct entry {
  long line;
  std::string key, value;
};

std::string trim(const std::string &s)
{
  std::size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> split_commas(const std::string &v)
{
  std::vector<std::string> out;
  std::string cur;
  std::istringstream is(v);
  while (std::getline(is, cur, ',')) out.push_back(trim(cur));
  if (!v.empty() && v.back() == ',') out.push_back("");
  return out;
}

// Every key of the format (docs/formats.md, "Scenario"), for the message
// that refuses an unknown one.
const char *const kKeyList =
    "name, lat_deg, lon_deg, h_m, rate_hz, log_rate_hz, attitude_deg, lever_arm_m, "
    "tool_axis_b, toolface_ref_b, gtf_deg, vertical_ref_azi_deg, duration_s, plan, station, "
    "hold, rotate, spin, drill, rpm, rpm_ramp_s, index_deg, index_rate_dps, index_ramp_s, "
    "rotate_ramp_s, rop_mph, rop_ramp_s, stand_m, first_connection_m, connections_m, "
    "connection_s";

class parser {
 public:
  parser(const std::string &where, const std::string &base, scenario &sc, std::string &err)
      : where_(where), base_(base), sc_(sc), err_(err)
  {
  }
  bool run(const std::string &text);

 private:
  bool fail(long line, const std::string &why)
  {
    err_ = where_ + ":" + std::to_string(line) + ": " + why;
    return false;
  }
  bool numbers(const entry &e, std::size_t n, double *out);
  bool number(const entry &e, double &v, double lo, double hi, bool lo_open, const char *unit);
  bool axis(const entry &e, const std::string &tok, vec3 &a);
  bool global(const entry &e);
  bool step(const entry &e);
  // timeline helpers
  void sync()
  {
    trajectory &tr = *sc_.traj;
    tr.md().hold(T_ - tr.md().end_time());
    body_->phi.hold(T_ - body_->phi.end_time());
  }
  void body_axis(const vec3 &a)
  {
    vec3 u = unit(a);
    if (norm(sub(u, body_->axis)) > 1e-15) {
      body_ = &sc_.traj->begin_body_segment(T_, u);
    }
  }
  bool drill_to(const entry &e, double md_to);
  void stretch(double md_to);
  void connection();

  std::string where_, base_;
  scenario &sc_;
  std::string &err_;
  std::set<std::string> seen_;
  std::vector<station> st_;
  // settings
  double rop_mps_ = 30.0 / 3600.0, rop_ramp_s_ = 10.0, rpm_ = 0.0, rpm_ramp_s_ = 5.0;
  double stand_m_ = 28.5, first_conn_m_ = NAN, connection_s_ = 180.0;
  double index_rad_ = 0.0, index_rate_rps_ = 10.0 * kDeg, index_ramp_s_ = 1.0;
  double rotate_ramp_s_ = 1.0;
  double next_conn_m_ = NAN;
  std::vector<double> conn_list_;  // connections_m: explicit connection depths
  double T_ = 0.0;
  body_segment *body_ = nullptr;
  // geometry
  mat3 att_;
  vec3 lever_;
  double gtf0_ = 0.0, ref_azi_ = 0.0, duration_ = 0.0;
};

bool parser::numbers(const entry &e, std::size_t n, double *out)
{
  std::vector<std::string> p = split_commas(e.value);
  if (p.size() != n)
    return fail(e.line, "'" + e.key + "' takes " + std::to_string(n) + " comma-separated numbers");
  for (std::size_t i = 0; i < n; ++i)
    if (!parse_double(p[i].data(), p[i].data() + p[i].size(), out[i]))
      return fail(e.line, "'" + e.key + "': '" + p[i] + "' is not a finite number");
  return true;
}

bool parser::number(const entry &e, double &v, double lo, double hi, bool lo_open,
                    const char *unit)
{
  if (!numbers(e, 1, &v)) return false;
  if (v < lo || v > hi || (lo_open && v == lo)) {
    char b[160];
    std::snprintf(b, sizeof b, "'%s' = %g %s is outside %s%g, %g]", e.key.c_str(), v, unit,
                  lo_open ? "(" : "[", lo, hi);
    return fail(e.line, b);
  }
  return true;
}

bool parser::axis(const entry &e, const std::string &tok, vec3 &a)
{
  a = vec3{};
  double sign = 1.0;
  bool any = false;
  for (char c : tok) {
    if (c == '+' || c == '-') {
      sign = c == '-' ? -1.0 : 1.0;
      continue;
    }
    if (c == 'x') a.x += sign;
    else if (c == 'y') a.y += sign;
    else if (c == 'z') a.z += sign;
    else return fail(e.line, "'" + tok + "' is not a body axis (x, -y, xz, x-y, ...)");
    sign = 1.0;
    any = true;
  }
  if (!any || norm(a) == 0.0) return fail(e.line, "'" + tok + "' is not a body axis");
  a = unit(a);
  return true;
}

bool parser::global(const entry &e)
{
  const std::string &k = e.key;
  if (k == "name") {
    sc_.name = e.value;
    return true;
  }
  if (k == "lat_deg") {
    double v;
    if (!number(e, v, -89.9, 89.9, false, "deg")) return false;
    sc_.lat_rad = v * kDeg;
    return true;
  }
  if (k == "lon_deg") {
    double v;
    if (!number(e, v, -180.0, 360.0, false, "deg")) return false;
    sc_.lon_rad = v * kDeg;
    return true;
  }
  if (k == "h_m") return number(e, sc_.h_m, -12000.0, 1e5, false, "m");
  if (k == "rate_hz") return number(e, sc_.rate_hz, 0.0, 1e5, true, "Hz");
  if (k == "log_rate_hz") return number(e, sc_.log_rate_hz, 0.0, 1e5, true, "Hz");
  if (k == "attitude_deg") {
    double v[3];
    if (!numbers(e, 3, v)) return false;
    if (std::fabs(v[0]) > 90.0) return fail(e.line, "pitch outside [-90, 90] deg");
    att_ = dcm_from_euler(v[0] * kDeg, v[1] * kDeg, v[2] * kDeg);
    return true;
  }
  if (k == "lever_arm_m") {
    double v[3];
    if (!numbers(e, 3, v)) return false;
    lever_ = {v[0], v[1], v[2]};
    if (norm(lever_) > 1.0) return fail(e.line, "lever arm longer than 1 m");
    return true;
  }
  if (k == "tool_axis_b" || k == "toolface_ref_b") {
    double v[3];
    if (!numbers(e, 3, v)) return false;
    vec3 a{v[0], v[1], v[2]};
    if (norm(a) == 0.0) return fail(e.line, "'" + k + "' is a zero vector");
    (k == "tool_axis_b" ? sc_.a_b : sc_.r_b) = a;
    return true;
  }
  if (k == "gtf_deg") {
    double v;
    if (!numbers(e, 1, &v)) return false;
    gtf0_ = v * kDeg;
    return true;
  }
  if (k == "vertical_ref_azi_deg") {
    double v;
    if (!numbers(e, 1, &v)) return false;
    ref_azi_ = v * kDeg;
    return true;
  }
  if (k == "duration_s") return number(e, duration_, 0.0, 1e7, true, "s");
  if (k == "plan") {
    std::string path = e.value;
    if (!path.empty() && path[0] != '/' && !base_.empty()) path = base_ + "/" + path;
    table t;
    std::string terr;
    if (!read_table(path, t, terr)) return fail(e.line, "plan: " + terr);
    int cm = t.col("md_m"), ci = t.col("inc_deg"), ca = t.col("azi_deg");
    if (cm < 0 || ci < 0 || ca < 0)
      return fail(e.line, "plan '" + path + "' needs the columns md_m, inc_deg, azi_deg");
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const std::vector<double> &r = t.rows[i];
      if (r[ci] < 0.0 || r[ci] > 180.0)
        return fail(e.line, path + ":" + std::to_string(t.line_no[i]) +
                                ": inclination outside [0, 180] deg");
      st_.push_back({r[cm], r[ci] * kDeg, r[ca] * kDeg});
    }
    return true;
  }
  return fail(e.line, "unknown key '" + k + "' (valid: " + kKeyList + ")");
}

void parser::stretch(double md_to)
{
  trajectory &tr = *sc_.traj;
  double w = rpm_ * 2.0 * kPi / 60.0;
  if (w != 0.0) {  // spin up off bottom
    sync();
    body_axis(sc_.a_b);
    body_->phi.append(rpm_ramp_s_, 0.0, w);
    T_ += rpm_ramp_s_;
  }
  sync();
  double T = tr.md().move(md_to - tr.md().end_value(), rop_mps_, rop_ramp_s_);
  if (w != 0.0) body_->phi.append(T, w, w);
  T_ += T;
  if (w != 0.0) {  // stop rotating
    sync();
    body_->phi.append(rpm_ramp_s_, w, 0.0);
    T_ += rpm_ramp_s_;
  }
  sync();
}

void parser::connection()
{
  double idx = index_rad_ != 0.0
                   ? std::fabs(index_rad_) / index_rate_rps_ + index_ramp_s_
                   : 0.0;
  double rest = std::max(0.0, connection_s_ - idx);
  T_ += 0.5 * rest;
  sync();
  if (idx > 0.0) {
    body_axis(sc_.a_b);
    sync();
    T_ += body_->phi.move(index_rad_, index_rate_rps_, index_ramp_s_);
    sync();
  }
  T_ += 0.5 * rest;
  sync();
}

bool parser::drill_to(const entry &e, double md_to)
{
  trajectory &tr = *sc_.traj;
  double md = tr.md().end_value();
  if (!(md_to > md))
    return fail(e.line, "drill: target depth must be below the current " + std::to_string(md) +
                            " m");
  if (md_to > tr.path_end_md() + 1e-9)
    return fail(e.line, "drill: target below the plan's last station (" +
                            std::to_string(tr.path_end_md()) + " m)");
  if (std::isnan(next_conn_m_))
    next_conn_m_ = std::isnan(first_conn_m_) ? tr.path_start_md() + stand_m_ : first_conn_m_;
  // The loop ends within 1 um of the target: a stretch's end is the sum of
  // its pieces, rounded, and 1e-12 m was below the rounding past about
  // 9 km MD (ulp 1.8e-12 m at 10 km): a last stretch that could not move
  // the sum looped for ever, appending pieces (the fuzzer: drill = 50003 ran
  // out of memory).  A stretch that does not move the depth is refused.
  const double kMdTol = 1e-6;
  while (tr.md().end_value() < md_to - kMdTol) {
    const double md_before = tr.md().end_value();
    double stop = md_to;
    bool conn = false;
    if (!conn_list_.empty()) {
      double here = tr.md().end_value();
      for (double c : conn_list_)
        if (c > here + 1e-9) {
          if (c <= md_to + 1e-9) {
            stop = std::min(c, md_to);
            conn = true;
          }
          break;
        }
    } else if (stand_m_ > 0.0) {
      while (next_conn_m_ <= tr.md().end_value() + 1e-9) next_conn_m_ += stand_m_;
      if (next_conn_m_ <= md_to + 1e-9) {
        stop = std::min(next_conn_m_, md_to);
        conn = true;
      }
    }
    stretch(stop);
    if (!(tr.md().end_value() > md_before))
      return fail(e.line, "drill: the depth does not advance at " + std::to_string(md_before) +
                              " m (rop_mph too small for the depth's rounding?)");
    if (conn) {
      connection();
      if (conn_list_.empty()) next_conn_m_ += stand_m_;
    }
  }
  return true;
}

bool parser::step(const entry &e)
{
  const std::string &k = e.key;
  double v;
  if (k == "rop_mph") {
    if (!number(e, v, 0.0, 1000.0, true, "m/h")) return false;
    rop_mps_ = v / 3600.0;
    return true;
  }
  if (k == "rop_ramp_s") return number(e, rop_ramp_s_, 0.0, 3600.0, false, "s");
  if (k == "rpm") {
    if (!numbers(e, 1, &v)) return false;
    double w = v * 2.0 * kPi / 60.0;
    if (std::fabs(w) > kGyroRange_rps * 0.98)
      return fail(e.line, "rpm " + e.value +
                              " is beyond the gyro range (1000 deg/s = 166.7 rpm, 2 % margin)");
    double acc = norm(sc_.traj->lever_arm()) * w * w;
    if (acc > kAccelRange_mps2)
      return fail(e.line, "rpm " + e.value + " with the lever arm gives a centripetal "
                          "acceleration beyond the accelerometer range (40 g)");
    rpm_ = v;
    return true;
  }
  if (k == "rpm_ramp_s") return number(e, rpm_ramp_s_, 0.0, 3600.0, true, "s");
  if (k == "stand_m") return number(e, stand_m_, 0.0, 1000.0, false, "m");
  if (k == "first_connection_m") {
    if (!numbers(e, 1, &v)) return false;
    first_conn_m_ = v;
    next_conn_m_ = v;
    return true;
  }
  if (k == "connections_m") {
    std::vector<std::string> p = split_commas(e.value);
    conn_list_.clear();
    for (const std::string &x : p) {
      if (!parse_double(x.data(), x.data() + x.size(), v))
        return fail(e.line, "'connections_m': '" + x + "' is not a finite number");
      if (!conn_list_.empty() && !(v > conn_list_.back()))
        return fail(e.line, "'connections_m': depths must increase");
      conn_list_.push_back(v);
    }
    return true;
  }
  if (k == "connection_s") return number(e, connection_s_, 0.0, 1e6, false, "s");
  if (k == "index_deg") {
    if (!number(e, v, -360.0, 360.0, false, "deg")) return false;
    index_rad_ = v * kDeg;
    return true;
  }
  if (k == "index_rate_dps") {
    if (!number(e, v, 0.0, 900.0, true, "deg/s")) return false;
    index_rate_rps_ = v * kDeg;
    return true;
  }
  if (k == "index_ramp_s") return number(e, index_ramp_s_, 0.0, 3600.0, false, "s");
  if (k == "rotate_ramp_s") return number(e, rotate_ramp_s_, 0.0, 3600.0, false, "s");
  if (k == "hold") {
    if (!number(e, v, 0.0, 1e7, true, "s")) return false;
    T_ += v;
    sync();
    return true;
  }
  if (k == "spin") {
    if (!number(e, v, 0.0, 1e7, true, "s")) return false;
    double w = rpm_ * 2.0 * kPi / 60.0;
    if (w == 0.0) return fail(e.line, "spin: set rpm first");
    sync();
    body_axis(sc_.a_b);
    body_->phi.append(rpm_ramp_s_, 0.0, w);
    body_->phi.append(v, w, w);
    body_->phi.append(rpm_ramp_s_, w, 0.0);
    T_ += v + 2.0 * rpm_ramp_s_;
    sync();
    return true;
  }
  if (k == "rotate") {
    std::vector<std::string> p = split_commas(e.value);
    if (p.size() != 3) return fail(e.line, "rotate = AXIS, ANGLE_deg, RATE_dps");
    vec3 a;
    double ang, rate;
    if (!axis(e, p[0], a)) return false;
    if (!parse_double(p[1].data(), p[1].data() + p[1].size(), ang) ||
        !parse_double(p[2].data(), p[2].data() + p[2].size(), rate) || !(rate > 0.0))
      return fail(e.line, "rotate: angle (deg) and a positive rate (deg/s) expected");
    if (rate * kDeg > kGyroRange_rps * 0.98)
      return fail(e.line, "rotate: rate beyond the gyro range (1000 deg/s)");
    sync();
    body_axis(a);
    sync();
    T_ += body_->phi.move(ang * kDeg, rate * kDeg, rotate_ramp_s_);
    sync();
    return true;
  }
  if (k == "drill") {
    if (!sc_.is_well) return fail(e.line, "drill needs a well plan (station or plan)");
    if (!numbers(e, 1, &v)) return false;
    return drill_to(e, v);
  }
  return global(e);
}

bool parser::run(const std::string &text)
{
  if (!check_config_text(text, where_, err_)) return false;
  // pass 1: lines into entries
  std::vector<entry> ents;
  std::istringstream is(text);
  std::string line;
  long n = 0;
  while (std::getline(is, line)) {
    ++n;
    std::size_t h = line.find('#');
    if (h != std::string::npos) line.erase(h);
    line = trim(line);
    if (line.empty()) continue;
    std::size_t eq = line.find('=');
    if (eq == std::string::npos) return fail(n, "expected 'key = value'");
    entry e{n, trim(line.substr(0, eq)), trim(line.substr(eq + 1))};
    if (e.key.empty() || e.value.empty()) return fail(n, "expected 'key = value'");
    ents.push_back(e);
  }
  static const std::set<std::string> once = {
      "name", "lat_deg", "lon_deg", "h_m", "rate_hz", "log_rate_hz", "attitude_deg",
      "lever_arm_m", "tool_axis_b", "toolface_ref_b", "gtf_deg", "vertical_ref_azi_deg",
      "duration_s", "plan"};
  // pass 2: site and geometry
  for (const entry &e : ents) {
    if (e.key == "station") {
      double v[3];
      if (!numbers(e, 3, v)) return false;
      if (v[1] < 0.0 || v[1] > 180.0) return fail(e.line, "inclination outside [0, 180] deg");
      st_.push_back({v[0], v[1] * kDeg, v[2] * kDeg});
      continue;
    }
    if (!once.count(e.key)) continue;
    if (!seen_.insert(e.key).second) return fail(e.line, "'" + e.key + "' given twice");
    if (!global(e)) return false;
  }
  if (sc_.log_rate_hz == 0.0) sc_.log_rate_hz = sc_.rate_hz;
  if (sc_.log_rate_hz > sc_.rate_hz * (1 + 1e-12))
    return fail(0, "log_rate_hz is above the sensor's rate_hz");
  {
    vec3 za = unit(sc_.a_b), r = sc_.r_b;
    if (norm(cross(za, unit(r))) < 1e-3)
      return fail(0, "toolface_ref_b is (nearly) parallel to tool_axis_b");
  }
  sc_.traj.reset(new trajectory);
  sc_.traj->set_lever_arm(lever_);
  sc_.is_well = !st_.empty();
  if (sc_.is_well) {
    if (seen_.count("attitude_deg"))
      return fail(0, "attitude_deg and a well plan exclude each other (the plan and gtf_deg "
                     "give the attitude)");
    std::string perr;
    if (!sc_.traj->set_path(st_, sc_.a_b, sc_.r_b, gtf0_, ref_azi_, &perr))
      return fail(0, "well plan: " + perr);
  } else {
    sc_.traj->set_point(att_);
  }
  body_ = &sc_.traj->begin_body_segment(0.0, sc_.a_b);
  // pass 3: settings and timeline, in order
  bool any = false;
  for (const entry &e : ents) {
    if (e.key == "station" || once.count(e.key)) continue;
    if (e.key == "hold" || e.key == "rotate" || e.key == "spin" || e.key == "drill") any = true;
    if (!step(e)) return false;
  }
  if (duration_ > 0.0) {
    if (T_ > duration_ + 1e-9) {
      char b[128];
      std::snprintf(b, sizeof b, "the timeline (%.3f s) is longer than duration_s", T_);
      return fail(0, b);
    }
    T_ = duration_;
    sync();
  } else if (!any) {
    return fail(0, "empty timeline: give hold/rotate/spin/drill lines or duration_s");
  }
  sc_.duration_s = T_;
  sc_.traj->finish(T_);
  if (sc_.name.empty()) sc_.name = where_;
  return true;
}

}  // namespace

bool parse_scenario(const std::string &text, const std::string &where, const std::string &base,
                    scenario &sc, std::string &err)
{
  parser p(where, base, sc, err);
  return p.run(text);
}

bool load_scenario(const std::string &path, scenario &sc, std::string &err)
{
  std::string text;
  if (!read_config_file(path, text, err)) return false;
  std::size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
  return parse_scenario(text, path, base, sc, err);
}

namespace {

// The site of the thesis's recordings (Appendix A): Calgary.
#define BN_SITE                                                                             \
  "lat_deg = 51.0794278\n"                                                                  \
  "lon_deg = -114.132858\n"                                                                 \
  "h_m = 1106.6\n"

const char *kStatic =
    "# 20 minutes at rest, level, heading 97.675 deg (the thesis lab's heading)\n"
    "name = static\n" BN_SITE
    "rate_hz = 400\n"
    "log_rate_hz = 1\n"
    "attitude_deg = 0.3, -0.2, 97.675\n"
    "hold = 1200\n";

// The six up/down calibration orientations of thesis section 2.3.1: one
// sensitive axis up or down, 20 minutes each.
#define BN_CAL(NAME, ATT, WHAT)                                                              \
  "# " WHAT ", 20 minutes at rest (thesis section 2.3.1)\n"                                  \
  "name = " NAME "\n" BN_SITE "rate_hz = 400\nlog_rate_hz = 1\nattitude_deg = " ATT          \
  "\nhold = 1200\n"

const char *kLab =
    "# The thesis's lab run: 10 minutes of stationary alignment, then 1 deg/s\n"
    "# rotations about one and two body axes with holds, and back.\n"
    "name = lab\n" BN_SITE
    "rate_hz = 400\n"
    "log_rate_hz = 1\n"
    "attitude_deg = 0.3, -0.2, 97.675\n"
    "rotate_ramp_s = 2\n"
    "hold = 600\n"
    "rotate = z, 90, 1\n"
    "hold = 60\n"
    "rotate = x, 45, 1\n"
    "hold = 60\n"
    "rotate = xy, 30, 1\n"
    "hold = 60\n"
    "rotate = xy, -30, 1\n"
    "rotate = x, -45, 1\n"
    "rotate = z, -90, 1\n"
    "hold = 120\n";

const char *kWell =
    "# A short deviated well: vertical to 30 m, kick-off, build at 7.5 deg/30 m\n"
    "# to 15 deg at azimuth 60, hold to 150 m; sliding at 180 m/h with a\n"
    "# connection every 28.5 m (120 s, toolface indexed by 30 deg at 2 deg/s);\n"
    "# 1 Hz log.\n"
    "name = well\n" BN_SITE
    "rate_hz = 400\n"
    "log_rate_hz = 1\n"
    "gtf_deg = 0\n"
    "vertical_ref_azi_deg = 60\n"
    "station = 0, 0, 60\n"
    "station = 30, 0, 60\n"
    "station = 90, 15, 60\n"
    "station = 150, 15, 60\n"
    "rop_mph = 180\n"
    "rop_ramp_s = 10\n"
    "stand_m = 28.5\n"
    "connection_s = 120\n"
    "index_deg = 30\n"
    "index_rate_dps = 2\n"
    "index_ramp_s = 5\n"
    "hold = 120\n"
    "drill = 150\n"
    "hold = 60\n";

const char *kRotary =
    "# A short rotary section at 400 Hz: 120 rpm about the tool axis, the IMU\n"
    "# 2 cm off the spin axis (about 3.2 m/s^2 centripetal), drilling at 30 m/h\n"
    "# in a hole inclined 30 deg, azimuth 120.\n"
    "name = rotary\n" BN_SITE
    "rate_hz = 400\n"
    "lever_arm_m = 0.02, 0, 0\n"
    "station = 1000, 30, 120\n"
    "station = 1100, 30, 120\n"
    "gtf_deg = 45\n"
    "rop_mph = 30\n"
    "rop_ramp_s = 1\n"
    "rpm = 120\n"
    "rpm_ramp_s = 1\n"
    "stand_m = 0\n"
    "hold = 1\n"
    "drill = 1000.03\n"
    "hold = 1\n";

}  // namespace

const std::vector<preset_info> &presets()
{
  static const std::vector<preset_info> p = {
      {"static", "20 min at rest, level (alignment)", kStatic},
      {"cal-xup", "20 min at rest, body x up", BN_CAL("cal-xup", "0, -90, 0", "body x up")},
      {"cal-xdown", "20 min at rest, body x down",
       BN_CAL("cal-xdown", "0, 90, 0", "body x down")},
      {"cal-yup", "20 min at rest, body y up", BN_CAL("cal-yup", "90, 0, 0", "body y up")},
      {"cal-ydown", "20 min at rest, body y down",
       BN_CAL("cal-ydown", "-90, 0, 0", "body y down")},
      {"cal-zup", "20 min at rest, body z up", BN_CAL("cal-zup", "0, 0, 0", "body z up")},
      {"cal-zdown", "20 min at rest, body z down",
       BN_CAL("cal-zdown", "0, 180, 0", "body z down")},
      {"lab", "the thesis's lab run: alignment, 1 deg/s rotations, holds, back", kLab},
      {"well", "short deviated well, sliding, connections, 1 Hz", kWell},
      {"rotary", "short rotary section, 120 rpm, 2 cm lever arm, 400 Hz", kRotary},
  };
  return p;
}

const preset_info *find_preset(const std::string &name)
{
  for (const preset_info &p : presets())
    if (name == p.name) return &p;
  return nullptr;
}

}  // namespace sim
}  // namespace bn
