#pragma once
// WGS84 longitude/latitude <-> the mission's local east-north frame (GeographicLib's LocalCartesian, a tangent plane
// at the origin, height 0).
#include "generator/mission.hpp"

namespace auvplan::generator {

struct LonLat {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
};

Point2 to_local(const GeoOrigin& origin, LonLat p);
LonLat to_geographic(const GeoOrigin& origin, Point2 p);

}  // namespace auvplan::generator
