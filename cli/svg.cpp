// svg.cpp: the SVG plotting library of svg.h.
#include "svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bn {
namespace svg {

std::string escape(const std::string &s)
{
  std::string o;
  o.reserve(s.size());
  for (unsigned char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default:
        if (c < 0x20 && c != '\t') break;  // not allowed in XML 1.0
        o += static_cast<char>(c);
    }
  }
  return o;
}

namespace {

// 1, 2 or 5 x 10^k nearest above span / target
double nice_step(double span, int target)
{
  if (target < 1) target = 1;
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  const double m = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0;
  return m * p;
}

std::string fmt(const char *f, double v)
{
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// a coordinate in pixels: two decimals are 1/100 px
std::string px(double v) { return fmt("%.2f", v); }

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target, double &step)
{
  std::vector<double> t;
  step = 0;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return t;
  step = nice_step(hi - lo, target);
  const double eps = 1e-9 * (hi - lo);
  const double k0 = std::ceil((lo - eps) / step), k1 = std::floor((hi + eps) / step);
  for (double k = k0; k <= k1 && t.size() < 1000; k += 1.0) {
    double v = k * step;
    if (std::fabs(v) < 1e-12 * step) v = 0.0;  // no "-0"
    t.push_back(v);
  }
  return t;
}

void nice_range(double &lo, double &hi, int target)
{
  if (!(hi > lo)) return;
  const double step = nice_step(hi - lo, target);
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::ceil(hi / step - 1e-9) * step;
}

std::vector<double> log_ticks(double lo, double hi, std::vector<bool> &major)
{
  std::vector<double> t;
  major.clear();
  if (!(lo > 0) || !(hi > lo)) return t;
  const int k0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  const int k1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  const bool minor = (std::log10(hi) - std::log10(lo)) < 3.0;
  for (int k = k0; k <= k1; ++k) {
    const double d = std::pow(10.0, k);
    for (double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && !minor) continue;
      const double v = m * d;
      if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9)) continue;
      t.push_back(v);
      major.push_back(m == 1.0);
    }
  }
  return t;
}

std::string tick_label(double v, double step)
{
  if (v == 0.0) return "0";
  if (std::fabs(v) >= 1e6 || std::fabs(v) < 1e-4) return fmt("%g", v);
  int dec = step > 0 ? static_cast<int>(-std::floor(std::log10(step) + 1e-9)) : 3;
  if (dec < 0) dec = 0;
  if (dec > 8) dec = 8;
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", dec, v);
  std::string s = b;
  if (s.find_first_not_of("-0.") == std::string::npos) return "0";
  return s;
}

std::string log_tick_label(double v)
{
  const double k = std::round(std::log10(v));
  const bool decade = std::fabs(v / std::pow(10.0, k) - 1.0) < 1e-9;
  if (decade && std::fabs(k) >= 4) return fmt("1e%.0f", k);
  return fmt("%g", v);
}

const char *palette(int k)
{
  // Okabe & Ito (2008), "Color Universal Design": distinguishable with the
  // common colour-vision deficiencies; black is kept for the truth.
  static const char *const c[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                  "#E69F00", "#56B4E9", "#F0E442", "#000000"};
  return c[((k % 8) + 8) % 8];
}

namespace {

struct range {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  void add(double v, bool log)
  {
    if (!std::isfinite(v) || (log && !(v > 0))) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool ok() const { return lo <= hi; }
};

// maps data to pixels on one axis
struct scale {
  double d0 = 0, d1 = 1;  // data range
  double p0 = 0, p1 = 1;  // pixel of d0, pixel of d1
  bool log = false;
  // log axes are built from positive data only, and the zero line is drawn on
  // linear axes only (cppcheck does not follow that guard)
  // cppcheck-suppress invalidFunctionArg
  double t(double v) const { return log ? std::log10(v) : v; }
  double operator()(double v) const { return p0 + (t(v) - t(d0)) / (t(d1) - t(d0)) * (p1 - p0); }
  double px_per_unit() const { return std::fabs(p1 - p0) / (t(d1) - t(d0)); }
};

void finish_range(range &r, const axis &a, bool equal_aspect)
{
  if (a.have_range) {
    r.lo = a.min;
    r.hi = a.max;
    return;
  }
  if (!r.ok()) {
    r.lo = a.log ? 1 : 0;
    r.hi = a.log ? 10 : 1;
    return;
  }
  if (a.log) {
    r.lo = std::pow(10.0, std::floor(std::log10(r.lo) + 1e-9));
    r.hi = std::pow(10.0, std::ceil(std::log10(r.hi) - 1e-9));
    if (r.hi <= r.lo) r.hi = r.lo * 10;
    return;
  }
  if (r.hi - r.lo <= 1e-12 * std::max(1.0, std::fabs(r.hi))) {
    const double d = std::fabs(r.lo) > 0 ? 0.1 * std::fabs(r.lo) : 1.0;
    r.lo -= d;
    r.hi += d;
  }
  (void)equal_aspect;
  const double pad = a.pad * (r.hi - r.lo);
  r.lo -= pad;
  r.hi += pad;
}

void text(std::string &s, double x, double y, const std::string &t, const char *anchor,
          const char *extra = "")
{
  s += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" text-anchor=\"" + anchor + "\"" + extra +
       ">" + escape(t) + "</text>\n";
}

void marker(std::string &s, char m, double x, double y, double r, const std::string &color)
{
  const std::string X = px(x), Y = px(y);
  switch (m) {
    case 'o':
      s += "<circle cx=\"" + X + "\" cy=\"" + Y + "\" r=\"" + px(r) + "\" fill=\"" + color +
           "\"/>";
      break;
    case 's':
      s += "<rect x=\"" + px(x - r) + "\" y=\"" + px(y - r) + "\" width=\"" + px(2 * r) +
           "\" height=\"" + px(2 * r) + "\" fill=\"" + color + "\"/>";
      break;
    case '^':
      s += "<polygon points=\"" + px(x) + "," + px(y - r) + " " + px(x - r) + "," +
           px(y + 0.8 * r) + " " + px(x + r) + "," + px(y + 0.8 * r) + "\" fill=\"" + color +
           "\"/>";
      break;
    case '+':
      s += "<path d=\"M" + px(x - r) + " " + Y + "H" + px(x + r) + "M" + X + " " + px(y - r) +
           "V" + px(y + r) + "\" stroke=\"" + color + "\" stroke-width=\"1.5\"/>";
      break;
    case 'x':
      s += "<path d=\"M" + px(x - r) + " " + px(y - r) + "L" + px(x + r) + " " + px(y + r) +
           "M" + px(x - r) + " " + px(y + r) + "L" + px(x + r) + " " + px(y - r) +
           "\" stroke=\"" + color + "\" stroke-width=\"1.5\"/>";
      break;
    default: return;
  }
  s += "\n";
}

bool usable(double x, double y, const scale &sx, const scale &sy)
{
  return std::isfinite(x) && std::isfinite(y) && (!sx.log || x > 0) && (!sy.log || y > 0);
}

void render_panel(std::string &s, const panel &p, double cx, double cy, double cw, double ch,
                  int id)
{
  const double ml = 78, mr = 18, mt = p.title.empty() ? 14 : 30, mb = 46;
  double x0 = cx + ml, y0 = cy + mt, w = cw - ml - mr, h = ch - mt - mb;
  if (w < 20) w = 20;
  if (h < 20) h = 20;

  range rx, ry;
  bool any = false;
  for (const series &l : p.lines)
    for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) {
      if (!std::isfinite(l.x[i]) || !std::isfinite(l.y[i])) continue;
      if ((p.x.log && !(l.x[i] > 0)) || (p.y.log && !(l.y[i] > 0))) continue;
      rx.add(l.x[i], p.x.log);
      ry.add(l.y[i], p.y.log);
      any = true;
    }
  for (const band &b : p.bands)
    for (std::size_t i = 0; i < b.x.size() && i < b.lo.size() && i < b.hi.size(); ++i) {
      if (!std::isfinite(b.x[i]) || !std::isfinite(b.lo[i]) || !std::isfinite(b.hi[i])) continue;
      rx.add(b.x[i], p.x.log);
      ry.add(b.lo[i], p.y.log);
      ry.add(b.hi[i], p.y.log);
      any = true;
    }
  for (const ellipse &e : p.ellipses) {
    // the bounding box of the rotated ellipse
    const double c = std::cos(e.angle_rad), sn = std::sin(e.angle_rad);
    const double hx = std::sqrt(e.a * e.a * c * c + e.b * e.b * sn * sn);
    const double hy = std::sqrt(e.a * e.a * sn * sn + e.b * e.b * c * c);
    if (!std::isfinite(e.cx) || !std::isfinite(e.cy) || !std::isfinite(hx + hy)) continue;
    rx.add(e.cx - hx, p.x.log);
    rx.add(e.cx + hx, p.x.log);
    ry.add(e.cy - hy, p.y.log);
    ry.add(e.cy + hy, p.y.log);
    any = true;
  }
  finish_range(rx, p.x, p.equal_aspect);
  finish_range(ry, p.y, p.equal_aspect);
  if (p.equal_aspect && !p.x.log && !p.y.log) {
    // the same metres per pixel on both axes: widen the axis that has room
    const double ux = (rx.hi - rx.lo) / w, uy = (ry.hi - ry.lo) / h;
    const double u = std::max(ux, uy);
    const double mxc = 0.5 * (rx.lo + rx.hi), myc = 0.5 * (ry.lo + ry.hi);
    rx.lo = mxc - 0.5 * u * w;
    rx.hi = mxc + 0.5 * u * w;
    ry.lo = myc - 0.5 * u * h;
    ry.hi = myc + 0.5 * u * h;
  }
  scale sx, sy;
  sx.d0 = rx.lo;
  sx.d1 = rx.hi;
  sx.log = p.x.log;
  sx.p0 = p.x.reversed ? x0 + w : x0;
  sx.p1 = p.x.reversed ? x0 : x0 + w;
  sy.d0 = ry.lo;
  sy.d1 = ry.hi;
  sy.log = p.y.log;
  sy.p0 = p.y.reversed ? y0 : y0 + h;
  sy.p1 = p.y.reversed ? y0 + h : y0;

  const std::string clip = "clip" + std::to_string(id);
  s += "<g class=\"panel\">\n";
  s += "<clipPath id=\"" + clip + "\"><rect x=\"" + px(x0) + "\" y=\"" + px(y0) + "\" width=\"" +
       px(w) + "\" height=\"" + px(h) + "\"/></clipPath>\n";
  s += "<rect x=\"" + px(x0) + "\" y=\"" + px(y0) + "\" width=\"" + px(w) + "\" height=\"" +
       px(h) + "\" fill=\"white\" stroke=\"none\"/>\n";

  // grid and ticks
  auto ticks = [&](const axis &a, const scale &sc, bool is_x) {
    std::vector<double> t;
    std::vector<bool> major;
    double step = 0;
    if (a.log) {
      t = log_ticks(sc.d0, sc.d1, major);
    } else {
      const int target = is_x ? std::max(2, static_cast<int>(w / 90)) : std::max(2, static_cast<int>(h / 55));
      if (a.tick_step > 0) {
        step = a.tick_step;
        for (double k = std::ceil(sc.d0 / step - 1e-9); k * step <= sc.d1 * (1 + 1e-12) + 1e-12; k += 1)
          t.push_back(k * step == 0 ? 0.0 : k * step);
      } else {
        // at least three labelled ticks: a finer step when the span falls
        // just short of the nice step's multiples
        int tg = target;
        t = nice_ticks(sc.d0, sc.d1, tg, step);
        while (t.size() < 3 && tg < 64) {
          tg *= 2;
          t = nice_ticks(sc.d0, sc.d1, tg, step);
        }
      }
      major.assign(t.size(), true);
    }
    if (a.log) {
      // minor grid: 3, 4, 6, 7, 8, 9 x 10^k (unlabelled)
      const int k0 = static_cast<int>(std::floor(std::log10(sc.d0)));
      const int k1 = static_cast<int>(std::ceil(std::log10(sc.d1)));
      for (int k = k0; k <= k1; ++k)
        for (int m = 2; m <= 9; ++m) {
          const double v = m * std::pow(10.0, k);
          if (v <= sc.d0 || v >= sc.d1) continue;
          const double q = sc(v);
          if (is_x)
            s += "<line x1=\"" + px(q) + "\" y1=\"" + px(y0) + "\" x2=\"" + px(q) + "\" y2=\"" +
                 px(y0 + h) + "\" stroke=\"#eeeeee\"/>\n";
          else
            s += "<line x1=\"" + px(x0) + "\" y1=\"" + px(q) + "\" x2=\"" + px(x0 + w) +
                 "\" y2=\"" + px(q) + "\" stroke=\"#eeeeee\"/>\n";
        }
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double q = sc(t[i]);
      const std::string lab = a.log ? log_tick_label(t[i]) : tick_label(t[i], step);
      const char *grid = major[i] ? "#cccccc" : "#e4e4e4";
      if (is_x) {
        s += "<line x1=\"" + px(q) + "\" y1=\"" + px(y0) + "\" x2=\"" + px(q) + "\" y2=\"" +
             px(y0 + h) + "\" stroke=\"" + grid + "\"/>\n";
        s += "<line x1=\"" + px(q) + "\" y1=\"" + px(y0 + h) + "\" x2=\"" + px(q) + "\" y2=\"" +
             px(y0 + h + 5) + "\" stroke=\"black\"/>\n";
        text(s, q, y0 + h + 18, lab, "middle");
      } else {
        s += "<line x1=\"" + px(x0) + "\" y1=\"" + px(q) + "\" x2=\"" + px(x0 + w) + "\" y2=\"" +
             px(q) + "\" stroke=\"" + grid + "\"/>\n";
        s += "<line x1=\"" + px(x0 - 5) + "\" y1=\"" + px(q) + "\" x2=\"" + px(x0) + "\" y2=\"" +
             px(q) + "\" stroke=\"black\"/>\n";
        text(s, x0 - 8, q + 4, lab, "end");
      }
    }
  };
  ticks(p.x, sx, true);
  ticks(p.y, sy, false);
  if (p.zero_line && !p.y.log && sy.d0 < 0 && sy.d1 > 0)
    s += "<line x1=\"" + px(x0) + "\" y1=\"" + px(sy(0)) + "\" x2=\"" + px(x0 + w) + "\" y2=\"" +
         px(sy(0)) + "\" stroke=\"#666666\" stroke-width=\"1\"/>\n";

  // data, clipped to the plot area
  s += "<g clip-path=\"url(#" + clip + ")\">\n";
  for (const band &b : p.bands) {
    // one polygon per run of finite points: hi forward, lo back
    std::size_t n = std::min(b.x.size(), std::min(b.lo.size(), b.hi.size()));
    std::size_t i = 0;
    while (i < n) {
      while (i < n && !(usable(b.x[i], b.lo[i], sx, sy) && usable(b.x[i], b.hi[i], sx, sy))) ++i;
      std::size_t j = i;
      while (j < n && usable(b.x[j], b.lo[j], sx, sy) && usable(b.x[j], b.hi[j], sx, sy)) ++j;
      if (j > i + 1) {
        std::string pts;
        for (std::size_t k = i; k < j; ++k) pts += px(sx(b.x[k])) + "," + px(sy(b.hi[k])) + " ";
        for (std::size_t k = j; k-- > i;) pts += px(sx(b.x[k])) + "," + px(sy(b.lo[k])) + " ";
        s += "<polygon points=\"" + pts + "\" fill=\"" + b.color + "\" fill-opacity=\"" +
             fmt("%.3g", b.opacity) + "\" stroke=\"none\"/>\n";
      }
      i = j;
    }
  }
  for (const ellipse &e : p.ellipses) {
    if (!std::isfinite(e.cx + e.cy + e.a + e.b + e.angle_rad)) continue;
    std::string pts;
    const double c = std::cos(e.angle_rad), sn = std::sin(e.angle_rad);
    const int N = 48;
    for (int k = 0; k < N; ++k) {
      const double t = 2 * 3.14159265358979323846 * k / N;
      const double u = e.a * std::cos(t), v = e.b * std::sin(t);
      const double xd = e.cx + c * u - sn * v, yd = e.cy + sn * u + c * v;
      if (!usable(xd, yd, sx, sy)) continue;
      pts += px(sx(xd)) + "," + px(sy(yd)) + " ";
    }
    s += "<polygon points=\"" + pts + "\" fill=\"" + e.color + "\" fill-opacity=\"0.12\" stroke=\"" +
         e.color + "\" stroke-width=\"1\"/>\n";
  }
  for (const series &l : p.lines) {
    const std::size_t n = std::min(l.x.size(), l.y.size());
    if (l.st.width > 0) {
      std::string pts;
      double lx = HUGE_VAL, ly = HUGE_VAL;
      auto flush = [&] {
        if (pts.find(' ') != pts.rfind(' ')) {  // at least two points
          s += "<polyline fill=\"none\" stroke=\"" + l.st.color + "\" stroke-width=\"" +
               fmt("%.3g", l.st.width) + "\" stroke-linejoin=\"round\"";
          if (!l.st.dash.empty()) s += " stroke-dasharray=\"" + escape(l.st.dash) + "\"";
          s += " points=\"" + pts + "\"/>\n";
        }
        pts.clear();
        lx = ly = HUGE_VAL;
      };
      for (std::size_t i = 0; i < n; ++i) {
        if (!usable(l.x[i], l.y[i], sx, sy)) {
          flush();
          continue;
        }
        const double qx = sx(l.x[i]), qy = sy(l.y[i]);
        // thin points closer than 0.3 px to the last one kept (not the last)
        if (i + 1 < n && std::fabs(qx - lx) < 0.3 && std::fabs(qy - ly) < 0.3) continue;
        pts += px(qx) + "," + px(qy) + " ";
        lx = qx;
        ly = qy;
      }
      flush();
    }
    if (l.st.marker)
      for (std::size_t i = 0; i < n; ++i)
        if (usable(l.x[i], l.y[i], sx, sy))
          marker(s, l.st.marker, sx(l.x[i]), sy(l.y[i]), l.st.marker_size, l.st.color);
  }
  s += "</g>\n";
  s += "<rect x=\"" + px(x0) + "\" y=\"" + px(y0) + "\" width=\"" + px(w) + "\" height=\"" +
       px(h) + "\" fill=\"none\" stroke=\"black\"/>\n";
  if (!any) text(s, x0 + w / 2, y0 + h / 2, "no data", "middle", " fill=\"#888888\"");

  // labels
  if (!p.title.empty()) text(s, x0 + w / 2, cy + 20, p.title, "middle", " font-size=\"14\"");
  text(s, x0 + w / 2, y0 + h + 38, p.x.label, "middle");
  const double ly = y0 + h / 2, lxp = cx + 16;
  text(s, lxp, ly, p.y.label, "middle",
       (" transform=\"rotate(-90 " + px(lxp) + " " + px(ly) + ")\"").c_str());
  if (!p.note.empty())
    text(s, x0 + 6, y0 + h - 6, p.note, "start", " font-size=\"11\" fill=\"#444444\"");

  // legend, top right inside the plot area
  struct entry {
    std::string label;
    int kind;  // 0 line, 1 band, 2 ellipse
    const series *l;
    std::string color;
  };
  std::vector<entry> ents;
  for (const series &l : p.lines)
    if (!l.label.empty()) ents.push_back({l.label, 0, &l, l.st.color});
  for (const band &b : p.bands)
    if (!b.label.empty()) ents.push_back({b.label, 1, nullptr, b.color});
  if (!p.ellipse_label.empty() && !p.ellipses.empty())
    ents.push_back({p.ellipse_label, 2, nullptr, p.ellipses.front().color});
  if (!ents.empty() && p.legend) {
    std::size_t maxc = 0;
    for (const entry &e : ents) maxc = std::max(maxc, e.label.size());
    const double lw = 46 + 7.2 * static_cast<double>(maxc), lh = 8 + 17.0 * ents.size();
    // the corner whose box covers the fewest data points: top right, top
    // left, bottom right, bottom left
    double best_x = x0 + w - lw - 6, best_y = y0 + 6;
    long best = -1;
    for (int c = 0; c < 4; ++c) {
      const double bx = (c % 2 == 0) ? x0 + w - lw - 6 : x0 + 6;
      const double by = (c < 2) ? y0 + 6 : y0 + h - lh - 6;
      long cnt = 0;
      auto in_box = [&](double x, double y) {
        if (!usable(x, y, sx, sy)) return;
        const double qx = sx(x), qy = sy(y);
        if (qx >= bx - 4 && qx <= bx + lw + 4 && qy >= by - 4 && qy <= by + lh + 4) ++cnt;
      };
      for (const series &l : p.lines)
        for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i) in_box(l.x[i], l.y[i]);
      for (const band &b : p.bands)
        for (std::size_t i = 0; i < b.x.size() && i < b.lo.size() && i < b.hi.size(); ++i) {
          in_box(b.x[i], b.lo[i]);
          in_box(b.x[i], b.hi[i]);
        }
      for (const ellipse &e : p.ellipses) in_box(e.cx, e.cy);
      if (best < 0 || cnt < best) {
        best = cnt;
        best_x = bx;
        best_y = by;
      }
    }
    const double lx0 = best_x, ly0 = best_y;
    s += "<g class=\"legend\">\n<rect x=\"" + px(lx0) + "\" y=\"" + px(ly0) + "\" width=\"" +
         px(lw) + "\" height=\"" + px(lh) +
         "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999999\"/>\n";
    for (std::size_t k = 0; k < ents.size(); ++k) {
      const double yy = ly0 + 14 + 17.0 * k;
      const entry &e = ents[k];
      if (e.kind == 0) {
        if (e.l->st.width > 0) {
          s += "<line x1=\"" + px(lx0 + 6) + "\" y1=\"" + px(yy - 4) + "\" x2=\"" + px(lx0 + 30) +
               "\" y2=\"" + px(yy - 4) + "\" stroke=\"" + e.color + "\" stroke-width=\"" +
               fmt("%.3g", e.l->st.width) + "\"";
          if (!e.l->st.dash.empty()) s += " stroke-dasharray=\"" + escape(e.l->st.dash) + "\"";
          s += "/>\n";
        }
        if (e.l->st.marker) marker(s, e.l->st.marker, lx0 + 18, yy - 4, e.l->st.marker_size, e.color);
      } else if (e.kind == 1) {
        s += "<rect x=\"" + px(lx0 + 6) + "\" y=\"" + px(yy - 10) + "\" width=\"24\" height=\"11\" fill=\"" +
             e.color + "\" fill-opacity=\"0.3\"/>\n";
      } else {
        s += "<ellipse cx=\"" + px(lx0 + 18) + "\" cy=\"" + px(yy - 4) + "\" rx=\"11\" ry=\"5\" fill=\"" +
             e.color + "\" fill-opacity=\"0.12\" stroke=\"" + e.color + "\"/>\n";
      }
      text(s, lx0 + 36, yy, e.label, "start");
    }
    s += "</g>\n";
  }
  s += "</g>\n";
}

}  // namespace

std::string figure::render() const
{
  std::string s;
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt("%.0f", width) + "\" height=\"" +
       fmt("%.0f", height) + "\" viewBox=\"0 0 " + fmt("%.0f", width) + " " + fmt("%.0f", height) +
       "\" font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\" font-size=\"12\">\n";
  if (!title.empty()) s += "<title>" + escape(title) + "</title>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const double top = title.empty() ? 0 : 34;
  if (!title.empty()) text(s, width / 2, 23, title, "middle", " font-size=\"16\"");
  const int nc = std::max(1, cols);
  const int nr = static_cast<int>((panels.size() + static_cast<std::size_t>(nc) - 1) / static_cast<std::size_t>(nc));
  const double cw = width / nc, ch = nr > 0 ? (height - top) / nr : 0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int r = static_cast<int>(i) / nc, c = static_cast<int>(i) % nc;
    render_panel(s, panels[i], c * cw, top + r * ch, cw, ch, static_cast<int>(i));
  }
  s += "</svg>\n";
  return s;
}

}  // namespace svg
}  // namespace bn
