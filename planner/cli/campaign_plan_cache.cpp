#include "planner/cli/campaign_plan_cache.hpp"

#include <nlohmann/json.hpp>

#include "model/error.hpp"

namespace auvplan::cli {

using nlohmann::json;

std::string plan_cache_text(const CachedPlan& plan) {
  json segments = json::array();
  for (const auto& s : plan.path.segments) {
    segments.push_back({static_cast<int>(s.kind), static_cast<int>(s.activity), s.start.x_m, s.start.y_m,
                        s.start.heading_rad, s.end.x_m, s.end.y_m, s.end.heading_rad, s.start_depth_m, s.end_depth_m,
                        s.centre_x_m, s.centre_y_m, s.signed_radius_m, s.length_m, s.speed_mps, s.duration_s,
                        s.action});
  }
  json j = {{"planned", plan.planned},
            {"explanation", plan.explanation},
            {"time_limited", plan.time_limited},
            {"segments", segments}};
  return j.dump() + "\n";
}

CachedPlan parse_plan_cache(const std::string& text, const std::string& source) {
  try {
    const json j = json::parse(text);
    CachedPlan plan;
    plan.planned = j.at("planned").get<bool>();
    plan.explanation = j.at("explanation").get<std::string>();
    plan.time_limited = j.value("time_limited", false);
    for (const auto& a : j.at("segments")) {
      if (a.size() != 17)
        throw model::InputError(source + ": a path segment of " + std::to_string(a.size()) + " fields");
      generator::PathSegment s;
      const int kind = a[0].get<int>(), activity = a[1].get<int>();
      if (kind < 0 || kind > 3 || activity < 0 || activity > 4) throw model::InputError(source + ": a bad segment");
      s.kind = static_cast<generator::PathSegment::Kind>(kind);
      s.activity = static_cast<generator::Activity>(activity);
      s.start = {a[2].get<double>(), a[3].get<double>(), a[4].get<double>()};
      s.end = {a[5].get<double>(), a[6].get<double>(), a[7].get<double>()};
      s.start_depth_m = a[8].get<double>();
      s.end_depth_m = a[9].get<double>();
      s.centre_x_m = a[10].get<double>();
      s.centre_y_m = a[11].get<double>();
      s.signed_radius_m = a[12].get<double>();
      s.length_m = a[13].get<double>();
      s.speed_mps = a[14].get<double>();
      s.duration_s = a[15].get<double>();
      s.action = a[16].get<std::string>();
      plan.path.segments.push_back(std::move(s));
    }
    return plan;
  } catch (const json::exception& e) {
    throw model::InputError(source + ": not a cached campaign plan (" + e.what() + "); delete it to plan again");
  }
}

}  // namespace auvplan::cli
