// bench_replay: replay throughput of the mechanization alone, in samples/s,
// on a 1-hour 400 Hz log (1 440 000 samples) of the closed-form motion of
// tests/tools/closed_form_imu.h (the sample log's turns, repeated).  The
// samples are made in chunks of 4000 outside the timed region; only the
// bn_mech_step calls are timed, so parsing and CSV output are excluded
// (bench_parse measures parsing; docs/benchmarks.md the whole command).
#include <chrono>
#include <cstdio>
#include <vector>

#include "../tools/closed_form_imu.h"
#include "borenav/bn_mech.h"

namespace {

double run(const cf::imu &m, double rate, long n, bool first_order, double &lat_out)
{
  bn_mech_cfg cfg = bn_mech_cfg_default();
  cfg.first_order = first_order ? 1 : 0;
  bn_nav_state x0;
  const bn_real v0[3] = {BN_R(0.0), BN_R(0.0), BN_R(0.0)};
  bn_nav_state_set(&x0, static_cast<bn_real>(m.lat()), static_cast<bn_real>(m.lon()),
                   static_cast<bn_real>(m.h()), v0, static_cast<bn_real>(cf::kPitch0Deg * cf::kDeg),
                   static_cast<bn_real>(cf::kRoll0Deg * cf::kDeg),
                   static_cast<bn_real>(cf::kAzimuth0Deg * cf::kDeg));
  bn_mech mech;
  if (bn_mech_init(&mech, &cfg, &x0) != BN_OK) return -1.0;
  const long chunk = 4000;
  std::vector<bn_sample> s(static_cast<std::size_t>(chunk));
  double secs = 0.0;
  for (long k0 = 0; k0 < n; k0 += chunk) {
    const long nk = (n - k0 < chunk) ? n - k0 : chunk;
    for (long j = 0; j < nk; ++j) {
      const double a = static_cast<double>(k0 + j) / rate, b = static_cast<double>(k0 + j + 1) / rate;
      double dth[3], dv[3];
      m.increments(a, b, dth, dv);
      bn_sample &q = s[static_cast<std::size_t>(j)];
      q.dt_s = static_cast<bn_real>(b - a);
      for (int i = 0; i < 3; ++i) {
        q.dtheta_b[i] = static_cast<bn_real>(dth[i]);
        q.dv_b[i] = static_cast<bn_real>(dv[i]);
      }
    }
    auto t0 = std::chrono::steady_clock::now();
    for (long j = 0; j < nk; ++j)
      if (bn_mech_step(&mech, &s[static_cast<std::size_t>(j)]) < 0) return -1.0;
    auto t1 = std::chrono::steady_clock::now();
    secs += std::chrono::duration<double>(t1 - t0).count();
  }
  lat_out = bn_nav_state_lat(&mech.x);
  return secs;
}

}  // namespace

int main()
{
  const double rate = 400.0;
  const long n = 3600L * 400L;
  const cf::imu m(cf::kSiteLatDeg * cf::kDeg, cf::kSiteLonDeg * cf::kDeg, cf::kSiteH,
                  cf::kPitch0Deg * cf::kDeg, cf::kRoll0Deg * cf::kDeg,
                  cf::kAzimuth0Deg * cf::kDeg, cf::sample_profile(4));
  for (int fo = 0; fo < 2; ++fo) {
    double lat = 0.0;
    const double secs = run(m, rate, n, fo != 0, lat);
    if (secs <= 0.0) {
      std::fprintf(stderr, "bench_replay: the mechanization failed\n");
      return 1;
    }
    std::printf("bench_replay (%s, %s update): 1 h at 400 Hz = %ld samples in %.3f s of "
                "bn_mech_step: %.3g samples/s, %.1f ns/sample, %.0fx real time  "
                "[final lat %.9f deg]\n",
                BN_REAL_IS_FLOAT ? "float" : "double", fo ? "first-order" : "exact", n, secs,
                static_cast<double>(n) / secs, secs * 1e9 / static_cast<double>(n),
                3600.0 / secs, lat / cf::kDeg);
  }
  return 0;
}
