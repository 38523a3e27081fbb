#pragma once
// Headland (contour) passes beside the no-go zones (issue 16). A cell's legs stop a turning radius before a grown
// no-go zone (cell_legs), so beside a zone edge oblique to the legs the corner of a strip next to the zone is imaged by
// no leg of the cell. A headland pass is an ordinary straight survey leg along an edge of a grown zone, offset from it
// outward (at least the turning radius, so that the turns at its ends and its run-in and run-out stay clear of the
// zone), whose swath images those corners. The cell survey planner adds them only where the cells' strips leave part
// of the region unimaged; they are legs of the one PDDL problem like every other (domain unchanged).
#include <vector>

#include "generator/area_decomposition.hpp"

namespace auvplan::generator {

struct HeadlandLeg {
  CellLeg leg;
  double run_a_m = 0.0, run_b_m = 0.0;  // how far it may run on before a and beyond b and stay on its clear line
};

struct HeadlandParameters {
  std::vector<double> offsets_m;  // distances from a grown zone's edge tried (each at least the turning radius)
  double half_band_m = 0.0;       // the half width its swath is counted with (its band r - u, estimated)
  double min_length_m = 1.0;
  int max_legs = 12;
  double min_gain_m2 = 0.01;  // a pass that images less is not added
};

// Greedy, while a pass images at least min_gain_m2 of `unimaged` (and at most max_legs): of the straight lines along
// the grown zones' outline edges at the largest offset outward (then, if they leave something unimaged, at every
// offset: the greedy starts again), each clipped to the stretch around the edge's middle where
// it stays at least its offset from every grown zone and inside one of `outlines` (the survey areas), then to the
// part along it whose swath (half_band_m to each side) images what is still unimaged, the one imaging most (near
// ties: the larger offset, then the shorter leg). Each is returned with how far it may run on along its line. What is
// unimaged is sampled: every vertex of its pieces and a grid of at most 0.5 m inside them (the leg runs on half a
// metre beyond its last sample at each end).
std::vector<HeadlandLeg> headland_legs(const Region& unimaged, const Region& zones,
                                       const std::vector<Polygon2>& outlines, const HeadlandParameters& p);

}  // namespace auvplan::generator
