#include "generator/geojson.hpp"

#include <numbers>

#include <nlohmann/json.hpp>

#include "generator/area_decomposition.hpp"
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

  json ring(const Polygon2& polygon) const { return json::array({linear_ring(polygon, true)}); }

  // A polygon with holes (RFC 7946, 3.1.6): the exterior ring counter-clockwise, then each hole clockwise.
  json rings(const SurveyArea& area) const {
    json r = json::array({linear_ring(area.outline, true)});
    for (const Polygon2& hole : area.holes) r.push_back(linear_ring(hole, false));
    return r;
  }

  json feature(const std::string& kind, json geometry, json properties = json::object()) const {
    properties["kind"] = kind;
    if (!m_.origin) properties["coordinates"] = "local_m";
    return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
  }

 private:
  // The ring in the given orientation (counter-clockwise or clockwise), its first position repeated at the end.
  json linear_ring(const Polygon2& polygon, bool counter_clockwise) const {
    Polygon2 p = polygon;
    double area2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Point2 a = p[i], b = p[(i + 1) % p.size()];
      area2 += a.x_m * b.y_m - b.x_m * a.y_m;
    }
    if ((area2 < 0.0) == counter_clockwise) std::reverse(p.begin(), p.end());
    json r = json::array();
    for (const Point2& v : p) r.push_back(position(v));
    r.push_back(position(p.front()));
    return r;
  }
  static double round(double v, double scale) { return std::round(v * scale) / scale; }
  const Mission& m_;
};

}  // namespace

std::string to_geojson(const Mission& m, const SurveyLayout& layout, const Path* path, double spacing) {
  const Writer w(m);
  json features = json::array();
  // Every survey area with its holes (a mission's `area` is areas[0]); the no-go zones, and with a clearance the
  // zones grown by it (what the legs and transits keep out of, area_decomposition.hpp); the cells of a decomposed
  // area with their leg direction.
  const std::vector<SurveyArea> areas = survey_areas(m);
  for (std::size_t i = 0; i < areas.size(); ++i) {
    json properties = {{"name", m.name}, {"depth_m", m.depth_m}};
    if (areas.size() > 1) properties["area"] = i;
    if (!areas[i].holes.empty()) properties["holes"] = areas[i].holes.size();
    features.push_back(
        w.feature("survey_area", {{"type", "Polygon"}, {"coordinates", w.rings(areas[i])}}, std::move(properties)));
  }
  for (const NoGoZone& z : m.no_go) {
    features.push_back(w.feature("no_go_zone", {{"type", "Polygon"}, {"coordinates", w.ring(z.polygon)}},
                                 {{"name", z.name}, {"clearance_m", z.clearance_m}}));
  }
  if (has_clearance(m)) {
    for (const SurveyArea& g : grown_no_go(m)) {
      features.push_back(w.feature("no_go_clearance", {{"type", "Polygon"}, {"coordinates", w.rings(g)}}));
    }
  }
  features.push_back(w.feature("bounding_rectangle", {{"type", "Polygon"}, {"coordinates", w.ring(layout.rectangle)}},
                               {{"leg_length_m", layout.leg_length_m}, {"area_width_m", layout.area_width_m}}));
  for (std::size_t i = 0; i < layout.cells.size(); ++i) {
    const LayoutCell& c = layout.cells[i];
    features.push_back(w.feature("cell", {{"type", "Polygon"}, {"coordinates", w.ring(c.outline)}},
                                 {{"cell", i},
                                  {"heading_deg", c.heading_rad * 180.0 / std::numbers::pi},
                                  {"width_m", c.width_m},
                                  {"legs", c.legs}}));
  }
  for (const Leg& leg : layout.legs) {
    const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
    features.push_back(w.feature("leg", {{"type", "LineString"}, {"coordinates", {w.position(a), w.position(b)}}},
                                 {{"from", leg.a}, {"to", leg.b}, {"length_m", leg.length_m}}));
  }
  for (const Waypoint& wp : layout.waypoints) {
    features.push_back(
        w.feature("waypoint", {{"type", "Point"}, {"coordinates", w.position(wp.position)}}, {{"name", wp.name}}));
  }
  for (const RevisitArea& r : layout.revisit_areas) {
    features.push_back(
        w.feature("revisit_area", {{"type", "Polygon"}, {"coordinates", w.ring(r.outline)}},
                  {{"name", r.name}, {"fix_uncertainty_m", r.fix_uncertainty_m}, {"contacts", r.contacts.size()}}));
    features.push_back(
        w.feature("revisit_crossing",
                  {{"type", "LineString"},
                   {"coordinates", {w.position({r.entry.x_m, r.entry.y_m}), w.position({r.exit.x_m, r.exit.y_m})}}},
                  {{"name", r.name}}));
  }
  for (const CommCentre& c : layout.comm_centres) {
    features.push_back(
        w.feature("communication_area", {{"type", "Polygon"}, {"coordinates", w.ring(m.comm_areas[c.area].polygon)}},
                  {{"name", c.name}, {"bit_rate_bytes_per_s", c.bit_rate_bytes_per_s}, {"comm_radius_m", c.radius_m}}));
  }
  for (const Contact& c : m.contacts) {
    features.push_back(w.feature("contact", {{"type", "Point"}, {"coordinates", w.position(c.position)}},
                                 {{"name", c.name}, {"uncertainty_m", c.uncertainty_m}}));
  }
  if (path != nullptr && !path->segments.empty()) {
    json line = json::array();
    for (const PathSample& s : path->sample(spacing)) line.push_back(w.position({s.x_m, s.y_m}, s.depth_m));
    features.push_back(w.feature("path", {{"type", "LineString"}, {"coordinates", line}},
                                 {{"length_m", path->length_m()},
                                  {"duration_s", path->duration_s()},
                                  {"altitude", "third coordinate = -depth (m)"}}));
  }
  json collection{{"type", "FeatureCollection"}, {"features", features}};
  if (!m.origin) collection["auvplan:coordinates"] = "local_m (east, north metres; not WGS84)";
  return collection.dump(1) + "\n";
}

}  // namespace auvplan::generator
