/*
 * chi2.h: the chi-square distribution for the tests' consistency checks
 * (Monte Carlo NEES bands, Bar-Shalom, Li and Kirubarajan, "Estimation with
 * Applications to Tracking and Navigation", 2001, sec. 5.4).  Header-only,
 * C99 and C++.
 *
 *   chi2_cdf(k, x)      = P(k/2, x/2), the regularized lower incomplete gamma
 *                         function: the probability that a chi-square
 *                         variable with k degrees of freedom is below x
 *   chi2_quantile(k, p) = the x with chi2_cdf(k, x) = p, 0 < p < 1
 *
 * P(a, y) by its power series y^a e^-y / Gamma(a+1) sum y^n / ((a+1)...(a+n))
 * for y < a + 1, and by the continued fraction of Q = 1 - P (modified Lentz)
 * otherwise; both converge fast on their side (Abramowitz and Stegun 6.5.29
 * and 6.5.31).  The quantile is bisection on [0, xmax] in the CDF, which is
 * monotonic: 200 halvings of the bracket reach the double's resolution.
 * Accuracy: 1e-12 in the CDF (tests/unit/test_chi2.cpp: the closed forms
 * for k = 1 and 2 and a published table for k = 10 ... 100).
 *
 * For N Monte Carlo runs of a k-dof NEES the run average times N is chi-square
 * with N k dof, so its two-sided 95 % band is
 *   [chi2_quantile(N k, 0.025) / N, chi2_quantile(N k, 0.975) / N].
 */
#ifndef BN_TEST_CHI2_H
#define BN_TEST_CHI2_H
#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

static inline double chi2_cdf(double k, double x)
{
  const double a = 0.5 * k, y = 0.5 * x;
  if (!(k > 0.0) || isnan(x)) return NAN;
  if (y <= 0.0) return 0.0;
  if (isinf(y)) return 1.0;
  const double lead = a * log(y) - y - lgamma(a);  /* log(y^a e^-y / Gamma(a)) */
  if (y < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 10000; ++n) {
      term *= y / (a + n);
      sum += term;
      if (fabs(term) < 1e-17 * fabs(sum)) break;
    }
    return exp(lead) * sum;
  }
  /* Q(a, y) = e^lead / (y + 1 - a - 1 (1 - a) / (y + 3 - a - 2 (2 - a) / ...)) */
  const double tiny = 1e-300;
  double b = y + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int n = 1; n < 10000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (fabs(d) < tiny) d = tiny;
    c = b + an / c;
    if (fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (fabs(del - 1.0) < 1e-16) break;
  }
  return 1.0 - exp(lead) * h;
}

static inline double chi2_quantile(double k, double p)
{
  if (!(k > 0.0) || !(p > 0.0 && p < 1.0)) return NAN;
  double lo = 0.0, hi = k + 10.0 * sqrt(2.0 * k) + 100.0;
  while (chi2_cdf(k, hi) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (chi2_cdf(k, mid) < p)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

#ifdef __cplusplus
}
#endif
#endif /* BN_TEST_CHI2_H */
