#pragma once
// Where a run lost coverage, and why: per sonar-on leg, the true track's across-track offset from the PLANNED line
// compared with the 3-sigma the plan assumed there (the mission's linear growth model, accumulated along the path
// since the last GPS fix) and with the filter's own 3-sigma across the leg; and the uncovered area split into the
// lanes between legs, the outer edges (beyond the outermost legs) and the leg ends (within `end_zone_m` of a leg's
// start or end, where run-in, run-out and turns decide), measured on a raster of the uncovered regions.
#include <cstddef>
#include <string>
#include <vector>

#include "generator/path.hpp"
#include "sim/coverage.hpp"
#include "sim/simulation.hpp"

namespace auvplan::sim {

// The plan's navigation model (mission "navigation" and "gps"): 3-sigma radius = initial + growth x distance,
// reset to the fix's 3-sigma at every GPS surface hold.
struct PlannedUncertaintyModel {
  double initial_m = 0.0;
  double growth_straight_per_m = 0.0;
  double growth_turning_per_m = 0.0;
  double fix_m = 0.0;
};

struct LegDiagnostic {
  std::size_t segment = 0;
  double length_m = 0.0;
  double planned_3sigma_start_m = 0.0;  // the plan's model at the leg's start and end
  double planned_3sigma_end_m = 0.0;
  double filter_3sigma_end_m = 0.0;     // 3 x the filter's across-track standard deviation at the leg's end
  double navigation_error_end_m = 0.0;  // true minus estimated position at the leg's end, across track
  double true_offset_start_m = 0.0;     // true position minus the planned line, across track, left positive
  double true_offset_end_m = 0.0;
  double true_offset_max_m = 0.0;       // largest |true offset| while imaging
  double tracking_offset_max_m = 0.0;   // largest |estimated offset|: what guidance left (no navigation error)
  double imaged_from_m = 0.0;           // along-track extent of the imaging (true track projected on the line)
  double imaged_to_m = 0.0;
  bool imaged = false;                  // the tracker executed the leg with the sonar on
};

struct LossBreakdown {
  double between_legs_m2 = 0.0;
  double outer_edges_m2 = 0.0;
  double leg_ends_m2 = 0.0;
  double total_m2() const { return between_legs_m2 + outer_edges_m2 + leg_ends_m2; }
};

struct RunDiagnostics {
  std::vector<LegDiagnostic> legs;
  LossBreakdown loss;
  int legs_outside_plan = 0;    // legs whose |true offset| exceeded the plan's 3-sigma somewhere
  int legs_outside_filter = 0;  // navigation error outside the filter's 3-sigma at the leg's end
};

struct DiagnosticParams {
  double end_zone_m = 15.0;  // along-track distance from a leg's ends counted as "leg ends"
  double cell_m = 0.5;       // raster cell of the loss breakdown
};

// The plan's 3-sigma (model) at the start of every segment of `path` and at its end (size segments + 1).
std::vector<double> planned_uncertainty(const generator::Path& path, const PlannedUncertaintyModel& model);

RunDiagnostics diagnose_run(const generator::Path& path, const Trajectory& run, const CoverageMap& map,
                            const PlannedUncertaintyModel& model, const DiagnosticParams& params = {});

// The navigation error across track (true minus estimated position, on the normal of the heading flown) against
// the distance flown since the start or the last GPS fix, in bins: 3 x its RMS over all runs added (the true 3-sigma)
// and 3 x the filter's RMS across-track standard deviation (the filter's 3-sigma). Sonar-on straights only.
class NavigationErrorProfile {
 public:
  explicit NavigationErrorProfile(double bin_m = 100.0) : bin_m_(bin_m) {}
  void add(const generator::Path& path, const Trajectory& run);
  struct Bin {
    double distance_m = 0.0;  // bin centre
    long samples = 0;
    double true_3sigma_m = 0.0;
    double filter_3sigma_m = 0.0;
  };
  std::vector<Bin> bins() const;
  std::string format() const;

 private:
  double bin_m_;
  std::vector<double> sum_error2_, sum_variance_;
  std::vector<long> count_;
};

// The relative error that opens or closes the lane between two neighbouring survey lines flown one after the
// other: the change of the distance between their true tracks (positive: apart), at the end where the turn joins
// them and at the far end; 3 x its RMS over all runs added. Consecutive imaged legs on one line (a leg split by a
// mid-leg GPS fix) count as one line; a pair counts when the lines are anti-parallel and no other line of the run
// lies between them. This is what a lane's overlap must absorb, as opposed to each leg's own 3-sigma.
class LaneOpeningProfile {
 public:
  void add(const generator::Path& path, const RunDiagnostics& run);
  long lanes() const { return lanes_; }
  double joined_3sigma_m() const;
  double far_3sigma_m() const;
  std::string format() const;

 private:
  long lanes_ = 0;
  double sum_joined2_ = 0.0, sum_far2_ = 0.0;
};

// A few lines per run: the loss breakdown and one line per leg.
std::string format_diagnostics(const RunDiagnostics& d);

}  // namespace auvplan::sim
