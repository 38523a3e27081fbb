#include "generator/geodesy.hpp"

#include <GeographicLib/LocalCartesian.hpp>

namespace auvplan::generator {

Point2 to_local(const GeoOrigin& origin, LonLat p) {
  const GeographicLib::LocalCartesian frame(origin.lat_deg, origin.lon_deg, 0.0);
  double x = 0.0, y = 0.0, z = 0.0;
  frame.Forward(p.lat_deg, p.lon_deg, 0.0, x, y, z);
  return {x, y};
}

LonLat to_geographic(const GeoOrigin& origin, Point2 p) {
  const GeographicLib::LocalCartesian frame(origin.lat_deg, origin.lon_deg, 0.0);
  double lat = 0.0, lon = 0.0, h = 0.0;
  // The local frame is a plane at height 0 at the origin; points on it lie slightly above the ellipsoid far away
  // (x^2/2R: 1 cm at 360 m), which is why the round trip goes through the plane and not the surface.
  frame.Reverse(p.x_m, p.y_m, 0.0, lat, lon, h);
  return {lon, lat};
}

}  // namespace auvplan::generator
