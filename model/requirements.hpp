#pragma once
// PDDL requirement flags: which ones a domain uses, and which ones auvplan supports.
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"

namespace auvplan::model {

// The requirements the domain (and, if given, the problem) actually use, in a canonical order, e.g.
// {":strips", ":typing", ":fluents"}. The PDDL writer declares exactly these.
std::vector<std::string> used_requirements(const Domain& domain, const Problem* problem = nullptr);

// Requirements the reader accepts (others are an "unsupported feature" error).
bool is_supported_requirement(std::string_view requirement);

}  // namespace auvplan::model
