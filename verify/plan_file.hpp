#pragma once
// IPC plan files: one action per line, optionally "TIME:" before it and "[DURATION]" after it;
// ';' starts a comment; blank lines are skipped; names are case-insensitive (kept lower case); CRLF is accepted.
//   (survey wp0 wp1)
//   0.000: (survey wp0 wp1) [12.5]   ; a comment
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/number.hpp"

namespace auvplan::verify {

struct PlanStep {
  std::string action;                     // "survey", lower case
  std::vector<std::string> arguments;     // {"wp0", "wp1"}, lower case
  int line = 0;                           // source line (1-based); 0 when not read from a file
  std::optional<model::Number> time;      // "0.000:" prefix, if any
  std::optional<model::Number> duration;  // "[12.5]" suffix, if any
  // "(survey wp0 wp1)".
  std::string to_string() const;
  friend bool operator==(const PlanStep&, const PlanStep&) = default;
};

// Parses plan text; throws model::ParseError ("FILE:LINE:COL: MESSAGE") on malformed lines.
std::vector<PlanStep> parse_plan(std::string_view text, const std::string& file_name = "<plan>");
// Reads and parses a plan file; throws model::InputError when the file cannot be read.
std::vector<PlanStep> read_plan_file(const std::string& path);
// Converts ground action strings such as the planner's "(survey wp0 wp1)" into steps (line = index + 1);
// throws model::ParseError (file "<actions>", line = index + 1) on a malformed string.
std::vector<PlanStep> plan_from_action_strings(const std::vector<std::string>& actions);

}  // namespace auvplan::verify
