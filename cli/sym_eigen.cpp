// sym_eigen.cpp: cyclic Jacobi eigen solver (sym_eigen.h).
#include "sym_eigen.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bn {

std::vector<double> sym_eigen(const std::vector<double> &A0, int n, std::vector<double> *Vout)
{
  std::vector<double> A(A0), V(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) V[static_cast<std::size_t>(i) * n + i] = 1.0;
  auto a = [&](int i, int j) -> double & { return A[static_cast<std::size_t>(i) * n + j]; };
  double fro = 0.0;
  for (double x : A) fro += x * x;
  fro = std::sqrt(fro);
  for (int sweep = 0; sweep < 60; ++sweep) {
    double off = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) off += a(i, j) * a(i, j);
    if (std::sqrt(off) <= 1e-15 * fro || fro == 0.0) break;
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) {
        double apq = a(p, q);
        if (apq == 0.0) continue;
        // rotation angle that zeroes a(p,q) (Golub & Van Loan alg. 8.5.1)
        double tau = (a(q, q) - a(p, p)) / (2.0 * apq);
        double t = (tau >= 0 ? 1.0 : -1.0) / (std::fabs(tau) + std::sqrt(1.0 + tau * tau));
        double c = 1.0 / std::sqrt(1.0 + t * t), s = t * c;
        for (int k = 0; k < n; ++k) {
          double akp = a(k, p), akq = a(k, q);
          a(k, p) = c * akp - s * akq;
          a(k, q) = s * akp + c * akq;
        }
        for (int k = 0; k < n; ++k) {
          double apk = a(p, k), aqk = a(q, k);
          a(p, k) = c * apk - s * aqk;
          a(q, k) = s * apk + c * aqk;
        }
        for (int k = 0; k < n; ++k) {
          double vkp = V[static_cast<std::size_t>(k) * n + p], vkq = V[static_cast<std::size_t>(k) * n + q];
          V[static_cast<std::size_t>(k) * n + p] = c * vkp - s * vkq;
          V[static_cast<std::size_t>(k) * n + q] = s * vkp + c * vkq;
        }
      }
  }
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int x, int y) { return a(x, x) < a(y, y); });
  std::vector<double> ev(n);
  for (int i = 0; i < n; ++i) ev[i] = a(idx[i], idx[i]);
  if (Vout) {
    Vout->assign(static_cast<std::size_t>(n) * n, 0.0);
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n; ++i)
        (*Vout)[static_cast<std::size_t>(k) * n + i] = V[static_cast<std::size_t>(k) * n + idx[i]];
  }
  return ev;
}

}  // namespace bn
