// bench_imu_model: samples per second of imu_model::apply (cli/imu_model.h)
// with the ln200 spec, still and vibrating (the parasitic oscillation costs
// 32 sin per axis), and of the normal generator (cli/rng.h).
// Run: cmake --build B --target bench  (or B/tests/bench_imu_model)
#include <chrono>
#include <cstdio>

#include "imu_model.h"
#include "rng.h"

int main()
{
  bn::imu_spec s;
  bn::imu_spec_builtin("ln200", s);
  const double dt = 1.0 / 400.0;
  const double th[3] = {1e-7, 2e-7, 3e-7}, dv[3] = {1e-5, 2e-5, 9.8 * dt};
  double sink = 0;
  for (int vib = 0; vib < 2; ++vib) {
    bn::imu_model m(s, 1);
    bn::imu_conditions c;
    c.vibrating = vib != 0;
    c.vib_g_pp[0] = c.vib_g_pp[1] = 6, c.vib_g_pp[2] = 20;
    const long n = vib ? 400000 : 4000000;
    auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < n; ++k) sink += m.apply(th, dv, dt, (k + 1) * dt, c).dtheta[0];
    double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("bench_imu_model: ln200 %s: %.3g samples/s (%.0f ns/sample)\n",
                vib ? "vibrating" : "still", n / sec, sec / n * 1e9);
  }
  bn::rng g(1);
  const long n = 20000000;
  auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < n; ++k) sink += g.normal();
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("bench_imu_model: rng normal(): %.1f ns each\n", sec / n * 1e9);
  std::printf("(checksum %g)\n", sink);
  return 0;
}
