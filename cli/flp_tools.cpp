// flp_tools.cpp: FLP step-size estimate and Allan deviation (flp_tools.h).
#include "flp_tools.h"

#include <cmath>

#include "sym_eigen.h"

namespace bn {

flp_eigen flp_estimate(const std::vector<double> &x0, int M, bool remove_mean)
{
  flp_eigen e;
  std::size_t N = x0.size();
  if (N == 0 || M < 1) return e;
  std::vector<double> x(x0);
  if (remove_mean) {
    double m = 0.0;
    for (double v : x) m += v;
    m /= static_cast<double>(N);
    for (double &v : x) v -= m;
  }
  std::vector<double> r(static_cast<std::size_t>(M), 0.0);
  for (int k = 0; k < M; ++k) {
    double s = 0.0;
    for (std::size_t n = 0; n + static_cast<std::size_t>(k) < N; ++n) s += x[n] * x[n + k];
    r[k] = s / static_cast<double>(N);
  }
  std::vector<double> R(static_cast<std::size_t>(M) * M);
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < M; ++j) R[static_cast<std::size_t>(i) * M + j] = r[std::abs(i - j)];
  std::vector<double> ev = sym_eigen(R, M, nullptr);
  e.lambda_min = ev.front();
  e.lambda_max = ev.back();
  e.power = r[0];
  e.mu_thesis = 1.0 / (e.lambda_max + e.lambda_min);
  e.mu_ms_bound = 2.0 / (M * r[0]);
  return e;
}

double allan_deviation(const std::vector<double> &rate, double dt, long m)
{
  long N = static_cast<long>(rate.size());
  if (m < 1 || 2 * m >= N) return 0.0;
  std::vector<double> th(static_cast<std::size_t>(N) + 1, 0.0);
  for (long k = 0; k < N; ++k) th[k + 1] = th[k] + rate[k] * dt;
  double s = 0.0;
  long cnt = 0;
  for (long k = 0; k + 2 * m <= N; ++k) {
    double d = th[k + 2 * m] - 2.0 * th[k + m] + th[k];
    s += d * d;
    ++cnt;
  }
  double tau = static_cast<double>(m) * dt;
  return std::sqrt(s / (2.0 * tau * tau * static_cast<double>(cnt)));
}

}  // namespace bn
