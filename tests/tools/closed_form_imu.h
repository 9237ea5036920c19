// closed_form_imu.h: an error-free LN-200 at rest on the Earth, turned at
// constant rates about its own body axes, with the EXACT interval integrals
// of what its gyros and accelerometers sense, in closed form.
//
// This is the oracle for the replay tests (data/README.md), written apart
// from the core: it uses none of src/ or include/borenav/ (its own 3x3
// algebra, Earth rate and gravity from conventions.md), so the mechanization
// is checked against physics, not against itself.
//
// Motion.  The IMU's position is fixed (lat, lon, h); a profile is a list of
// segments [t0, t1) in each of which the body turns relative to the
// local-level frame l at a constant rate w about one body axis u (w = 0: a
// hold).  With C_s the body-to-local DCM at the segment's start and K = [u x],
//   C_b2l(t) = C_s exp(theta K),  theta = w (t - t0)            (Rodrigues)
//   w_ib_b(t) = w u + C_b2l(t)^T w_ie_l,  w_ie_l = We [0, cos lat, sin lat]
//   f_b(t)    = C_b2l(t)^T [0, 0, g(lat, h)]      (at rest: f = -gravity)
// and the integrals over (a, b] inside a segment are, with L = b - a,
// theta_m the mid-interval angle and D = w L,
//   int exp(-theta K) dt = L I - S K + Cc K^2
//   S  = int sin(theta) dt     = L sin(theta_m) sinc(D/2)
//   Cc = int 1 - cos(theta) dt = L (2 sin^2(theta_m/2) + cos(theta_m)(1 - sinc(D/2)))
// (product-to-sum identities; no cancellation for small L).  An interval
// that spans segment boundaries is split and summed.
#ifndef BN_TESTS_CLOSED_FORM_IMU_H
#define BN_TESTS_CLOSED_FORM_IMU_H

#include <cmath>
#include <vector>

namespace cf {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kWe = 7.292115e-5;  // WGS84 Earth rate (rad/s), conventions.md

// The thesis's normal gravity (conventions.md), m/s^2.
inline double gravity(double lat_rad, double h_m)
{
  const double s2 = std::sin(lat_rad) * std::sin(lat_rad);
  return 9.7803267715 * (1.0 + 0.0052790414 * s2 + 0.0000232718 * s2 * s2) +
         (-0.000003087691089 + 0.000000004397731 * s2) * h_m + 0.000000000000721 * h_m * h_m;
}

struct mat3 {
  double m[3][3];
};

inline mat3 mul(const mat3 &A, const mat3 &B)
{
  mat3 C{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) C.m[i][j] += A.m[i][k] * B.m[k][j];
  return C;
}

// The body-to-local DCM of conventions.md from pitch, roll, azimuth (rad).
inline mat3 dcm_from_euler(double pitch, double roll, double azimuth)
{
  const double cth = std::cos(pitch), sth = std::sin(pitch);
  const double cph = std::cos(roll), sph = std::sin(roll);
  const double cps = std::cos(azimuth), sps = std::sin(azimuth);
  return mat3{{{cps * cph + sps * sth * sph, sps * cth, cps * sph - sps * sth * cph},
               {-sps * cph + cps * sth * sph, cps * cth, -sps * sph - cps * sth * cph},
               {-cth * sph, sth, cth * cph}}};
}

// pitch = asin(R32), roll = atan2(-R31, R33), azimuth = atan2(R12, R22) in [0, 2 pi).
inline void euler_from_dcm(const mat3 &C, double &pitch, double &roll, double &azimuth)
{
  double s = C.m[2][1];
  pitch = std::asin(s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s));
  roll = std::atan2(-C.m[2][0], C.m[2][2]);
  azimuth = std::atan2(C.m[0][1], C.m[1][1]);
  if (azimuth < 0.0) azimuth += 2.0 * kPi;
}

// exp(theta [e_axis x]): rotation by theta about a body axis.
inline mat3 axis_rotation(int axis, double theta)
{
  const double c = std::cos(theta), s = std::sin(theta);
  mat3 R{};
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  R.m[axis][axis] = 1.0;
  R.m[i][i] = c;
  R.m[j][j] = c;
  R.m[j][i] = s;  // e_i -> c e_i + s e_j (right-handed about e_axis)
  R.m[i][j] = -s;
  return R;
}

inline void cross(const double a[3], const double b[3], double o[3])
{
  o[0] = a[1] * b[2] - a[2] * b[1];
  o[1] = a[2] * b[0] - a[0] * b[2];
  o[2] = a[0] * b[1] - a[1] * b[0];
}

// sinc(x) = sin(x)/x and 1 - sinc(x), accurate for small x
inline double sinc(double x) { return std::fabs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }
inline double one_minus_sinc(double x)
{
  const double x2 = x * x;
  if (std::fabs(x) < 0.1)  // series to x^10: error below 1e-17 relative here
    return x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0 * (1.0 - x2 / 110.0))));
  return 1.0 - std::sin(x) / x;
}

struct segment {
  double t0, t1;   // s
  int axis;        // 0 = body x, 1 = y, 2 = z
  double rate_rps; // turn rate about that axis relative to l (rad/s); 0 = hold
};

class imu {
 public:
  // lat, lon (rad), h (m); initial attitude (rad); segments contiguous from
  // t = 0 (after the last one the IMU holds still).
  imu(double lat, double lon, double h, double pitch0, double roll0, double azimuth0,
      std::vector<segment> segs)
      : lat_(lat), lon_(lon), h_(h), segs_(std::move(segs))
  {
    w_ie_l_[0] = 0.0;
    w_ie_l_[1] = kWe * std::cos(lat);
    w_ie_l_[2] = kWe * std::sin(lat);
    f_l_[0] = f_l_[1] = 0.0;
    f_l_[2] = gravity(lat, h);
    mat3 C = dcm_from_euler(pitch0, roll0, azimuth0);
    double t = 0.0;
    for (segment &s : segs_) {
      s.t0 = t;  // contiguous by construction
      start_.push_back(C);
      C = mul(C, axis_rotation(s.axis, s.rate_rps * (s.t1 - s.t0)));
      t = s.t1;
    }
    segs_.push_back({t, 1e300, 2, 0.0});  // hold forever after
    start_.push_back(C);
  }

  double lat() const { return lat_; }
  double lon() const { return lon_; }
  double h() const { return h_; }
  double end_of_motion() const { return segs_.back().t0; }

  // C_b2l at time t (s), t >= 0
  mat3 attitude(double t) const
  {
    std::size_t i = find(t);
    const segment &s = segs_[i];
    return mul(start_[i], axis_rotation(s.axis, s.rate_rps * (t - s.t0)));
  }

  // Exact integrals over (a, b] of w_ib_b (rad) and f_b (m/s).
  void increments(double a, double b, double dtheta[3], double dv[3]) const
  {
    dtheta[0] = dtheta[1] = dtheta[2] = dv[0] = dv[1] = dv[2] = 0.0;
    for (std::size_t i = find(a); i < segs_.size() && segs_[i].t0 < b; ++i) {
      const segment &s = segs_[i];
      const double lo = a > s.t0 ? a : s.t0, hi = b < s.t1 ? b : s.t1;
      if (hi <= lo) continue;
      // the Earth rate and gravity in the body axes at the segment start
      const mat3 &C = start_[i];
      double we_b[3], f_b[3];
      for (int r = 0; r < 3; ++r) {
        we_b[r] = C.m[0][r] * w_ie_l_[0] + C.m[1][r] * w_ie_l_[1] + C.m[2][r] * w_ie_l_[2];
        f_b[r] = C.m[0][r] * f_l_[0] + C.m[1][r] * f_l_[1] + C.m[2][r] * f_l_[2];
      }
      const double L = hi - lo, w = s.rate_rps;
      const double th_m = w * (0.5 * (lo + hi) - s.t0), half = 0.5 * w * L;
      const double S = L * std::sin(th_m) * sinc(half);
      const double sh = std::sin(0.5 * th_m);
      const double Cc = L * (2.0 * sh * sh + std::cos(th_m) * one_minus_sinc(half));
      double u[3] = {0.0, 0.0, 0.0};
      u[s.axis] = 1.0;
      apply(u, L, S, Cc, we_b, dtheta);
      apply(u, L, S, Cc, f_b, dv);
      dtheta[s.axis] += w * L;
    }
  }

 private:
  // acc += (L I - S K + Cc K^2) v, K = [u x]
  static void apply(const double u[3], double L, double S, double Cc, const double v[3],
                    double acc[3])
  {
    double kv[3], kkv[3];
    cross(u, v, kv);
    cross(u, kv, kkv);
    for (int r = 0; r < 3; ++r) acc[r] += L * v[r] - S * kv[r] + Cc * kkv[r];
  }

  std::size_t find(double t) const
  {
    std::size_t i = 0;
    while (i + 1 < segs_.size() && t >= segs_[i].t1) ++i;
    return i;
  }

  double lat_, lon_, h_;
  double w_ie_l_[3], f_l_[3];
  std::vector<segment> segs_;
  std::vector<mat3> start_;
};

// The bundled sample's motion (data/README.md): 600 s at rest (alignment),
// then 1 deg/s turns about body z, x, y and back, each followed by a hold.
// repeat > 1 chains the turns again (for long logs; the attitude carries on).
inline std::vector<segment> sample_profile(int repeat = 1)
{
  const double r = 1.0 * kDeg;  // 1 deg/s
  const segment turns[] = {
      {0, 90, 2, r},   {0, 60, 2, 0},  // about z by +90 deg, hold 60 s
      {0, 45, 0, r},   {0, 60, 0, 0},  // about x by +45 deg
      {0, 60, 1, r},   {0, 60, 1, 0},  // about y by +60 deg
      {0, 60, 1, -r},  {0, 60, 1, 0},  // about y by -60 deg
      {0, 45, 0, -r},  {0, 60, 0, 0},  // about x by -45 deg
      {0, 180, 2, -r}, {0, 120, 2, 0}, // about z by -180 deg, hold 120 s
  };
  std::vector<segment> segs;
  double t = 600.0;
  segs.push_back({0.0, t, 2, 0.0});
  for (int k = 0; k < repeat; ++k)
    for (const segment &s : turns) {
      double len = s.t1;  // the table holds lengths
      segs.push_back({t, t + len, s.axis, s.rate_rps});
      t += len;
    }
  return segs;
}

// The thesis site (conventions.md) and the sample's start attitude (deg).
constexpr double kSiteLatDeg = 51.0794278, kSiteLonDeg = -114.132858, kSiteH = 1106.6;
constexpr double kPitch0Deg = 2.0, kRoll0Deg = -1.5, kAzimuth0Deg = 30.0;

}  // namespace cf
#endif
