// bandlimited.cpp: see bandlimited.h.
#include "bandlimited.h"

#include <cmath>

namespace bn {

bandlimited::bandlimited(rng &g, double rms, double f_lo_hz, double f_hi_hz, int K)
    : rms_(rms), amp_(rms * std::sqrt(2.0 / K))
{
  const double two_pi = 6.283185307179586;
  const double df = (f_hi_hz - f_lo_hz) / K;
  for (int k = 0; k < K; ++k) {
    w_.push_back(two_pi * (f_lo_hz + (k + g.uniform()) * df));
    p_.push_back(two_pi * g.uniform());
  }
}

double bandlimited::rms_of_average(double T) const
{
  double s = 0.0;
  for (double w : w_) {
    const double h = 0.5 * w * T;
    const double sc = h == 0.0 ? 1.0 : std::sin(h) / h;
    s += sc * sc;
  }
  return amp_ * std::sqrt(0.5 * s);
}

double bandlimited::a(double t) const
{
  double s = 0.0;
  for (std::size_t k = 0; k < w_.size(); ++k) s += std::cos(w_[k] * t + p_[k]);
  return amp_ * s;
}

double bandlimited::v(double t) const
{
  double s = 0.0;
  for (std::size_t k = 0; k < w_.size(); ++k) s += std::sin(w_[k] * t + p_[k]) / w_[k];
  return amp_ * s;
}

double bandlimited::x(double t) const
{
  double s = 0.0;
  for (std::size_t k = 0; k < w_.size(); ++k)
    s -= std::cos(w_[k] * t + p_[k]) / (w_[k] * w_[k]);
  return amp_ * s;
}

}  // namespace bn
