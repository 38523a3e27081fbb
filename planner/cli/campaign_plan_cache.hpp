#pragma once
// A campaign's plan of one mission variant, kept in the campaign's directory (plans/<variant id>.json) so that a
// resumed campaign flies the same path without planning again, and sent as these bytes from rank 0 to the other
// ranks under mpirun. The path's numbers are written so that they read back bit for bit (shortest round-trip form).
#include <optional>
#include <string>

#include "generator/path.hpp"

namespace auvplan::cli {

struct CachedPlan {
  bool planned = false;
  std::string explanation;    // why there is no plan
  generator::Path path;       // the certified plan's path (validated by the exact validator before it was cached)
  bool time_limited = false;  // the planning time cut the planning short: planning again may give another plan
  friend bool operator==(const CachedPlan&, const CachedPlan&) = default;
};

std::string plan_cache_text(const CachedPlan& plan);
// Throws model::InputError naming `source` when the text is not a cached plan.
CachedPlan parse_plan_cache(const std::string& text, const std::string& source);

}  // namespace auvplan::cli
