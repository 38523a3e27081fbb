#include "generator/imc/plan_limits_json.hpp"

#include <cmath>
#include <numbers>

#include "model/error.hpp"

namespace auvplan::imc {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

double number_at(const nlohmann::json& object, const char* key, const std::string& pointer, const std::string& source,
                 double lowest, double highest) {
  const std::string at = pointer + "/" + key;
  if (!object.contains(key)) throw model::InputError(source + ": " + at + ": missing");
  const nlohmann::json& v = object.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lowest || v.get<double>() > highest) {
    throw model::InputError(source + ": " + at + ": expected a number in [" + std::to_string(lowest) + ", " +
                            std::to_string(highest) + "], got " + v.dump());
  }
  return v.get<double>();
}

}  // namespace

nlohmann::json limits_to_json(const PlanLimits& limits) {
  nlohmann::json j{{"max_depth_m", limits.max_depth_m}};
  if (limits.home) {
    j["home"] = {{"lat_deg", limits.home->lat_rad / kDegree},
                 {"lon_deg", limits.home->lon_rad / kDegree},
                 {"max_distance_m", limits.home->max_distance_m}};
  }
  return j;
}

PlanLimits limits_from_json(const nlohmann::json& json, const std::string& source) {
  if (!json.is_object()) throw model::InputError(source + ": expected an object of vehicle limits");
  PlanLimits limits;
  limits.max_depth_m = number_at(json, "max_depth_m", "", source, 0.0, 11000.0);
  if (json.contains("home")) {
    const nlohmann::json& home = json.at("home");
    if (!home.is_object()) throw model::InputError(source + ": /home: expected an object");
    PlanLimits::Home h;
    h.lat_rad = number_at(home, "lat_deg", "/home", source, -90.0, 90.0) * kDegree;
    h.lon_rad = number_at(home, "lon_deg", "/home", source, -180.0, 180.0) * kDegree;
    h.max_distance_m = number_at(home, "max_distance_m", "/home", source, 0.0, 2.1e7);
    limits.home = h;
  }
  return limits;
}

std::string issues_text(const std::vector<PlanIssue>& issues) {
  std::string text;
  for (const PlanIssue& i : issues) text += i.where + ": " + i.what + "\n";
  return text;
}

}  // namespace auvplan::imc
