// bench_sim: simulated samples/s of `borenav simulate`'s sensor model (exact
// increments by quadrature, cli/sim_sensor.cpp) at 400 Hz, without the log
// formatting: about 60 s of each of three motions (at rest; sliding through a build;
// rotary at 120 rpm with a 2 cm lever arm).  docs/benchmarks.md has the
// figures and the whole command's speed (with output) on the long runs.
#include <chrono>
#include <cstdio>
#include <string>

#include "scenario.h"
#include "sim_sensor.h"

using namespace bn::sim;

namespace {

const char *kRest =
    "lat_deg = 51.0794278\nlon_deg = -114.132858\nh_m = 1106.6\nattitude_deg = 0.3, -0.2, 97.675\n"
    "hold = 60\n";
const char *kSlide =
    "lat_deg = 51.0794278\nlon_deg = -114.132858\nh_m = 1106.6\n"
    "station = 1000, 10, 45\nstation = 1200, 40, 80\nrop_mph = 30\nstand_m = 0\n"
    "drill = 1000.4\n";
const char *kRotary =
    "lat_deg = 51.0794278\nlon_deg = -114.132858\nh_m = 1106.6\nlever_arm_m = 0.02, 0, 0\n"
    "station = 1000, 10, 45\nstation = 1200, 40, 80\nrop_mph = 30\nrpm = 120\nstand_m = 0\n"
    "drill = 1000.35\n";

void run(const char *name, const char *text)
{
  scenario sc;
  std::string err;
  if (!parse_scenario(text, name, ".", sc, err)) {
    std::printf("%s: %s\n", name, err.c_str());
    return;
  }
  sensor sn(*sc.traj, *bn_earth_wgs84(), sc.lat_rad, sc.lon_rad, sc.h_m);
  const double rate = 400.0;
  const long n = static_cast<long>(sc.duration_s * rate);
  double sum = 0.0;
  auto t0 = std::chrono::steady_clock::now();
  for (long k = 1; k <= n; ++k) {
    increments inc;
    sn.integrate((k - 1) / rate, k / rate, inc);
    sum += inc.dv_b.z;
  }
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("bench_sim %-7s 400 Hz: %ld samples in %.3f s = %.0f samples/s (%.1f us/sample; "
              "check %.6f)\n",
              name, n, s, n / s, 1e6 * s / n, sum);
}

}  // namespace

int main()
{
  run("rest", kRest);
  run("sliding", kSlide);
  run("rotary", kRotary);
  return 0;
}
