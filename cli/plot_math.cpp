// plot_math.cpp: see plot_math.h.
#include "plot_math.h"

#include <algorithm>
#include <cmath>

namespace bn {

namespace {
const double kPi = 3.14159265358979323846;
const double D2R = kPi / 180.0, R2D = 180.0 / kPi;
double clamp1(double v) { return std::max(-1.0, std::min(1.0, v)); }
}  // namespace

void euler_dcm(double th, double ph, double ps, double R[3][3])
{
  const double cth = std::cos(th), sth = std::sin(th), cph = std::cos(ph), sph = std::sin(ph),
               cps = std::cos(ps), sps = std::sin(ps);
  R[0][0] = cps * cph + sps * sth * sph;
  R[0][1] = sps * cth;
  R[0][2] = cps * sph - sps * sth * cph;
  R[1][0] = -sps * cph + cps * sth * sph;
  R[1][1] = cps * cth;
  R[1][2] = -sps * sph - cps * sth * cph;
  R[2][0] = -cth * sph;
  R[2][1] = sth;
  R[2][2] = cth * cph;
}

void drilling_angles(double pitch, double roll, double azi, double &inc, double &bazi, double &gtf)
{
  double R[3][3];
  euler_dcm(pitch * D2R, roll * D2R, azi * D2R, R);
  const double t[3] = {-R[0][2], -R[1][2], -R[2][2]};  // R a_b, a_b = -z
  const double r[3] = {R[0][1], R[1][1], R[2][1]};     // R r_b, r_b = +y
  inc = std::acos(clamp1(-t[2])) * R2D;
  if (inc < 0.1 || inc > 179.9) {
    bazi = gtf = NAN;
    return;
  }
  bazi = std::atan2(t[0], t[1]) * R2D;
  if (bazi < 0) bazi += 360;
  // high side: Up minus its component along t, normalised
  double hs[3] = {-t[2] * t[0], -t[2] * t[1], 1 - t[2] * t[2]};
  const double hn = std::sqrt(hs[0] * hs[0] + hs[1] * hs[1] + hs[2] * hs[2]);
  for (double &c : hs) c /= hn;
  const double hxr[3] = {hs[1] * r[2] - hs[2] * r[1], hs[2] * r[0] - hs[0] * r[2],
                         hs[0] * r[1] - hs[1] * r[0]};
  gtf = std::atan2(t[0] * hxr[0] + t[1] * hxr[1] + t[2] * hxr[2],
                   hs[0] * r[0] + hs[1] * r[1] + hs[2] * r[2]) *
        R2D;
  if (gtf < 0) gtf += 360;
}

void attitude_error(double pe, double re, double ae, double pt, double rt, double at,
                    double out[3])
{
  double Ce[3][3], Ct[3][3], E[3][3];
  euler_dcm(pe * D2R, re * D2R, ae * D2R, Ce);
  euler_dcm(pt * D2R, rt * D2R, at * D2R, Ct);
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) {
      E[a][c] = 0;
      for (int m = 0; m < 3; ++m) E[a][c] += Ce[a][m] * Ct[c][m];
    }
  out[0] = std::asin(clamp1(0.5 * (E[2][1] - E[1][2]))) * R2D;
  out[1] = std::asin(clamp1(0.5 * (E[0][2] - E[2][0]))) * R2D;
  out[2] = -std::asin(clamp1(0.5 * (E[1][0] - E[0][1]))) * R2D;
}

void cov_ellipse(double sxx, double sxy, double syy, double &a, double &b, double &ang)
{
  const double m = 0.5 * (sxx + syy), d = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  a = std::sqrt(std::max(0.0, m + d));
  b = std::sqrt(std::max(0.0, m - d));
  ang = 0.5 * std::atan2(2 * sxy, sxx - syy);
}

}  // namespace bn
