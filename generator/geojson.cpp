#include "generator/geojson.hpp"

#include <nlohmann/json.hpp>

#include "generator/geodesy.hpp"
#include "generator/geometry.hpp"

namespace auvplan::generator {
namespace {

using nlohmann::json;

class Writer {
public:
  explicit Writer(const Mission& m) : m_(m) {}

  json position(Point2 p, std::optional<double> depth = std::nullopt) const {
    json c = json::array();
    if (m_.origin) {
      const LonLat g = to_geographic(*m_.origin, p);
      c = {round(g.lon_deg, 1e7), round(g.lat_deg, 1e7)};
    } else {
      c = {round(p.x_m, 1e3), round(p.y_m, 1e3)};
    }
    if (depth) c.push_back(round(-*depth, 1e3));
    return c;
  }

  json ring(const Polygon2& polygon) const {
    // RFC 7946: exterior rings counter-clockwise, first position repeated at the end.
    Polygon2 p = polygon;
    double area2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point2 a = p[i], b = p[(i + 1) % p.size()];
      area2 += a.x_m * b.y_m - b.x_m * a.y_m;
    }
    if (area2 < 0.0) std::reverse(p.begin(), p.end());
    json r = json::array();
    for (const Point2& v : p) r.push_back(position(v));
    r.push_back(position(p.front()));
    return json::array({r});
  }

  json feature(const std::string& kind, json geometry, json properties = json::object()) const {
    properties["kind"] = kind;
    if (!m_.origin) properties["coordinates"] = "local_m";
    return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
  }

private:
  static double round(double v, double scale) { return std::round(v * scale) / scale; }
  const Mission& m_;
};

}  // namespace

std::string to_geojson(const Mission& m, const SurveyLayout& layout, const Path* path, double spacing) {
  const Writer w(m);
  json features = json::array();
  features.push_back(w.feature("survey_area", {{"type", "Polygon"}, {"coordinates", w.ring(m.area)}},
                               {{"name", m.name}, {"depth_m", m.depth_m}}));
  features.push_back(w.feature("bounding_rectangle", {{"type", "Polygon"}, {"coordinates", w.ring(layout.rectangle)}},
                               {{"leg_length_m", layout.leg_length_m}, {"area_width_m", layout.area_width_m}}));
  for (const Leg& leg : layout.legs) {
    const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
    features.push_back(w.feature("leg", {{"type", "LineString"}, {"coordinates", {w.position(a), w.position(b)}}},
                                 {{"from", leg.a}, {"to", leg.b}}));
  }
  for (const Waypoint& wp : layout.waypoints) {
    features.push_back(w.feature("waypoint", {{"type", "Point"}, {"coordinates", w.position(wp.position)}},
                                 {{"name", wp.name}}));
  }
  for (const RevisitArea& r : layout.revisit_areas) {
    features.push_back(w.feature("revisit_area", {{"type", "Polygon"}, {"coordinates", w.ring(r.outline)}},
                                 {{"name", r.name}, {"fix_uncertainty_m", r.fix_uncertainty_m},
                                  {"contacts", r.contacts.size()}}));
    features.push_back(w.feature("revisit_crossing",
                                 {{"type", "LineString"},
                                  {"coordinates", {w.position({r.entry.x_m, r.entry.y_m}),
                                                   w.position({r.exit.x_m, r.exit.y_m})}}},
                                 {{"name", r.name}}));
  }
  for (const CommCentre& c : layout.comm_centres) {
    features.push_back(w.feature("communication_area",
                                 {{"type", "Polygon"}, {"coordinates", w.ring(m.comm_areas[c.area].polygon)}},
                                 {{"name", c.name}, {"bit_rate_bytes_per_s", c.bit_rate_bytes_per_s},
                                  {"comm_radius_m", c.radius_m}}));
  }
  for (const Contact& c : m.contacts) {
    features.push_back(w.feature("contact", {{"type", "Point"}, {"coordinates", w.position(c.position)}},
                                 {{"name", c.name}, {"uncertainty_m", c.uncertainty_m}}));
  }
  if (path != nullptr && !path->segments.empty()) {
    json line = json::array();
    for (const PathSample& s : path->sample(spacing)) line.push_back(w.position({s.x_m, s.y_m}, s.depth_m));
    features.push_back(w.feature("path", {{"type", "LineString"}, {"coordinates", line}},
                                 {{"length_m", path->length_m()}, {"duration_s", path->duration_s()},
                                  {"altitude", "third coordinate = -depth (m)"}}));
  }
  json collection{{"type", "FeatureCollection"}, {"features", features}};
  if (!m.origin) collection["auvplan:coordinates"] = "local_m (east, north metres; not WGS84)";
  return collection.dump(1) + "\n";
}

}  // namespace auvplan::generator
