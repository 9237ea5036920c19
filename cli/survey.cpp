// survey.cpp: `borenav survey --plan PLAN.csv [-o OUT.csv]`, the
// minimum-curvature survey listing of a plan given as stations
// (docs/formats.md, "Survey plan and survey listing"; equations in
// docs/survey.md).  The listing is computed in double whatever bn_real is
// (bn_survey_next_d); the CSV reading and writing is table_io's.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "borenav/bn_survey.h"
#include "commands.h"
#include "option_check.h"
#include "table_io.h"

namespace bn {
namespace {

const double D2R = 3.14159265358979323846 / 180.0;

const char *const survey_help =
    "usage: borenav survey --plan PLAN.csv [-o OUT.csv] [options]\n"
    "\n"
    "Minimum-curvature survey listing of a plan given as stations: TVD, north,\n"
    "east (true north), dogleg severity and vertical section at every station.\n"
    "\n"
    "options:\n"
    "  --plan PLAN.csv      the stations, CSV with a header; '-' reads stdin.  Columns\n"
    "                       are found by name: md_m (or md_ft with --plan-units ft),\n"
    "                       inc_deg (inclination, degrees, 0..180) and azi_deg\n"
    "                       (azimuth from true north, degrees, clockwise); other\n"
    "                       columns are ignored; '#' lines are comments.  MD must\n"
    "                       increase from row to row.\n"
    "  -o, --output OUT.csv the listing (default: stdout; '-' is stdout)\n"
    "  --tie-on MD,INC,AZI,TVD,N,E\n"
    "                       the tie-on station: measured depth, inclination (deg),\n"
    "                       azimuth (deg), TVD, north, east; lengths in --units.\n"
    "                       The listing starts there; plan stations with MD <= the\n"
    "                       tie-on MD are skipped (their count is reported on\n"
    "                       stderr).  Default: the first station, at TVD = N = E = 0.\n"
    "  --vs-azimuth DEG     azimuth of the vertical section plane (degrees from true\n"
    "                       north; default 0): vs = N cos(DEG) + E sin(DEG), from\n"
    "                       the reference point N = E = 0\n"
    "  --units m|ft         units of the listing's lengths and of --tie-on (default\n"
    "                       m).  In feet the columns are md_ft, tvd_ft, north_ft,\n"
    "                       east_ft, vs_ft and the dogleg severity is dls_deg100ft\n"
    "                       (deg per 100 ft) instead of dls_deg30m (deg per 30 m).\n"
    "  --plan-units m|ft    the plan's MD column: md_m (default) or md_ft\n"
    "  -h, --help           this text\n"
    "\n"
    "output columns (metres): md_m,inc_deg,azi_deg,tvd_m,north_m,east_m,dls_deg30m,vs_m\n"
    "  lengths with 4 decimals, angles with 6, dogleg severity with 4; the first row\n"
    "  is the tie-on (dls 0); each other row's dls is that of the course ending there.\n"
    "exit status: 0 success, 1 bad plan data, 2 bad usage, 3 I/O error.\n";


bool parse_units(const char *s, bool &feet)
{
  if (!std::strcmp(s, "m")) feet = false;
  else if (!std::strcmp(s, "ft")) feet = true;
  else return false;
  return true;
}

const char *status_reason(bn_status st)
{
  switch (st) {
    case BN_E_SINGULAR: return "the direction reverses (dogleg 180 deg) or changes over a zero-length course";
    case BN_E_ARG: return "measured depth decreases or inclination outside 0..180 deg";
    case BN_E_NANINF: return "not a finite number";
    default: return "minimum curvature failed";
  }
}

}  // namespace

int cmd_survey(int argc_in, char **argv_in)
{
  // --name=value as --name value (option_check.h)
  inline_args args(argc_in, argv_in, {"--help"});
  if (!args.ok()) return args.refuse("survey");
  const int argc = args.argc();
  char **argv = args.argv();
  std::string plan, out = "-";
  bool feet = false, plan_feet = false, have_tie = false;
  double tie[6] = {0, 0, 0, 0, 0, 0};
  double vs_az_deg = 0.0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto need = [&](const char *opt) -> const char * {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "borenav survey: %s needs a value (borenav survey --help)\n", opt);
        return nullptr;
      }
      return argv[++i];
    };
    if (a == "-h" || a == "--help") {
      std::fputs(survey_help, stdout);
      return EXIT_OK;
    } else if (a == "--plan") {
      const char *v = need("--plan");
      if (!v) return EXIT_USAGE;
      plan = v;
    } else if (a == "-o" || a == "--output") {
      const char *v = need("-o");
      if (!v) return EXIT_USAGE;
      out = v;
    } else if (a == "--tie-on") {
      const char *v = need("--tie-on");
      if (!v) return EXIT_USAGE;
      std::vector<double> vals;
      std::string reason;
      if (!parse_csv_numbers(v, std::strlen(v), -1, vals, reason) || vals.size() != 6) {
        if (reason.empty()) reason = std::to_string(vals.size()) + " values";
        std::fprintf(stderr, "borenav survey: --tie-on '%s': %s, want 6: MD,INC,AZI,TVD,N,E\n", v,
                     reason.c_str());
        return EXIT_USAGE;
      }
      for (int k = 0; k < 6; ++k) tie[k] = vals[static_cast<std::size_t>(k)];
      if (tie[1] < 0.0 || tie[1] > 180.0 || tie[2] < 0.0 || tie[2] >= 360.0) {
        std::fprintf(stderr, "borenav survey: --tie-on: inclination %g, azimuth %g: the valid "
                     "ranges are [0, 180] deg and [0, 360) deg\n", tie[1], tie[2]);
        return EXIT_USAGE;
      }
      have_tie = true;
    } else if (a == "--vs-azimuth") {
      const char *v = need("--vs-azimuth");
      if (!v) return EXIT_USAGE;
      std::string nerr;
      if (!number_in("--vs-azimuth", v, -360, false, 360, false, "deg", vs_az_deg, nerr)) {
        std::fprintf(stderr, "borenav survey: %s\n", nerr.c_str());
        return EXIT_USAGE;
      }
    } else if (a == "--units" || a == "--plan-units") {
      const char *v = need(a.c_str());
      if (!v) return EXIT_USAGE;
      if (!parse_units(v, a == "--units" ? feet : plan_feet)) {
        std::fprintf(stderr, "borenav survey: %s '%s': want m or ft\n", a.c_str(), v);
        return EXIT_USAGE;
      }
    } else {
      std::fprintf(stderr, "borenav survey: unknown option '%s' (borenav survey --help)\n", a.c_str());
      return EXIT_USAGE;
    }
  }
  if (plan.empty()) {
    std::fprintf(stderr, "borenav survey: --plan PLAN.csv is required (borenav survey --help)\n");
    return EXIT_USAGE;
  }

  // ---- read the plan ----
  if (plan != "-") {
    std::FILE *f = std::fopen(plan.c_str(), "rb");
    if (!f) {
      std::fprintf(stderr, "%s:0: cannot open: %s\n", plan.c_str(), std::strerror(errno));
      return EXIT_IO;
    }
    std::fclose(f);
  }
  table t;
  std::string err;
  if (!read_table(plan, t, err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return EXIT_DATA;
  }
  const char *md_name = plan_feet ? "md_ft" : "md_m";
  const int cm = t.col(md_name), ci = t.col("inc_deg"), ca = t.col("azi_deg");
  if (cm < 0 || ci < 0 || ca < 0) {
    std::string miss = cm < 0 ? md_name : ci < 0 ? "inc_deg" : "azi_deg";
    std::string hint;
    if (cm < 0 && t.col(plan_feet ? "md_m" : "md_ft") >= 0)
      hint = plan_feet ? " (it has md_m: drop --plan-units ft)" : " (it has md_ft: use --plan-units ft)";
    std::fprintf(stderr, "%s:%ld: no column '%s' in the header%s\n", plan.c_str(), t.header_line,
                 miss.c_str(), hint.c_str());
    return EXIT_DATA;
  }
  if (t.rows.empty()) {
    std::fprintf(stderr, "%s:%ld: no stations\n", plan.c_str(), t.header_line);
    return EXIT_DATA;
  }
  const double plan_scale = plan_feet ? BN_SURVEY_FT_M : 1.0;
  const double out_scale = feet ? BN_SURVEY_FT_M : 1.0;
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    double inc = t.rows[k][static_cast<std::size_t>(ci)];
    if (inc < 0.0 || inc > 180.0) {
      std::fprintf(stderr, "%s:%ld: inclination %g deg outside 0..180\n", plan.c_str(), t.line_no[k], inc);
      return EXIT_DATA;
    }
    if (k > 0 && !(t.rows[k][static_cast<std::size_t>(cm)] > t.rows[k - 1][static_cast<std::size_t>(cm)])) {
      std::fprintf(stderr, "%s:%ld: measured depth %g does not increase (previous station %g, line %ld)\n",
                   plan.c_str(), t.line_no[k], t.rows[k][static_cast<std::size_t>(cm)],
                   t.rows[k - 1][static_cast<std::size_t>(cm)], t.line_no[k - 1]);
      return EXIT_DATA;
    }
  }

  // ---- tie-on ----
  bn_survey_station_d cur;
  std::size_t first = 0;
  if (have_tie) {
    cur = {tie[0] * out_scale, tie[1] * D2R, tie[2] * D2R, tie[3] * out_scale, tie[4] * out_scale,
           tie[5] * out_scale};
    std::size_t skipped = 0;
    while (first < t.rows.size() && t.rows[first][static_cast<std::size_t>(cm)] * plan_scale <= cur.md_m) {
      ++first;
      ++skipped;
    }
    if (skipped)
      std::fprintf(stderr, "borenav survey: %zu plan station%s at or above the tie-on MD %g skipped\n",
                   skipped, skipped == 1 ? "" : "s", tie[0]);
  } else {
    const auto &r0 = t.rows[0];
    cur = {r0[static_cast<std::size_t>(cm)] * plan_scale, r0[static_cast<std::size_t>(ci)] * D2R,
           r0[static_cast<std::size_t>(ca)] * D2R, 0.0, 0.0, 0.0};
    first = 1;
  }

  // ---- the listing, computed whole before anything is written ----
  const double cva = std::cos(vs_az_deg * D2R), sva = std::sin(vs_az_deg * D2R);
  std::vector<std::vector<double>> rows;
  auto emit = [&](const bn_survey_station_d &s, double dls30, double dls100) {
    double azi = std::fmod(s.azi_rad / D2R, 360.0);
    if (azi < 0.0) azi += 360.0;
    rows.push_back({s.md_m / out_scale, s.inc_rad / D2R, azi, s.tvd_m / out_scale,
                    s.north_m / out_scale, s.east_m / out_scale, feet ? dls100 : dls30,
                    (s.north_m * cva + s.east_m * sva) / out_scale});
  };
  emit(cur, 0.0, 0.0);
  for (std::size_t k = first; k < t.rows.size(); ++k) {
    const auto &r = t.rows[k];
    bn_survey_station_d nx = {r[static_cast<std::size_t>(cm)] * plan_scale,
                              r[static_cast<std::size_t>(ci)] * D2R,
                              r[static_cast<std::size_t>(ca)] * D2R, 0, 0, 0};
    bn_survey_course_d c;
    bn_status st = bn_survey_next_d(&cur, &nx, &c);
    if (st != BN_OK) {
      std::fprintf(stderr, "%s:%ld: %s\n", plan.c_str(), t.line_no[k], status_reason(st));
      return EXIT_DATA;
    }
    emit(nx, c.dls_deg30m, c.dls_deg100ft);
    cur = nx;
  }

  std::FILE *fo = (out == "-") ? stdout : std::fopen(out.c_str(), "wb");
  if (!fo) {
    std::fprintf(stderr, "%s:0: cannot create: %s\n", out.c_str(), std::strerror(errno));
    return EXIT_IO;
  }
  const char *u = feet ? "ft" : "m";
  std::vector<column> cols = {{std::string("md_") + u, 4},    {"inc_deg", 6},
                              {"azi_deg", 6},                 {std::string("tvd_") + u, 4},
                              {std::string("north_") + u, 4}, {std::string("east_") + u, 4},
                              {feet ? "dls_deg100ft" : "dls_deg30m", 4}, {std::string("vs_") + u, 4}};
  table_writer w(fo, cols);
  w.header();
  for (const auto &r : rows) w.row(r.data());
  int rc = EXIT_OK;
  if (std::fflush(fo) != 0 || std::ferror(fo)) {
    std::fprintf(stderr, "%s:0: write error\n", out.c_str());
    rc = EXIT_IO;
  }
  if (fo != stdout && std::fclose(fo) != 0 && rc == EXIT_OK) {
    std::fprintf(stderr, "%s:0: write error\n", out.c_str());
    rc = EXIT_IO;
  }
  return rc;
}

}  // namespace bn
