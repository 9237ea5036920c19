// cli/local_frame (the trajectory CSV's east/north/up) against closed-form
// geometry of the WGS84 ellipsoid, computed here without GeographicLib:
// straight up, along the meridian (the meridian ellipse in its plane), along
// the parallel (a circle), each with the drop of the curved surface below
// the tangent plane; and the inverse giving back the point.
#include <cmath>

#include "check.h"
#include "local_frame.h"

int main()
{
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  const double lat0 = 51.0794278, lon0 = -114.132858, h0 = 1106.6;
  const double d2r = 3.14159265358979323846 / 180.0;
  const double s = std::sin(lat0 * d2r), w2 = 1.0 - e2 * s * s;
  const double M = a * (1.0 - e2) / (w2 * std::sqrt(w2)), N = a / std::sqrt(w2);
  bn::local_frame lf(lat0, lon0, h0);
  double e, n, u;

  lf.enu(lat0, lon0, h0, e, n, u);
  check_near("origin east (m)", e, 0, 1e-9, 0);
  check_near("origin north (m)", n, 0, 1e-9, 0);
  check_near("origin up (m)", u, 0, 1e-9, 0);

  // 100 m straight up along the normal: exactly up
  lf.enu(lat0, lon0, h0 + 100.0, e, n, u);
  check_near("100 m up: up (m)", u, 100.0, 1e-9, 0);
  check_near("100 m up: north (m)", n, 0.0, 1e-9, 0);

  // 1e-4 rad north along the meridian (~637 m): in the meridian plane a point
  // is (p, z) = ((N + h) cos(lat), (N (1 - e2) + h) sin(lat)); north and up
  // are the projections of the difference onto the origin's north
  // (-sin lat0, cos lat0) and up (cos lat0, sin lat0) directions, exactly.
  const double dlat = 1e-4, lat1 = lat0 * d2r + dlat, s1 = std::sin(lat1);
  const double N1 = a / std::sqrt(1.0 - e2 * s1 * s1);
  const double dp = (N1 + h0) * std::cos(lat1) - (N + h0) * std::cos(lat0 * d2r);
  const double dz = (N1 * (1.0 - e2) + h0) * s1 - (N * (1.0 - e2) + h0) * s;
  lf.enu(lat1 / d2r, lon0, h0, e, n, u);
  // 1e-8 m: rounding of coordinates of 6.4e6 m (1e-9 m each) with margin
  check_near("meridian: north (m)", n, -s * dp + std::cos(lat0 * d2r) * dz, 1e-8, 0);
  check_near("meridian: up (m)", u, std::cos(lat0 * d2r) * dp + s * dz, 1e-8, 0);
  // and against the arc: north ~ (M + h) dlat within the change of M along it
  // (dM/dlat dlat / 2 = 3 m of 6.4e6: 5e-7 relative, 3e-4 m)
  check_near("meridian: north ~ (M+h) dlat (m)", n, (M + h0) * dlat, 1e-3, 0);
  check_near("meridian: east (m)", e, 0.0, 1e-9, 0);

  // 1e-4 rad east along the parallel: east = (N + h0) cos(lat) sin(dlon)
  // (the parallel is a circle of that radius, exactly)
  const double dlon = 1e-4, r = (N + h0) * std::cos(lat0 * d2r);
  lf.enu(lat0, lon0 + dlon / d2r, h0, e, n, u);
  check_near("parallel: east = (N+h) cos(lat) sin dlon (m)", e, r * std::sin(dlon), 1e-8, 0);
  // the parallel's chord leaves the tangent plane: up = -r(1 - cos dlon) cos(lat),
  // north = r(1 - cos dlon) sin(lat) (the circle's centre is on the axis)
  check_near("parallel: up (m)", u, -r * (1.0 - std::cos(dlon)) * std::cos(lat0 * d2r), 1e-8, 0);
  check_near("parallel: north (m)", n, r * (1.0 - std::cos(dlon)) * std::sin(lat0 * d2r), 1e-8, 0);

  // inverse
  double lat, lon, h;
  lf.geodetic(1234.5, -678.9, -42.0, lat, lon, h);
  lf.enu(lat, lon, h, e, n, u);
  check_near("round trip east (m)", e, 1234.5, 1e-8, 0);
  check_near("round trip north (m)", n, -678.9, 1e-8, 0);
  check_near("round trip up (m)", u, -42.0, 1e-8, 0);
  check_true("round trip values finite", std::isfinite(lat + lon + h));
  return check_failures();
}
