/**
 * @file bn_earth.h
 * @brief WGS84 Earth model: radii of curvature, normal gravity, Earth rate
 *        and transport rate in the local-level ENU frame, geodetic <-> ECEF.
 *
 * Local-level frame l: x East, y North, z Up, z normal to the ellipsoid.
 * Latitude and longitude are geodetic, in radians; heights are ellipsoidal,
 * in metres.
 *
 * The model is a small constant struct passed by pointer, so a
 * thesis-reproduction run can select the thesis's Appendix A constants
 * (bn_earth_thesis()) without changing code.  The default is WGS84
 * (bn_earth_wgs84()).
 */
#ifndef BORENAV_BN_EARTH_H
#define BORENAV_BN_EARTH_H

#include "bn_config.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Constants of an Earth model; all SI. */
typedef struct {
  double a_m;      /**< equatorial radius (m) */
  double e2;       /**< first eccentricity squared (1) */
  double we_rps;   /**< Earth rotation rate (rad/s) */
  /** normal gravity g = a1(1 + a2 s^2 + a3 s^4) + (a4 + a5 s^2) h + a6 h^2,
   *  s = sin(lat), h in m, g in m/s^2 (Schwarz and Wei's fit for GRS80) */
  double g_a[6];
  /** The same constants as bn_real, for the per-sample functions, so that a
   *  float build converts no double on its hot path (on a Cortex-M4F each
   *  conversion is a soft-float call).  Filled in the built-in models; after
   *  changing a double member call bn_earth_refresh() (bn_mech_init and
   *  bn_nav_init do so on their copies). */
  bn_real a_r, e2_r, we_r, g_r[6];
} bn_earth;

/** Refresh the bn_real mirror of a model's constants from its doubles. */
void bn_earth_refresh(bn_earth *E);

/**
 * WGS84: a = 6378137 m, f = 1/298.257223563 (e^2 = 6.69437999014e-3),
 * We = 7.292115e-5 rad/s, and the thesis's normal gravity coefficients
 * a1..a6 = 9.7803267715, 0.0052790414, 0.0000232718, -0.000003087691089,
 * 0.000000004397731, 0.000000000000721.  a1 is GRS80's equatorial gravity,
 * 1.4e-6 m/s^2 above WGS84's; the formula's measured difference from
 * GeographicLib's NormalGravity::WGS84 is in docs/earth.md and is tested.
 */
const bn_earth *bn_earth_wgs84(void);
/** The thesis's Appendix A constants: We = 7.291597763887421e-5 rad/s,
 *  e^2 = 6.694380035512815e-3 (same a and gravity coefficients). */
const bn_earth *bn_earth_thesis(void);

/**
 * Meridian and prime-vertical radii of curvature (m):
 * M = a(1-e^2)/(1-e^2 sin^2 lat)^1.5, N = a/sqrt(1-e^2 sin^2 lat).
 */
void bn_earth_radii(const bn_earth *E, bn_real lat_rad, bn_real *M_m, bn_real *N_m);

/** Normal gravity magnitude (m/s^2) at geodetic latitude and height; the
 *  local-level gravity vector is g_l = [0, 0, -g]. */
bn_real bn_earth_gravity(const bn_earth *E, bn_real lat_rad, bn_real h_m);

/** Earth rate in l: w_ie_l = We [0, cos lat, sin lat] (rad/s). */
void bn_earth_rate_l(const bn_earth *E, bn_real lat_rad, bn_real w_ie_l[3]);

/**
 * Transport rate, the rate of l with respect to e, in l (rad/s):
 * w_el_l = [-vN/(M+h), vE/(N+h), vE tan(lat)/(N+h)].
 */
void bn_earth_transport_rate_l(const bn_earth *E, bn_real lat_rad, bn_real h_m,
                               const bn_real v_l[3], bn_real w_el_l[3]);

/** Everything the mechanization needs of the Earth at one point, from one
 *  sine and one cosine of the latitude. */
typedef struct {
  bn_real sin_lat, cos_lat; /**< of the geodetic latitude */
  bn_real M_m, N_m;         /**< meridian and prime-vertical radii (m) */
  bn_real g_mps2;           /**< normal gravity magnitude (m/s^2) */
  bn_real w_ie_l[3];        /**< Earth rate in l (rad/s) */
  bn_real w_el_l[3];        /**< transport rate in l (rad/s) */
} bn_earth_local;

/**
 * Evaluate radii, gravity, Earth rate and transport rate at (lat, h) with
 * ENU velocity v_l: the same formulas as the single functions above
 * (bn_earth_radii, bn_earth_gravity, bn_earth_rate_l,
 * bn_earth_transport_rate_l), sharing one sin/cos.
 */
void bn_earth_local_eval(const bn_earth *E, bn_real lat_rad, bn_real h_m,
                         const bn_real v_l[3], bn_earth_local *out);

/**
 * Geodetic to ECEF (m).  In double whatever bn_real is: a float ECEF
 * coordinate resolves only about 0.5 m; these are not on the per-sample path.
 */
void bn_earth_geodetic_to_ecef(const bn_earth *E, double lat_rad, double lon_rad,
                               double h_m, double xyz_m[3]);
/**
 * ECEF to geodetic by Bowring's method with two Newton refinements:
 * better than 5e-9 m in height (the rounding floor of a 6.4e6 m double is
 * 9.3e-10 m) and 1e-15 rad in latitude for |h| < 1e5 m (tested against
 * GeographicLib's Geocentric).
 */
void bn_earth_ecef_to_geodetic(const bn_earth *E, const double xyz_m[3],
                               double *lat_rad, double *lon_rad, double *h_m);

/** C_e2l, the rotation from ECEF to local ENU at (lat, lon), double. */
void bn_earth_ecef_to_enu_dcm(double lat_rad, double lon_rad, double C_e2l[3][3]);

#ifdef __cplusplus
}
#endif
#endif /* BORENAV_BN_EARTH_H */
