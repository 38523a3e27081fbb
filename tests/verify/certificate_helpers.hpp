#pragma once
// Certificates for the checker's tests: the planner's optimal search with a proof log, on a domain and problem, and
// the line edits the mutation tests make.
#include <sstream>
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/grounding.hpp"
#include "model/problem.hpp"
#include "planner/best_first_search.hpp"
#include "planner/compiled_task.hpp"
#include "planner/planner.hpp"
#include "planner/proof_log.hpp"
#include "verify/optimality_certificate_check.hpp"
#include "verify/optimality_certificate_file.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

namespace auvplan::verify_test {

struct Certified {
  std::string text;     // the certificate (version 1), empty when none was written
  std::string binary;   // the same in version 2
  std::string optimum;  // the validator's exact metric of the plan ("" when unsolvable); the bound of a "bound" claim
  std::size_t states = 0;
};

// `heuristic` "blind" logs the A* itself; any other adds the certifying search.
inline Certified certificate_of(const model::Domain& domain, const model::Problem& problem,
                                const std::string& heuristic = "oc", bool dominance = true) {
  const model::GroundTask ground = model::ground(domain, problem);
  const planner::CompiledTask task(ground);
  planner::ProofLog log;
  planner::PlannerOptions o;
  o.algorithm = planner::Algorithm::AStar;
  o.heuristic = heuristic;
  o.dominance_pruning = dominance;
  o.proof_log = &log;
  const planner::SearchResult r = planner::solve(task, o);
  Certified c;
  if (!log.complete) return c;
  std::string claim = "unsolvable";
  if (r.plan) {
    std::vector<std::string> steps;
    for (int a : r.plan->actions) steps.push_back(ground.actions[a].to_string());
    const verify::ValidationResult v = verify::validate(domain, problem, verify::plan_from_action_strings(steps));
    c.optimum = v.metric ? v.metric->exact_string() : std::to_string(steps.size());
    claim = "optimal";
  }
  c.text = planner::write_optimality_certificate(task, log, claim, c.optimum);
  std::ostringstream binary;
  planner::write_optimality_certificate(binary, task, log, claim, c.optimum, planner::CertificateFormat::Binary);
  c.binary = std::move(binary).str();
  c.states = log.entries.size();
  return c;
}

// The claim "bound" of a blind A* stopped after `max_expansions` expansions (no incumbent): the version-1 text, the
// search's least open g (stopped_bound_g) in `optimum`'s place as the metric text; empty when it finished.
inline Certified bound_certificate_of(const model::Domain& domain, const model::Problem& problem,
                                      std::uint64_t max_expansions, double* bound_g = nullptr) {
  const model::GroundTask ground = model::ground(domain, problem);
  const planner::CompiledTask task(ground);
  planner::ProofLog log;
  planner::BlindHeuristic h;
  planner::BestFirstOptions o;
  o.prune_with_h = true;
  o.max_expansions = max_expansions;
  o.proof_log = &log;
  planner::Budget budget({});
  planner::best_first_search(task, h, o, budget, {});
  Certified c;
  if (log.complete || !log.stopped_bound_g) return c;
  if (bound_g) *bound_g = *log.stopped_bound_g;
  c.optimum = planner::stopped_bound_text(task, *log.stopped_bound_g);
  c.text = planner::write_optimality_certificate(task, log, "bound", c.optimum);
  std::ostringstream binary;
  planner::write_optimality_certificate(binary, task, log, "bound", c.optimum, planner::CertificateFormat::Binary);
  c.binary = std::move(binary).str();
  c.states = log.entries.size();
  return c;
}

// "a/b" or a decimal, exactly.
inline verify::Rational parse_rational(const std::string& text) {
  const auto slash = text.find('/');
  if (slash != std::string::npos) return verify::Rational::fraction(text.substr(0, slash), text.substr(slash + 1));
  return verify::Rational(model::Number::parse(text));
}

inline verify::CertificateVerdict check_text(const model::Domain& domain, const model::Problem& problem,
                                             const std::string& text,
                                             const verify::CertificateCheckOptions& options = {}) {
  std::istringstream in(text);
  return verify::check_optimality_certificate(domain, problem, verify::read_optimality_certificate(in, "<test>"),
                                              options);
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

inline std::string text_of(const std::vector<std::string>& lines) {
  std::string t;
  for (const auto& l : lines) t += l + "\n";
  return t;
}

// The index of state `id`'s line ("ID PARENT KIND G ...") among `lines`.
inline std::size_t state_line(const std::vector<std::string>& lines, std::size_t id) {
  std::size_t header = 0;
  while (!lines[header].starts_with("states ")) ++header;
  return header + 1 + id;
}

// The whitespace-separated fields of a line, and back.
inline std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string t; in >> t;) f.push_back(t);
  return f;
}

inline std::string joined(const std::vector<std::string>& f) {
  std::string s;
  for (const auto& t : f) s += (s.empty() ? "" : " ") + t;
  return s;
}

}  // namespace auvplan::verify_test
