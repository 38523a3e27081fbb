#pragma once
// Whether planned moves keep out of the mission's no-go zones grown by their clearance (issue 16): a transit or GPS
// transit whose horizontal track enters one is not a move of the problem.
#include "generator/area_decomposition.hpp"
#include "generator/dubins.hpp"
#include "generator/gps_path.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

class NoGoCheck {
 public:
  explicit NoGoCheck(const Mission& mission);
  bool empty() const { return zones_.empty(); }
  const Region& zones() const { return zones_; }
  bool inside(Point2 p) const;  // strictly inside a grown zone (its boundary is allowed)
  // Sampled every `step_m` (and at the ends): whether a point of the track is inside a grown zone.
  bool enters(const DubinsPath& path, double step_m = 1.0) const;
  bool enters(const GpsTransit& transit, double turn_radius_m, double step_m = 1.0) const;

 private:
  Region zones_;
};

}  // namespace auvplan::generator
