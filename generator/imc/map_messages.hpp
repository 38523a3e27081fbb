#pragma once
// The map messages (IMC 5.4 "CCU": Map 602, MapFeature 603, MapPoint 604), ids and fields in wire order from
// IMC.xml 5.4.31, transcribed by hand: the areas and zones a console (Neptus) draws beside a plan. See maneuvers.hpp
// for visit_fields.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "generator/imc/enums.hpp"

namespace auvplan::imc {

// MapPoint (604): lat/lon in radians (WGS84), alt in metres.
struct MapPoint {
  static constexpr std::uint16_t kId = 604;
  static constexpr std::string_view kName = "MapPoint";
  double lat = 0.0, lon = 0.0;
  float alt = 0.0F;
  static void visit_fields(auto& m, auto&& f) {
    f("lat", m.lat);
    f("lon", m.lon);
    f("alt", m.alt);
  }
  bool operator==(const MapPoint&) const = default;
};

// MapFeature (603): a point, line or polygon (the polygon's vertices once each, not closed), with its colour.
struct MapFeature {
  static constexpr std::uint16_t kId = 603;
  static constexpr std::string_view kName = "MapFeature";
  std::string id;
  MapFeatureType feature_type = MapFeatureType::PointOfInterest;
  std::uint8_t rgb_red = 0, rgb_green = 0, rgb_blue = 0;
  std::vector<MapPoint> feature;
  static void visit_fields(auto& m, auto&& f) {
    f("id", m.id);
    f("feature_type", m.feature_type);
    f("rgb_red", m.rgb_red);
    f("rgb_green", m.rgb_green);
    f("rgb_blue", m.rgb_blue);
    f("feature", m.feature);
  }
  bool operator==(const MapFeature&) const = default;
};

// Map (602): a named set of features.
struct Map {
  static constexpr std::uint16_t kId = 602;
  static constexpr std::string_view kName = "Map";
  std::string id;
  std::vector<MapFeature> features;
  static void visit_fields(auto& m, auto&& f) {
    f("id", m.id);
    f("features", m.features);
  }
  bool operator==(const Map&) const = default;
};

}  // namespace auvplan::imc
