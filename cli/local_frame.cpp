// local_frame.cpp: see local_frame.h.
#include "local_frame.h"

#include <GeographicLib/Geocentric.hpp>

namespace bn {

local_frame::local_frame(double lat0_deg, double lon0_deg, double h0_m)
    : lc_(lat0_deg, lon0_deg, h0_m, GeographicLib::Geocentric::WGS84())
{
}

void local_frame::enu(double lat_deg, double lon_deg, double h_m, double &east_m,
                      double &north_m, double &up_m) const
{
  lc_.Forward(lat_deg, lon_deg, h_m, east_m, north_m, up_m);
}

void local_frame::geodetic(double east_m, double north_m, double up_m, double &lat_deg,
                           double &lon_deg, double &h_m) const
{
  lc_.Reverse(east_m, north_m, up_m, lat_deg, lon_deg, h_m);
}

}  // namespace bn
