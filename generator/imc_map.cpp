#include "generator/imc_map.hpp"

#include <numbers>

#include "generator/area_decomposition.hpp"
#include "generator/geodesy.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

struct Colour {
  std::uint8_t red, green, blue;
};
// Neptus draws each feature in its colour: areas green, holes grey, zones red, clearances orange, cells blue.
constexpr Colour kArea{0, 160, 0}, kHole{128, 128, 128}, kZone{220, 0, 0}, kClearance{255, 140, 0}, kCell{40, 90, 220},
    kStart{0, 0, 0};

class MapWriter {
 public:
  explicit MapWriter(const GeoOrigin& origin) : origin_(origin) {}

  // A feature of points in the mission's local frame.
  void add(std::string id, imc::MapFeatureType type, Colour c, const std::vector<Point2>& points) {
    std::vector<LonLat> geographic;
    for (const Point2& p : points) geographic.push_back(to_geographic(origin_, p));
    add(std::move(id), type, c, geographic);
  }
  void add(std::string id, imc::MapFeatureType type, Colour c, const std::vector<LonLat>& points) {
    imc::MapFeature f;
    f.id = std::move(id);
    f.feature_type = type;
    f.rgb_red = c.red;
    f.rgb_green = c.green;
    f.rgb_blue = c.blue;
    for (const LonLat& g : points) f.feature.push_back(imc::MapPoint{g.lat_deg * kRad, g.lon_deg * kRad, 0.0F});
    map.features.push_back(std::move(f));
  }

  imc::Map map;

 private:
  const GeoOrigin& origin_;
};

}  // namespace

imc::Map imc_map(const Mission& m, const SurveyLayout& layout, const std::string& map_id) {
  if (!m.origin) {
    throw model::InputError("IMC map: the mission has no geographic origin (give it in wgs84 or add /origin)");
  }
  MapWriter w(*m.origin);
  w.map.id = map_id;
  using Type = imc::MapFeatureType;
  const std::vector<SurveyArea> areas = survey_areas(m);
  for (std::size_t i = 0; i < areas.size(); ++i) {
    const std::string name = "area" + std::to_string(i);
    w.add(name, Type::ContouredPolygon, kArea, areas[i].outline);
    for (std::size_t k = 0; k < areas[i].holes.size(); ++k) {
      w.add(name + "_hole" + std::to_string(k), Type::ContouredPolygon, kHole, areas[i].holes[k]);
    }
  }
  for (const NoGoZone& z : m.no_go) w.add("no_go_" + z.name, Type::FilledPolygon, kZone, z.polygon);
  if (has_clearance(m)) {
    const Region grown = grown_no_go(m);
    for (std::size_t i = 0; i < grown.size(); ++i) {
      const std::string name = "no_go_clearance" + std::to_string(i);
      w.add(name, Type::ContouredPolygon, kClearance, grown[i].outline);
      for (std::size_t k = 0; k < grown[i].holes.size(); ++k) {
        w.add(name + "_hole" + std::to_string(k), Type::ContouredPolygon, kClearance, grown[i].holes[k]);
      }
    }
  }
  for (std::size_t i = 0; i < layout.cells.size(); ++i) {
    w.add("cell" + std::to_string(i), Type::ContouredPolygon, kCell, layout.cells[i].outline);
  }
  w.add("start", Type::StartLocation, kStart, std::vector<Point2>{{m.start.x_m, m.start.y_m}});
  if (m.vehicle.home) {
    const GeoOrigin& h = m.vehicle.home->position;
    w.add("home", Type::HomeReference, kStart, std::vector<LonLat>{{h.lon_deg, h.lat_deg}});
  }
  return std::move(w.map);
}

}  // namespace auvplan::generator
