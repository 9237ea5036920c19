// plot.cpp: `borenav plot FILE.csv... -o OUT.svg [--kind ...]`, SVG plots of
// borenav's tables (docs/cli.md "borenav plot"; formats in docs/formats.md):
// plan view and vertical section of trajectories and survey listings with
// 1-sigma ellipses, attitude and drilling angles, errors against a truth
// with 1-sigma envelopes, Allan deviation curves.  Columns are found by
// name; the drawing is cli/svg.h's.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <GeographicLib/LocalCartesian.hpp>

#include "commands.h"
#include "option_check.h"
#include "plot_math.h"
#include "svg.h"
#include "table_io.h"

namespace bn {

namespace {

const double kPi = 3.14159265358979323846;
const double D2R = kPi / 180.0;

const char *const kUsage =
    "usage: borenav plot FILE.csv... [-o OUT.svg] [--kind KIND] [options]\n";

const char *const kHelp =
    "SVG plots of borenav's tables (trajectory CSV, survey listing, Allan table;\n"
    "docs/formats.md), columns found by name.  '-' reads one FILE from stdin.\n"
    "\n"
    "  --kind KIND        what to draw (default: allan for an Allan table, else plan):\n"
    "     plan            north vs east, equal aspect, 1-sigma ellipses at stations\n"
    "     section         vertical section: TVD (or -up_m) vs the horizontal\n"
    "                     displacement along --vs-azimuth, 1-sigma ellipses\n"
    "     well            plan and section side by side\n"
    "     angles          attitude (pitch, roll, azimuth) and drilling angles\n"
    "                     (inclination, borehole azimuth, gravity toolface) vs --x\n"
    "     errors          errors against --truth (rows matched by t_s): position\n"
    "                     east/north/up (m) and attitude tilt east/north, azimuth\n"
    "                     (deg), each with the file's +-1-sigma envelope\n"
    "     allan           Allan deviation curves (log-log), one panel per unit\n"
    "  -o, --output OUT.svg  the SVG (default stdout; '-' is stdout).  Written as\n"
    "                     OUT.svg.part and renamed when complete\n"
    "  --truth FILE       a truth trajectory: drawn dashed black (plan, section,\n"
    "                     angles); the reference of --kind errors (required there)\n"
    "  --labels a,b,...   legend labels of the FILEs, in order (default: file names)\n"
    "  --vs-azimuth DEG   azimuth of the vertical-section plane (deg from true\n"
    "                     north, default 0): vs = N cos(DEG) + E sin(DEG)\n"
    "  --x t_s|md_m       the abscissa of angles and errors (default t_s when every\n"
    "                     FILE has it, else md_m; errors need t_s)\n"
    "  --ellipses N       at most N 1-sigma ellipses per trajectory, evenly spaced\n"
    "                     (default 10; a survey listing: every station); 0: none\n"
    "  --ellipse-scale K  draw ellipses K times the 1-sigma size (default 1; the\n"
    "                     plot says so when K != 1)\n"
    "  --title TEXT       the figure's title\n"
    "  --size WxH         the figure size in px (default: plan, section 900x640;\n"
    "                     well 1200x560; angles, errors 1000x900 (1000x600 with\n"
    "                     two panels); allan 1100x520 (700x520 with one panel))\n"
    "  -h, --help         this text\n"
    "Drilling angles are computed from pitch, roll and azimuth for the default\n"
    "mounting (tool axis a_b = -z, toolface reference r_b = +y; conventions.md)\n"
    "unless the file has inc_deg, azi_deg (and gtf_deg) columns.\n"
    "Exit: 0 ok, 1 bad table (file:line: reason), 2 bad usage, 3 I/O error.\n";

struct options {
  std::vector<std::string> files;
  std::string out = "-", kind, truth, x, title;
  std::vector<std::string> labels;
  double vs_az_deg = 0, ellipse_scale = 1;
  long ellipses = 10;
  bool have_ellipses = false;  // --ellipses given (else a listing shows every station's)
  double width = 0, height = 0;
};

int usage_error(const std::string &msg)
{
  std::fprintf(stderr, "borenav plot: %s\n%s(borenav plot --help for the options)\n", msg.c_str(),
               kUsage);
  return EXIT_USAGE;
}

std::vector<std::string> split(const std::string &s, char sep)
{
  std::vector<std::string> v;
  std::size_t b = 0;
  for (;;) {
    std::size_t c = s.find(sep, b);
    v.push_back(s.substr(b, c == std::string::npos ? std::string::npos : c - b));
    if (c == std::string::npos) break;
    b = c + 1;
  }
  return v;
}

bool num(const std::string &s, double &v) { return parse_double(s.data(), s.data() + s.size(), v); }

// Returns -1 when the options are good, else the exit code.
int parse_options(int argc, char **argv, options &o)
{
  bool stdin_used = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i], val;
    bool inl = false;
    if (a.size() > 2 && a[0] == '-' && a[1] == '-') {
      std::size_t eq = a.find('=');
      if (eq != std::string::npos) {
        val = a.substr(eq + 1);
        a = a.substr(0, eq);
        inl = true;
      }
    }
    auto value = [&](std::string &v) -> bool {
      if (inl) {
        v = val;
        return true;
      }
      if (i + 1 >= argc) return false;
      v = argv[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      std::fputs(kHelp, stdout);
      return EXIT_OK;
    }
    if (a == "-" || a[0] != '-') {
      if (a == "-") {
        if (stdin_used) return usage_error("'-' (stdin) given twice");
        stdin_used = true;
      }
      o.files.push_back(a);
      continue;
    }
    const bool known = a == "-o" || a == "--output" || a == "--kind" || a == "--truth" ||
                       a == "--labels" || a == "--vs-azimuth" || a == "--x" || a == "--ellipses" ||
                       a == "--ellipse-scale" || a == "--title" || a == "--size";
    if (!known) return usage_error("unknown option '" + a + "'");
    if (!value(v)) return usage_error(a + ": needs a value");
    if (a == "-o" || a == "--output") {
      if (v.empty()) return usage_error(a + ": needs a file name");
      o.out = v;
    } else if (a == "--kind") {
      static const char *const kinds[] = {"plan", "section", "well", "angles", "errors", "allan"};
      bool ok = false;
      for (const char *k : kinds) ok = ok || v == k;
      if (!ok)
        return usage_error("--kind: '" + v +
                           "': the valid values are plan, section, well, angles, errors, allan");
      o.kind = v;
    } else if (a == "--truth") {
      if (v.empty()) return usage_error("--truth: needs a file name");
      if (v == "-") {
        if (stdin_used) return usage_error("'-' (stdin) given twice");
        stdin_used = true;
      }
      o.truth = v;
    } else if (a == "--labels") {
      o.labels = split(v, ',');
    } else if (a == "--vs-azimuth") {
      std::string nerr;
      if (!number_in(a, v, -360, false, 360, false, "deg", o.vs_az_deg, nerr)) return usage_error(nerr);
    } else if (a == "--x") {
      if (v != "t_s" && v != "md_m") return usage_error("--x: '" + v + "': the valid values are t_s, md_m");
      o.x = v;
    } else if (a == "--ellipses") {
      double n;
      if (!num(v, n) || n < 0 || n > 10000 || n != std::floor(n))
        return usage_error("--ellipses: '" + v + "' is not a whole number in [0, 10000]");
      o.ellipses = static_cast<long>(n);
      o.have_ellipses = true;
    } else if (a == "--ellipse-scale") {
      std::string nerr;
      if (!number_in(a, v, 0, true, 1e6, false, "", o.ellipse_scale, nerr)) return usage_error(nerr);
    } else if (a == "--title") {
      o.title = v;
    } else if (a == "--size") {
      std::vector<std::string> p = split(v, 'x');
      if (p.size() != 2 || !num(p[0], o.width) || !num(p[1], o.height) || o.width < 200 ||
          o.height < 150 || o.width > 10000 || o.height > 10000)
        return usage_error("--size: '" + v + "' is not WxH in px, 200 <= W, 150 <= H <= 10000");
    }
  }
  if (o.files.empty()) return usage_error("no FILE given");
  if (!o.labels.empty() && o.labels.size() != o.files.size())
    return usage_error("--labels: " + std::to_string(o.labels.size()) + " labels for " +
                       std::to_string(o.files.size()) + " files");
  if (o.kind == "errors" && o.truth.empty()) return usage_error("--kind errors needs --truth FILE");
  if (o.kind == "errors" && o.x == "md_m")
    return usage_error("--kind errors: rows are matched by t_s, so --x must be t_s");
  return -1;
}

// A table read for plotting: its label and column access.
struct input {
  table t;
  std::string label;
  long header = 1;
  bool has(const char *c) const { return t.col(c) >= 0; }
  // a column's values (NaN-free: read_table refuses non-finite cells)
  std::vector<double> col(const char *c) const
  {
    std::vector<double> v;
    const int k = t.col(c);
    if (k < 0) return v;
    v.reserve(t.rows.size());
    for (const auto &r : t.rows) v.push_back(r[static_cast<std::size_t>(k)]);
    return v;
  }
  bool trajectory() const { return has("east_m") && has("north_m") && has("up_m"); }
  bool listing() const { return has("tvd_m") && has("north_m") && has("east_m"); }
  std::string name() const { return t.path == "-" ? std::string("stdin") : t.path; }
};

struct plot_error {
  int code;
  std::string msg;
};

std::string base_name(const std::string &p)
{
  if (p == "-") return "stdin";
  std::size_t s = p.find_last_of('/');
  return s == std::string::npos ? p : p.substr(s + 1);
}

void load(const std::string &path, const std::string &label, input &in)
{
  if (path != "-") {
    std::FILE *f = std::fopen(path.c_str(), "rb");
    if (!f) throw plot_error{EXIT_IO, "borenav plot: cannot open '" + path + "': " + std::strerror(errno)};
    std::fclose(f);
  }
  std::string err;
  if (!read_table(path, in.t, err)) throw plot_error{EXIT_DATA, err};
  // a survey listing in feet (survey --units ft): plotted in metres
  if (in.t.col("tvd_m") < 0 && in.t.col("tvd_ft") >= 0) {
    for (std::size_t c = 0; c < in.t.cols.size(); ++c) {
      std::string &n = in.t.cols[c];
      if (n.size() > 3 && n.compare(n.size() - 3, 3, "_ft") == 0 && in.t.col(n.substr(0, n.size() - 3) + "_m") < 0) {
        n = n.substr(0, n.size() - 3) + "_m";
        for (auto &r : in.t.rows) r[c] *= 0.3048;  // international foot
      }
    }
  }
  in.label = label.empty() ? base_name(path) : label;
  in.header = in.t.header_line;
  if (in.t.rows.empty())
    throw plot_error{EXIT_DATA, in.name() + ":" + std::to_string(in.header) + ": no rows to plot"};
}

[[noreturn]] void missing(const input &in, const std::string &what)
{
  std::string cols;
  for (const auto &c : in.t.cols) cols += (cols.empty() ? "" : ",") + c;
  throw plot_error{EXIT_DATA, in.name() + ":" + std::to_string(in.header) + ": " + what +
                                  " (the header has " + cols + ")"};
}

// evenly spaced row indices, at most n of them (all when n < 0)
std::vector<std::size_t> stations(std::size_t rows, long n)
{
  std::vector<std::size_t> v;
  if (n == 0 || rows == 0) return v;
  if (n < 0 || static_cast<std::size_t>(n) >= rows) {
    for (std::size_t i = 0; i < rows; ++i) v.push_back(i);
    return v;
  }
  if (n == 1) return {rows - 1};
  for (long k = 0; k < n; ++k)
    v.push_back(static_cast<std::size_t>(std::llround(static_cast<double>(k) *
                                                      static_cast<double>(rows - 1) /
                                                      static_cast<double>(n - 1))));
  return v;
}

// Horizontal covariance (east, north) of row i, when the table has one:
// ellipse_major_m, ellipse_minor_m, ellipse_azi_deg (azimuth of the major
// axis from north, clockwise), else sigma_e_m, sigma_n_m (a trajectory) or
// sigma_east_m, sigma_north_m (a survey listing), with corr_en (the
// correlation coefficient) when present, else uncorrelated.
bool horiz_cov(const input &in, std::size_t i, double &see, double &sen, double &snn)
{
  const auto &r = in.t.rows[i];
  int ce = in.t.col("sigma_e_m"), cn = in.t.col("sigma_n_m");
  if (ce < 0 || cn < 0) {  // a survey listing's names
    ce = in.t.col("sigma_east_m");
    cn = in.t.col("sigma_north_m");
  }
  const int cr = in.t.col("corr_en");
  const int ca = in.t.col("ellipse_major_m"), cb = in.t.col("ellipse_minor_m"),
            cz = in.t.col("ellipse_azi_deg");
  if (ca >= 0 && cb >= 0 && cz >= 0) {
    const double A = r[static_cast<std::size_t>(ca)], B = r[static_cast<std::size_t>(cb)],
                 z = r[static_cast<std::size_t>(cz)] * D2R;
    const double ue = std::sin(z), un = std::cos(z);  // the major axis, (east, north)
    see = A * A * ue * ue + B * B * un * un;
    snn = A * A * un * un + B * B * ue * ue;
    sen = (A * A - B * B) * ue * un;
    return true;
  }
  if (ce >= 0 && cn >= 0) {
    const double se = r[static_cast<std::size_t>(ce)], sn = r[static_cast<std::size_t>(cn)];
    const double rho = cr >= 0 ? r[static_cast<std::size_t>(cr)] : 0.0;
    see = se * se;
    snn = sn * sn;
    sen = rho * se * sn;
    return true;
  }
  return false;
}

// TVD (positive down) of row i: tvd_m of a listing, -up_m of a trajectory
double tvd(const input &in, std::size_t i)
{
  const int c = in.t.col("tvd_m");
  if (c >= 0) return in.t.rows[i][static_cast<std::size_t>(c)];
  return -in.t.rows[i][static_cast<std::size_t>(in.t.col("up_m"))];
}

double sigma_down(const input &in, std::size_t i, bool &ok)
{
  int c = in.t.col("sigma_tvd_m");
  if (c < 0) c = in.t.col("sigma_u_m");
  ok = c >= 0;
  return ok ? in.t.rows[i][static_cast<std::size_t>(c)] : 0.0;
}

svg::style style_of(int k, bool is_truth)
{
  svg::style s;
  if (is_truth) {
    s.color = "#000000";
    s.dash = "6,4";
    s.width = 1.5;
  } else {
    s.color = svg::palette(k);
  }
  return s;
}

void check_position(const input &in)
{
  if (!in.trajectory() && !in.listing())
    missing(in, "no position columns: a trajectory needs east_m,north_m,up_m, a survey listing "
                "tvd_m,north_m,east_m");
}

// plan (north vs east) or section (TVD vs vs) panel
svg::panel position_panel(bool plan, const std::vector<input> &ins, const input *truth,
                          const options &o)
{
  svg::panel p;
  const double az = o.vs_az_deg * D2R, ca = std::cos(az), sa = std::sin(az);
  char buf[160];
  if (plan) {
    p.title = "plan view";
    p.x.label = "east (m)";
    p.y.label = "north (m)";
  } else {
    std::snprintf(buf, sizeof buf, "vertical section, azimuth %g deg", o.vs_az_deg);
    p.title = buf;
    std::snprintf(buf, sizeof buf, "horizontal displacement along %g deg (m)", o.vs_az_deg);
    p.x.label = buf;
    p.y.label = "TVD, down (m)";
    p.y.reversed = true;
  }
  p.equal_aspect = true;
  std::vector<const input *> all;
  for (const input &in : ins) all.push_back(&in);
  if (truth) all.push_back(truth);
  bool any_ell = false;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const input &in = *all[k];
    check_position(in);
    const bool is_truth = truth && k + 1 == all.size();
    svg::series s;
    s.label = is_truth ? "truth" : in.label;
    s.st = style_of(static_cast<int>(k), is_truth);
    const std::vector<double> e = in.col("east_m"), n = in.col("north_m");
    for (std::size_t i = 0; i < in.t.rows.size(); ++i) {
      if (plan) {
        s.x.push_back(e[i]);
        s.y.push_back(n[i]);
      } else {
        s.x.push_back(n[i] * ca + e[i] * sa);
        s.y.push_back(tvd(in, i));
      }
    }
    const bool is_listing = !in.trajectory();
    if (is_listing && in.t.rows.size() <= 60) {  // stations as markers, when few
      s.st.marker = 'o';
      s.st.marker_size = 2.5;
    }
    // the start point
    svg::series st;
    st.x = {s.x.front()};
    st.y = {s.y.front()};
    st.st = s.st;
    st.st.width = 0;
    st.st.marker = 's';
    st.st.marker_size = 3.5;
    p.lines.push_back(s);
    p.lines.push_back(st);
    if (is_truth) continue;
    const long nmax = is_listing && !o.have_ellipses ? -1 : o.ellipses;
    for (std::size_t i : stations(in.t.rows.size(), nmax)) {
      double see, sen, snn;
      if (!horiz_cov(in, i, see, sen, snn)) break;
      svg::ellipse el;
      el.color = s.st.color;
      el.cx = p.lines[p.lines.size() - 2].x[i];
      el.cy = p.lines[p.lines.size() - 2].y[i];
      if (plan) {
        cov_ellipse(see, sen, snn, el.a, el.b, el.angle_rad);
      } else {
        bool ok;
        const double sd = sigma_down(in, i, ok);
        if (!ok) break;
        // along the section: var(sin(az) e + cos(az) n); the vertical is
        // taken as uncorrelated with it (no such column exists)
        el.a = std::sqrt(std::max(0.0, sa * sa * see + 2 * sa * ca * sen + ca * ca * snn));
        el.b = sd;
        el.angle_rad = 0;
      }
      el.a *= o.ellipse_scale;
      el.b *= o.ellipse_scale;
      if (el.a > 0 || el.b > 0) {
        p.ellipses.push_back(el);
        any_ell = true;
      }
    }
  }
  if (any_ell) {
    p.ellipse_label = "1-sigma";
    if (o.ellipse_scale != 1) {
      std::snprintf(buf, sizeof buf, "ellipses drawn %g x 1-sigma", o.ellipse_scale);
      p.note = buf;
      std::snprintf(buf, sizeof buf, "%g x 1-sigma", o.ellipse_scale);
      p.ellipse_label = buf;
    }
  }
  return p;
}

// a series of angles in [0, 360) broken (NaN) where it wraps
void push_wrapped(svg::series &s, double x, double y)
{
  if (!s.y.empty() && std::isfinite(s.y.back()) && std::isfinite(y) && std::fabs(y - s.y.back()) > 180) {
    s.x.push_back(x);
    s.y.push_back(NAN);
  }
  s.x.push_back(x);
  s.y.push_back(y);
}

std::string x_label(const std::string &x) { return x == "t_s" ? "time (s)" : "measured depth (m)"; }

std::vector<svg::panel> angle_panels(const std::vector<input> &ins, const input *truth,
                                     const std::string &xc)
{
  const char *names[6] = {"pitch", "roll", "azimuth (attitude)", "inclination",
                          "borehole azimuth", "gravity toolface"};
  std::vector<svg::panel> p(6);
  for (int k = 0; k < 6; ++k) {
    p[static_cast<std::size_t>(k)].title = names[k];
    p[static_cast<std::size_t>(k)].x.label = x_label(xc);
    svg::panel &q = p[static_cast<std::size_t>(k)];
    q.y.label = std::string(k == 0 ? "pitch" : k == 1 ? "roll" : k == 3 ? "inclination" : k == 5 ? "toolface" : "azimuth") + " (deg)";
    q.x.pad = 0;
    if (k == 2 || k == 4 || k == 5) {  // angles in [0, 360)
      q.y.have_range = true;
      q.y.min = 0;
      q.y.max = 360;
      q.y.tick_step = 90;
    }
  }
  std::vector<const input *> all;
  for (const input &in : ins) all.push_back(&in);
  if (truth) all.push_back(truth);
  for (std::size_t f = 0; f < all.size(); ++f) {
    const input &in = *all[f];
    const bool is_truth = truth && f + 1 == all.size();
    if (!in.has(xc.c_str())) missing(in, "no column '" + xc + "' for the abscissa (--x)");
    const bool att = in.has("pitch_deg") && in.has("roll_deg") && in.has("azimuth_deg");
    const bool drl = in.has("inc_deg") && in.has("azi_deg");
    if (!att && !drl)
      missing(in, "no angle columns: pitch_deg,roll_deg,azimuth_deg or inc_deg,azi_deg");
    svg::series s[6];
    for (svg::series &e : s) {
      e.label = is_truth ? "truth" : in.label;
      e.st = style_of(static_cast<int>(f), is_truth);
    }
    const std::vector<double> x = in.col(xc.c_str());
    std::vector<double> pi = in.col("pitch_deg"), ro = in.col("roll_deg"), az = in.col("azimuth_deg"),
                        inc = in.col("inc_deg"), bz = in.col("azi_deg"), gt = in.col("gtf_deg"),
                        sz = in.col("sigma_azimuth_deg"), si = in.col("sigma_inc_deg"),
                        sa = in.col("sigma_azi_deg");
    svg::band b, bi, ba;
    b.label = is_truth ? "" : in.label + " +-1 sigma";
    b.color = s[0].st.color;
    bi.label = ba.label = b.label;
    bi.color = ba.color = b.color;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (att) {
        s[0].x.push_back(x[i]);
        s[0].y.push_back(pi[i]);
        s[1].x.push_back(x[i]);
        s[1].y.push_back(ro[i]);
        push_wrapped(s[2], x[i], az[i]);
        if (!sz.empty()) {
          b.x.push_back(x[i]);
          b.lo.push_back(az[i] - sz[i]);
          b.hi.push_back(az[i] + sz[i]);
        }
      }
      double I, A, G = NAN;
      if (drl) {
        I = inc[i];
        A = std::fmod(std::fmod(bz[i], 360.0) + 360.0, 360.0);
        if (!gt.empty()) G = gt[i];
      } else {
        drilling_angles(pi[i], ro[i], az[i], I, A, G);
      }
      s[3].x.push_back(x[i]);
      s[3].y.push_back(I);
      push_wrapped(s[4], x[i], A);
      if (drl && !si.empty()) {
        bi.x.push_back(x[i]);
        bi.lo.push_back(I - si[i]);
        bi.hi.push_back(I + si[i]);
      }
      if (drl && !sa.empty()) {  // broken where the azimuth wraps
        if (!ba.x.empty() && std::fabs(A - 0.5 * (ba.lo.back() + ba.hi.back())) > 180) {
          ba.x.push_back(x[i]);
          ba.lo.push_back(NAN);
          ba.hi.push_back(NAN);
        }
        ba.x.push_back(x[i]);
        ba.lo.push_back(A - sa[i]);
        ba.hi.push_back(A + sa[i]);
      }
      if (att || !gt.empty()) push_wrapped(s[5], x[i], G);
    }
    for (int k = 0; k < 6; ++k)
      if (!s[k].x.empty()) p[static_cast<std::size_t>(k)].lines.push_back(s[k]);
    if (!b.x.empty()) p[2].bands.push_back(b);
    if (!bi.x.empty()) p[3].bands.push_back(bi);
    if (!ba.x.empty()) p[4].bands.push_back(ba);
  }
  return p;
}

// errors of each input against the truth, rows matched by t_s
std::vector<svg::panel> error_panels(const std::vector<input> &ins, const input &truth)
{
  const char *titles[6] = {"east error", "north error", "up error",
                           "tilt error about east", "tilt error about north", "azimuth error"};
  const char *ylab[6] = {"east (m)", "north (m)", "up (m)", "tilt east (deg)", "tilt north (deg)",
                         "azimuth (deg)"};
  const char *sig[6] = {"sigma_e_m", "sigma_n_m", "sigma_u_m", "sigma_tilt_e_deg",
                        "sigma_tilt_n_deg", "sigma_azimuth_deg"};
  std::vector<svg::panel> p(6);
  for (int k = 0; k < 6; ++k) {
    p[static_cast<std::size_t>(k)].title = titles[k];
    p[static_cast<std::size_t>(k)].x.label = "time (s)";
    p[static_cast<std::size_t>(k)].y.label = ylab[k];
    p[static_cast<std::size_t>(k)].zero_line = true;
    p[static_cast<std::size_t>(k)].x.pad = 0;
  }
  auto need = [](const input &in) {
    for (const char *c : {"t_s", "lat_deg", "lon_deg", "h_m", "pitch_deg", "roll_deg", "azimuth_deg"})
      if (!in.has(c))
        missing(in, std::string("no column '") + c + "' (errors need a trajectory CSV)");
  };
  need(truth);
  const std::vector<double> tt = truth.col("t_s");
  for (std::size_t i = 1; i < tt.size(); ++i)
    if (!(tt[i] > tt[i - 1]))
      throw plot_error{EXIT_DATA, truth.name() + ":" + std::to_string(truth.t.line_no[i]) +
                                      ": t_s does not increase (rows are matched by t_s)"};
  const int tl = truth.t.col("lat_deg"), tn = truth.t.col("lon_deg"), th = truth.t.col("h_m"),
            tp = truth.t.col("pitch_deg"), tr = truth.t.col("roll_deg"), ta = truth.t.col("azimuth_deg");
  for (std::size_t f = 0; f < ins.size(); ++f) {
    const input &in = ins[f];
    need(in);
    const int cl = in.t.col("lat_deg"), cn = in.t.col("lon_deg"), ch = in.t.col("h_m"),
              cp = in.t.col("pitch_deg"), cr = in.t.col("roll_deg"), ca = in.t.col("azimuth_deg"),
              ct = in.t.col("t_s");
    int cs[6];
    for (int k = 0; k < 6; ++k) cs[k] = in.t.col(sig[k]);
    svg::series s[6];
    svg::band b[6];
    for (int k = 0; k < 6; ++k) {
      s[k].label = in.label;
      s[k].st = style_of(static_cast<int>(f), false);
      b[k].label = in.label + " +-1 sigma";
      b[k].color = s[k].st.color;
    }
    long unmatched = 0, matched = 0;
    GeographicLib::LocalCartesian lc;
    for (std::size_t i = 0; i < in.t.rows.size(); ++i) {
      const auto &r = in.t.rows[i];
      const double t = r[static_cast<std::size_t>(ct)];
      // the truth row at the same time: both are written with 1 us decimals
      auto it = std::lower_bound(tt.begin(), tt.end(), t - 5e-7);
      if (it == tt.end() || std::fabs(*it - t) > 5e-7) {
        ++unmatched;
        continue;
      }
      ++matched;
      const auto &q = truth.t.rows[static_cast<std::size_t>(it - tt.begin())];
      auto at = [](const std::vector<double> &row, int c) { return row[static_cast<std::size_t>(c)]; };
      // position error: the estimate in the truth point's local ENU (exact)
      lc.Reset(at(q, tl), at(q, tn), at(q, th));
      double e, n, u;
      lc.Forward(at(r, cl), at(r, cn), at(r, ch), e, n, u);
      double att[3];
      attitude_error(at(r, cp), at(r, cr), at(r, ca), at(q, tp), at(q, tr), at(q, ta), att);
      const double err[6] = {e, n, u, att[0], att[1], att[2]};
      for (int k = 0; k < 6; ++k) {
        s[k].x.push_back(t);
        s[k].y.push_back(err[k]);
        if (cs[k] >= 0) {
          const double sg = r[static_cast<std::size_t>(cs[k])];
          b[k].x.push_back(t);
          b[k].lo.push_back(-sg);
          b[k].hi.push_back(sg);
        }
      }
    }
    if (matched == 0)
      throw plot_error{EXIT_DATA, in.name() + ": no row's t_s matches a row of the truth " +
                                      truth.name() + " (within 0.5 us)"};
    if (unmatched)
      std::fprintf(stderr, "borenav plot: %s: %ld of %zu rows have no truth row at their t_s "
                   "(not plotted)\n", in.name().c_str(), unmatched, in.t.rows.size());
    for (int k = 0; k < 6; ++k) {
      p[static_cast<std::size_t>(k)].lines.push_back(s[k]);
      if (!b[k].x.empty()) p[static_cast<std::size_t>(k)].bands.push_back(b[k]);
    }
  }
  // every panel has the same entries: one legend, in the first
  for (std::size_t k = 1; k < p.size(); ++k) p[k].legend = false;
  return p;
}

// unit suffix of an Allan column (adev_wx_dph -> deg/h)
std::string unit_name(const std::string &u)
{
  if (u == "dph") return "deg/h";
  if (u == "ug") return "ug";
  if (u == "mps2") return "m/s^2";
  if (u == "radps") return "rad/s";
  if (u == "degps") return "deg/s";
  if (u == "mg") return "mg";
  return u;
}

std::vector<svg::panel> allan_panels(const std::vector<input> &ins)
{
  std::vector<std::string> units;
  std::vector<svg::panel> p;
  for (std::size_t f = 0; f < ins.size(); ++f) {
    const input &in = ins[f];
    if (!in.has("tau_s")) missing(in, "no column 'tau_s' (an Allan table: tau_s,adev_..._UNIT)");
    const std::vector<double> tau = in.col("tau_s");
    int nk = 0;
    for (std::size_t c = 0; c < in.t.cols.size(); ++c) {
      const std::string &name = in.t.cols[c];
      if (name.compare(0, 5, "adev_") != 0) continue;
      const std::size_t us = name.find('_', 5);
      const std::string chan = name.substr(5, us == std::string::npos ? std::string::npos : us - 5);
      const std::string unit = us == std::string::npos ? std::string() : name.substr(us + 1);
      std::size_t pk = static_cast<std::size_t>(std::find(units.begin(), units.end(), unit) - units.begin());
      if (pk == units.size()) {
        units.push_back(unit);
        svg::panel np;
        np.x.log = np.y.log = true;
        np.x.label = "averaging time tau (s)";
        np.y.label = "Allan deviation (" + unit_name(unit) + ")";
        np.title = "Allan deviation, " + unit_name(unit);
        p.push_back(np);
      }
      svg::series s;
      s.label = ins.size() > 1 ? in.label + " " + chan : chan;
      s.st.color = svg::palette(static_cast<int>(p[pk].lines.size()));
      s.st.marker = 'o';
      s.st.marker_size = 2;
      s.x = tau;
      s.y = in.col(name.c_str());
      p[pk].lines.push_back(s);
      ++nk;
    }
    if (nk == 0) missing(in, "no Allan deviation columns (adev_CHANNEL_UNIT)");
  }
  return p;
}

bool write_all(const std::string &out, const std::string &doc)
{
  if (out == "-") {
    return std::fwrite(doc.data(), 1, doc.size(), stdout) == doc.size() && std::fflush(stdout) == 0;
  }
  const std::string part = out + ".part";
  std::FILE *f = std::fopen(part.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(doc.data(), 1, doc.size(), f) == doc.size();
  if (std::fclose(f) != 0 || !ok || std::rename(part.c_str(), out.c_str()) != 0) {
    std::remove(part.c_str());
    return false;
  }
  return true;
}

}  // namespace

int cmd_plot(int argc, char **argv)
{
  options o;
  int rc = parse_options(argc, argv, o);
  if (rc >= 0) return rc;
  try {
    std::vector<input> ins(o.files.size());
    for (std::size_t i = 0; i < o.files.size(); ++i)
      load(o.files[i], o.labels.empty() ? std::string() : o.labels[i], ins[i]);
    input truth;
    if (!o.truth.empty()) {
      load(o.truth, "truth", truth);
      // the truth is interpolated in time: its t_s must increase
      std::string terr;
      const int tc = truth.t.col("t_s");
      if (tc >= 0 && !column_increases(truth.t, tc, terr)) throw plot_error{EXIT_DATA, terr};
    }
    const input *tp = o.truth.empty() ? nullptr : &truth;
    std::string kind = o.kind;
    if (kind.empty()) kind = ins[0].has("tau_s") ? "allan" : "plan";

    svg::figure fig;
    fig.title = o.title;
    if (kind == "plan" || kind == "section") {
      fig.panels.push_back(position_panel(kind == "plan", ins, tp, o));
      fig.width = 900;
      fig.height = 640;
    } else if (kind == "well") {
      fig.panels.push_back(position_panel(true, ins, tp, o));
      fig.panels.push_back(position_panel(false, ins, tp, o));
      fig.cols = 2;
      fig.width = 1200;
      fig.height = 560;
    } else if (kind == "angles" || kind == "errors") {
      std::string xc = o.x;
      if (xc.empty()) {
        bool all_t = true;
        for (const input &in : ins) all_t = all_t && in.has("t_s");
        if (tp) all_t = all_t && tp->has("t_s");
        xc = all_t || kind == "errors" ? "t_s" : "md_m";
      }
      fig.panels = kind == "angles" ? angle_panels(ins, tp, xc) : error_panels(ins, truth);
      // drop empty angle panels (e.g. a survey listing has no pitch or roll)
      std::vector<svg::panel> keep;
      for (svg::panel &p : fig.panels)
        if (!p.lines.empty()) keep.push_back(p);
      fig.panels = keep;
      fig.cols = fig.panels.size() > 2 ? 2 : 1;
      fig.width = 1000;
      fig.height = fig.panels.size() > 2 ? 900 : 600;
    } else {  // allan
      if (tp) std::fprintf(stderr, "borenav plot: --truth is not used by --kind allan\n");
      fig.panels = allan_panels(ins);
      fig.cols = fig.panels.size() > 1 ? 2 : 1;
      fig.width = fig.panels.size() > 1 ? 1100 : 700;
      fig.height = 520;
    }
    if (o.width > 0) {
      fig.width = o.width;
      fig.height = o.height;
    }
    if (!write_all(o.out, fig.render())) {
      std::fprintf(stderr, "borenav plot: cannot write '%s': %s\n", o.out == "-" ? "stdout" : o.out.c_str(),
                   std::strerror(errno));
      return EXIT_IO;
    }
  } catch (const plot_error &e) {
    std::fprintf(stderr, "%s\n", e.msg.c_str());
    return e.code;
  }
  return EXIT_OK;
}

}  // namespace bn
