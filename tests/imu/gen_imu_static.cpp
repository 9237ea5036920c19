// gen_imu_static: a static LN-200 log (increment form, docs/formats.md) made
// by the IMU error model on the exact stationary input of
// tests/unit/imu_static.h (level, body y North, lat 51.0794278 deg, h 1106.6 m).
// A trajectory-free generator for the Allan CLI tests (fast: no quadrature);
// `borenav simulate --imu` makes the same kind of log from a scenario.
//   gen_imu_static SPEC SEED RATE_HZ SECONDS OUT.log
#include <cstdio>
#include <cstdlib>
#include <string>

#include "imu_model.h"
#include "../unit/imu_static.h"

int main(int argc, char **argv)
{
  if (argc != 6) {
    std::fprintf(stderr, "usage: gen_imu_static SPEC SEED RATE_HZ SECONDS OUT.log\n");
    return 2;
  }
  bn::imu_spec s;
  std::string err;
  if (!bn::imu_spec_load(argv[1], s, err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 1;
  }
  const unsigned long long seed = std::strtoull(argv[2], nullptr, 10);
  const double rate = std::atof(argv[3]), secs = std::atof(argv[4]);
  std::FILE *f = std::fopen(argv[5], "wb");
  if (!f || !(rate > 0) || !(secs > 0)) return 3;
  double C[3][3];
  imu_test::level_north(C);
  const imu_test::static_input in =
      imu_test::stationary(C, 51.0794278 * imu_test::kPi / 180.0, 1106.6);
  const double dt = 1.0 / rate;
  double xth[3], xv[3];
  for (int i = 0; i < 3; ++i) xth[i] = in.w_b[i] * dt, xv[i] = in.f_b[i] * dt;
  bn::imu_model m(s, seed);
  bn::imu_conditions still;
  std::fprintf(f, "# static log: spec %s, seed %llu, %g Hz, increments (rad, m/s)\n", argv[1],
               seed, rate);
  const long n = static_cast<long>(secs * rate + 0.5);  // NOLINT(bugprone-incorrect-roundings): > 0
  for (long k = 0; k < n; ++k) {
    bn::imu_output o = m.apply(xth, xv, dt, (k + 1) * dt, still);
    std::fprintf(f, "%.9e %.9e %.9e %.9e %.9e %.9e\n", o.dtheta[0], o.dtheta[1], o.dtheta[2],
                 o.dv[0], o.dv[1], o.dv[2]);
  }
  return std::fclose(f) == 0 ? 0 : 3;
}
