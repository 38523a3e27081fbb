#pragma once
// What a console should draw beside the vehicle plan, as an IMC Map (imc/map_messages.hpp; map.imc beside
// vehicle_plan.imc): every survey area and its holes (contoured polygons), the no-go zones (filled) and, with a
// clearance, the zones grown by it (contoured: what the legs and transits keep out of), the cells of a decomposed
// area, the start (STARTLOC) and the vehicle's home (HOMEREF). Vertices in WGS84 radians at alt 0, each once (a
// polygon is not closed by a repeated vertex). Needs a geographic origin (a WGS84 mission, or /origin); throws
// InputError otherwise.
#include <cstdint>
#include <string>
#include <vector>

#include "generator/imc/map_messages.hpp"
#include "generator/layout.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

imc::Map imc_map(const Mission& mission, const SurveyLayout& layout, const std::string& map_id);

}  // namespace auvplan::generator
