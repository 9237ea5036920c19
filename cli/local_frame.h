// local_frame.h: east/north/up metres from a start point in its local tangent
// plane (the trajectory CSV's east_m, north_m, up_m), through GeographicLib's
// LocalCartesian on the WGS84 ellipsoid: the geodetic point goes to ECEF and
// is rotated into the start point's ENU axes, exact (no flat-Earth
// approximation), so "up" is height above the start's tangent plane, not the
// ellipsoidal height difference.
#ifndef BN_CLI_LOCAL_FRAME_H
#define BN_CLI_LOCAL_FRAME_H

#include <GeographicLib/LocalCartesian.hpp>

namespace bn {

class local_frame {
 public:
  // origin: geodetic latitude, longitude (deg) and ellipsoidal height (m)
  local_frame(double lat0_deg, double lon0_deg, double h0_m);
  // ENU metres of a geodetic point (deg, deg, m) from the origin
  void enu(double lat_deg, double lon_deg, double h_m, double &east_m, double &north_m,
           double &up_m) const;
  // the inverse: geodetic point (deg, deg, m) of ENU metres
  void geodetic(double east_m, double north_m, double up_m, double &lat_deg, double &lon_deg,
                double &h_m) const;

 private:
  GeographicLib::LocalCartesian lc_;
};

}  // namespace bn
#endif
