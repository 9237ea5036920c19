// gen_ln200: writes an error-free LN-200 text log (docs/formats.md) of the
// closed-form motion of closed_form_imu.h, and optionally its truth as a
// trajectory CSV.  It made data/sample_1hz.log and data/sample_1hz_truth.csv
// (data/README.md) and makes the long logs of docs/benchmarks.md on the fly.
//
//   gen_ln200 [--rate HZ] [--duration S] [--repeat N] [--time-column]
//             [--increments] [--truth FILE] [--truth-rate HZ] [-o LOG]
//
// Numbers are written with std::to_chars' shortest round-trip form, so the
// log holds the closed-form doubles exactly.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "closed_form_imu.h"
#include "table_io.h"

namespace {

void put(std::string &line, double v)
{
  char tmp[40];
  auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
  line.append(tmp, r.ptr);
}

int usage()
{
  std::fprintf(stderr,
               "usage: gen_ln200 [--rate HZ] [--duration S] [--repeat N] [--time-column]\n"
               "                 [--increments] [--truth FILE] [--truth-rate HZ] [-o LOG]\n");
  return 2;
}

}  // namespace

int main(int argc, char **argv)
{
  double rate = 1.0, duration = -1.0, truth_rate = -1.0;
  int repeat = 1;
  bool time_column = false, increments = false;
  std::string out, truth;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto val = [&]() -> const char * { return i + 1 < argc ? argv[++i] : nullptr; };
    const char *v = nullptr;
    if (a == "--rate" && (v = val())) rate = std::atof(v);
    else if (a == "--duration" && (v = val())) duration = std::atof(v);
    else if (a == "--repeat" && (v = val())) repeat = std::atoi(v);
    else if (a == "--truth-rate" && (v = val())) truth_rate = std::atof(v);
    else if (a == "--truth" && (v = val())) truth = v;
    else if (a == "-o" && (v = val())) out = v;
    else if (a == "--time-column") time_column = true;
    else if (a == "--increments") increments = true;
    else return usage();
  }
  if (!(rate > 0) || repeat < 1) return usage();
  if (truth_rate <= 0) truth_rate = rate;

  const cf::imu m(cf::kSiteLatDeg * cf::kDeg, cf::kSiteLonDeg * cf::kDeg, cf::kSiteH,
                  cf::kPitch0Deg * cf::kDeg, cf::kRoll0Deg * cf::kDeg,
                  cf::kAzimuth0Deg * cf::kDeg, cf::sample_profile(repeat));
  if (duration < 0) duration = m.end_of_motion();
  const long n = std::lround(duration * rate);

  std::FILE *f = out.empty() ? stdout : std::fopen(out.c_str(), "wb");
  if (!f) {
    std::perror(out.c_str());
    return 3;
  }
  std::string cmd;
  for (int i = 1; i < argc; ++i) cmd += std::string(" ") + argv[i];
  std::fprintf(f,
               "# borenav closed-form LN-200 log: tests/tools/gen_ln200%s\n"
               "# at rest at lat %.7f lon %.6f h %.1f m, start pitch %.1f roll %.1f azimuth %.1f deg;\n"
               "# 1 deg/s turns about body axes (tests/tools/closed_form_imu.h), %g Hz, %ld samples\n"
               "# columns: %s%s\n",
               cmd.c_str(), cf::kSiteLatDeg, cf::kSiteLonDeg, cf::kSiteH, cf::kPitch0Deg,
               cf::kRoll0Deg, cf::kAzimuth0Deg, rate, n, time_column ? "t_s " : "",
               increments ? "dthx_rad dthy_rad dthz_rad dvx_mps dvy_mps dvz_mps"
                          : "wx_radps wy_radps wz_radps fx_mps2 fy_mps2 fz_mps2");
  std::string line;
  for (long k = 1; k <= n; ++k) {
    const double a = static_cast<double>(k - 1) / rate, b = static_cast<double>(k) / rate;
    double dth[3], dv[3];
    m.increments(a, b, dth, dv);
    const double s = increments ? 1.0 : 1.0 / (b - a);
    line.clear();
    if (time_column) {
      put(line, b);
      line.push_back(' ');
    }
    for (int i = 0; i < 3; ++i) {
      put(line, dth[i] * s);
      line.push_back(' ');
    }
    for (int i = 0; i < 3; ++i) {
      put(line, dv[i] * s);
      line.push_back(i < 2 ? ' ' : '\n');
    }
    std::fwrite(line.data(), 1, line.size(), f);
  }
  if (f != stdout && std::fclose(f) != 0) return 3;

  if (!truth.empty()) {
    std::FILE *tf = std::fopen(truth.c_str(), "wb");
    if (!tf) {
      std::perror(truth.c_str());
      return 3;
    }
    // the trajectory CSV's columns and decimals (cli/replay.cpp)
    bn::table_writer w(tf, {{"t_s", 6}, {"lat_deg", 10}, {"lon_deg", 10}, {"h_m", 4},
                            {"east_m", 4}, {"north_m", 4}, {"up_m", 4}, {"ve_mps", 6},
                            {"vn_mps", 6}, {"vu_mps", 6}, {"pitch_deg", 7}, {"roll_deg", 7},
                            {"azimuth_deg", 7}});
    w.header();
    const long nt = std::lround(duration * truth_rate);
    for (long k = 0; k <= nt; ++k) {
      const double t = static_cast<double>(k) / truth_rate;
      double p, r, az;
      cf::euler_from_dcm(m.attitude(t), p, r, az);
      const double row[13] = {t, cf::kSiteLatDeg, cf::kSiteLonDeg, cf::kSiteH, 0, 0, 0, 0, 0, 0,
                              p / cf::kDeg, r / cf::kDeg, az / cf::kDeg};
      w.row(row);
    }
    if (std::fclose(tf) != 0) return 3;
  }
  return 0;
}
