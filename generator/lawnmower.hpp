#pragma once
// The baseline the thesis compares against (table 6-1): a plain lawnmower over the same minimum-area rectangle and
// leg direction as the survey planner, legs one swath (2 x range per side) apart starting half a swath inside the
// first side, ceil(width / swath) legs flown alternately, no along- or across-track compensation, no fixes,
// Dubins turns between the legs.
#include "generator/mission.hpp"
#include "generator/path.hpp"

namespace auvplan::generator {

Path lawnmower_path(const Mission& mission);

}  // namespace auvplan::generator
