#pragma once
// Geometric coverage check of a realised plan: does the union of the legs' uncertainty-shrunk swaths contain the
// survey polygon, or the mission's real region (every area minus its holes minus the no-go zones grown by their
// clearance, generator/area_decomposition.hpp)? Computed exactly with CGAL's Boolean set operations behind the
// generator's region interface (area_region.cpp, exact predicates and constructions kernel). The shrunk swath of a
// surveyed leg is the rectangle of the credited band r - u across, centred on the leg, and the rectangle's full length
// l along (the run-in and run-out of u compensate the along-track uncertainty, figure 3-1).
#include <vector>

#include "generator/mission.hpp"
#include "planner/system/full_model.hpp"

namespace auvplan::system {

struct CoverageCheck {
  double area_m2 = 0.0;
  double uncovered_m2 = 0.0;
  bool covered = false;                     // uncovered area below 1e-6 m^2 (rounding of the inputs only)
  std::vector<generator::Polygon2> swaths;  // the shrunk swaths, for drawings
};

CoverageCheck check_coverage(const generator::Polygon2& area, const Realisation& realisation);
CoverageCheck check_coverage(const generator::Mission& mission, const Realisation& realisation);

}  // namespace auvplan::system
