#pragma once
// What an exhausted A* logs for an optimality certificate (docs/verification.md, "Optimality certificates"): the
// states it expanded, each named by its parent and the action that reached it (so that a checker can recompute it
// exactly), with the search's g and numeric values for cross-checking. Filled only when a blind search exhausted its
// space: then every state not expanded has g >= the bound, or is dominated by a known state with no greater g.
#include <cstdint>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "planner/compiled_task.hpp"

namespace auvplan::planner {

struct ProofLogEntry {
  std::int64_t parent = -1;  // index into ProofLog::entries (parents come first); -1 for the initial state
  int action = -1;           // ground action index reaching it from the parent; -1 for the initial state
  double g = 0.0;            // the search's g (metric change from the initial state)
  bool expanded = false;     // false: listed only as an ancestor of an expanded state
};

struct ProofLog {
  bool complete = false;  // set by a search that exhausted its space under g pruning only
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

// Writes version 1. `claim` is "optimal" or "unsolvable"; `bound_exact` the exact metric value of the optimal plan
// (the validator's), ignored for "unsolvable".
std::string write_optimality_certificate(const CompiledTask& task, const ProofLog& log, const std::string& claim,
                                         const std::string& bound_exact);
// Written to `out` as it is made, a megabyte at a time (a million states are 60 MB of text, 50 MB of records).
void write_optimality_certificate(std::ostream& out, const CompiledTask& task, const ProofLog& log,
                                  const std::string& claim, const std::string& bound_exact,
                                  CertificateFormat format = CertificateFormat::Binary);

}  // namespace auvplan::planner
