#pragma once
// What an exhausted A* logs for an optimality certificate (docs/verification.md, "Optimality certificates"): the
// states it expanded, each named by its parent and the action that reached it (so that a checker can recompute it
// exactly), with the search's g and numeric values for cross-checking. Filled when a blind search exhausted its
// space (complete): then every state not expanded has g >= the bound, or is dominated by a known state with no
// greater g. Also filled when a blind search from the initial state was stopped by a time or expansion limit
// (stopped_bound_g): then every state it did not expand has g >= the least g of its open list, which bounds every
// plan from below (the claim "bound": docs/verification.md).
#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "planner/compiled_task.hpp"

namespace auvplan::planner {

// 24 bytes (the wide fields first: no padding between them): a log holds one per listed state.
struct ProofLogEntry {
  std::int64_t parent = -1;  // index into ProofLog::entries (parents come first); -1 for the initial state
  double g = 0.0;            // the search's g (metric change from the initial state)
  int action = -1;           // ground action index reaching it from the parent; -1 for the initial state
  bool expanded = false;     // false: listed only as an ancestor of an expanded state
};

struct ProofLog {
  bool complete = false;  // set by a search that exhausted its space under g pruning only
  // Not complete: set by a blind search stopped by a limit, the least g among the states it had not expanded (its
  // open list, the state whose expansion the limit interrupted, the incumbent's g): no plan has a smaller g.
  std::optional<double> stopped_bound_g;
  std::vector<ProofLogEntry> entries;
  // The search's numeric slots of each entry, `slots` per entry in entry order (one array: a million entries).
  int slots = 0;
  std::vector<double> values;
  std::span<const double> values_of(std::size_t entry) const {
    return {values.data() + entry * static_cast<std::size_t>(slots), static_cast<std::size_t>(slots)};
  }
  bool certifying_search = false;  // written by a second, blind search after the proving A* (planner.hpp)
  double search_time_s = 0.0;      // the time of the search that wrote it
  std::string stopped_by;          // the limit that stopped the certifying search ("" when none did)
};

// The certificate's formats (docs/verification.md): version 1, one text line per state (what tests edit), or
// version 2, the text header with a table of actions and one binary record per state (smaller, and written and read
// without number formatting: what `solve --certificate` writes).
enum class CertificateFormat { Text, Binary };

// Writes version 1. `claim` is "optimal", "bound" or "unsolvable"; `bound_exact` the exact metric value of the
// optimal plan (the validator's) or the lower bound (stopped_bound_text), ignored for "unsolvable".
std::string write_optimality_certificate(const CompiledTask& task, const ProofLog& log, const std::string& claim,
                                         const std::string& bound_exact);
// The claim "bound"'s metric text for a log's stopped_bound_g: its metric value, lowered (raised when maximising) by
// a relative 1e-8 for the doubles' rounding, as the shortest decimal of that double.
std::string stopped_bound_text(const CompiledTask& task, double bound_g);
// Written to `out` as it is made, a megabyte at a time (a million states are 60 MB of text, 50 MB of records).
void write_optimality_certificate(std::ostream& out, const CompiledTask& task, const ProofLog& log,
                                  const std::string& claim, const std::string& bound_exact,
                                  CertificateFormat format = CertificateFormat::Binary);

}  // namespace auvplan::planner
