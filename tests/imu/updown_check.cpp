// updown_check: the thesis's six-position calibration (section 2.3.1,
// equations 2.9, 2.10, 2.14) on a simulated log, against the values the
// simulator drew (its "# imu drawn:" header line).
//   updown_check LOG TRUTH.csv RATE_HZ [GYRO_TOL_DPH ACCEL_TOL_UG SCALE_TOL_PPM]
// LOG: rates form with a time column (borenav simulate --time-column), the
// six holds in the order x up, x down, y up, y down, z up, z down (the
// scenario data/imu/six_position.scn); TRUTH: its truth CSV, whose
// `stationary` column marks the holds.  For each hold the channel of the
// axis pointing up or down is averaged (10 s left out at each end, which
// also covers a truth written every 5 s),
// then per axis
//   gyro d = (l_up + l_down) / 2
//   accel b = (l_up + l_down) / 2,  s = (l_up - l_down - 2 g) / (2 g)
// with g the truth's normal gravity (|f| of an ideal hold is g; here the
// magnitude g is taken from the known latitude and height through the
// conventions' closed form).  Prints a table; exit 1 if an estimate is
// farther from the drawn value than its tolerance (defaults: the 4-sd noise
// bounds of the ln200 spec over 20-min holds, tests/accuracy/test_imu_six_position.cpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ln200_log.h"
#include "table_io.h"

int main(int argc, char **argv)
{
  if (argc != 4 && argc != 7) {
    std::fprintf(stderr, "usage: updown_check LOG TRUTH.csv RATE_HZ [GYRO_DPH ACCEL_UG SCALE_PPM]\n");
    return 2;
  }
  const double tol_g = argc == 7 ? std::atof(argv[4]) : 0.55;
  const double tol_a = argc == 7 ? std::atof(argv[5]) : 152.0;
  const double tol_s = argc == 7 ? std::atof(argv[6]) : 152.0;
  // the drawn values from the header
  double drawn[12] = {};
  bool have = false;
  {
    std::FILE *f = std::fopen(argv[1], "rb");
    if (!f) return 3;
    char line[1024];
    while (std::fgets(line, sizeof line, f) && line[0] == '#') {
      if (std::sscanf(line,
                      "# imu drawn: gyro_bias_dph %lf %lf %lf; accel_bias_ug %lf %lf %lf; "
                      "gyro_scale_ppm %lf %lf %lf; accel_scale_ppm %lf %lf %lf",
                      &drawn[0], &drawn[1], &drawn[2], &drawn[3], &drawn[4], &drawn[5], &drawn[6],
                      &drawn[7], &drawn[8], &drawn[9], &drawn[10], &drawn[11]) == 12)
        have = true;
    }
    std::fclose(f);
  }
  if (!have) {
    std::fprintf(stderr, "%s: no '# imu drawn:' header line\n", argv[1]);
    return 1;
  }
  bn::table tr;
  std::string err;
  if (!bn::read_table(argv[2], tr, err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  const int it = tr.col("t_s"), is = tr.col("stationary");
  if (it < 0 || is < 0) {
    std::fprintf(stderr, "%s: needs t_s and stationary columns\n", argv[2]);
    return 1;
  }
  // stationary intervals [t0, t1] from the truth rows
  std::vector<std::pair<double, double>> holds;
  bool in = false;
  double t0 = 0;
  for (std::size_t r = 0; r < tr.rows.size(); ++r) {
    const bool st = tr.rows[r][static_cast<std::size_t>(is)] != 0;
    const double t = tr.rows[r][static_cast<std::size_t>(it)];
    if (st && !in) t0 = t, in = true;
    if (!st && in) holds.push_back({t0, t}), in = false;
  }
  if (in) holds.push_back({t0, tr.rows.back()[static_cast<std::size_t>(it)]});
  if (holds.size() != 6) {
    std::fprintf(stderr, "%s: %zu stationary holds, want 6\n", argv[2], holds.size());
    return 1;
  }
  bn::ln200_options opt;
  opt.rate_hz = std::atof(argv[3]);
  opt.time_column = true;
  std::FILE *f = std::fopen(argv[1], "rb");
  bn::ln200_reader rd(f, argv[1], opt);
  bn::ln200_record rec;
  double sum[6][2] = {}, cnt[6] = {};
  int st;
  while ((st = rd.next(rec, err)) == 1) {
    for (int h = 0; h < 6; ++h)
      if (rec.t_s - rec.dt_s >= holds[static_cast<std::size_t>(h)].first + 10 &&
          rec.t_s <= holds[static_cast<std::size_t>(h)].second - 10) {
        const int axis = h / 2;
        sum[h][0] += rec.raw[axis];
        sum[h][1] += rec.raw[3 + axis];
        cnt[h] += 1;
      }
  }
  std::fclose(f);
  if (st < 0) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  // g at the scenario's point (lat 51.0794278 deg, h 1106.6 m), conventions.md
  const double lat = 51.0794278 * 3.14159265358979323846 / 180, hm = 1106.6, s2 = std::sin(lat) * std::sin(lat);
  const double g = 9.7803267715 * (1 + 0.0052790414 * s2 + 0.0000232718 * s2 * s2) +
                   (-0.000003087691089 + 0.000000004397731 * s2) * hm + 0.000000000000721 * hm * hm;
  const double dph = 180 / 3.14159265358979323846 * 3600, ug = 1e6 / 9.80665;
  int fails = 0;
  std::printf("axis  gyro d (deg/h)  drawn     accel b (ug)  drawn      accel s (ppm)  drawn\n");
  for (int k = 0; k < 3; ++k) {
    const double up_g = sum[2 * k][0] / cnt[2 * k], dn_g = sum[2 * k + 1][0] / cnt[2 * k + 1];
    const double up_a = sum[2 * k][1] / cnt[2 * k], dn_a = sum[2 * k + 1][1] / cnt[2 * k + 1];
    const double d = (up_g + dn_g) / 2 * dph, b = (up_a + dn_a) / 2 * ug;
    const double sc = (up_a - dn_a - 2 * g) / (2 * g) * 1e6;
    std::printf("%c     %10.4f  %10.4f   %10.2f  %10.2f   %10.1f  %10.1f\n", "xyz"[k], d,
                drawn[k], b, drawn[3 + k], sc, drawn[9 + k]);
    fails += std::fabs(d - drawn[k]) > tol_g;
    fails += std::fabs(b - drawn[3 + k]) > tol_a;
    fails += std::fabs(sc - drawn[9 + k]) > tol_s;
  }
  std::printf("%d of 9 estimates outside the tolerances (%g deg/h, %g ug, %g ppm)\n", fails, tol_g,
              tol_a, tol_s);
  return fails ? 1 : 0;
}
