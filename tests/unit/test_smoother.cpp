// test_smoother: the RTS smoother of cli/postprocess.h against the exact
// fixed-interval answer of the same linear-Gaussian problem, the batch
// least-squares solution over all epochs at once (the smoother is its
// recursive form, Rauch, Tung & Striebel 1965).
//
// Model: constant velocity, x = [p, v], x(k+1) = Phi x(k) + w,
// Phi = [1 T; 0 1], Q = q [T^3/3 T^2/2; T^2/2 T]; z(k) = p(k) + v, R = r.
// The forward filter is run closed-loop as bn_ekf runs: after each update
// the error estimate dx = -(K nu) (estimate minus truth of the nominal) is
// "fed back" and reported to the smoother's hook with P_f, then the
// prediction is reported with Phi and P_p.  The smoothed states must equal
// the batch solution to rounding, and the smoothed variances the diagonal
// of the batch information matrix's inverse.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "check.h"
#include "postprocess.h"
#include "testrng.h"

using namespace bn;

int main()
{
  const int N = 40, n = 2;
  const double T = 0.5, q = 0.04, r = 0.25, p0 = 4.0, v0s = 1.0;
  bn_test_rng rng = {99u, 0, 0.0};
  // truth and measurements
  std::vector<double> zp(N);
  double pt = 1.0, vt = 0.3;
  for (int k = 0; k < N; ++k) {
    if (k > 0) {
      double a = std::sqrt(q) * bn_test_randn(&rng);  // white acceleration, approx.
      pt += vt * T + 0.5 * a * T;
      vt += a;
    }
    zp[k] = pt + std::sqrt(r) * bn_test_randn(&rng);
  }
  double Phi[2][2] = {{1, T}, {0, 1}};
  double Q[2][2] = {{q * T * T * T / 3, q * T * T / 2}, {q * T * T / 2, q * T}};

  // forward filter, closed loop, reporting to the smoother
  static bn_ekf f;  // only n, P, Phi, x_fed are read by the hook
  f.n = n;
  rts_smoother sm;
  std::string err;
  check_true("smoother opens", sm.open(n, err));
  double x[2] = {0.0, 0.0}, P[2][2] = {{p0, 0}, {0, v0s}};
  std::vector<double> xf(2 * N);
  for (int k = 0; k < N; ++k) {
    if (k > 0) {
      // BEFORE: P_f(k-1), its corrections (already in f.x_fed)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) f.P[i][j] = P[i][j];
      rts_smoother::hook(&sm, &f, BN_EKF_HOOK_BEFORE_PREDICT);
      double xn[2] = {x[0] + T * x[1], x[1]}, Pn[2][2];
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          double s = 0;
          for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b) s += Phi[i][a] * P[a][b] * Phi[j][b];
          Pn[i][j] = s + Q[i][j];
        }
      x[0] = xn[0];
      x[1] = xn[1];
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          P[i][j] = Pn[i][j];
          f.P[i][j] = Pn[i][j];
          f.Phi[i][j] = Phi[i][j];
        }
      rts_smoother::hook(&sm, &f, BN_EKF_HOOK_AFTER_PREDICT);
    }
    // update with z = p
    double S = P[0][0] + r, K0 = P[0][0] / S, K1 = P[1][0] / S, nu = zp[k] - x[0];
    x[0] += K0 * nu;
    x[1] += K1 * nu;
    double P00 = (1 - K0) * P[0][0], P01 = (1 - K0) * P[0][1], P11 = P[1][1] - K1 * P[0][1];
    P[0][0] = P00;
    P[0][1] = P[1][0] = P01;
    P[1][1] = P11;
    f.x_fed[0] = -K0 * nu;  // estimate-minus-truth error the nominal had
    f.x_fed[1] = -K1 * nu;
    xf[2 * k] = x[0];
    xf[2 * k + 1] = x[1];
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) f.P[i][j] = P[i][j];
  check_true("smoother finish", sm.finish(&f, err));
  check_true("smoother run", sm.run(err));
  check_true("epochs recorded", sm.epochs() == static_cast<std::size_t>(N));

  // batch: minimise (x0 - 0)' P0^-1 (x0) + sum (z - p)^2/r + sum w' Q^-1 w
  const int M = 2 * N;
  std::vector<double> H(M * M, 0.0), g(M, 0.0);
  double Qi[2][2], det = Q[0][0] * Q[1][1] - Q[0][1] * Q[1][0];
  Qi[0][0] = Q[1][1] / det; Qi[1][1] = Q[0][0] / det; Qi[0][1] = Qi[1][0] = -Q[0][1] / det;
  H[0] += 1 / p0;
  H[1 * M + 1] += 1 / v0s;
  for (int k = 0; k < N; ++k) {
    H[(2 * k) * M + 2 * k] += 1 / r;
    g[2 * k] += zp[k] / r;
  }
  for (int k = 0; k + 1 < N; ++k) {
    // residual w = x(k+1) - Phi x(k): J = [-Phi I] over (x_k, x_k+1)
    double J[2][4] = {{-1, -T, 1, 0}, {0, -1, 0, 1}};
    int idx[4] = {2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3};
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        double s = 0;
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) s += J[i][a] * Qi[i][j] * J[j][b];
        H[idx[a] * M + idx[b]] += s;
      }
  }
  // solve H xs = g and invert H (Gauss-Jordan, small)
  std::vector<double> A = H, I(M * M, 0.0), xs = g;
  for (int i = 0; i < M; ++i) I[i * M + i] = 1.0;
  for (int c = 0; c < M; ++c) {
    double piv = A[c * M + c];
    for (int j = 0; j < M; ++j) { A[c * M + j] /= piv; I[c * M + j] /= piv; }
    xs[c] /= piv;
    for (int rr = 0; rr < M; ++rr) {
      if (rr == c) continue;
      double fct = A[rr * M + c];
      if (fct == 0) continue;
      for (int j = 0; j < M; ++j) { A[rr * M + j] -= fct * A[c * M + j]; I[rr * M + j] -= fct * I[c * M + j]; }
      xs[rr] -= fct * xs[c];
    }
  }
  double worst_x = 0, worst_s = 0;
  for (int k = 0; k < N; ++k) {
    const double *e = sm.err_s(static_cast<std::size_t>(k));
    const double *sg = sm.sigma_s(static_cast<std::size_t>(k));
    for (int i = 0; i < 2; ++i) {
      double smoothed = xf[2 * k + i] - e[i];
      worst_x = std::fmax(worst_x, std::fabs(smoothed - xs[2 * k + i]));
      worst_s = std::fmax(worst_s, std::fabs(sg[i] - std::sqrt(I[(2 * k + i) * M + 2 * k + i])));
    }
  }
  std::printf("smoothed vs batch: worst state difference %.3e, worst sigma difference %.3e\n",
              worst_x, worst_s);
  // double: rounding of a 80 x 80 Gauss-Jordan and the RTS recursion, 1e-9
  // relative to states and sigmas of order 1.  float: the hook reads P, Phi
  // and the corrections from the float bn_ekf, 6e-8 relative each; over 40
  // epochs 1e-6 bounds it (measured 1.1e-7)
  const double tol = BN_REAL_IS_FLOAT ? 1e-6 : 1e-9;
  check_near("smoothed states = batch least squares", worst_x, 0.0, tol, 0.0);
  check_near("smoothed sigmas = sqrt(diag(batch information^-1))", worst_s, 0.0, tol, 0.0);
  return check_failures();
}
