// imu_static.h: exact readings of a stationary IMU, computed here from
// conventions.md (the oracle of the IMU-model tests): with the body axes'
// directions in ENU as the columns of C_b2l, an IMU at rest on the Earth at
// latitude lat reads
//   w_ib_b = C_b2l^T [0, We cos lat, We sin lat]     (constant)
//   f_b    = C_b2l^T [0, 0, g]                        (constant)
// so the exact increments over dt are w_ib_b dt and f_b dt.
// g from the conventions' closed form (Schwarz and Wei) at height h.
#ifndef BN_TEST_IMU_STATIC_H
#define BN_TEST_IMU_STATIC_H

#include <cmath>

namespace imu_test {

const double kWe = 7.292115e-5;
const double kPi = 3.14159265358979323846;

inline double gravity(double lat_rad, double h_m)
{
  const double s = std::sin(lat_rad), s2 = s * s;
  return 9.7803267715 * (1 + 0.0052790414 * s2 + 0.0000232718 * s2 * s2) +
         (-0.000003087691089 + 0.000000004397731 * s2) * h_m + 0.000000000000721 * h_m * h_m;
}

struct static_input {
  double w_b[3], f_b[3];
};

// C: body axes in ENU as columns (C[row][col]).
inline static_input stationary(const double C[3][3], double lat_rad, double h_m)
{
  const double wl[3] = {0.0, kWe * std::cos(lat_rad), kWe * std::sin(lat_rad)};
  const double fl[3] = {0.0, 0.0, gravity(lat_rad, h_m)};
  static_input in;
  for (int i = 0; i < 3; ++i) {
    in.w_b[i] = C[0][i] * wl[0] + C[1][i] * wl[1] + C[2][i] * wl[2];
    in.f_b[i] = C[0][i] * fl[0] + C[1][i] * fl[1] + C[2][i] * fl[2];
  }
  return in;
}

// Level, body y toward North: C = I (x East, y North, z Up).
inline void level_north(double C[3][3])
{
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[i][j] = i == j ? 1.0 : 0.0;
}

// Body axis k pointing up (sign +1) or down (-1); the next axis (k+1 mod 3)
// toward North; the third completes a right-handed triad.
inline void axis_up(int k, int sign, double C[3][3])
{
  double e[3][3] = {};  // e[axis] = its ENU direction
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  e[k][2] = sign;
  e[k1][1] = 1.0;
  // e[k2] = e[k] x e[k1]
  e[k2][0] = e[k][1] * e[k1][2] - e[k][2] * e[k1][1];
  e[k2][1] = e[k][2] * e[k1][0] - e[k][0] * e[k1][2];
  e[k2][2] = e[k][0] * e[k1][1] - e[k][1] * e[k1][0];
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < 3; ++r) C[r][a] = e[a][r];
}

}  // namespace imu_test
#endif
