// test_allan.cpp: the overlapping Allan deviation of cli/allan against the
// closed-form curves of IEEE Std 952-1997 Annex C: white rate noise N
// (ADEV = N / sqrt(tau)), rate random walk K (ADEV = K sqrt(tau / 3)), and
// a deterministic check on a sequence whose second differences are known.
#include <cmath>
#include <cstdio>
#include <vector>

#include "allan.h"
#include "check.h"
#include "rng.h"

int main()
{
  bn_check_verbose = 1;
  // Exact: y alternating +1, -1 (dt = 1): theta = 1, 0, 1, 0, ...; at m = 1
  // every second difference is +-2 (theta_{j+2} - 2 theta_{j+1} + theta_j),
  // AVAR = 4 / 2 = 2; at m = 2 they are 0.
  {
    std::vector<double> y;
    for (int k = 0; k < 64; ++k) y.push_back(k % 2 ? -1.0 : 1.0);
    std::vector<bn::allan_point> c = bn::allan_overlapping(y, 1.0);
    check_near("alternating: ADEV(1) = sqrt 2", c[0].adev, std::sqrt(2.0), 1e-14, 0);
    check_near("alternating: ADEV(2) = 0", c[1].adev, 0.0, 1e-14, 0);
    check_near("octaves up to (N-1)/2", c.back().tau_s, 16, 0, 0);  // 1,2,4,8,16 (+1 s, 3 s)
  }
  // White noise, N = 0.01 (units*sqrt(s)), dt = 0.01 s, 2*10^5 samples.
  // The overlapping estimator's relative sd at tau = m dt is about
  // sqrt(4 m / (3 n)) / 2 for white noise: at tau = 1 s (m = 100) 1.3 %,
  // tolerance 5 %; the 1 s point must exist (m = 100 is not an octave).
  {
    const double dt = 0.01, N = 0.01;
    bn::rng g(21);
    std::vector<double> y(200000);
    for (double &v : y) v = N / std::sqrt(dt) * g.normal();
    std::vector<bn::allan_point> c = bn::allan_overlapping(y, dt);
    bool has1 = false;
    for (const bn::allan_point &p : c) {
      if (std::fabs(p.tau_s - 1.0) < 1e-12) has1 = true;
      if (p.clusters >= 100) {
        char lab[64];
        std::snprintf(lab, sizeof lab, "white ADEV at tau %g s", p.tau_s);
        check_near(lab, p.adev, N / std::sqrt(p.tau_s), 0,
                   5 * std::sqrt(4.0 / (3.0 * p.clusters)) / 2 + 0.005);
      }
    }
    check_true("tau = 1 s point present", has1);
    bn::allan_readings r = bn::allan_read(c);
    check_near("white N read at 1 s", r.white, N, 0, 0.05);
    check_near("white: read at tau", r.white_tau_s, 1.0, 0, 0);
    check_true("white: no rate random walk", std::isnan(r.rrw));
    check_true("white: no flat part resolved (B an upper bound)", !r.bias_resolved);
  }
  // White + rate random walk: y = N w / sqrt(dt) + b, b += K sqrt(dt) w'.
  // K read on the +1/2 slope, 15 % (few long-tau clusters).
  {
    const double dt = 0.1, N = 0.001, K = 0.001;
    bn::rng g(22), h(23);
    std::vector<double> y(400000);
    double b = 0;
    for (double &v : y) {
      v = N / std::sqrt(dt) * g.normal() + b;
      b += K * std::sqrt(dt) * h.normal();
    }
    std::vector<bn::allan_point> c = bn::allan_overlapping(y, dt);
    bn::allan_readings r = bn::allan_read(c);
    check_near("RRW K", r.rrw, K, 0, 0.15);
    // the 1 s reading holds both terms there: sqrt(N^2 / 1 + K^2 * 1 / 3)
    check_near("ADEV(1 s) beside RRW", r.white, std::sqrt(N * N + K * K / 3), 0, 0.05);
    // the flat point is the minimum of N/sqrt(tau) and K sqrt(tau/3):
    // at tau = sqrt(3) N / K = 1.73 s, sqrt(N^2/tau + K^2 tau / 3) there;
    // the octave grid's nearest points read within 10 % (the curve is flat)
    const double tm = std::sqrt(3.0) * N / K;
    const double amin = std::sqrt(N * N / tm + K * K * tm / 3);
    check_near("flat point ADEV (min of white + RRW)", r.bias * 0.664, amin, 0, 0.10);
  }
  return check_failures();
}
