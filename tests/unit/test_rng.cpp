// test_rng.cpp: cli/rng against known answers computed independently from the
// published algorithm descriptions (tests/unit/rng_reference.py, Python big
// integers; SplitMix64(1234567) and xoshiro256** from state {1,2,3,4} also
// agree with the vectors quoted with the reference implementations), the
// logarithm against libm, and the statistics of the normal sequence.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "check.h"
#include "rng.h"

static int check_u64(const char *label, std::uint64_t got, std::uint64_t want)
{
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s got %llu want %llu", label,
                static_cast<unsigned long long>(got), static_cast<unsigned long long>(want));
  return check_true(buf, got == want);
}

int main()
{
  bn_check_verbose = 0;
  // SplitMix64 from 1234567.
  {
    const std::uint64_t want[5] = {6457827717110365317ULL, 3203168211198807973ULL,
                                   9817491932198370423ULL, 4593380528125082431ULL,
                                   16408922859458223821ULL};
    std::uint64_t st = 1234567;
    for (std::uint64_t w : want) check_u64("splitmix64", bn::splitmix64_next(st), w);
  }
  // xoshiro256** from state {1, 2, 3, 4}.
  {
    const std::uint64_t want[6] = {11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL,
                                   1216172134540287360ULL, 607988272756665600ULL};
    bn::rng g(1, 2, 3, 4);
    for (std::uint64_t w : want) check_u64("xoshiro256** {1,2,3,4}", g.next_u64(), w);
  }
  // Seeding through SplitMix64, with streams.
  {
    const std::uint64_t want[4] = {1546998764402558742ULL, 6990951692964543102ULL,
                                   12544586762248559009ULL, 17057574109182124193ULL};
    bn::rng g(42, 0);
    for (std::uint64_t w : want) check_u64("rng(42,0)", g.next_u64(), w);
    bn::rng h(42, 7);
    check_u64("rng(42,7) #1", h.next_u64(), 12324983354704563866ULL);
    check_u64("rng(42,7) #2", h.next_u64(), 327361404529169866ULL);
  }
  // Normals: the Python polar method uses libm's log, so agreement is to
  // rounding (a few ulp of the log propagate through sqrt: 1e-15 relative).
  {
    const double want[6] = {-0.72621913824478568, -0.21119691823195985, 0.22162270150359331,
                            0.52277168775601457,  0.46417731016247366,  0.74097889168655617};
    bn::rng g(42, 0);
    for (double w : want) check_near("normal rng(42,0)", g.normal(), w, 0.0, 1e-15);
  }
  // Bit-reproducibility across builds: the first 3 normals of rng(2026, 3)
  // as exact doubles (hex float); the Python reference (libm log) gives the
  // same bits for these three, and the same bits must come out everywhere.
  {
    bn::rng g(2026, 3);
    double a = g.normal(), b = g.normal(), c = g.normal();
    std::printf("pin: %a %a %a\n", a, b, c);
    check_true("normal bits pinned #1", a == -0x1.df596e77745c2p-2);
    check_true("normal bits pinned #2", b == -0x1.3aefd0f19c5bfp-1);
    check_true("normal bits pinned #3", c == -0x1.1e8059ecdf957p+1);
  }
  // portable_log against libm: relative error within 2 ulp over many decades.
  {
    double worst = 0.0;
    bn::rng g(7);
    for (int i = 0; i < 200000; ++i) {
      double x = std::ldexp(1.0 + g.uniform(), static_cast<int>(g.next_u64() % 2000) - 1000);
      double l = std::log(x), p = bn::portable_log(x);
      double rel = l == 0.0 ? std::fabs(p) : std::fabs(p - l) / std::fabs(l);
      if (rel > worst) worst = rel;
    }
    // near x = 1 the relative error of ln is ill-conditioned; check the
    // absolute error there separately
    double worst_abs = 0.0;
    for (int i = 0; i < 100000; ++i) {
      double x = 0.7 + 0.7 * g.uniform();
      double e = std::fabs(bn::portable_log(x) - std::log(x));
      if (e > worst_abs) worst_abs = e;
    }
    bn_check_verbose = 1;
    check_near("portable_log max rel err vs libm", worst, 0.0, 4.5e-16, 0.0);
    check_near("portable_log max abs err on [0.7,1.4]", worst_abs, 0.0, 2.3e-16, 0.0);
    check_near("portable_log(1)", bn::portable_log(1.0), 0.0, 0.0, 0.0);
    check_near("portable_log(2^-1074)", bn::portable_log(0x1.0p-1074), -744.44007192138126,
               0.0, 1e-15);
  }
  // Statistics of 10^6 normals: mean, variance, lag-1 and lag-2
  // autocorrelation, fourth moment.  Standard errors for n = 10^6: mean
  // 1e-3, variance sqrt(2/n) = 1.4e-3, autocorrelation 1e-3, kurtosis
  // sqrt(96/n) ~ 1e-2; tolerances are 5 standard errors.
  {
    const int n = 1000000;
    bn::rng g(12345, 1);
    double s1 = 0, s2 = 0, s4 = 0, c1 = 0, c2 = 0, p1 = 0, p2 = 0;
    for (int i = 0; i < n; ++i) {
      double x = g.normal();
      s1 += x;
      s2 += x * x;
      s4 += x * x * x * x;
      c1 += x * p1;
      c2 += x * p2;
      p2 = p1;
      p1 = x;
    }
    double mean = s1 / n, var = s2 / n - mean * mean;
    check_near("normal mean", mean, 0.0, 5e-3, 0.0);
    check_near("normal variance", var, 1.0, 7e-3, 0.0);
    check_near("normal lag-1 autocorrelation", c1 / n, 0.0, 5e-3, 0.0);
    check_near("normal lag-2 autocorrelation", c2 / n, 0.0, 5e-3, 0.0);
    check_near("normal 4th moment", s4 / n, 3.0, 5e-2, 0.0);
    // uniform: mean 1/2, variance 1/12 (standard errors 2.9e-4, 2.7e-4)
    double u1 = 0, u2 = 0;
    for (int i = 0; i < n; ++i) {
      double u = g.uniform();
      u1 += u;
      u2 += u * u;
    }
    check_near("uniform mean", u1 / n, 0.5, 1.5e-3, 0.0);
    check_near("uniform variance", u2 / n - (u1 / n) * (u1 / n), 1.0 / 12.0, 1.4e-3, 0.0);
  }
  // Streams differ; the same (seed, stream) repeats.
  {
    bn::rng a(5, 1), b(5, 2), c(5, 1);
    std::uint64_t xa = a.next_u64(), xb = b.next_u64(), xc = c.next_u64();
    check_true("streams differ", xa != xb);
    check_true("same seed and stream repeat", xa == xc);
  }
  return check_failures();
}
