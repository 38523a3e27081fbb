#pragma once
// Invariant files: named PDDL conditions over a domain, the input of `auvplan verify DOMAIN --invariants FILE`.
//   ; comments
//   (:invariant total_time_nonnegative (>= (total_time) 0))
//   (:assumption survey_speed_positive (> (survey_speed) 0))
// Conditions are read with the PDDL reader against the domain (so they are type-checked); errors are ParseErrors
// with the file's line and column.
#include <string>
#include <string_view>
#include <vector>

#include "model/domain.hpp"

namespace auvplan::verify {

struct InvariantFile {
  std::vector<model::NamedCondition> invariants;
  std::vector<model::NamedCondition> assumptions;
};

InvariantFile read_invariants(std::string_view text, const model::Domain& domain,
                              const std::string& file_name = "<invariants>");
InvariantFile read_invariants_file(const std::string& path, const model::Domain& domain);
std::string write_invariants(const InvariantFile& f);

}  // namespace auvplan::verify
