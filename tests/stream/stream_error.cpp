// stream_error: the errors of a replayed trajectory against the simulator's
// truth (rows matched by t_s to 1 us), as the sensor-stream tests state them:
// max_h, end_h (horizontal, m), max_up, end_up (m), max_az (deg).  Each
// further argument is a bound `NAME<=VALUE` or `NAME>=VALUE`; exit 1 when
// one is broken, 2 on bad input.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "table_io.h"

int main(int argc, char **argv)
{
  if (argc < 3) {
    std::fprintf(stderr, "usage: stream_error TRAJ TRUTH [NAME<=V|NAME>=V ...]\n");
    return 2;
  }
  bn::table a, t;
  std::string err;
  if (!bn::read_table(argv[1], a, err) || !bn::read_table(argv[2], t, err)) {
    std::fprintf(stderr, "stream_error: %s\n", err.c_str());
    return 2;
  }
  const char *names[5] = {"t_s", "east_m", "north_m", "up_m", "azimuth_deg"};
  int ca[5], ct[5];
  for (int i = 0; i < 5; ++i) {
    ca[i] = a.col(names[i]);
    ct[i] = t.col(names[i]);
    if (ca[i] < 0 || ct[i] < 0) {
      std::fprintf(stderr, "stream_error: no column %s\n", names[i]);
      return 2;
    }
  }
  std::map<std::string, double> e = {{"max_h", 0}, {"end_h", 0}, {"max_up", 0}, {"end_up", 0},
                                     {"max_az", 0}};
  std::size_t j = 0, matched = 0;
  for (const auto &r : a.rows) {
    auto at = [&](const std::vector<double> &row, const int *c, int k) {
      return row[static_cast<std::size_t>(c[k])];
    };
    while (j + 1 < t.rows.size() && at(t.rows[j], ct, 0) < at(r, ca, 0) - 1e-6) ++j;
    if (std::fabs(at(t.rows[j], ct, 0) - at(r, ca, 0)) > 1e-6) continue;
    ++matched;
    double h = std::hypot(at(r, ca, 1) - at(t.rows[j], ct, 1), at(r, ca, 2) - at(t.rows[j], ct, 2));
    double up = std::fabs(at(r, ca, 3) - at(t.rows[j], ct, 3));
    double az = std::fabs(std::remainder(at(r, ca, 4) - at(t.rows[j], ct, 4), 360.0));
    e["max_h"] = std::fmax(e["max_h"], h);
    e["max_up"] = std::fmax(e["max_up"], up);
    e["max_az"] = std::fmax(e["max_az"], az);
    e["end_h"] = h;
    e["end_up"] = up;
  }
  std::printf("rows matched %zu of %zu: max_h %.3f m, end_h %.3f m, max_up %.3f m, end_up %.3f m, "
              "max_az %.4f deg\n",
              matched, a.rows.size(), e["max_h"], e["end_h"], e["max_up"], e["end_up"], e["max_az"]);
  if (matched * 2 < a.rows.size()) {
    std::fprintf(stderr, "stream_error: fewer than half of the rows matched the truth's times\n");
    return 2;
  }
  int bad = 0;
  for (int i = 3; i < argc; ++i) {
    std::string b = argv[i];
    std::size_t p = b.find_first_of("<>");
    if (p == std::string::npos || p + 2 > b.size() || b[p + 1] != '=' || !e.count(b.substr(0, p))) {
      std::fprintf(stderr, "stream_error: bad bound '%s'\n", b.c_str());
      return 2;
    }
    double v = std::strtod(b.c_str() + p + 2, nullptr), got = e[b.substr(0, p)];
    bool ok = b[p] == '<' ? got <= v : got >= v;
    std::printf("%s %s (got %.4g)\n", ok ? "ok  " : "FAIL", b.c_str(), got);
    bad += !ok;
  }
  return bad ? 1 : 0;
}
