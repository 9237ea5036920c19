// station_check: compare a replay's survey listing (formats.md, "Survey
// listing from a replay") with the simulator's truth at each station's time:
// inclination, azimuth (where the inclination exceeds 1 deg), the INS
// position (ins_*) against the true tangent-plane position, and the
// minimum-curvature TVD/N/E against it too.  Tolerances on the command
// line; prints every difference.
//   station_check LISTING TRUTH inc_deg azi_deg ins_m mc_m min_stations
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "table_io.h"

int main(int argc, char **argv)
{
  if (argc != 8) {
    std::fprintf(stderr, "usage: station_check LISTING TRUTH TOL_INC_DEG TOL_AZI_DEG TOL_INS_M TOL_MC_M MIN_STATIONS\n");
    return 2;
  }
  bn::table L, T;
  std::string err;
  if (!bn::read_table(argv[1], L, err) || !bn::read_table(argv[2], T, err)) {
    std::fprintf(stderr, "station_check: %s\n", err.c_str());
    return 2;
  }
  const double ti = std::atof(argv[3]), ta = std::atof(argv[4]), tp = std::atof(argv[5]),
               tm = std::atof(argv[6]);
  const long nmin = std::atol(argv[7]);
  int lt = L.col("t_s"), li = L.col("inc_deg"), la = L.col("azi_deg"), lb = L.col("bit");
  int ltv = L.col("tvd_m"), ln = L.col("north_m"), le = L.col("east_m");
  int lin = L.col("ins_north_m"), lie = L.col("ins_east_m"), lit = L.col("ins_tvd_m");
  int tt = T.col("t_s"), tinc = T.col("inc_deg"), taz = T.col("azi_deg");
  int tn = T.col("north_m"), te = T.col("east_m"), tu = T.col("up_m");
  if (lt < 0 || li < 0 || la < 0 || lin < 0 || tt < 0 || tinc < 0 || taz < 0 || tn < 0) {
    std::fprintf(stderr, "station_check: missing columns\n");
    return 2;
  }
  int bad = 0;
  long n = 0;
  for (std::size_t r = 0; r < L.rows.size(); ++r) {
    const std::vector<double> &s = L.rows[r];
    if (lb >= 0 && s[static_cast<std::size_t>(lb)] > 0) continue;  // the bit projection
    ++n;
    std::size_t best = 0;
    for (std::size_t k = 0; k < T.rows.size(); ++k)
      if (std::fabs(T.rows[k][static_cast<std::size_t>(tt)] - s[static_cast<std::size_t>(lt)]) <
          std::fabs(T.rows[best][static_cast<std::size_t>(tt)] - s[static_cast<std::size_t>(lt)]))
        best = k;
    const std::vector<double> &w = T.rows[best];
    auto at = [&](const std::vector<double> &v, int c) { return v[static_cast<std::size_t>(c)]; };
    double di = at(s, li) - at(w, tinc);
    double da = at(w, tinc) > 1.0 ? std::remainder(at(s, la) - at(w, taz), 360.0) : 0.0;
    double dins = std::hypot(at(s, lin) - at(w, tn), at(s, lie) - at(w, te));
    double dinsv = at(s, lit) + at(w, tu);
    double dmc = std::hypot(at(s, ln) - at(w, tn), at(s, le) - at(w, te));
    double dmcv = at(s, ltv) + at(w, tu);
    bool ok = std::fabs(di) <= ti && std::fabs(da) <= ta && dins <= tp && std::fabs(dinsv) <= tp &&
              dmc <= tm && std::fabs(dmcv) <= tm;
    bad += !ok;
    std::printf("station md %9.3f t %8.1f: dinc %+.4f dazi %+.4f deg, INS horiz %.3f vert %+.3f m, "
                "min-curv horiz %.3f vert %+.3f m %s\n",
                s[0], at(s, lt), di, da, dins, dinsv, dmc, dmcv, ok ? "ok" : "FAIL");
  }
  std::printf("%ld stations (want >= %ld), %d out of tolerance (inc %g deg, azi %g deg, INS %g m, "
              "min-curv %g m)\n", n, nmin, bad, ti, ta, tp, tm);
  return (bad || n < nmin) ? 1 : 0;
}
