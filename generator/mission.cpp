#include "generator/mission.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "generator/geodesy.hpp"
#include "generator/geometry.hpp"
#include "generator/json_reader.hpp"
#include "generator/navigation_model.hpp"
#include "generator/rounding.hpp"
#include "generator/sonar.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

constexpr double kMaxLocalCoordinateM = 1e8;
// A geographic point farther than this from the mission's origin is an error: the local frame is the tangent plane
// at the origin, whose scale away from it is off by about (d / R)^2 / 2 (6e-5 at 100 km: 0.6 m in 10 km of legs);
// across a hemisphere the plane folds the area (an area beyond the antimeridian from its origin read as an eighth of
// its size), so the plan would be made for the wrong water.
constexpr double kMaxGeographicDistanceM = 100e3;

using nlohmann::json;

constexpr double kDegree = std::numbers::pi / 180.0;

// Compass degrees (clockwise from north) to the math convention (counter-clockwise from east), in [-pi, pi).
double heading_from_compass(double degrees) {
  const double a = (90.0 - degrees) * kDegree;
  return std::remainder(a, 2.0 * std::numbers::pi);
}

bool valid_area_name(const std::string& name) {
  if (name.empty() || name.front() < 'a' || name.front() > 'z') return false;
  for (char ch : name) {
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-')) return false;
  }
  const bool revisit_like = name.size() > 1 && name.front() == 'r' &&
                            name.find_first_not_of("0123456789", 1) == std::string::npos;
  const bool waypoint_like = name == "start" || (name.size() > 2 && name.rfind("wp", 0) == 0 &&
                                                 name.find_first_not_of("0123456789", 2) == std::string::npos);
  return !revisit_like && !waypoint_like;
}

class MissionReader {
public:
  explicit MissionReader(std::string source) : source_(std::move(source)) {}

  Mission read(const json& root) {
    JsonObject top(root, "", source_);
    Mission m;
    m.source = source_;
    m.name = top.string("name", "survey_task");
    const std::string coordinates = top.string("coordinates", "local_m");
    if (coordinates != "local_m" && coordinates != "wgs84") top.fail("coordinates", "\"local_m\" or \"wgs84\"");
    geographic_ = coordinates == "wgs84";
    if (auto origin = top.optional_object("origin")) {
      GeoOrigin o;
      o.lat_deg = origin->number("lat_deg");
      o.lon_deg = origin->number("lon_deg");
      if (std::abs(o.lat_deg) > 89.0) origin->fail("lat_deg", "a latitude within [-89, 89] degrees");
      if (std::abs(o.lon_deg) > 180.0) origin->fail("lon_deg", "a longitude within [-180, 180] degrees");
      origin->finish();
      m.origin = o;
    }

    read_areas(top, m);

    JsonObject vehicle = top.object("vehicle");
    m.vehicle.survey_speed_mps = vehicle.positive("survey_speed_mps");
    m.vehicle.transit_speed_mps = vehicle.positive("transit_speed_mps", m.vehicle.survey_speed_mps);
    m.vehicle.min_turn_radius_m = vehicle.positive("min_turn_radius_m");
    const double pitch = vehicle.positive("max_pitch_deg");
    if (pitch >= 90.0) vehicle.fail("max_pitch_deg", "a pitch in (0, 90) degrees");
    m.vehicle.max_pitch_rad = pitch * kDegree;
    read_limits(vehicle, m.vehicle);
    const bool sensors_named = vehicle.has("navigation_grade") || vehicle.has("sensors");
    if (sensors_named) read_sensors(vehicle, m.navigation);
    vehicle.finish();

    const bool growth_given = top.has("navigation") && top.raw("navigation").is_object() &&
                              top.raw("navigation").contains("growth_straight_per_m");
    if (!sensors_named || top.has("navigation")) {
      JsonObject navigation = top.object("navigation");
      if (sensors_named && !growth_given && navigation.has("growth_turning_per_m")) {
        navigation.fail("growth_turning_per_m", "growth_straight_per_m as well (or neither, to propagate them)");
      }
      if (!sensors_named || growth_given) {
        m.navigation.growth_straight_per_m = navigation.non_negative("growth_straight_per_m");
        m.navigation.growth_turning_per_m =
            navigation.non_negative("growth_turning_per_m", m.navigation.growth_straight_per_m);
      }
      if (navigation.has("horizon_m")) {
        if (!sensors_named || growth_given) {
          navigation.fail("horizon_m", "no horizon_m with growth_* numbers (it is the whole lawnmower's length then)");
        }
        m.navigation.horizon_m = navigation.positive("horizon_m");
        if (m.navigation.horizon_m > 1e8) navigation.fail("horizon_m", "a horizon of at most 1e8 m");
      }
      navigation.finish();
    }
    m.navigation.source = !sensors_named ? NavigationSource::GrowthOnly
                          : growth_given ? NavigationSource::GrowthOverride
                                         : NavigationSource::Propagated;

    if (auto current = top.optional_object("current")) {
      m.current.east_mps = current->number("east_mps", 0.0);
      m.current.north_mps = current->number("north_mps", 0.0);
      m.current.variation_sigma_mps = current->non_negative("variation_sigma_mps", 0.0);
      m.current.variation_time_constant_s = current->positive("variation_time_constant_s", 600.0);
      if (std::hypot(m.current.east_mps, m.current.north_mps) >= std::min(m.vehicle.survey_speed_mps, m.vehicle.transit_speed_mps)) {
        current->fail("east_mps", "a current slower than the vehicle's survey and transit speeds");
      }
      current->finish();
    }

    JsonObject start = top.object("start");
    const Point2 p = point(start.raw("position"), start.child_pointer("position"));
    m.start = Pose2{p.x_m, p.y_m, heading_from_compass(start.number("heading_deg", 0.0))};
    m.navigation.initial_uncertainty_m = start.non_negative("uncertainty_m", 0.0);
    start.finish();

    read_sonar(top.object("sonar"), m);

    if (auto gps = top.optional_object("gps")) {
      m.gps.allowed = gps->boolean("allowed", true);
      m.gps.surface_distance_m = gps->non_negative("surface_distance_m", 0.0);
      m.gps.surface_time_s = gps->non_negative("surface_time_s", 0.0);
      m.gps.fix_uncertainty_m = gps->non_negative("fix_uncertainty_m", 0.0);
      if (m.gps.fix_uncertainty_m >= 2.0 * m.sonar_range_per_side_m) {
        gps->fail("fix_uncertainty_m", "an uncertainty below the sonar swath (" +
                                           std::to_string(2.0 * m.sonar_range_per_side_m) + " m)");
      }
      gps->finish();
    }

    if (top.has("no_go")) read_no_go(top.raw("no_go"), top.child_pointer("no_go"), m);
    check_outside_no_go(m);
    if (top.has("contacts")) read_contacts(top.raw("contacts"), top.child_pointer("contacts"), m);
    if (top.has("communication_areas")) {
      read_comm_areas(top.raw("communication_areas"), top.child_pointer("communication_areas"), m);
    }

    if (auto data = top.optional_object("data")) {
      m.data_per_leg_bytes = data->non_negative("per_leg_bytes", 0.0);
      if (data->has("threshold_bytes")) {
        m.data_threshold_bytes = data->positive("threshold_bytes");
        if (*m.data_threshold_bytes <= m.data_per_leg_bytes) {
          data->fail("threshold_bytes", "a threshold above per_leg_bytes (the survey action needs data + per_leg < threshold)");
        }
      }
      if (m.data_per_leg_bytes > 0.0 && m.comm_areas.empty() && !m.gps.allowed) {
        throw_input_error(source_, data->child_pointer("per_leg_bytes"),
                          "data must be handed over but there is no communication area and GPS fixes are not allowed");
      }
      data->finish();
    }

    const bool needs_cells = m.areas.size() > 1 || !m.no_go.empty() ||
                             std::any_of(m.areas.begin(), m.areas.end(), [](const SurveyArea& a) { return !a.holes.empty(); });
    if (needs_cells) m.parameters.decomposition = GeneratorParameters::Decomposition::Cells;
    if (auto generator = top.optional_object("generator")) read_parameters(*generator, m.parameters);
    if (needs_cells && m.parameters.decomposition != GeneratorParameters::Decomposition::Cells) {
      throw_input_error(source_, "/generator/decomposition",
                        "expected \"cells\": the bounding rectangle cannot leave out holes, no-go zones or the water "
                        "between several areas");
    }
    if (auto requirement = top.optional_object("coverage_requirement")) {
      m.coverage_requirement = read_coverage_requirement(*requirement);
    }
    top.finish();
    check_magnitudes(m);
    check_limits(m);
    // The one-leg check needs the growth: the mission's own numbers now, propagated ones after the derivation.
    const bool propagated = m.navigation.source == NavigationSource::Propagated;
    if (!propagated) check_geometry(m);
    derive_navigation(m);
    if (propagated) check_geometry(m);
    return m;
  }

private:
  GeoOrigin first_vertex(const json& value, const std::string& pointer) {
    if (!value.is_array() || value.empty()) throw_input_error(source_, pointer, "expected an array of [lon, lat] points");
    const Point2 p = raw_point(value.at(0), pointer + "/0");
    return GeoOrigin{p.y_m, p.x_m};
  }

  // [x, y] (or [lon, lat]) as written.
  Point2 raw_point(const json& value, const std::string& pointer) {
    const std::string expected = geographic_ ? "[lon_deg, lat_deg]" : "[x_m, y_m]";
    if (!value.is_array() || value.size() != 2 || !value.at(0).is_number() || !value.at(1).is_number()) {
      throw_input_error(source_, pointer, "expected a point " + expected + ", got " + describe_json_type(value));
    }
    const Point2 p{value.at(0).get<double>(), value.at(1).get<double>()};
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) throw_input_error(source_, pointer, "expected finite numbers");
    if (geographic_ && (std::abs(p.x_m) > 180.0 || std::abs(p.y_m) > 89.0)) {
      throw_input_error(source_, pointer, "expected a longitude in [-180, 180] and a latitude in [-89, 89]");
    }
    // No place on Earth is farther than this from a local origin (UTM northings reach 10^7 m); beyond it the
    // geometry's products overflow a double (1e308 * 350 is infinite) before any check could name the point.
    if (!geographic_ && (std::abs(p.x_m) > kMaxLocalCoordinateM || std::abs(p.y_m) > kMaxLocalCoordinateM)) {
      throw_input_error(source_, pointer, "expected local coordinates within 1e8 m of the origin");
    }
    return p;
  }

  Point2 point(const json& value, const std::string& pointer) {
    const Point2 p = raw_point(value, pointer);
    if (!geographic_) return p;
    const Point2 local = to_local(*origin_, LonLat{p.x_m, p.y_m});
    check_near_origin(local, pointer);
    return local;
  }

  void check_near_origin(Point2 local, const std::string& pointer) const {
    const double distance = std::hypot(local.x_m, local.y_m);
    if (distance > kMaxGeographicDistanceM) {
      throw_input_error(source_, pointer,
                        "expected a point within 100 km of the mission's origin (/origin, or the first vertex of the "
                        "first area), where its local plane is accurate, but it is " +
                            std::to_string(distance / 1000.0) + " km from it");
    }
  }

  Polygon2 polygon(const json& value, const std::string& pointer) {
    if (!value.is_array() || value.size() < 3) {
      throw_input_error(source_, pointer, "expected an array of at least 3 points, got " + describe_json_type(value));
    }
    Polygon2 result;
    for (std::size_t i = 0; i < value.size(); ++i) result.push_back(point(value.at(i), pointer + "/" + std::to_string(i)));
    if (result.size() > 3 && result.front() == result.back()) result.pop_back();  // a closed ring, GeoJSON style
    if (result.size() < 3) throw_input_error(source_, pointer, "expected at least 3 distinct vertices");
    for (std::size_t i = 0; i < result.size(); ++i) {
      const std::size_t next = (i + 1) % result.size();
      if (result[i] == result[next]) {
        throw_input_error(source_, pointer + "/" + std::to_string(next),
                          "expected a vertex other than its neighbour " + pointer + "/" + std::to_string(i) +
                              ", but both are the same point (a repeated vertex leaves an edge of length 0)");
      }
    }
    if (auto crossing = first_self_intersection(result)) {
      throw_input_error(source_, pointer,
                        "expected a simple polygon, but edges " + std::to_string(crossing->first) + " and " +
                            std::to_string(crossing->second) + " intersect (edge i joins vertex i and i+1)");
    }
    if (polygon_area_m2(result) <= 1e-6) throw_input_error(source_, pointer, "expected a polygon with a positive area");
    return result;
  }

  // `area` (one survey area) or `areas` (several, at one survey depth), each a polygon with optional holes.
  void read_areas(JsonObject& top, Mission& m) {
    if (top.has("area") && top.has("areas")) {
      throw_input_error(source_, "/areas", "expected either area (one survey area) or areas (several), not both");
    }
    if (!top.has("area") && !top.has("areas")) {
      throw_input_error(source_, "/area", "required key is missing (or areas, for several survey areas)");
    }
    if (top.has("area")) {
      JsonObject area = top.object("area");
      m.depth_m = read_area(area, m);
      return;
    }
    areas_listed_ = true;
    const json& list = top.raw("areas");
    const std::string pointer = top.child_pointer("areas");
    if (!list.is_array() || list.empty()) {
      throw_input_error(source_, pointer, "expected an array of at least one area, got " + describe_json_type(list));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      JsonObject area(list.at(i), pointer + "/" + std::to_string(i), source_);
      const double depth = read_area(area, m);
      if (i == 0) m.depth_m = depth;
      if (depth != m.depth_m) {
        area.fail("depth_m", "the depth of /areas/0 (the survey has one depth: " + std::to_string(m.depth_m) + " m)");
      }
    }
  }

  // One area object: its polygon, holes strictly inside it, and its depth (returned).
  double read_area(JsonObject& area, Mission& m) {
    if (geographic_ && !m.origin) m.origin = first_vertex(area.raw("polygon"), area.child_pointer("polygon"));
    origin_ = m.origin;
    SurveyArea a;
    a.outline = polygon(area.raw("polygon"), area.child_pointer("polygon"));
    if (area.has("holes")) {
      const json& holes = area.raw("holes");
      const std::string pointer = area.child_pointer("holes");
      if (!holes.is_array()) throw_input_error(source_, pointer, "expected an array of polygons");
      for (std::size_t i = 0; i < holes.size(); ++i) {
        const std::string at = pointer + "/" + std::to_string(i);
        Polygon2 hole = polygon(holes.at(i), at);
        if (!strictly_inside(a.outline, hole)) {
          throw_input_error(source_, at, "expected a hole strictly inside its area's polygon (" + area.child_pointer("polygon") +
                                             "), not touching or crossing its boundary");
        }
        a.holes.push_back(std::move(hole));
      }
    }
    const double depth = area.non_negative("depth_m");
    area.finish();
    if (m.areas.empty()) m.area = a.outline;
    m.areas.push_back(std::move(a));
    return depth;
  }

  void read_no_go(const json& value, const std::string& pointer, Mission& m) {
    if (!value.is_array()) throw_input_error(source_, pointer, "expected an array of no-go zones");
    for (std::size_t i = 0; i < value.size(); ++i) {
      JsonObject z(value.at(i), pointer + "/" + std::to_string(i), source_);
      NoGoZone zone;
      zone.name = z.string("name", "no_go" + std::to_string(i));
      zone.polygon = polygon(z.raw("polygon"), z.child_pointer("polygon"));
      zone.clearance_m = z.non_negative("clearance_m", 0.0);
      if (zone.clearance_m > 1e5) z.fail("clearance_m", "a clearance of at most 1e5 m");
      z.finish();
      m.no_go.push_back(std::move(zone));
    }
  }

  // The vehicle starts, and is operated from, outside every no-go zone and its clearance.
  void check_outside_no_go(const Mission& m) {
    const auto check = [&](Point2 p, const std::string& pointer, const std::string& what) {
      for (std::size_t i = 0; i < m.no_go.size(); ++i) {
        const NoGoZone& z = m.no_go[i];
        const double distance = distance_to_polygon_m(z.polygon, p);
        if (distance == 0.0 || distance < z.clearance_m) {
          char clearance[32];
          std::snprintf(clearance, sizeof clearance, "%g", z.clearance_m);
          throw_input_error(source_, pointer,
                            "expected " + what + " outside no-go zone /no_go/" + std::to_string(i) + " (" + z.name +
                                ") and its clearance of " + clearance + " m, but it is " +
                                (distance == 0.0 ? std::string("inside it") : std::to_string(distance) + " m from it"));
        }
      }
    };
    check({m.start.x_m, m.start.y_m}, "/start/position", "a start");
    if (m.vehicle.home && m.origin) {
      const Point2 home = to_local(*m.origin, LonLat{m.vehicle.home->position.lon_deg, m.vehicle.home->position.lat_deg});
      check_near_origin(home, "/vehicle/home");
      check(home, "/vehicle/home", "a home");
    }
  }

  void read_sonar(JsonObject sonar, Mission& m) {
    if (sonar.has("range_per_side_m") == sonar.has("pod_curve")) {
      throw_input_error(source_, sonar.pointer(), "expected exactly one of range_per_side_m or pod_curve (with pod_threshold)");
    }
    if (sonar.has("range_per_side_m")) {
      m.sonar_range_per_side_m = sonar.positive("range_per_side_m");
    } else {
      const json& curve = sonar.raw("pod_curve");
      const std::string pointer = sonar.child_pointer("pod_curve");
      if (!curve.is_array() || curve.size() < 2) {
        throw_input_error(source_, pointer, "expected an array of at least 2 {range_m, probability} points");
      }
      std::vector<PodPoint> points;
      for (std::size_t i = 0; i < curve.size(); ++i) {
        JsonObject p(curve.at(i), pointer + "/" + std::to_string(i), source_);
        PodPoint q{p.non_negative("range_m"), p.non_negative("probability")};
        if (q.probability > 1.0) p.fail("probability", "a probability in [0, 1]");
        if (!points.empty() && q.range_m <= points.back().range_m) p.fail("range_m", "ranges in increasing order");
        p.finish();
        points.push_back(q);
      }
      const double k = sonar.positive("pod_threshold");
      if (k > 1.0) sonar.fail("pod_threshold", "a probability in (0, 1]");
      const double range = range_from_pod(points, k);
      if (!(range > 0.0)) {
        throw_input_error(source_, pointer, "the curve never reaches the threshold k = " + std::to_string(k) +
                                                " at a positive range, so nothing is covered");
      }
      m.sonar_range_per_side_m = range;
    }
    sonar.finish();
  }

  void read_contacts(const json& value, const std::string& pointer, Mission& m) {
    if (!value.is_array()) throw_input_error(source_, pointer, "expected an array of contacts");
    for (std::size_t i = 0; i < value.size(); ++i) {
      JsonObject c(value.at(i), pointer + "/" + std::to_string(i), source_);
      Contact contact;
      contact.name = c.string("name", "contact" + std::to_string(i));
      contact.position = point(c.raw("position"), c.child_pointer("position"));
      contact.uncertainty_m = c.non_negative("uncertainty_m");
      contact.heading_rad = heading_from_compass(c.number("heading_deg"));
      c.finish();
      m.contacts.push_back(contact);
    }
  }

  void read_comm_areas(const json& value, const std::string& pointer, Mission& m) {
    if (!value.is_array()) throw_input_error(source_, pointer, "expected an array of communication areas");
    for (std::size_t i = 0; i < value.size(); ++i) {
      JsonObject c(value.at(i), pointer + "/" + std::to_string(i), source_);
      CommArea area;
      area.name = c.string("name", "c" + std::to_string(i));
      if (!valid_area_name(area.name)) {
        c.fail("name", "a name of a lower-case letter then letters, digits, '_' or '-', not r<digits> (revisit areas)");
      }
      for (const CommArea& other : m.comm_areas) {
        if (other.name == area.name) c.fail("name", "a name not used by another communication area");
      }
      area.polygon = polygon(c.raw("polygon"), c.child_pointer("polygon"));
      area.bit_rate_bytes_per_s = c.positive("bit_rate_bytes_per_s");
      c.finish();
      m.comm_areas.push_back(area);
    }
  }

  CoverageRequirement read_coverage_requirement(JsonObject c) {
    CoverageRequirement r;
    const auto percent = [&](const std::string& key, std::optional<double> fallback) {
      const double value = c.number(key, fallback);
      if (!(value >= 0.0 && value <= 100.0)) c.fail(key, "a percentage in [0, 100]");
      return value;
    };
    r.mean_percent = percent("mean_percent", std::nullopt);
    r.full_runs_percent = percent("full_runs_percent", 0.0);
    r.full_threshold_percent = percent("full_threshold_percent", r.full_threshold_percent);
    r.runs = c.integer("runs", 1, r.runs);
    if (r.runs > 100000) c.fail("runs", "an integer in [1, 100000]");
    const double seed = c.number("seed", static_cast<double>(r.seed));
    if (!(seed >= 0.0 && seed <= 9.0e15) || seed != std::floor(seed)) c.fail("seed", "an integer in [0, 9e15]");
    r.seed = static_cast<std::uint64_t>(seed);
    if (c.has("max_operation_time_s")) r.max_operation_time_s = c.positive("max_operation_time_s");
    c.finish();
    return r;
  }

  void read_parameters(JsonObject g, GeneratorParameters& p) {
    p.legs_along_given = g.has("legs_along");
    const std::string along = g.string("legs_along", "longest_edge");
    if (along == "longest_edge") p.legs_along = GeneratorParameters::LegsAlong::LongestEdge;
    else if (along == "shortest_edge") p.legs_along = GeneratorParameters::LegsAlong::ShortestEdge;
    else g.fail("legs_along", "\"longest_edge\" or \"shortest_edge\"");
    const std::string decomposition = g.string(
        "decomposition", p.decomposition == GeneratorParameters::Decomposition::Cells ? "cells" : "bounding_rectangle");
    if (decomposition == "cells") p.decomposition = GeneratorParameters::Decomposition::Cells;
    else if (decomposition == "bounding_rectangle") p.decomposition = GeneratorParameters::Decomposition::BoundingRectangle;
    else g.fail("decomposition", "\"bounding_rectangle\" or \"cells\"");
    p.nearest_connections = g.integer("nearest_connections", 1, p.nearest_connections);
    p.distance_threshold_m = g.positive("distance_threshold_m", p.distance_threshold_m);
    p.cluster_max_length_m = g.non_negative("cluster_max_length_m", p.cluster_max_length_m);
    const double angle = g.non_negative("cluster_max_angle_deg", p.cluster_max_angle_rad / kDegree);
    if (angle > 180.0) g.fail("cluster_max_angle_deg", "an angle in [0, 180] degrees");
    p.cluster_max_angle_rad = angle * kDegree;
    p.decimals = g.integer("decimals", 0, p.decimals);
    if (p.decimals > 6) g.fail("decimals", "an integer in [0, 6]");
    if (g.has("domain") && g.has("deadlock_free"))
      g.fail("deadlock_free", "either /generator/domain or this older key for it, not both");
    if (g.has("deadlock_free")) {  // files written before generator.domain: the two fixes they could choose
      p.domain =
          g.boolean("deadlock_free") ? model::SurveyDomainVariant::HasSurvey : model::SurveyDomainVariant::Original;
    }
    const std::string domain(model::name(p.domain));
    const auto variant = model::survey_domain_variant(g.string("domain", domain));
    if (!variant) g.fail("domain", model::survey_domain_variant_names());
    p.domain = *variant;
    p.comm_guard = g.boolean("comm_guard", p.comm_guard);
    g.finish();
  }

  // The performance limits the mission states (PerformanceLimits). Not given: nothing is capped.
  void read_limits(JsonObject& vehicle, Vehicle& v) {
    for (const char* key : {"max_speed_mps", "max_climb_rate_mps", "max_dive_rate_mps", "max_depth_m", "home",
                            "navigation_grade", "sensors"}) {
      vehicle.allow(key);
    }
    if (vehicle.has("max_speed_mps")) v.limits.max_speed_mps = vehicle.positive("max_speed_mps");
    if (vehicle.has("max_climb_rate_mps")) v.limits.max_climb_rate_mps = vehicle.positive("max_climb_rate_mps");
    if (vehicle.has("max_dive_rate_mps")) v.limits.max_dive_rate_mps = vehicle.positive("max_dive_rate_mps");
    if (vehicle.has("max_depth_m")) v.limits.max_depth_m = vehicle.positive("max_depth_m");
    if (auto home = vehicle.optional_object("home")) {
      VehicleHome h;
      h.position.lat_deg = home->number("lat_deg");
      h.position.lon_deg = home->number("lon_deg");
      if (std::abs(h.position.lat_deg) > 89.0) home->fail("lat_deg", "a latitude within [-89, 89] degrees");
      if (std::abs(h.position.lon_deg) > 180.0) home->fail("lon_deg", "a longitude within [-180, 180] degrees");
      h.max_distance_m = home->positive("max_distance_m");
      home->finish();
      v.home = h;
    }
  }

  // The named grade (default: the calibrated one) with the mission's overrides of single sensor figures.
  void read_sensors(JsonObject& vehicle, Navigation& n) {
    const std::string grade = vehicle.string("navigation_grade", default_navigation_grade().name);
    const auto found = find_navigation_grade(grade);
    if (!found) vehicle.fail("navigation_grade", "one of " + navigation_grade_names());
    n.grade = found->name;
    n.sensors = found->sensors;
    if (auto s = vehicle.optional_object("sensors")) {
      NavigationSensors& x = n.sensors;
      const auto field = [&](const char* key, double& value) { value = s->non_negative(key, value); };
      field("accel_noise_mps2", x.accel_noise_mps2);
      field("accel_bias_initial_mps2", x.accel_bias_initial_mps2);
      field("accel_bias_walk_mps2_rts", x.accel_bias_walk_mps2_rts);
      field("heading_noise_rad", x.heading_noise_rad);
      field("heading_bias_initial_rad", x.heading_bias_initial_rad);
      field("heading_bias_walk_rad_rts", x.heading_bias_walk_rad_rts);
      field("pitch_noise_rad", x.pitch_noise_rad);
      x.velocity_over_ground = s->boolean("dvl", x.velocity_over_ground);
      field("velocity_noise_mps", x.velocity_noise_mps);
      field("velocity_scale_sigma", x.velocity_scale_sigma);
      field("depth_noise_m", x.depth_noise_m);
      field("gps_noise_m", x.gps_noise_m);
      field("gps_time_to_fix_s", x.gps_time_to_fix_s);
      x.gps_period_s = s->positive("gps_period_s", x.gps_period_s);
      if (x.velocity_scale_sigma >= 0.5) s->fail("velocity_scale_sigma", "a scale-factor error below 0.5");
      if (x.heading_bias_walk_rad_rts > 1.0) s->fail("heading_bias_walk_rad_rts", "a walk of at most 1 rad/sqrt(s)");
      if (x.gps_time_to_fix_s > 1e5) s->fail("gps_time_to_fix_s", "a time to a fix of at most 1e5 s");
      s->finish();
    }
  }

  // What the mission asks of the vehicle against what it states the vehicle can do: an input error, never a cap.
  void check_limits(const Mission& m) {
    const PerformanceLimits& l = m.vehicle.limits;
    char text[400];
    if (l.max_depth_m && m.depth_m > *l.max_depth_m) {
      std::snprintf(text, sizeof text, "expected a depth the vehicle can dive to, at most /vehicle/max_depth_m = %g m, got %g",
                    *l.max_depth_m, m.depth_m);
      throw_input_error(source_, "/area/depth_m", text);
    }
    if (l.max_speed_mps) {
      for (const auto& [key, v] : {std::pair{"survey_speed_mps", m.vehicle.survey_speed_mps},
                                   std::pair{"transit_speed_mps", m.vehicle.transit_speed_mps}}) {
        if (v > *l.max_speed_mps) {
          std::snprintf(text, sizeof text, "expected a speed the vehicle can fly, at most /vehicle/max_speed_mps = %g m/s, got %g",
                        *l.max_speed_mps, v);
          throw_input_error(source_, std::string("/vehicle/") + key, text);
        }
      }
    }
    // A GPS fix climbs and descends at the maximum pitch and the transit speed (gps_path.hpp).
    const double vertical = m.vehicle.transit_speed_mps * std::sin(m.vehicle.max_pitch_rad);
    const auto check_rate = [&](const std::optional<double>& limit, const char* what, const char* key) {
      if (m.gps.allowed && m.depth_m > 0.0 && limit && vertical > *limit) {
        std::snprintf(text, sizeof text,
                      "expected a %s the vehicle can fly: at /vehicle/max_pitch_deg and /vehicle/transit_speed_mps a "
                      "GPS fix %ss at %g m/s, above /vehicle/%s = %g m/s",
                      what, what, vertical, key, *limit);
        throw_input_error(source_, "/vehicle/max_pitch_deg", text);
      }
    };
    check_rate(l.max_climb_rate_mps, "climb", "max_climb_rate_mps");
    check_rate(l.max_dive_rate_mps, "dive", "max_dive_rate_mps");
  }

  // The leg length and the width across the legs of the minimum-area rectangle, for the mission's leg direction.
  static std::pair<double, double> length_and_width(const Mission& m, const Polygon2& area) {
    const Polygon2 r = min_area_rectangle(area);
    const double a = std::hypot(r[1].x_m - r[0].x_m, r[1].y_m - r[0].y_m);
    const double b = std::hypot(r[2].x_m - r[1].x_m, r[2].y_m - r[1].y_m);
    const bool longest = m.parameters.legs_along == GeneratorParameters::LegsAlong::LongestEdge;
    return longest ? std::pair{std::max(a, b), std::min(a, b)} : std::pair{std::min(a, b), std::max(a, b)};
  }

  std::string area_pointer(std::size_t i) const {
    return areas_listed_ ? "/areas/" + std::to_string(i) : std::string("/area");
  }

  // Checks that need the growth: one leg must not use up the sonar's margin by itself.
  void check_geometry(const Mission& m) {
    double length = 0.0;
    for (const SurveyArea& a : m.areas) length = std::max(length, length_and_width(m, a.outline).first);
    const double swath = 2.0 * m.sonar_range_per_side_m;
    const double leg_growth = m.navigation.growth_straight_per_m * length;
    if (swath <= leg_growth + m.navigation.initial_uncertainty_m) {
      throw_input_error(source_, "/sonar",
                        "expected a sonar swath (" + std::to_string(swath) +
                            " m) larger than the uncertainty after one leg (" +
                            std::to_string(leg_growth + m.navigation.initial_uncertainty_m) + " m)");
    }
  }

  // Checks of values that are each in range but break the problem's numbers (found by
  // tests/bench/random_missions.py): lengths beyond the 1e8 m of the coordinates (a turning radius of 1e300 m made
  // the GPS path's segments loop until memory ran out), a GPS fix that needs an absurd number of helix turns (their
  // count overflowed an int), and the quantities rounded down to generator.decimals digits (speeds, the swath, bit
  // rates, the data threshold) that round to 0 or below the leg's data: a survey speed of 1e-300 m/s became 0 in the
  // problem, every survey divided by zero and `plan` reported the problem "proved unsolvable".
  void check_magnitudes(const Mission& m) {
    constexpr double kMaxLength = 1e8;  // as the coordinates
    const auto at_most = [&](const std::string& pointer, double value) {
      if (value > kMaxLength) {
        throw_input_error(source_, pointer, "expected at most 1e8 m (the bound of the coordinates), got " +
                                                std::to_string(value));
      }
    };
    at_most("/area/depth_m", m.depth_m);
    at_most("/vehicle/min_turn_radius_m", m.vehicle.min_turn_radius_m);
    at_most("/gps/surface_distance_m", m.gps.surface_distance_m);
    const int d = m.parameters.decimals;
    const std::string digits = "generator.decimals = " + std::to_string(d) + " digits";
    const auto stays_positive = [&](const std::string& pointer, double value, const std::string& what) {
      if (!(round_down(value, d) > 0.0)) {
        throw_input_error(source_, pointer,
                          "expected " + what + " of at least " + std::to_string(std::pow(10.0, -d)) + " (" + digits +
                              "; it is rounded down in the problem and would be 0), got " + std::to_string(value));
      }
    };
    stays_positive("/vehicle/survey_speed_mps", m.vehicle.survey_speed_mps, "a speed");
    stays_positive("/vehicle/transit_speed_mps", m.vehicle.transit_speed_mps, "a speed");
    stays_positive("/sonar", 2.0 * m.sonar_range_per_side_m, "a swath");
    for (std::size_t i = 0; i < m.comm_areas.size(); ++i) {
      stays_positive("/communication_areas/" + std::to_string(i) + "/bit_rate_bytes_per_s",
                     m.comm_areas[i].bit_rate_bytes_per_s, "a bit rate");
    }
    if (m.data_threshold_bytes &&
        !(round_down(*m.data_threshold_bytes, d) > round_up(m.data_per_leg_bytes, d))) {
      throw_input_error(source_, "/data/threshold_bytes",
                        "expected a threshold above per_leg_bytes at " + digits + " (the threshold is rounded down, "
                        "the leg's data up, and a survey needs data + per_leg < threshold), got " +
                            std::to_string(*m.data_threshold_bytes) + " against " +
                            std::to_string(m.data_per_leg_bytes));
    }
    if (m.gps.allowed) {
      constexpr double kMaxHelixTurns = 1e5;
      const double track = 2.0 * m.depth_m / std::tan(m.vehicle.max_pitch_rad) + m.gps.surface_distance_m;
      const double turns = track / (2.0 * std::numbers::pi * m.vehicle.min_turn_radius_m);
      if (!(turns <= kMaxHelixTurns)) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", track);
        throw_input_error(source_, "/gps",
                          "expected GPS fixes a vehicle can fly: at /area/depth_m and /vehicle/max_pitch_deg a fix "
                          "needs " + std::string(text) + " m of track, more than 1e5 helix turns of "
                          "/vehicle/min_turn_radius_m (set /gps/allowed false)");
      }
    }
  }

  std::string source_;
  bool geographic_ = false;
  bool areas_listed_ = false;  // the file used `areas` (errors name /areas/i, not /area)
  std::optional<GeoOrigin> origin_;
};

}  // namespace

Mission parse_mission(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw model::InputError(source + ": not valid JSON: " + e.what());
  } catch (const json::out_of_range& e) {  // a number beyond a double, such as 1e400 (found by the mission tests)
    throw model::InputError(source + ": not valid JSON: " + e.what());
  }
  return MissionReader(source).read(root);
}

std::vector<SurveyArea> survey_areas(const Mission& m) {
  return m.areas.empty() ? std::vector<SurveyArea>{{m.area, {}}} : m.areas;
}

bool has_clearance(const Mission& m) {
  return std::any_of(m.no_go.begin(), m.no_go.end(), [](const NoGoZone& z) { return z.clearance_m > 0.0; });
}

Mission load_mission(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw model::InputError(path + ": cannot open the mission file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_mission(text.str(), path);
}

}  // namespace auvplan::generator
