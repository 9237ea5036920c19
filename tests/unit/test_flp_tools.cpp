// test_flp_tools.cpp: the host-side FLP helpers against closed forms:
//  - the Jacobi eigen solver on a matrix with known eigenvalues
//    (Q diag(d) Q^T for a Householder Q built here);
//  - the Toeplitz autocorrelation of white noise of variance s^2 about a
//    mean c: R = s^2 I + c^2 1 1^T, lambda_max = s^2 + M c^2, lambda_min =
//    s^2 (to the sampling error of r(k), ~ s^2/sqrt(N) per element, which
//    spreads the eigenvalues by ~ 2 sqrt(M/N) s^2);
//  - the Allan deviation of white rate noise: sigma_A(tau) = s sqrt(dt/tau).
#include <cmath>
#include <cstdio>

#include "check.h"
#include "flp_tools.h"
#include "test_rng.h"
#include "sym_eigen.h"

int main()
{
  {
    const int n = 5;
    const double d[n] = {-1.0, 0.5, 2.0, 3.0, 10.0};
    double v[n] = {1, 2, -1, 0.5, 3}, vv = 0;
    for (double x : v) vv += x * x;
    std::vector<double> A(n * n, 0.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double s = 0;
        for (int k = 0; k < n; ++k) {
          double qik = (i == k) - 2 * v[i] * v[k] / vv, qjk = (j == k) - 2 * v[j] * v[k] / vv;
          s += qik * d[k] * qjk;
        }
        A[i * n + j] = s;
      }
    std::vector<double> V;
    std::vector<double> ev = bn::sym_eigen(A, n, &V);
    for (int k = 0; k < n; ++k) check_near("Jacobi eigenvalue", ev[k], d[k], 1e-13, 0.0);
    // A v = lambda v for the returned vectors
    double worst = 0;
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n; ++i) {
        double s = 0;
        for (int j = 0; j < n; ++j) s += A[i * n + j] * V[j * n + k];
        worst = std::fmax(worst, std::fabs(s - ev[k] * V[i * n + k]));
      }
    check_near("Jacobi A v - lambda v", worst, 0.0, 1e-13, 0.0);
  }
  {
    test_rng r;
    test_rng_seed(&r, 5);
    const int M = 20;
    const long N = 200000;
    const double c = 2.0, s = 0.5;
    std::vector<double> x(N);
    for (double &v : x) v = c + s * test_rng_normal(&r);
    bn::flp_eigen e = bn::flp_estimate(x, M, false);
    // sampling spread 2 sqrt(M/N) s^2 = 0.005; the mean's own estimate
    // error moves lambda_max by 2 M c dc (dc = s/sqrt(N)): 0.09 of 80.25
    check_near("lambda_max = s^2 + M c^2", e.lambda_max, s * s + M * c * c, 0.0, 0.005);
    check_near("lambda_min = s^2", e.lambda_min, s * s, 0.02, 0.0);
    check_near("mu_thesis = 1/(lmax+lmin)", e.mu_thesis, 1.0 / (2 * s * s + M * c * c), 0.0, 0.01);
    bn::flp_eigen e0 = bn::flp_estimate(x, M, true);
    check_near("mean removed: lambda_max = s^2", e0.lambda_max, s * s, 0.02, 0.0);
    check_near("mean-square bound 2/(M r0)", e0.mu_ms_bound, 2.0 / (M * s * s), 0.0, 0.01);
  }
  {
    test_rng r;
    test_rng_seed(&r, 9);
    const long N = 400000;
    const double s = 2e-5;
    std::vector<double> x(N);
    for (double &v : x) v = 1e-4 + s * test_rng_normal(&r);
    // relative sd of an overlapping Allan estimate ~ 1/sqrt(N/m): 1 % at m = 40
    for (long m : {1L, 10L, 40L}) {
      char l[64];
      std::snprintf(l, sizeof l, "Allan deviation of white noise, m = %ld", m);
      check_near(l, bn::allan_deviation(x, 1.0, m), s / std::sqrt(static_cast<double>(m)), 0.0, 0.04);
    }
  }
  return check_failures();
}
