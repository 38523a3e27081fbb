#pragma once
// Real survey areas (issue 16): the region to image (the survey areas minus their holes and minus the no-go zones
// grown by their clearance) and its split into cells that straight parallel legs cover, each cell with its own leg
// direction chosen by cost. CGAL computes the region exactly (area_region.cpp); the cells are a boustrophedon
// decomposition computed here: the region is cut into trapezoids between the across-positions of its vertices,
// and a trapezoid is joined to the one next to it across the legs when each is the other's only neighbour there,
// so every line along the legs meets a cell in one interval (the cell is monotone across the legs).
#include <optional>
#include <utility>
#include <vector>

#include "generator/mission.hpp"

namespace auvplan::generator {

// Pieces of the plane, each an outline (counter-clockwise) with holes (clockwise), pairwise disjoint interiors.
using Region = std::vector<SurveyArea>;

// Every survey area minus its holes minus the grown no-go zones (CGAL Boolean set operations, exact kernel).
Region surveyed_region(const Mission& m);
// The no-go zones grown by their clearance: the Minkowski sum with a regular 16-gon whose inscribed circle has the
// clearance's radius, so the grown zone contains every point within the clearance. Overlapping zones are joined.
Region grown_no_go(const Mission& m);
double region_area_m2(const Region& region);
// The area of a minus b (exact, CGAL), for checks that cells cover a region.
double difference_area_m2(const Region& a, const Region& b);
Region join_regions(const Region& a, const Region& b);
// a minus b, and a and b (exact, CGAL).
Region difference_regions(const Region& a, const Region& b);
Region intersect_regions(const Region& a, const Region& b);

// One trapezoid of a cell in the cell's frame: t across the legs, s along them; left (smaller s) and right sides
// linear in t between t_lo and t_hi.
struct CellSlice {
  double t_lo = 0.0, t_hi = 0.0;
  double left_lo = 0.0, left_hi = 0.0, right_lo = 0.0, right_hi = 0.0;
  friend bool operator==(const CellSlice&, const CellSlice&) = default;
};

struct Cell {
  double heading_rad = 0.0;       // direction of the legs (math convention, counter-clockwise from east)
  std::vector<CellSlice> slices;  // increasing t, each starting where the previous ends
  Polygon2 outline;               // counter-clockwise, in the local frame

  Point2 along() const;                    // unit vector along the legs
  Point2 across() const;                   // unit vector across the legs (increasing t)
  Point2 point(double s, double t) const;  // the frame's point at along s, across t
  double t_min() const { return slices.front().t_lo; }
  double t_max() const { return slices.back().t_hi; }
  double width_m() const { return t_max() - t_min(); }
  // The along interval a leg at across position t must span to image the cell's strip [t - h, t + h].
  std::pair<double, double> leg_span(double t, double half_width_m) const;
  friend bool operator==(const Cell&, const Cell&) = default;
};

// The boustrophedon cells of one piece for legs along heading_rad.
std::vector<Cell> decompose(const SurveyArea& piece, double heading_rad);

// A straight survey leg, from a to b.
struct CellLeg {
  Point2 a, b;
  double length_m() const;
};

// n legs across the cell, equidistant (width / n), each spanning its strip of the cell and extended by
// extension_m at both ends (eq. 4-2); beyond the cell's own interval on the leg's line, the leg stops before an
// obstacle by stand_off_m, pulled back into the cell if need be (the turning radius: a vehicle that ran up to a
// zone could not turn away from it); the strip beside and before the obstacle is then not imaged.
std::vector<CellLeg> cell_legs(const Cell& cell, int n, double extension_m, const Region& obstacles,
                               double stand_off_m);

// The across positions of n equidistant lines (width / n apart, half that from the cell's edges): cell_legs' lines.
std::vector<double> equidistant_lines(const Cell& cell, int n);
// cell_legs on the given lines (increasing across), each spanning its share of the cell (midway to the next lines,
// the cell's edge beyond the first and the last); spans_strips, if given, says whether every leg, stopped before
// the obstacles, spans its share and crosses none.
std::vector<CellLeg> cell_legs_on(const Cell& cell, const std::vector<double>& lines, double extension_m,
                                  const Region& obstacles, double stand_off_m, bool* spans_strips = nullptr);

// The no-go zones a cell's legs stop before (grown by their clearance) and how far before them (cell_legs).
struct Obstacles {
  Region zones;
  double stand_off_m = 0.0;
  bool split_sweeps = true;  // decompose_by_cost may offer sweeps whose lines cross the zones (split there)
};

// What a leg direction costs in a cell: legs `spacing_m` apart (the fewest covering the width), their length and
// the Dubins turns between them (radius turn_radius_m); and whether those legs, stopped before the obstacles as
// cell_legs stops them, still span their strips of the cell (when not, the corner beside the obstacle is imaged by
// no leg of the cell: a leg direction along the obstacle's edge images it).
struct CellCost {
  int legs = 0;
  double track_m = 0.0;  // legs + turns
  bool spans_strips = true;
};
CellCost cell_cost(const Cell& cell, double spacing_m, double turn_radius_m, const Obstacles& obstacles = {});
// Whether n legs over the cell (cell_legs, stopped before the obstacles) span their strips and cross no obstacle
// (a spanning cell's lines may cross one between its parts).
bool legs_span_strips(const Cell& cell, int n, const Obstacles& obstacles);

// Lines across the cell that pass beside the zones instead of crossing them: at most max_gap_m apart and half that
// from the cell's edges, none within a metre of a zone's across range where the zone lies along the cell; placed
// greedily from the lower edge, each as far up as the gap allows and moved down below a zone it would meet. Nullopt
// when a zone leaves no room (it is wider than the gap allows) or more than max_lines are needed. The legs beside
// a zone then image the strip around it, and no line is split there.
std::optional<std::vector<double>> zone_free_lines(const Cell& cell, double max_gap_m, const Obstacles& obstacles,
                                                   int max_lines);

struct Decomposition {
  std::vector<Cell> cells;
  double track_m = 0.0;  // the sum of the cells' costs and the centroid distances between them (nearest first)
  int short_cells = 0;   // cells whose legs do not span their strips (CellCost::spans_strips)
  bool split = false;    // a sweep whose lines cross zones (Obstacles::split_sweeps)
};

// The region's cells with a leg direction each: over the directions of the region's edges, the decomposition whose
// cells, each given the cheapest direction in which it stays one cell, have the fewest legs stopped short of their
// strips by an obstacle, then cost least (a direction whose legs span their strips is preferred to any that does
// not); then neighbouring cells are merged while a merged cell, in its cheapest direction, costs less than the two
// and its legs span their strips wherever theirs did. Each heading also offers one sweep per piece (its cells
// spanned as one, the legs over its holes: the bounding rectangle's sweep clipped to the piece), compared the same
// way; the moves between cells count by their centroids' distances, nearest first.
Decomposition decompose_by_cost(const Region& region, double spacing_m, double turn_radius_m,
                                const Obstacles& obstacles = {});

}  // namespace auvplan::generator
