#include "planner/proof_log.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace auvplan::planner {

namespace {

// The shortest text that reads back as the same double: the checker compares these with its exact values.
void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "undefined";
    return;
  }
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  out.append(b, r.ptr);
}

}  // namespace

void write_optimality_certificate(std::ostream& sink, const CompiledTask& task, const ProofLog& log,
                                  const std::string& claim, const std::string& bound_exact) {
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  const model::GroundTask& ground = task.ground();
  std::string out = "auvplan-optimality-certificate 1\n";
  out += "domain " + ground.domain_name + "\n";
  out += "problem " + ground.problem_name + "\n";
  out += claim == "optimal" ? "claim optimal " + bound_exact + "\n" : "claim unsolvable\n";
  out += "values";
  for (int slot = 0; slot < task.slots(); ++slot) out += " " + ground.numeric_variables[task.variable_of(slot)];
  out += "\nstates " + std::to_string(log.entries.size()) + "\n";
  // The action texts once each: a million states name a few hundred actions.
  std::vector<std::string> action_text(ground.actions.size());
  out.reserve(kChunk + 4096);
  for (std::size_t i = 0; i < log.entries.size(); ++i) {
    const ProofLogEntry& e = log.entries[i];
    out += std::to_string(i);
    out += ' ';
    out += e.parent < 0 ? std::string("-") : std::to_string(e.parent);
    out += e.expanded ? " e " : " r ";
    append_number(out, e.g);
    for (double v : log.values_of(i)) {
      out += ' ';
      append_number(out, v);
    }
    out += ' ';
    if (e.action < 0) {
      out += '-';
    } else {
      std::string& text = action_text[static_cast<std::size_t>(e.action)];
      if (text.empty()) text = ground.actions[static_cast<std::size_t>(e.action)].to_string();
      out += text;
    }
    out += '\n';
    if (out.size() >= kChunk) {
      sink.write(out.data(), static_cast<std::streamsize>(out.size()));
      out.clear();
    }
  }
  out += "end\n";
  sink.write(out.data(), static_cast<std::streamsize>(out.size()));
}

std::string write_optimality_certificate(const CompiledTask& task, const ProofLog& log, const std::string& claim,
                                         const std::string& bound_exact) {
  std::ostringstream out;
  write_optimality_certificate(out, task, log, claim, bound_exact);
  return std::move(out).str();
}

}  // namespace auvplan::planner
