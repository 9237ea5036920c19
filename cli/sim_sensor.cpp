// sim_sensor.cpp: exact increments and truth (sim_sensor.h).
#include "sim_sensor.h"

#include <algorithm>
#include <cmath>

namespace bn {
namespace sim {

namespace {

const double kPi = 3.14159265358979323846;

// 6-point Gauss-Legendre on [-1, 1]: roots of P6 and w = 2/((1-x^2) P6'(x)^2),
// computed to 30 digits (Abramowitz and Stegun, Table 25.4)
const double kGx[6] = {-0.932469514203152027812301554494, -0.661209386466264513661399595020,
                       -0.238619186083196908630501721681, 0.238619186083196908630501721681,
                       0.661209386466264513661399595020,  0.932469514203152027812301554494};
const double kGw[6] = {0.171324492379170345040296142173, 0.360761573048138607569833513838,
                       0.467913934572691047389870343990, 0.467913934572691047389870343990,
                       0.360761573048138607569833513838, 0.171324492379170345040296142173};

// largest body rotation in one quadrature sub-interval (rad)
const double kMaxTurn = 0.25;

mat3 ecef_to_enu(double lat, double lon)
{
  double C[3][3];
  bn_earth_ecef_to_enu_dcm(lat, lon, C);
  mat3 M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M.m[i][j] = C[i][j];
  return M;
}

}  // namespace

sensor::sensor(const trajectory &traj, const bn_earth &E, double lat0, double lon0, double h0)
    : traj_(traj), E_(E)
{
  bn_earth_geodetic_to_ecef(&E_, lat0, lon0, h0, r0_e_);
  C_w2e_ = transpose(ecef_to_enu(lat0, lon0));
  kinematics k;
  traj_.eval(0.0, k);
  p0_w_ = k.p_w;
}

double sensor::gravity(double lat, double h) const
{
  // bn_earth_gravity()'s formula (conventions.md) in double: bn_earth_gravity
  // returns bn_real, whose float rounding (6e-7 m/s^2) would enter the truth.
  const double *c = E_.g_a;
  double s2 = std::sin(lat) * std::sin(lat);
  return c[0] * (1.0 + c[1] * s2 + c[2] * s2 * s2) + (c[3] + c[4] * s2) * h + c[5] * h * h;
}

namespace {
struct point_eval {
  vec3 w_ib_b, f_b;
  double lat, lon, h;
  vec3 v_l;
  mat3 C_b2l;
};
}  // namespace

static void evaluate(const trajectory &traj, const bn_earth &E, const double r0[3],
                     const mat3 &C_w2e, const vec3 &p0_w, double t, kinematics &k,
                     point_eval &pe, const sensor &sn)
{
  traj.eval(t, k);
  k.p_w = sub(k.p_w, p0_w);
  vec3 dr = mul(C_w2e, k.p_w), rd = mul(C_w2e, k.v_w), rdd = mul(C_w2e, k.a_w);
  double r[3] = {r0[0] + dr.x, r0[1] + dr.y, r0[2] + dr.z};
  bn_earth_ecef_to_geodetic(&E, r, &pe.lat, &pe.lon, &pe.h);
  mat3 C_e2l = ecef_to_enu(pe.lat, pe.lon);
  double g = sn.gravity(pe.lat, pe.h);
  vec3 g_e = tmul(C_e2l, vec3{0, 0, -g});
  vec3 W{0, 0, E.we_rps};
  vec3 f_e = sub(add(rdd, scale(cross(W, rd), 2.0)), g_e);
  mat3 C_b2e = mul(C_w2e, k.C_b2w);
  pe.f_b = tmul(C_b2e, f_e);
  pe.w_ib_b = add(k.w_wb_b, tmul(C_b2e, W));
  pe.v_l = mul(C_e2l, rd);
  pe.C_b2l = mul(C_e2l, C_b2e);
}

void sensor::rates(double t, vec3 &w, vec3 &f) const
{
  kinematics k;
  point_eval pe;
  evaluate(traj_, E_, r0_e_, C_w2e_, p0_w_, t, k, pe, *this);
  w = pe.w_ib_b;
  f = pe.f_b;
}

void sensor::integrate(double ta, double tb, increments &out) const
{
  out.t0_s = ta;
  out.t1_s = tb;
  out.dtheta_b = vec3{};
  out.dv_b = vec3{};
  const std::vector<double> &kn = traj_.knots();
  auto it = std::upper_bound(kn.begin(), kn.end(), ta);
  double a = ta;
  kinematics k;
  point_eval pe;
  // Sum the sub-interval contributions separately so that the knots'
  // splitting does not change a smooth interval's rounding pattern.
  while (a < tb) {
    double b = tb;
    if (it != kn.end() && *it < tb) b = *it++;
    double len = b - a;
    if (len > 0.0) {
      double wmax = traj_.max_rate(a, b) + E_.we_rps;
      int n = std::max(1, static_cast<int>(std::ceil(wmax * len / kMaxTurn)));
      double h = len / n;
      for (int j = 0; j < n; ++j) {
        double c = a + (j + 0.5) * h, hw = 0.5 * h;
        vec3 sw{}, sf{};
        for (int q = 0; q < 6; ++q) {
          evaluate(traj_, E_, r0_e_, C_w2e_, p0_w_, c + hw * kGx[q], k, pe, *this);
          sw = add(sw, scale(pe.w_ib_b, kGw[q]));
          sf = add(sf, scale(pe.f_b, kGw[q]));
        }
        out.dtheta_b = add(out.dtheta_b, scale(sw, hw));
        out.dv_b = add(out.dv_b, scale(sf, hw));
      }
    }
    a = b;
  }
}

void sensor::state(double t, truth &out) const
{
  kinematics k;
  point_eval pe;
  evaluate(traj_, E_, r0_e_, C_w2e_, p0_w_, t, k, pe, *this);
  out.t_s = t;
  out.lat_rad = pe.lat;
  out.lon_rad = pe.lon;
  out.h_m = pe.h;
  out.enu_m = k.p_w;
  out.v_l = pe.v_l;
  out.C_b2l = pe.C_b2l;
  out.md_m = k.md_m;
  out.stationary = k.stationary;
  out.w_ib_b = pe.w_ib_b;
  out.f_b = pe.f_b;
}

bool euler_from_dcm(const mat3 &C, double tol, double &pitch, double &roll, double &azimuth)
{
  double s = C.m[2][1], c = std::sqrt(C.m[2][0] * C.m[2][0] + C.m[2][2] * C.m[2][2]);
  pitch = std::atan2(s, c);
  auto wrap = [](double a) {
    double r = std::fmod(a, 2.0 * kPi);
    if (r < 0) r += 2.0 * kPi;
    if (r >= 2.0 * kPi) r -= 2.0 * kPi;
    return r;
  };
  if (c < std::sin(tol)) {
    roll = 0.0;
    azimuth = wrap(std::atan2(-C.m[1][0], C.m[0][0]));
    return true;
  }
  roll = std::atan2(-C.m[2][0], C.m[2][2]);
  azimuth = wrap(std::atan2(C.m[0][1], C.m[1][1]));
  return false;
}

void drilling_angles(const mat3 &C, const vec3 &a_b, const vec3 &r_b, double &inc, double &azi,
                     double &gtf)
{
  vec3 zt = unit(a_b), yt = unit(sub(r_b, scale(zt, dot(r_b, zt))));
  vec3 t = mul(C, zt), r = mul(C, yt), up{0, 0, 1};
  inc = std::atan2(std::sqrt(t.x * t.x + t.y * t.y), -t.z);
  azi = gtf = 0.0;
  if (inc < 1e-3 || inc > kPi - 1e-3) return;
  azi = std::atan2(t.x, t.y);
  if (azi < 0) azi += 2.0 * kPi;
  vec3 h = unit(sub(up, scale(t, dot(up, t))));
  gtf = std::atan2(dot(t, cross(h, r)), dot(h, r));
  if (gtf < 0) gtf += 2.0 * kPi;
}

}  // namespace sim
}  // namespace bn
