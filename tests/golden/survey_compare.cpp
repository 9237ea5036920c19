// survey_compare: the judge of the survey golden tests (tests/golden/survey.cmake).
//
//   survey_compare EXPECTED ACTUAL [--subset] [COL=TOL ...]
//       Same header in both; the rows are matched by the first column (MD);
//       every row of EXPECTED must be in ACTUAL (or, with --subset, every
//       row of ACTUAL must be in EXPECTED) and agree within the column's
//       absolute tolerance (default 0: the values as read must be equal).
//   survey_compare --published PLAN LISTING TOL [--ft]
//       The listing's tvd_m (tvd_ft) against the plan's published tvd_m
//       (tvd_ft) at the same md_m (md_ft), within TOL.
//   survey_compare --vs LISTING AZ_DEG
//       vs = north cos(AZ) + east sin(AZ) on every row, within 1.5e-4 (the
//       4-decimal rounding of the three columns: 5e-5 (1 + |cos| + |sin|)).
// Prints the largest difference per column; exits 0 when all agree, 1 on a
// difference ("file:line: ..." per failure), 2 on bad usage or input.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "table_io.h"

namespace {

bool load(const std::string &p, bn::table &t)
{
  std::string err;
  if (!bn::read_table(p, t, err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return false;
  }
  return true;
}

// row index of MD value md in t (exact match of the parsed numbers, or
// within 1e-9 relative for MD converted between units), -1 when absent
long find_md(const bn::table &t, int col, double md)
{
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    if (std::fabs(t.rows[k][static_cast<std::size_t>(col)] - md) <= 1e-9 * std::fmax(1.0, std::fabs(md)))
      return static_cast<long>(k);
  return -1;
}

int compare(int argc, char **argv)
{
  bn::table e, a;
  if (!load(argv[1], e) || !load(argv[2], a)) return 2;
  bool subset = false;
  std::map<std::string, double> tol;
  for (int i = 3; i < argc; ++i) {
    std::string s = argv[i];
    if (s == "--subset") {
      subset = true;
      continue;
    }
    auto eq = s.find('=');
    double v;
    if (eq == std::string::npos || !bn::parse_double(s.data() + eq + 1, s.data() + s.size(), v)) {
      std::fprintf(stderr, "survey_compare: bad tolerance '%s' (want COL=TOL)\n", s.c_str());
      return 2;
    }
    tol[s.substr(0, eq)] = v;
  }
  if (e.cols != a.cols) {
    std::fprintf(stderr, "%s: header differs from %s\n", argv[2], argv[1]);
    return 1;
  }
  const bn::table &from = subset ? a : e, &in = subset ? e : a;
  int fails = 0;
  std::vector<double> maxd(e.cols.size(), 0.0);
  for (std::size_t k = 0; k < from.rows.size(); ++k) {
    long j = find_md(in, 0, from.rows[k][0]);
    if (j < 0) {
      std::fprintf(stderr, "%s:%ld: MD %.4f not found in %s\n", from.path.c_str(), from.line_no[k],
                   from.rows[k][0], in.path.c_str());
      ++fails;
      continue;
    }
    const auto &re = subset ? in.rows[static_cast<std::size_t>(j)] : from.rows[k];
    const auto &ra = subset ? from.rows[k] : in.rows[static_cast<std::size_t>(j)];
    long line = subset ? from.line_no[k] : in.line_no[static_cast<std::size_t>(j)];
    for (std::size_t c = 0; c < e.cols.size(); ++c) {
      double d = std::fabs(ra[c] - re[c]);
      double t = tol.count(e.cols[c]) ? tol[e.cols[c]] : 0.0;
      maxd[c] = std::fmax(maxd[c], d);
      if (!(d <= t)) {
        std::fprintf(stderr, "%s:%ld: %s got %.10g want %.10g (diff %.3g, tol %.3g)\n", a.path.c_str(),
                     line, e.cols[c].c_str(), ra[c], re[c], d, t);
        ++fails;
      }
    }
  }
  if (!subset && a.rows.size() != e.rows.size()) {
    std::fprintf(stderr, "%s: %zu rows, %s has %zu\n", a.path.c_str(), a.rows.size(), e.path.c_str(),
                 e.rows.size());
    ++fails;
  }
  for (std::size_t c = 0; c < e.cols.size(); ++c)
    std::printf("%-14s max diff %.3g (tol %.3g)\n", e.cols[c].c_str(), maxd[c],
                tol.count(e.cols[c]) ? tol[e.cols[c]] : 0.0);
  std::printf("%zu rows compared, %d differences\n", from.rows.size(), fails);
  return fails ? 1 : 0;
}

int published(int argc, char **argv)
{
  bn::table p, l;
  double tol;
  if (argc < 5 || !bn::parse_double(argv[4], argv[4] + std::strlen(argv[4]), tol)) {
    std::fprintf(stderr, "survey_compare --published PLAN LISTING TOL [--ft]\n");
    return 2;
  }
  bool ft = argc > 5 && !std::strcmp(argv[5], "--ft");
  if (!load(argv[2], p) || !load(argv[3], l)) return 2;
  const char *md = ft ? "md_ft" : "md_m", *tvd = ft ? "tvd_ft" : "tvd_m";
  int pm = p.col(md), pt = p.col(tvd), lm = l.col(md), lt = l.col(tvd);
  if (pm < 0 || pt < 0 || lm < 0 || lt < 0) {
    std::fprintf(stderr, "survey_compare: %s and %s need %s and %s\n", argv[2], argv[3], md, tvd);
    return 2;
  }
  int fails = 0;
  double maxd = 0.0, at = 0.0;
  for (std::size_t k = 0; k < p.rows.size(); ++k) {
    long j = find_md(l, lm, p.rows[k][static_cast<std::size_t>(pm)]);
    if (j < 0) {
      std::fprintf(stderr, "%s:%ld: MD %g not in the listing\n", argv[2], p.line_no[k],
                   p.rows[k][static_cast<std::size_t>(pm)]);
      ++fails;
      continue;
    }
    double d = std::fabs(l.rows[static_cast<std::size_t>(j)][static_cast<std::size_t>(lt)] -
                         p.rows[k][static_cast<std::size_t>(pt)]);
    if (d > maxd) {
      maxd = d;
      at = p.rows[k][static_cast<std::size_t>(pm)];
    }
    if (!(d <= tol)) {
      std::fprintf(stderr, "%s:%ld: %s %.4f, published %.4f (diff %.4f, tol %g)\n", argv[3],
                   l.line_no[static_cast<std::size_t>(j)], tvd,
                   l.rows[static_cast<std::size_t>(j)][static_cast<std::size_t>(lt)],
                   p.rows[k][static_cast<std::size_t>(pt)], d, tol);
      ++fails;
    }
  }
  std::printf("%zu stations, max |%s - published| %.5f at %s %g (tol %g), %d failures\n", p.rows.size(),
              tvd, maxd, md, at, tol, fails);
  return fails ? 1 : 0;
}

int vs(int argc, char **argv)
{
  bn::table l;
  double az;
  if (argc < 4 || !bn::parse_double(argv[3], argv[3] + std::strlen(argv[3]), az)) {
    std::fprintf(stderr, "survey_compare --vs LISTING AZ_DEG\n");
    return 2;
  }
  if (!load(argv[2], l)) return 2;
  int n = l.col("north_m"), e = l.col("east_m"), v = l.col("vs_m");
  if (n < 0 || e < 0 || v < 0) {
    std::fprintf(stderr, "survey_compare: %s needs north_m, east_m, vs_m\n", argv[2]);
    return 2;
  }
  const double r = az * 3.14159265358979323846 / 180.0;
  int fails = 0;
  double maxd = 0.0;
  for (std::size_t k = 0; k < l.rows.size(); ++k) {
    const auto &row = l.rows[k];
    double want = row[static_cast<std::size_t>(n)] * std::cos(r) + row[static_cast<std::size_t>(e)] * std::sin(r);
    double d = std::fabs(row[static_cast<std::size_t>(v)] - want);
    maxd = std::fmax(maxd, d);
    if (!(d <= 1.5e-4)) {
      std::fprintf(stderr, "%s:%ld: vs_m %.4f, want %.4f\n", argv[2], l.line_no[k],
                   row[static_cast<std::size_t>(v)], want);
      ++fails;
    }
  }
  std::printf("%zu rows, max |vs - (N cos + E sin)| %.3g\n", l.rows.size(), maxd);
  return fails ? 1 : 0;
}

}  // namespace

int main(int argc, char **argv)
{
  if (argc >= 2 && !std::strcmp(argv[1], "--published")) return published(argc, argv);
  if (argc >= 2 && !std::strcmp(argv[1], "--vs")) return vs(argc, argv);
  if (argc < 3) {
    std::fprintf(stderr, "usage: survey_compare EXPECTED ACTUAL [--subset] [COL=TOL ...]\n"
                         "       survey_compare --published PLAN LISTING TOL [--ft]\n"
                         "       survey_compare --vs LISTING AZ_DEG\n");
    return 2;
  }
  return compare(argc, argv);
}
