// test_chi2: the chi-square CDF and quantile of tests/common/chi2.h, which the
// Monte Carlo consistency tools (tests/cli/station_mc.cpp) take their 95 %
// bands from.  Oracles: the closed forms for 1, 2 and 4 degrees of freedom
// (erf(sqrt(x/2)), 1 - e^-x/2, 1 - e^-x/2 (1 + x/2)) over both branches of
// the incomplete gamma (series below y = a + 1, continued fraction above),
// and the published critical values of the NIST/SEMATECH e-Handbook of
// Statistical Methods, table 1.3.6.7.4 (three decimals: tolerance 6e-4).
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "check.h"
#include "chi2.h"

int main()
{
  bn_check_verbose = 0;
  for (double x = 0.01; x < 60.0; x *= 1.25) {
    check_near("cdf k=1 against erf(sqrt(x/2))", chi2_cdf(1.0, x), std::erf(std::sqrt(0.5 * x)),
               1e-12, 0.0);
    check_near("cdf k=2 against 1 - exp(-x/2)", chi2_cdf(2.0, x), 1.0 - std::exp(-0.5 * x), 1e-12,
               0.0);
    check_near("cdf k=4 against 1 - exp(-x/2)(1 + x/2)", chi2_cdf(4.0, x),
               1.0 - std::exp(-0.5 * x) * (1.0 + 0.5 * x), 1e-12, 0.0);
  }
  bn_check_verbose = 1;
  // quantiles: k = 2 inverts in closed form, x = -2 ln(1 - p); k = 1 is the
  // square of the normal quantile (1.959963985 for p = 0.95)
  check_near("quantile k=2 p=0.975", chi2_quantile(2.0, 0.975), -2.0 * std::log(0.025), 1e-9, 0.0);
  check_near("quantile k=2 p=0.025", chi2_quantile(2.0, 0.025), -2.0 * std::log(0.975), 1e-9, 0.0);
  check_near("quantile k=1 p=0.95", chi2_quantile(1.0, 0.95), 1.959963985 * 1.959963985, 1e-8, 0.0);
  // NIST table 1.3.6.7.4: upper critical values (p = 0.975) and lower
  // (p = 0.025)
  struct row {
    double k, lo, hi;
  };
  const row nist[] = {{1, 0.001, 5.024},    {5, 0.831, 12.833},   {10, 3.247, 20.483},
                      {20, 9.591, 34.170},  {30, 16.791, 46.979}, {50, 32.357, 71.420},
                      {100, 74.222, 129.561}};
  for (const row &r : nist) {
    char l[64];
    std::snprintf(l, sizeof l, "NIST k=%g p=0.025", r.k);
    check_near(l, chi2_quantile(r.k, 0.025), r.lo, 6e-4, 0.0);
    std::snprintf(l, sizeof l, "NIST k=%g p=0.975", r.k);
    check_near(l, chi2_quantile(r.k, 0.975), r.hi, 6e-4, 0.0);
  }
  // the round trip and the edges
  for (double k : {1.0, 3.0, 30.0, 600.0})
    for (double p : {1e-6, 0.025, 0.5, 0.975, 1.0 - 1e-9}) {
      char l[64];
      std::snprintf(l, sizeof l, "cdf(quantile) k=%g p=%g", k, p);
      check_near(l, chi2_cdf(k, chi2_quantile(k, p)), p, 1e-12, 1e-9);
    }
  check_true("cdf(k, 0) = 0", chi2_cdf(3.0, 0.0) == 0.0);
  check_true("cdf(k, inf) = 1", chi2_cdf(3.0, INFINITY) == 1.0);
  check_true("quantile outside (0, 1) is NaN", std::isnan(chi2_quantile(3.0, 1.0)) &&
                                                   std::isnan(chi2_quantile(3.0, 0.0)));
  check_true("cdf of k <= 0 is NaN", std::isnan(chi2_cdf(0.0, 1.0)));
  return check_failures();
}
