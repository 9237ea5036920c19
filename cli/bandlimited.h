// bandlimited.h: band-limited random signal with exact integrals, for the
// IMU model's parasitic vibration oscillation and for the simulator's
// vibration motion (docs/imu_model.md "Band-limited vibration").
//
//   a(t) = sum_k A cos(w_k t + p_k),  k = 0..K-1,  A = rms * sqrt(2/K)
//
// with w_k = 2 pi f_k, f_k jittered-stratified over [f_lo, f_hi] (one
// frequency drawn uniformly in each of K equal sub-bands) and p_k uniform in
// [0, 2 pi), all drawn once from the rng.  The time-averaged mean square of
// a(t) is exactly rms^2 (for distinct frequencies, over a long window).
// Its antiderivatives are closed form, so a sensor increment or a motion
// derived from it is exact:
//   v(t) = sum A/w_k sin(w_k t + p_k)        (v' = a, zero mean)
//   x(t) = -sum A/w_k^2 cos(w_k t + p_k)     (x' = v, zero mean)
// For motion: x is displacement (m), v velocity (m/s), a acceleration
// (m/s^2) with rms given in m/s^2; for a rate: a is the rate, v the angle.
// A sinusoid's peak-to-peak level is 2 sqrt(2) rms: rms_from_pp() uses that
// convention to turn the thesis's "g p-p" into an rms.
#ifndef BN_CLI_BANDLIMITED_H
#define BN_CLI_BANDLIMITED_H

#include <vector>

#include "rng.h"

namespace bn {

class bandlimited {
 public:
  bandlimited() = default;
  // rms > 0 (units of a), 0 < f_lo < f_hi (Hz), K >= 1 components.
  bandlimited(rng &g, double rms, double f_lo_hz, double f_hi_hz, int K = 32);

  double a(double t) const;  // signal at t (s)
  double v(double t) const;  // first antiderivative
  double x(double t) const;  // second antiderivative
  // exact integral of a over [t0, t1]: v(t1) - v(t0)
  double integral(double t0, double t1) const { return v(t1) - v(t0); }
  double rms() const { return rms_; }
  // rms of the T-second running average of a (T > 0): the average shrinks
  // each component by sinc(w_k T / 2) = sin(w_k T/2) / (w_k T/2), so
  //   rms_T = A sqrt(sum_k sinc^2(w_k T / 2) / 2).
  double rms_of_average(double T) const;
  static double rms_from_pp(double pp) { return pp / 2.8284271247461903; }

 private:
  double rms_ = 0.0, amp_ = 0.0;
  std::vector<double> w_, p_;
};

}  // namespace bn
#endif
