// test_svg: the SVG plotting library (cli/svg.h) against values worked out by
// hand: nice linear ticks (1-2-5 steps), decade ticks, tick labels, XML
// escaping, and the geometry of the rendered document (an equal-aspect
// panel draws a circle of radius r with the same pixel radius on both axes;
// a reversed axis puts larger values lower).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "check.h"
#include "svg.h"

namespace {

bool same(const std::vector<double> &a, const std::vector<double> &b)
{
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::fabs(a[i] - b[i]) > 1e-12 * (1 + std::fabs(b[i]))) return false;
  return true;
}

void check_str(const char *label, const std::string &got, const std::string &want)
{
  const bool ok = got == want;
  if (!ok) std::printf("  got '%s' want '%s'\n", got.c_str(), want.c_str());
  check_true(label, ok);
}

// the numbers of a polygon's points="..." attribute after position `from`
std::vector<double> polygon_points(const std::string &doc, std::size_t from)
{
  std::vector<double> v;
  std::size_t p = doc.find("points=\"", from);
  if (p == std::string::npos) return v;
  p += 8;
  const std::size_t e = doc.find('"', p);
  std::string s = doc.substr(p, e - p);
  for (char &c : s)
    if (c == ',') c = ' ';
  const char *q = s.c_str();
  char *end;
  for (;;) {
    double d = std::strtod(q, &end);
    if (end == q) break;
    v.push_back(d);
    q = end;
  }
  return v;
}

}  // namespace

int main()
{
  using namespace bn::svg;
  double step;
  // [0, 1] in about 5 intervals: step 0.2, ticks 0, 0.2, ..., 1
  check_true("ticks [0,1]/5", same(nice_ticks(0, 1, 5, step), {0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  check_near("step [0,1]/5", step, 0.2, 0, 1e-15);
  // [-3.7, 12.2] in about 4: raw 3.975 -> 5; ticks 0, 5, 10
  check_true("ticks [-3.7,12.2]/4", same(nice_ticks(-3.7, 12.2, 4, step), {0, 5, 10}));
  check_near("step [-3.7,12.2]/4", step, 5, 0, 0);
  // [1500, 1501] in about 5: raw 0.2 -> 0.2; 1500.0 .. 1501.0
  check_true("ticks [1500,1501]/5",
             same(nice_ticks(1500, 1501, 5, step), {1500, 1500.2, 1500.4, 1500.6, 1500.8, 1501}));
  // [-0.07, 0.03] in about 5: raw 0.02 -> 0.02; -0.06 .. 0.02, zero exactly 0
  std::vector<double> t = nice_ticks(-0.07, 0.03, 5, step);
  check_true("ticks [-0.07,0.03]/5", same(t, {-0.06, -0.04, -0.02, 0, 0.02}));
  check_true("zero tick is +0", t.size() == 5 && t[3] == 0.0 && !std::signbit(t[3]));
  double lo = -3.7, hi = 12.2;
  nice_range(lo, hi, 4);
  check_near("nice_range lo", lo, -5, 0, 0);
  check_near("nice_range hi", hi, 15, 0, 0);

  std::vector<bool> major;
  check_true("log ticks [1,1000]", same(log_ticks(1, 1000, major), {1, 10, 100, 1000}));
  check_true("log ticks [0.1,10] with 2, 5",
             same(log_ticks(0.1, 10, major), {0.1, 0.2, 0.5, 1, 2, 5, 10}));
  check_true("log majors", major.size() == 7 && major[0] && !major[1] && !major[2] && major[3]);
  check_true("log ticks [3e-3, 2e4]", same(log_ticks(3e-3, 2e4, major), {1e-2, 1e-1, 1, 10, 100, 1e3, 1e4}));

  check_str("label 0.25", tick_label(0.25, 0.05), "0.25");
  check_str("label 1500", tick_label(1500, 500), "1500");
  check_str("label -0.002", tick_label(-0.002, 0.001), "-0.002");
  check_str("label 1500.2", tick_label(1500.2, 0.2), "1500.2");
  check_str("label 0", tick_label(0, 0.2), "0");
  check_str("log label 0.01", log_tick_label(0.01), "0.01");
  check_str("log label 1e5", log_tick_label(1e5), "1e5");
  check_str("log label 1e-6", log_tick_label(1e-6), "1e-6");
  check_str("log label 20", log_tick_label(20), "20");

  check_str("escape", escape("a<b & \"c\" 'd'>\x01"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");

  // an equal-aspect panel on a wide figure: a circle of radius 1 about (0, 0)
  // with data spanning 10 x 2 must come out round in pixels
  figure f;
  f.width = 800;
  f.height = 400;
  panel p;
  p.equal_aspect = true;
  p.x.label = "east (m) <&>";
  p.y.label = "north (m)";
  series s;
  s.label = "track";
  s.x = {-5, 5};
  s.y = {-1, 1};
  p.lines.push_back(s);
  ellipse e;
  e.a = e.b = 1;
  p.ellipses.push_back(e);
  f.panels.push_back(p);
  const std::string doc = f.render();
  check_true("document ends with </svg>", doc.size() > 100 && doc.rfind("</svg>\n") == doc.size() - 7);
  check_true("label escaped", doc.find("east (m) &lt;&amp;&gt;") != std::string::npos);
  check_true("no raw label", doc.find("east (m) <&>") == std::string::npos);
  // the ellipse is the first polygon with fill-opacity 0.12
  const std::size_t ep = doc.find("fill-opacity=\"0.12\"");
  std::size_t start = doc.rfind("<polygon", ep);
  std::vector<double> pts = polygon_points(doc, start);
  check_true("ellipse polygon has 48 points", pts.size() == 96);
  if (pts.size() == 96) {
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    for (std::size_t i = 0; i < pts.size(); i += 2) {
      xmin = std::fmin(xmin, pts[i]);
      xmax = std::fmax(xmax, pts[i]);
      ymin = std::fmin(ymin, pts[i + 1]);
      ymax = std::fmax(ymax, pts[i + 1]);
    }
    // pixel coordinates are written with 2 decimals: 0.01 px each end
    check_near("equal aspect: pixel width = height", xmax - xmin, ymax - ymin, 0.03, 0);
    check_true("circle is not degenerate", xmax - xmin > 10);
  }

  // a reversed y axis (TVD down): the point with larger y is drawn lower
  figure g;
  panel q;
  q.y.reversed = true;
  series d;
  d.x = {0, 1};
  d.y = {0, 100};
  d.st.width = 0;
  d.st.marker = 'o';
  q.lines.push_back(d);
  g.panels.push_back(q);
  const std::string gd = g.render();
  std::size_t c1 = gd.find("<circle cx=\""), c2 = gd.find("<circle cx=\"", c1 + 1);
  check_true("two markers", c1 != std::string::npos && c2 != std::string::npos);
  if (c1 != std::string::npos && c2 != std::string::npos) {
    const double y1 = std::strtod(gd.c_str() + gd.find("cy=\"", c1) + 4, nullptr);
    const double y2 = std::strtod(gd.c_str() + gd.find("cy=\"", c2) + 4, nullptr);
    check_true("reversed axis: y = 100 below y = 0", y2 > y1 + 100);
  }
  // non-finite data are skipped, never written
  figure h;
  panel r;
  series n;
  n.x = {0, 1, 2, 3};
  n.y = {1, NAN, INFINITY, 2};
  r.lines.push_back(n);
  h.panels.push_back(r);
  const std::string hd = h.render();
  check_true("no nan/inf in the document",
             hd.find("nan") == std::string::npos && hd.find("inf") == std::string::npos);
  // an empty panel says so
  figure k;
  k.panels.push_back(panel());
  check_true("empty panel: 'no data'", k.render().find(">no data<") != std::string::npos);
  return check_failures();
}
