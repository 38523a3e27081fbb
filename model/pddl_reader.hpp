#pragma once
// The PDDL reader: PDDL 2.1 without durative actions (the exact fragment is in docs/pddl.md). Type-checks while
// reading; every mistake is a ParseError "FILE:LINE:COL: MESSAGE" saying what was expected.
#include <string>
#include <string_view>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"

namespace auvplan::model {

// `file_name` is used in error messages only. `notes`, when given, gets a "FILE:LINE:COL: MESSAGE" line for what the
// reader accepted but ignored: an initial value of a function the domain does not declare (IPC 2023's markettrader
// instances assign (fuel-used)); nothing else is ignored.
Domain read_domain(std::string_view text, std::string file_name = "<domain>");
Problem read_problem(std::string_view text, const Domain& domain, std::string file_name = "<problem>",
                     std::vector<std::string>* notes = nullptr);

// Read the file at `path` (InputError if it cannot be read) and parse it as above.
Domain read_domain_file(const std::string& path);
Problem read_problem_file(const std::string& path, const Domain& domain, std::vector<std::string>* notes = nullptr);

}  // namespace auvplan::model
