// allan.h: overlapping Allan deviation and the noise terms read off it
// (docs/imu_model.md "Allan deviation"; IEEE Std 952-1997 Annex C; El-Sheimy,
// Hou and Niu, IEEE Trans. Instrum. Meas. 57(1), 2008).
//
// For a uniformly sampled rate y_k (k = 0..N-1, interval dt) with
// theta_j = dt * sum_{k<j} y_k, the overlapping Allan variance at
// tau = m dt is
//   AVAR(tau) = sum_{j=0}^{N-2m} (theta_{j+2m} - 2 theta_{j+m} + theta_j)^2
//               / (2 tau^2 (N - 2m + 1)).
// Readings (units of y and seconds):
//   white     N = ADEV(1 s) * sqrt(1 s) on the -1/2 slope (ARW, VRW); when
//             tau = 1 s is not a multiple of dt, ADEV(tau0) sqrt(tau0) at the
//             smallest tau;
//   bias      B = ADEV / 0.664 at the flat part of the curve: its first
//             local minimum (a flicker floor; white + rate random walk;
//             white + the rising side of a Gauss-Markov bias), or without
//             one the point of smallest |log-log slope| (a Gauss-Markov
//             hump's top), over the taus with at least 8 clusters;
//             when ADEV there is within max(15 %, 2 standard errors,
//             1/sqrt(2 (K - 1)) each for K clusters) of the white line
//             N / sqrt(tau), no flat part is resolved and B is an upper bound;
//   rrw       K = ADEV(tau) sqrt(3 / tau) averaged over the taus past the
//             minimum where the log-log slope lies in [0.3, 0.7]; NaN when
//             there is no +1/2 slope.
#ifndef BN_CLI_ALLAN_H
#define BN_CLI_ALLAN_H

#include <vector>

namespace bn {

struct allan_point {
  double tau_s;
  long m;           // tau / dt
  double adev;      // units of y
  long clusters;    // N / m, non-overlapping clusters
};

// Octave-spaced m = 1, 2, 4, ... with m <= (N - 1) / 2, plus the m giving
// tau = 1 s and 3 s exactly when they are integers.  y is modified
// (mean removed, then cumulated).
std::vector<allan_point> allan_overlapping(std::vector<double> &y, double dt);

struct allan_readings {
  double white = 0.0;        // N (y * sqrt(s))
  double white_tau_s = 0.0;  // tau it was read at
  double bias = 0.0;         // B (y)
  double bias_tau_s = 0.0;   // tau it was read at
  bool bias_resolved = true; // false: ADEV there is within max(15 %, 2
                             // standard errors) of the white line
                             // N / sqrt(tau), so B is only an upper bound
  double rrw = 0.0;          // K (y / sqrt(s)), NaN if absent
};

allan_readings allan_read(const std::vector<allan_point> &c);

}  // namespace bn
#endif
