#pragma once
// The mission, layout and path as GeoJSON (RFC 7946): a FeatureCollection of the survey area, its bounding
// rectangle, legs, waypoints, revisit and communication areas, contacts and (optionally) the path as a LineString
// with a third coordinate (altitude = -depth, metres). Longitude/latitude when the mission has a geographic origin;
// otherwise local east/north metres, which RFC 7946 does not provide for, flagged by the foreign member
// "auvplan:coordinates": "local_m" and by a "coordinates" property on every feature.
#include <string>

#include "generator/layout.hpp"
#include "generator/mission.hpp"
#include "generator/path.hpp"

namespace auvplan::generator {

std::string to_geojson(const Mission& mission, const SurveyLayout& layout, const Path* path = nullptr,
                       double sample_spacing_m = 5.0);

}  // namespace auvplan::generator
