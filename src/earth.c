/* bn_earth: WGS84 Earth model (see bn_earth.h). */
#include "borenav/bn_earth.h"

/* e^2 = f (2 - f) with f = 1/298.257223563, to double precision.  The
 * 12-digit 6.69437999014e-3 of conventions.md is the same number rounded; its
 * 1.3e-15 rounding moved ECEF z by up to 8e-9 m against GeographicLib. */
static const bn_earth bn_wgs84 = {
  6378137.0, 6.694379990141317e-3, 7.292115e-5,
  { 9.7803267715, 0.0052790414, 0.0000232718, -0.000003087691089,
    0.000000004397731, 0.000000000000721 },
  BN_R(6378137.0), BN_R(6.694379990141317e-3), BN_R(7.292115e-5),
  { BN_R(9.7803267715), BN_R(0.0052790414), BN_R(0.0000232718), BN_R(-0.000003087691089),
    BN_R(0.000000004397731), BN_R(0.000000000000721) }
};

static const bn_earth bn_thesis = {
  6378137.0, 6.694380035512815e-3, 7.291597763887421e-5,
  { 9.7803267715, 0.0052790414, 0.0000232718, -0.000003087691089,
    0.000000004397731, 0.000000000000721 },
  BN_R(6378137.0), BN_R(6.694380035512815e-3), BN_R(7.291597763887421e-5),
  { BN_R(9.7803267715), BN_R(0.0052790414), BN_R(0.0000232718), BN_R(-0.000003087691089),
    BN_R(0.000000004397731), BN_R(0.000000000000721) }
};

const bn_earth *bn_earth_wgs84(void) { return &bn_wgs84; }

void bn_earth_refresh(bn_earth *E)
{
  int i;
  E->a_r = (bn_real)E->a_m;
  E->e2_r = (bn_real)E->e2;
  E->we_r = (bn_real)E->we_rps;
  for (i = 0; i < 6; ++i) E->g_r[i] = (bn_real)E->g_a[i];
}
const bn_earth *bn_earth_thesis(void) { return &bn_thesis; }

void bn_earth_radii(const bn_earth *E, bn_real lat_rad, bn_real *M_m, bn_real *N_m)
{
  bn_real a = E->a_r, e2 = E->e2_r;
  bn_real s = bn_sin(lat_rad);
  bn_real w2 = BN_R(1.0) - e2 * s * s;
  bn_real w = bn_sqrt(w2);
  bn_real N = a / w;
  if (N_m) *N_m = N;
  if (M_m) *M_m = a * (BN_R(1.0) - e2) / (w2 * w);
}

bn_real bn_earth_gravity(const bn_earth *E, bn_real lat_rad, bn_real h_m)
{
  const bn_real *c = E->g_r;
  bn_real s = bn_sin(lat_rad);
  bn_real s2 = s * s;
  return c[0] * (BN_R(1.0) + c[1] * s2 + c[2] * s2 * s2) + (c[3] + c[4] * s2) * h_m +
         c[5] * h_m * h_m;
}

void bn_earth_rate_l(const bn_earth *E, bn_real lat_rad, bn_real w_ie_l[3])
{
  bn_real we = E->we_r;
  w_ie_l[0] = BN_R(0.0);
  w_ie_l[1] = we * bn_cos(lat_rad);
  w_ie_l[2] = we * bn_sin(lat_rad);
}

void bn_earth_transport_rate_l(const bn_earth *E, bn_real lat_rad, bn_real h_m,
                               const bn_real v_l[3], bn_real w_el_l[3])
{
  bn_real M, N;
  bn_earth_radii(E, lat_rad, &M, &N);
  w_el_l[0] = -v_l[1] / (M + h_m);
  w_el_l[1] = v_l[0] / (N + h_m);
  w_el_l[2] = v_l[0] * bn_tan(lat_rad) / (N + h_m);
}

void bn_earth_local_eval(const bn_earth *E, bn_real lat_rad, bn_real h_m,
                         const bn_real v_l[3], bn_earth_local *o)
{
  const bn_real *c = E->g_r;
  bn_real a = E->a_r, e2 = E->e2_r, we = E->we_r;
  bn_real s = bn_sin(lat_rad), co = bn_cos(lat_rad);
  bn_real s2 = s * s;
  bn_real w2 = BN_R(1.0) - e2 * s2;
  bn_real w = bn_sqrt(w2);
  bn_real N = a / w, M = a * (BN_R(1.0) - e2) / (w2 * w);
  bn_real rn = BN_R(1.0) / (N + h_m);
  o->sin_lat = s;
  o->cos_lat = co;
  o->M_m = M;
  o->N_m = N;
  o->g_mps2 = c[0] * (BN_R(1.0) + c[1] * s2 + c[2] * s2 * s2) + (c[3] + c[4] * s2) * h_m +
              c[5] * h_m * h_m;
  o->w_ie_l[0] = BN_R(0.0);
  o->w_ie_l[1] = we * co;
  o->w_ie_l[2] = we * s;
  o->w_el_l[0] = -v_l[1] / (M + h_m);
  o->w_el_l[1] = v_l[0] * rn;
  o->w_el_l[2] = v_l[0] * (s / co) * rn;
}

void bn_earth_geodetic_to_ecef(const bn_earth *E, double lat, double lon, double h,
                               double xyz[3])
{
  double s = sin(lat), c = cos(lat);
  double N = E->a_m / sqrt(1.0 - E->e2 * s * s);
  xyz[0] = (N + h) * c * cos(lon);
  xyz[1] = (N + h) * c * sin(lon);
  xyz[2] = (N * (1.0 - E->e2) + h) * s;
}

void bn_earth_ecef_to_geodetic(const bn_earth *E, const double xyz[3], double *lat_rad,
                               double *lon_rad, double *h_m)
{
  double a = E->a_m, e2 = E->e2;
  double b = a * sqrt(1.0 - e2);
  double ep2 = (a * a - b * b) / (b * b);
  double p = sqrt(xyz[0] * xyz[0] + xyz[1] * xyz[1]);
  double z = xyz[2];
  double lat, N, s, c, h = 0.0;
  int it;
  if (p < 1e-9) { /* on the axis */
    *lat_rad = (z >= 0.0) ? 1.5707963267948966 : -1.5707963267948966;
    *lon_rad = 0.0;
    *h_m = fabs(z) - b;
    return;
  }
  {
    double th = atan2(z * a, p * b);
    double st = sin(th), ct = cos(th);
    lat = atan2(z + ep2 * b * st * st * st, p - e2 * a * ct * ct * ct);
  }
  /* Newton-like refinement on the exact relations (two passes suffice). */
  for (it = 0; it < 2; ++it) {
    s = sin(lat); c = cos(lat);
    N = a / sqrt(1.0 - e2 * s * s);
    h = p * c + z * s - a * a / N; /* exact height given lat (Groves 2.115) */
    lat = atan2(z, p * (1.0 - e2 * N / (N + h)));
  }
  s = sin(lat); c = cos(lat);
  N = a / sqrt(1.0 - e2 * s * s);
  h = p * c + z * s - a * a / N;
  *lat_rad = lat;
  *lon_rad = atan2(xyz[1], xyz[0]);
  *h_m = h;
}

void bn_earth_ecef_to_enu_dcm(double lat, double lon, double C[3][3])
{
  double sl = sin(lat), cl = cos(lat), so = sin(lon), co = cos(lon);
  C[0][0] = -so;      C[0][1] = co;       C[0][2] = 0.0;
  C[1][0] = -sl * co; C[1][1] = -sl * so; C[1][2] = cl;
  C[2][0] = cl * co;  C[2][1] = cl * so;  C[2][2] = sl;
}
