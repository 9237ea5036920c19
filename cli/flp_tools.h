// flp_tools.h: host-side helpers for the forward linear predictor
// (docs/flp.md): the thesis's step size 1/(lambda_max + lambda_min) of the
// tap-input autocorrelation matrix, estimated from data.
//
// Estimate: the biased autocorrelation r(k) = (1/N) sum_{n=0}^{N-1-k}
// x(n) x(n+k), k = 0..M-1, of the window x (with or without its mean
// removed), which makes the M x M Toeplitz matrix R = [r(|i-j|)] positive
// semi-definite (Haykin, Adaptive Filter Theory, sec. 1.5); its extreme
// eigenvalues by the Jacobi method (sym_eigen.h).
#ifndef BN_CLI_FLP_TOOLS_H
#define BN_CLI_FLP_TOOLS_H

#include <vector>

namespace bn {

struct flp_eigen {
  double lambda_min = 0, lambda_max = 0;
  double power = 0;       // r(0), the mean square of x
  double mu_thesis = 0;   // 1 / (lambda_max + lambda_min)   (thesis eq. 2.23)
  double mu_ms_bound = 0; // 2 / (M r(0)) = 2 / trace(R)     (mean-square bound)
};

flp_eigen flp_estimate(const std::vector<double> &x, int M, bool remove_mean);

// Overlapping Allan deviation of a rate signal sampled every dt at cluster
// time m dt (IEEE Std 952, annex C).
double allan_deviation(const std::vector<double> &rate, double dt, long m);

}  // namespace bn
#endif
