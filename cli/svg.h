// svg.h: a small dependency-free SVG plotting library (docs/cli.md, "SVG
// conventions").  A figure is a grid of panels; a panel has two axes (linear
// or log10, each with a label that carries the unit), any number of series
// (polyline and/or markers), filled bands (1-sigma envelopes), ellipses given
// in data coordinates, a legend and a title.  Ticks are "nice" (1, 2, 5 x
// 10^k on linear axes; decades, with 2 and 5 between when few decades show,
// on log axes).  An equal-aspect panel (plan views) draws one metre the same
// length on both axes.  All text is XML-escaped; all numbers written are
// finite (non-finite data points break a line instead).
#ifndef BN_CLI_SVG_H
#define BN_CLI_SVG_H

#include <string>
#include <vector>

namespace bn {
namespace svg {

// '&', '<', '>', '"', '\'' escaped; control characters other than tab are
// dropped (they are not allowed in XML 1.0).
std::string escape(const std::string &s);

// Linear ticks covering [lo, hi] at a 1, 2 or 5 x 10^k step giving about
// `target` intervals; step is returned.  Ticks lie inside [lo, hi] (within
// 1e-9 of the span).  lo < hi required.
std::vector<double> nice_ticks(double lo, double hi, int target, double &step);
// A nice range: lo rounded down and hi up to multiples of the step.
void nice_range(double &lo, double &hi, int target);
// Log ticks in [lo, hi] (lo > 0): every decade, and 2, 5 x 10^k when the
// range spans fewer than three decades.  major[i] is true at decades.
std::vector<double> log_ticks(double lo, double hi, std::vector<bool> &major);
// Tick label: as few decimals as the step needs ("0.25", "1500", "-0.002");
// log ticks at decades as 10^k for |k| >= 4.
std::string tick_label(double v, double step);
std::string log_tick_label(double v);

struct axis {
  std::string label;        // with the unit, e.g. "east (m)"
  bool log = false;         // log10 scale (data must be > 0; others are skipped)
  bool reversed = false;    // values grow downward (y) or leftward (x): TVD
  bool have_range = false;  // use [min, max] instead of the data's extent
  double min = 0, max = 1;
  double pad = 0.04;        // fraction of the data's span added at both ends
  double tick_step = 0;     // > 0: ticks at multiples of this (e.g. 90 deg)
};

struct style {
  std::string color = "#1f77b4";
  double width = 1.5;       // line width (px); 0: no line
  std::string dash;         // SVG stroke-dasharray, e.g. "6,3"; empty: solid
  char marker = 0;          // 0 none, 'o' circle, 's' square, '+' plus, 'x' cross, '^' triangle
  double marker_size = 3.0; // radius (px)
};

struct series {
  std::string label;  // legend entry; empty: not in the legend
  std::vector<double> x, y;
  style st;
};

// A filled band between lo(x) and hi(x) (a 1-sigma envelope).
struct band {
  std::string label;
  std::vector<double> x, lo, hi;
  std::string color = "#1f77b4";
  double opacity = 0.2;
};

// An ellipse in data coordinates: centre, semi-axes a (along the direction
// angle_rad from the +x data axis toward +y) and b (perpendicular).  Drawn as
// a closed polygon in pixels, so it stays right under any axis scaling.
struct ellipse {
  double cx = 0, cy = 0, a = 0, b = 0, angle_rad = 0;
  std::string color = "#1f77b4";
};

struct panel {
  std::string title;
  axis x, y;
  bool equal_aspect = false;  // one data unit has the same length on x and y
  bool zero_line = false;     // a thin line at y = 0 (error plots)
  std::vector<series> lines;
  std::vector<band> bands;    // drawn below the lines
  std::vector<ellipse> ellipses;
  std::string ellipse_label;  // legend entry of the ellipses (empty: none)
  std::string note;           // small text in the lower left (e.g. "ellipses drawn 100 x 1-sigma")
  bool legend = true;         // false: no legend (another panel has the same one)
};

struct figure {
  double width = 900, height = 600;  // px
  std::string title;
  int cols = 1;                      // panels laid out row by row
  std::vector<panel> panels;
  // The SVG document.  Panels without any finite data show "no data".
  std::string render() const;
};

// The colours used for series k (a colour-blind-safe cycle, Okabe-Ito).
const char *palette(int k);

}  // namespace svg
}  // namespace bn
#endif
