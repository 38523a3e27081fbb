#include "planner/proof_log.hpp"

#include <cmath>
#include <cstdio>

namespace auvplan::planner {

namespace {

// Round-trip precision: the checker compares these with its exact values within a tolerance.
std::string number(double v) {
  if (std::isnan(v)) return "undefined";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

}  // namespace

std::string write_optimality_certificate(const CompiledTask& task, const ProofLog& log, const std::string& claim,
                                         const std::string& bound_exact) {
  const model::GroundTask& ground = task.ground();
  std::string out = "auvplan-optimality-certificate 1\n";
  out += "domain " + ground.domain_name + "\n";
  out += "problem " + ground.problem_name + "\n";
  out += claim == "optimal" ? "claim optimal " + bound_exact + "\n" : "claim unsolvable\n";
  out += "values";
  for (int slot = 0; slot < task.slots(); ++slot) out += " " + ground.numeric_variables[task.variable_of(slot)];
  out += "\nstates " + std::to_string(log.entries.size()) + "\n";
  for (std::size_t i = 0; i < log.entries.size(); ++i) {
    const ProofLogEntry& e = log.entries[i];
    out += std::to_string(i) + " " + (e.parent < 0 ? std::string("-") : std::to_string(e.parent)) + " " +
           (e.expanded ? "e" : "r") + " " + number(e.g);
    for (double v : e.values) out += " " + number(v);
    out += " " + (e.action < 0 ? std::string("-") : ground.actions[e.action].to_string()) + "\n";
  }
  out += "end\n";
  return out;
}

}  // namespace auvplan::planner
