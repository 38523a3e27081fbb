#pragma once
// A survey mission, as the user describes it in a mission file (docs/mission-format.md), converted to the local
// east-north frame in metres. Angles here are radians, headings counter-clockwise from east (generator/path.hpp);
// the file uses compass degrees. Uncertainties are 3-sigma radii in metres.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "generator/path.hpp"
#include "generator/vehicle_model.hpp"
#include "model/survey_domain_variant.hpp"

namespace auvplan::generator {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

using Polygon2 = std::vector<Point2>;  // simple polygon, vertices in order, not closed (first != last)

// The WGS84 point the local frame is centred at, when the mission was given in longitude/latitude.
struct GeoOrigin {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  friend bool operator==(const GeoOrigin&, const GeoOrigin&) = default;
};

// Where the vehicle is operated from and how far from there it may go (the IMC plan's checks before sending,
// generator/imc/plan_check.hpp): a plan beyond it is a mistake (degrees for radians, the wrong place).
struct VehicleHome {
  GeoOrigin position;
  double max_distance_m = 0.0;
  friend bool operator==(const VehicleHome&, const VehicleHome&) = default;
};

struct Vehicle {
  double survey_speed_mps = 1.2;
  double transit_speed_mps = 1.2;
  double min_turn_radius_m = 10.0;
  double max_pitch_rad = 0.26;
  PerformanceLimits limits;  // what the mission states; nothing caps what it does not state
  VehicleResponse response;  // the vehicle class's, not a mission key
  std::optional<VehicleHome> home;
  friend bool operator==(const Vehicle&, const Vehicle&) = default;
};

// Where the planner's linear uncertainty numbers come from (docs/mission-format.md, "Navigation model").
enum class NavigationSource {
  Propagated,      // from the vehicle's sensors by error propagation (generator/navigation_model.hpp)
  GrowthOnly,      // the mission's growth_* numbers; the simulated sensors are scaled to match them at the horizon
  GrowthOverride,  // the mission names its sensors and also gives growth_* numbers, which the planner uses as given
};

struct Navigation {
  double initial_uncertainty_m = 0.0;
  double growth_straight_per_m = 0.0;  // 3-sigma growth per metre flown straight
  double growth_turning_per_m = 0.0;   // 3-sigma growth per metre flown on a turn
  // The vehicle's navigation (issue 14): the grade it names (empty: none named, the calibrated default flies), the
  // sensors the simulated vehicle flies with (the grade with the mission's overrides; for GrowthOnly scaled by
  // simulated_noise_scale), and the horizon: the linear numbers bound the propagated 3-sigma up to horizon_m flown
  // since a fix, which the domain enforces as total_uncertainty <= max_uncertainty_m.
  NavigationSource source = NavigationSource::GrowthOnly;
  std::string grade;
  NavigationSensors sensors;
  double simulated_noise_scale = 1.0;
  double horizon_m = 0.0;
  double max_uncertainty_m = 0.0;
  friend bool operator==(const Navigation&, const Navigation&) = default;
};

struct Gps {
  bool allowed = false;
  double surface_distance_m = 0.0;  // d_gps of eq. 5-1: distance flown at the surface for a reliable fix
  double surface_time_s = 0.0;      // extra time held at the surface (e.g. to send data)
  double fix_uncertainty_m = 0.0;   // 3-sigma of the GPS fix itself
  friend bool operator==(const Gps&, const Gps&) = default;
};

struct Contact {
  std::string name;
  Point2 position;
  double uncertainty_m = 0.0;
  double heading_rad = 0.0;  // the vehicle's heading when it saw the contact (math convention)
  friend bool operator==(const Contact&, const Contact&) = default;
};

struct CommArea {
  std::string name;
  Polygon2 polygon;
  double bit_rate_bytes_per_s = 0.0;
  friend bool operator==(const CommArea&, const CommArea&) = default;
};

// A survey area: its outline and the holes inside it that are not surveyed (docs/mission-format.md, "Areas and
// no-go zones"). Holes lie inside the outline; they may overlap each other.
struct SurveyArea {
  Polygon2 outline;
  std::vector<Polygon2> holes;
  friend bool operator==(const SurveyArea&, const SurveyArea&) = default;
};

// A place the vehicle must not go, nor come closer to than clearance_m: a hole of every survey area it overlaps and
// an obstacle for every transit. Zones may overlap.
struct NoGoZone {
  std::string name;
  Polygon2 polygon;
  double clearance_m = 0.0;
  friend bool operator==(const NoGoZone&, const NoGoZone&) = default;
};

struct GeneratorParameters {
  enum class LegsAlong { LongestEdge, ShortestEdge };
  LegsAlong legs_along = LegsAlong::LongestEdge;
  bool legs_along_given = false;            // the mission file says which (a coverage requirement keeps to it)
  // How the survey area is covered (generator.decomposition): legs over its minimum-area bounding rectangle (the
  // thesis's planner), or cells of the area minus its holes and no-go zones, each with its own leg direction
  // (cell_survey_planner.hpp). Cells by default when the mission has holes, no-go zones or several areas.
  enum class Decomposition { BoundingRectangle, Cells };
  Decomposition decomposition = Decomposition::BoundingRectangle;
  int nearest_connections = 4;              // k nearest waypoints per waypoint
  double distance_threshold_m = 1.0e9;      // no connection longer than this (straight-line distance)
  double cluster_max_length_m = 100.0;      // revisit clusters: along-heading extent
  double cluster_max_angle_rad = 0.3490658503988659;  // revisit clusters: spread of headings (20 degrees)
  int decimals = 2;                         // digits after the point in the problem's numbers
  // The domain's deadlock fix (generator.domain; the older generator.deadlock_free: true = has_survey, false =
  // original). Default: the repaired fix, loss-free wherever the loss check decided (docs/verification.md).
  model::SurveyDomainVariant domain = model::kDefaultSurveyDomainVariant;
  bool comm_guard = false;                  // the domain's communication-uncertainty guard
  friend bool operator==(const GeneratorParameters&, const GeneratorParameters&) = default;
};

// What the operator asks of the coverage the vehicle will achieve (docs/mission-format.md): a statistical
// requirement, checked by flying the candidate paths in simulation (planner/cli/coverage_selection.hpp), since the
// thesis's 3-sigma model (eq. 4-1) cannot certify it (docs/simulation.md, "What a lane must absorb").
struct CoverageRequirement {
  double mean_percent = 0.0;              // mean coverage over the runs, at least
  double full_runs_percent = 0.0;         // share of runs at >= full_threshold_percent, at least
  double full_threshold_percent = 99.5;   // a run "is full" at or above this coverage (table 6-1)
  int runs = 100;                         // runs of each candidate
  std::uint64_t seed = 1000001;           // run i uses seed + i: disjoint from `simulate`'s default seeds 1..
  std::optional<double> max_operation_time_s;  // candidates planned to take longer are not flown
  friend bool operator==(const CoverageRequirement&, const CoverageRequirement&) = default;
};

struct Mission {
  std::string source = "mission";   // the file it was read from: errors found after reading (survey planner) name it
  std::string name = "survey_task";
  std::optional<GeoOrigin> origin;  // set when the file was in WGS84
  Polygon2 area;                    // local metres: the first survey area's outline (areas.front().outline)
  std::vector<SurveyArea> areas;    // every survey area (`area`, or `areas[]`), at least one
  std::vector<NoGoZone> no_go;
  double depth_m = 0.0;
  Pose2 start;
  Vehicle vehicle;
  double sonar_range_per_side_m = 50.0;
  Navigation navigation;
  CurrentDescription current;
  Gps gps;
  std::vector<Contact> contacts;
  std::vector<CommArea> comm_areas;
  double data_per_leg_bytes = 0.0;
  std::optional<double> data_threshold_bytes;
  GeneratorParameters parameters;
  std::optional<CoverageRequirement> coverage_requirement;
  friend bool operator==(const Mission&, const Mission&) = default;
};

// Parses mission JSON text; `source` names it in error messages. Throws model::InputError with the JSON pointer of
// the offending value and what was expected.
Mission parse_mission(const std::string& text, const std::string& source = "mission");
Mission load_mission(const std::string& path);

// Every survey area with its holes: `areas`, or the one `area` outline without holes of a mission built in code.
std::vector<SurveyArea> survey_areas(const Mission& m);
// Whether some no-go zone has a clearance (its grown zone differs from the zone).
bool has_clearance(const Mission& m);

}  // namespace auvplan::generator
