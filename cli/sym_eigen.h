// sym_eigen.h: eigenvalues and eigenvectors of a real symmetric matrix by
// the cyclic Jacobi method (Golub & Van Loan, Matrix Computations, 4th ed.,
// sec. 8.5): rotations until every off-diagonal element is below
// 1e-15 of the Frobenius norm.  O(n^3) per sweep, a handful of sweeps; used
// host-side for the calibration's observability check (4 x 4) and the FLP
// step size (M x M autocorrelation, M <= a few hundred).
#ifndef BN_CLI_SYM_EIGEN_H
#define BN_CLI_SYM_EIGEN_H

#include <vector>

namespace bn {

// A: n x n row-major symmetric (only read).  Returns the eigenvalues in
// ascending order; V (if not null) receives the eigenvectors as columns,
// row-major n x n, in the same order.
std::vector<double> sym_eigen(const std::vector<double> &A, int n, std::vector<double> *V);

}  // namespace bn
#endif
