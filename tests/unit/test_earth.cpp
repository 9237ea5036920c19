// test_earth.cpp: the WGS84 Earth model (src/earth.c) against GeographicLib
// (Ellipsoid, Geocentric, NormalGravity: independent implementations of the
// same ellipsoid) and against closed forms computed here.
//
// Oracles are evaluated in double from the bn_real value passed to the
// library, so the float build is judged on its own arithmetic.  Grids report
// their largest error in one check; docs/earth.md quotes these figures.
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Ellipsoid.hpp>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/NormalGravity.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "borenav/bn_earth.h"
#include "check.h"

using GeographicLib::Ellipsoid;
using GeographicLib::Geocentric;
using GeographicLib::NormalGravity;

namespace {

const double PI = 3.14159265358979323846;
const double DEG = PI / 180.0;
const double EPS_R = static_cast<double>(BN_EPS);

double D(bn_real x) { return static_cast<double>(x); }
bn_real R(double x) { return static_cast<bn_real>(x); }

// Relative tolerance of a bn_real closed form of a few operations (a sqrt, a
// division, a sine): each rounds by eps/2; 8 eps covers them with margin.
// Measured maxima: double <= 1.5e-16, float <= 1.4e-7 relative.
const double TOL_REL = 8 * EPS_R;

// C_e2l from GeographicLib: Forward's M maps ENU components to ECEF ones
// (v_e = M v_l), so C_e2l = M^T.
void glib_c_e2l(double lat_deg, double lon_deg, double C[3][3])
{
  std::vector<double> M(9);
  double X, Y, Z;
  Geocentric::WGS84().Forward(lat_deg, lon_deg, 0.0, X, Y, Z, M);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[i][j] = M[3 * j + i];
}

void test_constants()
{
  const bn_earth *E = bn_earth_wgs84();
  const Ellipsoid &W = Ellipsoid::WGS84();
  check_near("WGS84 a (m) vs GeographicLib", E->a_m, GeographicLib::Constants::WGS84_a(), 0, 0);
  // e^2 = f (2 - f) to double precision (conventions.md prints it rounded
  // to 12 digits, 6.69437999014e-3, which would move ECEF z by 8e-9 m)
  check_near("WGS84 e^2 = f(2 - f) vs GeographicLib", E->e2, W.EccentricitySq(), 2e-18, 0);
  check_near("WGS84 e^2 = conventions.md's 12 digits", E->e2, 6.69437999014e-3, 5e-15, 0);
  check_near("WGS84 We (rad/s) vs GeographicLib", E->we_rps,
             GeographicLib::Constants::WGS84_omega(), 0, 0);
  const bn_earth *T = bn_earth_thesis();
  check_near("thesis We (Appendix A)", T->we_rps, 7.291597763887421e-5, 0, 0);
  check_near("thesis e^2 (Appendix A)", T->e2, 6.694380035512815e-3, 0, 0);
}

void test_radii()
{
  const bn_earth *E = bn_earth_wgs84();
  const Ellipsoid &W = Ellipsoid::WGS84();
  double eM = 0, eN = 0, eMc = 0;
  for (int k = -180; k <= 180; ++k) {
    bn_real lat = R(k * 0.5 * DEG);
    double lat_deg = D(lat) / DEG;
    bn_real M, N;
    bn_earth_radii(E, lat, &M, &N);
    double Mw = W.MeridionalCurvatureRadius(lat_deg);
    double Nw = W.TransverseCurvatureRadius(lat_deg);
    eM = std::max(eM, std::fabs(D(M) - Mw) / Mw);
    eN = std::max(eN, std::fabs(D(N) - Nw) / Nw);
    // closed form of conventions.md in double, from GeographicLib's a, e^2
    double s = std::sin(D(lat)), e2 = W.EccentricitySq(), a = W.EquatorialRadius();
    double Mc = a * (1 - e2) / std::pow(1 - e2 * s * s, 1.5);
    eMc = std::max(eMc, std::fabs(D(M) - Mc) / Mc);
  }
  check_near("M vs Ellipsoid::MeridionalCurvatureRadius, max rel err", eM, 0, TOL_REL, 0);
  check_near("N vs Ellipsoid::TransverseCurvatureRadius, max rel err", eN, 0, TOL_REL, 0);
  check_near("M vs a(1-e2)/(1-e2 s^2)^1.5, max rel err", eMc, 0, TOL_REL, 0);
  bn_real M0, N0;
  bn_earth_radii(E, R(0.0), &M0, nullptr);  // NULL outputs allowed
  bn_earth_radii(E, R(0.0), nullptr, &N0);
  check_near("N(0) = a", D(N0), 6378137.0, 6378137.0 * TOL_REL, 0);
  check_near("M(0) = a (1 - e2)", D(M0), 6378137.0 * (1 - W.EccentricitySq()),
             6378137.0 * TOL_REL, 0);
}

void test_ecef()
{
  const bn_earth *E = bn_earth_wgs84();
  const Geocentric &G = Geocentric::WGS84();
  const double hs[] = {-10000.0, -1000.0, 0.0, 1106.6, 10000.0, 1e5};
  double e_fwd = 0, e_rt_h = 0, e_rt_lat = 0, e_rt_hor = 0, e_rev_h = 0, e_rev_hor = 0;
  double e_dcm = 0;
  for (int ilat = -90; ilat <= 90; ilat += 3)
    for (int ilon = -180; ilon <= 180; ilon += 15)
      for (double h : hs) {
        // off-grid latitudes too (x.37 deg), and the poles themselves
        double lat_deg = (ilat == -90 || ilat == 90) ? ilat : ilat + 0.37;
        double lon_deg = ilon + 0.11;
        double lat = lat_deg * DEG, lon = lon_deg * DEG;
        double x[3], X, Y, Z;
        bn_earth_geodetic_to_ecef(E, lat, lon, h, x);
        G.Forward(lat_deg, lon_deg, h, X, Y, Z);
        e_fwd = std::max({e_fwd, std::fabs(x[0] - X), std::fabs(x[1] - Y), std::fabs(x[2] - Z)});
        // round trip within borenav
        double lat2, lon2, h2;
        bn_earth_ecef_to_geodetic(E, x, &lat2, &lon2, &h2);
        double M = Ellipsoid::WGS84().MeridionalCurvatureRadius(lat_deg);
        double N = Ellipsoid::WGS84().TransverseCurvatureRadius(lat_deg);
        double dlon = std::remainder(lon2 - lon, 2 * PI);
        e_rt_h = std::max(e_rt_h, std::fabs(h2 - h));
        e_rt_lat = std::max(e_rt_lat, std::fabs(lat2 - lat));
        e_rt_hor = std::max(e_rt_hor, std::hypot((lat2 - lat) * (M + h), dlon * (N + h) * std::cos(lat)));
        // GeographicLib's ECEF point back through borenav's inverse,
        // against GeographicLib's own inverse
        double xg[3] = {X, Y, Z}, lat3, lon3, h3, glat, glon, gh;
        bn_earth_ecef_to_geodetic(E, xg, &lat3, &lon3, &h3);
        G.Reverse(X, Y, Z, glat, glon, gh);
        dlon = std::remainder(lon3 - glon * DEG, 2 * PI);
        e_rev_h = std::max(e_rev_h, std::fabs(h3 - gh));
        e_rev_hor = std::max(e_rev_hor, std::hypot((lat3 - glat * DEG) * (M + h),
                                                   dlon * (N + h) * std::cos(lat)));
        // ECEF -> ENU rotation
        if (h == 0.0) {
          double C[3][3], W[3][3];
          bn_earth_ecef_to_enu_dcm(lat, lon, C);
          glib_c_e2l(lat_deg, lon_deg, W);
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) e_dcm = std::max(e_dcm, std::fabs(C[i][j] - W[i][j]));
        }
      }
  // An ECEF coordinate of 6.4e6 m has an ulp of 9.3e-10 m: the conversions
  // cannot do better than a few of those.  Bounds sit a little above the
  // measured maxima (docs/earth.md quotes them):
  //   forward vs GeographicLib: measured 1.9e-9 m;
  //   round trip |dh| 3.2e-9 m (bn_earth.h's "1e-9 m" is below this
  //   rounding floor), |dlat| 2.2e-16 rad, horizontal 1.5e-9 m;
  //   inverse vs GeographicLib's inverse: |dh| 3.4e-9 m, horizontal 2.9e-9 m.
  check_near("geodetic->ECEF vs Geocentric::Forward, max |dx| (m)", e_fwd, 0, 3e-9, 0);
  check_near("ECEF round trip, max |dh| (m)", e_rt_h, 0, 5e-9, 0);
  check_near("ECEF round trip, max |dlat| (rad)", e_rt_lat, 0, 1e-15, 0);
  check_near("ECEF round trip, max horizontal error (m)", e_rt_hor, 0, 2.5e-9, 0);
  check_near("ECEF->geodetic vs Geocentric::Reverse, max |dh| (m)", e_rev_h, 0, 5e-9, 0);
  check_near("ECEF->geodetic vs Geocentric::Reverse, max horizontal (m)", e_rev_hor, 0, 4e-9, 0);
  check_near("C_e2l vs Geocentric rotation M^T, max elem err", e_dcm, 0, 4 * 2.2e-16, 0);

  // on the axis: the poles, and the geocentre's neighbourhood on the axis
  const double b = Ellipsoid::WGS84().PolarRadius();
  for (double z : {b + 500.0, -(b - 2000.0)}) {
    double x[3] = {0.0, 0.0, z}, lat, lon, h;
    bn_earth_ecef_to_geodetic(E, x, &lat, &lon, &h);
    check_near("on the axis: |lat| = 90 deg", std::fabs(lat), PI / 2, 0, 0);
    check_near("on the axis: h = |z| - b", h, std::fabs(z) - b, 1e-9, 0);
    check_true("on the axis: lon = 0 and finite", lon == 0.0 && std::isfinite(lat));
  }
  {
    // 1 mm off the axis: the general path, still to rounding
    double x[3] = {1e-3, 0.0, b + 10.0}, lat, lon, h, glat, glon, gh;
    bn_earth_ecef_to_geodetic(E, x, &lat, &lon, &h);
    G.Reverse(x[0], x[1], x[2], glat, glon, gh);
    check_near("1 mm off the axis: h vs Geocentric::Reverse (m)", h, gh, 2e-9, 0);
    check_near("1 mm off the axis: lat vs Geocentric::Reverse (rad)", lat, glat * DEG, 1e-15, 0);
  }
}

// The thesis's (Schwarz and Wei's GRS80) formula against WGS84 normal
// gravity.  The bound is the measured maximum rounded up, so a change of the
// formula or its coefficients fails; docs/earth.md quotes the measured value.
void test_gravity()
{
  const bn_earth *E = bn_earth_wgs84();
  const NormalGravity &G = NormalGravity::WGS84();
  double emax = 0, lat_at = 0, h_at = 0, e_up = 0, gy_max = 0;
  for (int ilat = 0; ilat <= 360; ++ilat)          // 0 .. 90 deg, 0.25 deg steps
    for (int ih = -1000; ih <= 10000; ih += 50) {  // -1000 .. 10000 m
      bn_real lat = R(ilat * 0.25 * DEG), h = R(ih);
      double gy, gz;
      G.Gravity(D(lat) / DEG, D(h), gy, gz);
      double g = D(bn_earth_gravity(E, lat, h));
      double d = std::fabs(g - std::hypot(gy, gz));
      if (d > emax) { emax = d; lat_at = D(lat) / DEG; h_at = D(h); }
      e_up = std::max(e_up, std::fabs(g + gz));  // against the Up component alone
      gy_max = std::max(gy_max, std::fabs(gy));
    }
  std::printf("measured: max |g_thesis - |gamma_WGS84|| = %.4g m/s^2 at lat %.2f deg, h %.0f m\n",
              emax, lat_at, h_at);
  // g_l = [0, 0, -g] leaves out the northward component of normal gravity
  // off the ellipsoid (zero on it): report its size for docs/earth.md
  std::printf("measured: max |gamma_north| (left out of g_l) = %.4g m/s^2\n", gy_max);
#if BN_REAL_IS_FLOAT
  // float adds the rounding of a 9.8 m/s^2 sum of a few terms, about two
  // ulp(9.8) = 1.9e-6 on top of the 2.1e-6; measured 4.2e-6 (0.4 ugal-level,
  // far below an LN-200's accelerometer bias)
  const double bound = 4.5e-6;
#else
  const double bound = 2.3e-6;  // measured 2.141e-6 m/s^2 (lat 28.25 deg, h 10 km)
#endif
  check_near("gravity formula vs NormalGravity::WGS84 |gamma|, max (m/s^2)", emax, 0, bound, 0);
  check_near("gravity formula vs -gamma_z (Up component), max (m/s^2)", e_up, 0, bound, 0);
  // at the equator on the ellipsoid the difference is a1 - gamma_e(WGS84):
  // GRS80's equatorial gravity against WGS84's, the 1.4e-6 of conventions.md
  double g0 = D(bn_earth_gravity(E, R(0.0), R(0.0)));
  check_near("g(0, 0) - gamma_e(WGS84) = 1.4356e-6 m/s^2", g0 - G.EquatorialGravity(),
             1.4356e-6, 1e-10 + 0.5 * EPS_R * 16, 0);
  // on the ellipsoid against GRS80 normal gravity, whose fit it is
  double e80 = 0;
  for (int ilat = 0; ilat <= 90; ++ilat) {
    bn_real lat = R(ilat * DEG);
    double d = std::fabs(D(bn_earth_gravity(E, lat, R(0.0))) -
                         NormalGravity::GRS80().SurfaceGravity(D(lat) / DEG));
    e80 = std::max(e80, d);
  }
  std::printf("measured: max |g_thesis(h=0) - gamma_GRS80| = %.4g m/s^2\n", e80);
  // the fit is not GRS80's Somigliana formula either: measured 1.24e-6 m/s^2
  // (at the pole); float measured 1.92e-6
#if BN_REAL_IS_FLOAT
  check_near("gravity formula vs NormalGravity::GRS80 on the ellipsoid (m/s^2)", e80, 0, 2.2e-6, 0);
#else
  check_near("gravity formula vs NormalGravity::GRS80 on the ellipsoid (m/s^2)", e80, 0, 1.3e-6, 0);
#endif
  // symmetric about the equator
  check_near("g(-40 deg) = g(40 deg)", D(bn_earth_gravity(E, R(-40 * DEG), R(500.0))),
             D(bn_earth_gravity(E, R(40 * DEG), R(500.0))), 0, 0);
}

void test_rates()
{
  const bn_earth *E = bn_earth_wgs84();
  const Ellipsoid &W = Ellipsoid::WGS84();
  const double we = GeographicLib::Constants::WGS84_omega();
  double e_ie = 0, e_el = 0, e_fd = 0;
  const double lats[] = {-80.0, -45.0, -10.0, 0.0, 30.0, 51.0794278, 75.0, 85.0};
  const double vs[][3] = {{0, 0, 0}, {50, -30, 0.5}, {-120, 80, -2}, {0.01, 0.0083, 0}};
  for (double lat_deg : lats) {
    bn_real lat = R(lat_deg * DEG);
    double latd = D(lat), latd_deg = latd / DEG;
    // Earth rate: C_e2l (GeographicLib) times [0, 0, We] in ECEF
    bn_real w[3];
    bn_earth_rate_l(E, lat, w);
    double C[3][3];
    glib_c_e2l(latd_deg, 17.0, C);
    for (int i = 0; i < 3; ++i) e_ie = std::max(e_ie, std::fabs(D(w[i]) - C[i][2] * we) / we);
    for (const auto &v : vs) {
      for (double h : {-3000.0, 0.0, 1106.6}) {
        bn_real vl[3] = {R(v[0]), R(v[1]), R(v[2])}, wel[3];
        bn_earth_transport_rate_l(E, lat, R(h), vl, wel);
        double M = W.MeridionalCurvatureRadius(latd_deg), N = W.TransverseCurvatureRadius(latd_deg);
        double hd = D(R(h));
        double want[3] = {-D(vl[1]) / (M + hd), D(vl[0]) / (N + hd),
                          D(vl[0]) * std::tan(latd) / (N + hd)};
        double scale = std::sqrt(v[0] * v[0] + v[1] * v[1]) / (N + hd) / std::cos(latd);
        if (scale == 0) scale = 1e-30;
        for (int i = 0; i < 3; ++i) e_el = std::max(e_el, std::fabs(D(wel[i]) - want[i]) / scale);
        if (scale > 1e-6) {
          // physics: move along the ellipsoid with the velocity and watch
          // GeographicLib's local frame turn: [w_el_l x] = C_e2l dC_l2e/dt,
          // central difference over +-dt (rotation 1e-5 rad: O(1e-10) error)
          const double dt = 1.0;
          double dlat = D(vl[1]) / (M + hd) * dt;
          double dlon = D(vl[0]) / ((N + hd) * std::cos(latd)) * dt;
          double Cp[3][3], Cm[3][3], C0[3][3], S[3][3];
          glib_c_e2l((latd + dlat) / DEG, 17.0 + dlon / DEG, Cp);
          glib_c_e2l((latd - dlat) / DEG, 17.0 - dlon / DEG, Cm);
          glib_c_e2l(latd_deg, 17.0, C0);
          // S = C_e2l (C_l2e(+) - C_l2e(-)) / (2 dt), C_l2e = C_e2l^T
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
              S[i][j] = 0;
              for (int k = 0; k < 3; ++k) S[i][j] += C0[i][k] * (Cp[j][k] - Cm[j][k]) / (2 * dt);
            }
          double fd[3] = {S[2][1], S[0][2], S[1][0]};
          for (int i = 0; i < 3; ++i) e_fd = std::max(e_fd, std::fabs(D(wel[i]) - fd[i]) / scale);
        }
      }
    }
  }
  check_near("w_ie_l vs C_e2l [0,0,We] (GeographicLib), max rel err", e_ie, 0, TOL_REL, 0);
  check_near("w_el_l vs closed form with GeographicLib M, N, max rel err", e_el, 0, TOL_REL, 0);
  // The frame's orientation depends on lat, lon only, so this checks the
  // signs and the lat/lon-rate geometry of w_el_l independently of M, N.
  // 1e-6 relative: truncation O((w dt)^2) = 1e-10, rounding of the C
  // differences 1e-16 / 1e-5 rad = 1e-11, float's bn_real inputs 1e-7.
  check_near("w_el_l vs finite-difference turn of the ENU frame, max rel err", e_fd, 0, 1e-6, 0);
}

}  // namespace

int main()
{
  test_constants();
  test_radii();
  test_ecef();
  test_gravity();
  test_rates();
  return check_failures();
}
