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
  // Inside a grown zone or nearer than margin_m to one.
  bool near(Point2 p, double margin_m) const;
  // Sampled every `step_m` at most (and at the ends): whether a point of the track may be inside a grown zone. A
  // sample nearer to a zone than half the samples' spacing counts as inside: every point of the track lies within
  // that of a sample, so a track found clear has no point inside, whichever points a later check samples (the
  // certificate's, every metre of the flown path from its own start, found a transit clipping a zone's corner
  // between the 1 m samples that had passed it).
  bool enters(const DubinsPath& path, double step_m = 1.0) const;
  bool enters(const GpsTransit& transit, double turn_radius_m, double step_m = 1.0) const;

 private:
  Region zones_;
};

}  // namespace auvplan::generator
