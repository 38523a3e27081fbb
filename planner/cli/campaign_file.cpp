#include "planner/cli/campaign_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "generator/json_reader.hpp"
#include "model/error.hpp"

namespace auvplan::cli {

namespace {

using generator::JsonObject;
using generator::throw_input_error;
using nlohmann::json;

// The array at `key` (absent: `fallback`, when there is one), every element read by `element`, none twice.
template <typename T, typename Read>
std::vector<T> list(JsonObject& object, const std::string& key, const std::optional<std::vector<T>>& fallback,
                    const std::string& source, Read element) {
  if (!object.has(key)) {
    if (fallback) return *fallback;
    object.fail(key, "a non-empty array");
  }
  const json& array = object.raw(key);
  if (!array.is_array() || array.empty()) object.fail(key, "a non-empty array");
  std::vector<T> out;
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string pointer = object.child_pointer(key) + "/" + std::to_string(i);
    T value = element(array[i], pointer);
    for (const T& seen : out)
      if (seen == value) throw_input_error(source, pointer, "this value is listed twice");
    out.push_back(std::move(value));
  }
  return out;
}

double number_at(const json& v, const std::string& pointer, const std::string& source) {
  if (!v.is_number()) throw_input_error(source, pointer, "expected a number, got " + generator::describe_json_type(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw_input_error(source, pointer, "expected a finite number");
  return d;
}

Campaign read(const json& root, const std::string& source) {
  Campaign c;
  c.source = source;
  JsonObject top(root, "", source);
  const std::filesystem::path base = std::filesystem::path(source).parent_path();
  c.missions = list<std::string>(top, "missions", std::nullopt, source, [&](const json& v, const std::string& p) {
    if (!v.is_string() || v.get<std::string>().empty())
      throw_input_error(source, p, "expected a mission file name, got " + generator::describe_json_type(v));
    const std::filesystem::path file = v.get<std::string>();
    const std::filesystem::path resolved = file.is_absolute() ? file : base / file;
    if (!std::filesystem::is_regular_file(resolved))
      throw_input_error(source, p, "no mission file " + resolved.string());
    return resolved.lexically_normal().string();
  });
  c.planning_time_s = top.positive("planning_time_s", 4.0);
  static const json kNone = json::object();  // no variations: the mission's own vehicle, noise x 1, seed 1, 100 runs
  JsonObject variations = top.has("variations") ? top.object("variations") : JsonObject(kNone, "/variations", source);
  c.navigation_grades = list<std::string>(
      variations, "navigation_grades", std::vector<std::string>{""}, source, [&](const json& v, const std::string& p) {
        if (!v.is_string() || !generator::find_navigation_grade(v.get<std::string>()))
          throw_input_error(
              source, p,
              "expected one of " + generator::navigation_grade_names() + ", got " + generator::describe_json_type(v));
        return v.get<std::string>();
      });
  c.currents = list<CampaignCurrent>(variations, "currents", std::vector<CampaignCurrent>{{"mission", std::nullopt}},
                                     source, [&](const json& v, const std::string& p) {
                                       JsonObject o(v, p, source);
                                       generator::CurrentDescription d;
                                       d.east_mps = o.number("east_mps", 0.0);
                                       d.north_mps = o.number("north_mps", 0.0);
                                       d.variation_sigma_mps = o.non_negative("variation_sigma_mps", 0.0);
                                       d.variation_time_constant_s = o.positive("variation_time_constant_s", 600.0);
                                       o.finish();
                                       std::ostringstream label;
                                       label << d.east_mps << "," << d.north_mps;
                                       if (d.variation_sigma_mps > 0.0) label << "~" << d.variation_sigma_mps;
                                       return CampaignCurrent{label.str(), d};
                                     });
  c.noise_scales = list<double>(variations, "noise_scales", std::vector<double>{1.0}, source,
                                [&](const json& v, const std::string& p) {
                                  const double d = number_at(v, p, source);
                                  if (d < 0.0) throw_input_error(source, p, "expected a noise scale >= 0");
                                  return d;
                                });
  c.seeds = list<std::uint64_t>(
      variations, "seeds", std::vector<std::uint64_t>{1}, source, [&](const json& v, const std::string& p) {
        if (!v.is_number_unsigned() || v.get<std::uint64_t>() > 9000000000000000ULL)
          throw_input_error(source, p, "expected a seed, an integer 0..9e15, got " + generator::describe_json_type(v));
        return v.get<std::uint64_t>();
      });
  c.runs = list<int>(variations, "runs", std::vector<int>{100}, source, [&](const json& v, const std::string& p) {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 1 || v.get<std::int64_t>() > 1000000)
      throw_input_error(source, p,
                        "expected a run count, an integer 1..1000000, got " + generator::describe_json_type(v));
    return v.get<int>();
  });
  variations.finish();
  top.finish();
  return c;
}

}  // namespace

Campaign parse_campaign(const std::string& text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw model::InputError(source + ": not valid JSON: " + e.what());
  }
  return read(root, source);
}

Campaign load_campaign(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw model::InputError(path + ": cannot open the campaign file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_campaign(text.str(), path);
}

}  // namespace auvplan::cli
