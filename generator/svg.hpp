#pragma once
// An SVG drawing of a mission in its local frame (north up): survey area and bounding rectangle, legs and waypoints,
// revisit areas with their crossing direction, communication areas with their centre and guard circle, contacts
// with the heading they were seen from, and (optionally) the path, sonar-on parts drawn bold, GPS fixes dashed;
// with a scale bar, a north arrow and a legend.
#include <string>

#include "generator/layout.hpp"
#include "generator/mission.hpp"
#include "generator/path.hpp"

namespace auvplan::generator {

std::string to_svg(const Mission& mission, const SurveyLayout& layout, const Path* path = nullptr);

}  // namespace auvplan::generator
