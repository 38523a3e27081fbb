// The lifted validator against the grounder: random walks through ground tasks (the thesis's survey problem and the
// shared IPC 2023 instances) replayed by the validator on the lifted domain and problem. Every ground-applicable
// action must be accepted by the validator, and both must reach the same state, step after step; so a bug in
// either (or in the PDDL reader feeding both) shows up as a disagreement.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "model/error.hpp"
#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

using namespace auvplan::model;
using auvplan::verify::plan_from_action_strings;
using auvplan::verify::Rational;
using auvplan::verify::State;
using auvplan::verify::validate;
using auvplan::verify::ValidationFailure;
namespace fs = std::filesystem;

namespace {

// The ground semantics, written independently of the planner: exact, with undefined values and division by zero
// making a condition false (and an action reading them inapplicable).
struct GroundState {
  std::vector<bool> props;
  std::vector<std::optional<Rational>> values;
};

std::optional<Rational> value(const GroundExpression& e, const GroundState& s) {
  switch (e.kind) {
    case GroundExpression::Kind::Constant:
      return Rational(e.constant);
    case GroundExpression::Kind::Variable:
      return s.values.at(static_cast<std::size_t>(e.variable));
    case GroundExpression::Kind::Arithmetic:
      break;
  }
  std::optional<Rational> r = value(e.operands.at(0), s);
  if (!r) return std::nullopt;
  if (e.op == ArithmeticOp::Negate) return -*r;
  for (std::size_t i = 1; i < e.operands.size(); ++i) {
    const std::optional<Rational> v = value(e.operands[i], s);
    if (!v) return std::nullopt;
    switch (e.op) {
      case ArithmeticOp::Add:
        *r += *v;
        break;
      case ArithmeticOp::Subtract:
        *r -= *v;
        break;
      case ArithmeticOp::Multiply:
        *r *= *v;
        break;
      case ArithmeticOp::Divide:
        if (v->is_zero()) return std::nullopt;
        *r /= *v;
        break;
      case ArithmeticOp::Negate:
        break;
    }
  }
  return r;
}

bool holds(const GroundConjunction& c, const GroundState& s) {
  for (const PropositionId p : c.positive) {
    if (!s.props.at(static_cast<std::size_t>(p))) return false;
  }
  for (const PropositionId p : c.negative) {
    if (s.props.at(static_cast<std::size_t>(p))) return false;
  }
  for (const auto& n : c.numeric) {
    const auto a = value(n.lhs, s), b = value(n.rhs, s);
    if (!a || !b) return false;
    switch (n.comparison) {
      case Comparison::Less:
        if (!(*a < *b)) return false;
        break;
      case Comparison::LessEqual:
        if (!(*a <= *b)) return false;
        break;
      case Comparison::Equal:
        if (!(*a == *b)) return false;
        break;
      case Comparison::GreaterEqual:
        if (!(*a >= *b)) return false;
        break;
      case Comparison::Greater:
        if (!(*a > *b)) return false;
        break;
    }
  }
  return true;
}

// The successor, or nullopt when an effect reads an undefined value or divides by zero.
std::optional<GroundState> apply(const GroundAction& a, const GroundState& s) {
  std::vector<const GroundEffects*> effects{&a.effects};
  for (const auto& ce : a.conditional_effects) {
    if (holds(ce.condition, s)) effects.push_back(&ce.effects);
  }
  GroundState next = s;
  for (const auto* e : effects) {
    for (const PropositionId p : e->del) next.props.at(static_cast<std::size_t>(p)) = false;
  }
  for (const auto* e : effects) {
    for (const PropositionId p : e->add) next.props.at(static_cast<std::size_t>(p)) = true;
    for (const auto& n : e->numeric) {
      const std::optional<Rational> v = value(n.value, s);
      const std::optional<Rational>& old = s.values.at(static_cast<std::size_t>(n.target));
      if (!v || (n.op != NumericOp::Assign && !old)) return std::nullopt;
      Rational r = n.op == NumericOp::Assign ? *v : *old;
      switch (n.op) {
        case NumericOp::Assign:
          break;
        case NumericOp::Increase:
          r += *v;
          break;
        case NumericOp::Decrease:
          r -= *v;
          break;
        case NumericOp::ScaleUp:
          r *= *v;
          break;
        case NumericOp::ScaleDown:
          if (v->is_zero()) return std::nullopt;
          r /= *v;
          break;
      }
      next.values.at(static_cast<std::size_t>(n.target)) = r;
    }
  }
  return next;
}

// Disagreements between the ground state and the validator's lifted state, as text ("" when they agree).
std::string compare(const GroundTask& task, const GroundState& g, const State& lifted) {
  const auto facts = lifted.all();
  std::set<std::string> atoms;
  for (const auto& a : facts.atoms) atoms.insert(a.to_string());
  std::string diff;
  for (std::size_t p = 0; p < task.propositions.size(); ++p) {
    if (g.props[p] != atoms.contains(task.propositions[p])) diff += " " + task.propositions[p];
  }
  std::map<std::string, std::optional<Rational>> values;
  for (const auto& [f, v] : facts.fluents) values[f.to_string()] = v;
  for (std::size_t v = 0; v < task.numeric_variables.size(); ++v) {
    // The grounder's (total-time) counts the steps; the validator derives it from the plan length for the metric.
    if (task.numeric_variables[v] == "(total-time)") continue;
    const auto it = values.find(task.numeric_variables[v]);
    const std::optional<Rational> lifted_value = it == values.end() ? std::nullopt : it->second;
    if (g.values[v] != lifted_value) diff += " " + task.numeric_variables[v];
  }
  return diff;
}

struct WalkResult {
  std::size_t steps = 0;
  std::size_t checked_actions = 0;  // applicable ground actions seen along the walk
};

// Walks up to `max_steps` ground-applicable actions chosen by a fixed-seed generator, checking the validator at
// every step. Each applicable action of the state is checked to be accepted by the validator too.
WalkResult walk(const Domain& domain, const Problem& problem, const GroundTask& task, std::size_t max_steps,
                std::uint64_t seed) {
  GroundState g;
  g.props.assign(task.propositions.size(), false);
  for (const PropositionId p : task.initial_true) g.props[static_cast<std::size_t>(p)] = true;
  for (const auto& v : task.initial_values)
    g.values.push_back(v ? std::optional<Rational>(Rational(*v)) : std::nullopt);

  WalkResult result;
  std::vector<std::string> plan;
  std::uint64_t rng = seed;
  for (std::size_t step = 0; step < max_steps; ++step) {
    std::vector<std::size_t> applicable;
    for (std::size_t i = 0; i < task.actions.size(); ++i) {
      if (task.actions[i].auxiliary) continue;  // the grounder's goal actions are no PDDL actions
      if (holds(task.actions[i].precondition, g) && apply(task.actions[i], g)) applicable.push_back(i);
    }
    if (applicable.empty()) break;
    // Every applicable ground action is accepted by the validator from this state (a sample of at most 8).
    for (std::size_t k = 0; k < applicable.size() && k < 8; ++k) {
      std::vector<std::string> probe = plan;
      probe.push_back(task.actions[applicable[(k * 7919) % applicable.size()]].to_string());
      const auto r = validate(domain, problem, plan_from_action_strings(probe));
      INFO("probe: " << probe.back() << " -> " << r.summary());
      CHECK((r.valid || r.failure->step == 0));
      ++result.checked_actions;
    }
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    const GroundAction& chosen = task.actions[applicable[(rng >> 33) % applicable.size()]];
    g = *apply(chosen, g);
    plan.push_back(chosen.to_string());
    const auto r = validate(domain, problem, plan_from_action_strings(plan));
    REQUIRE_MESSAGE((r.valid || r.failure->step == 0), r.summary());
    const std::string diff = compare(task, g, r.trace.back());
    INFO("after " << plan.size() << " steps, last " << plan.back());
    CHECK(diff == "");
    result.steps = plan.size();
  }
  return result;
}

const fs::path kIpc = fs::path(AUVPLAN_SHARED_DIR) / "benchmarks/ipc2023-numeric";

}  // namespace

TEST_CASE("validator and grounder agree on random walks through the two-leg survey problem") {
  const Domain domain = read_domain_file(std::string(AUVPLAN_SOURCE_DIR) + "/tests/model/data/appendix_b_domain.pddl");
  const std::string problem_path = std::string(AUVPLAN_SOURCE_DIR) + "/tests/verify/data/two_legs.pddl";
  const Problem problem = read_problem_file(problem_path, domain);
  const GroundTask task = ground(domain, problem);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const WalkResult w = walk(domain, problem, task, 10, seed);
    CHECK(w.steps >= 3);
  }
}

TEST_CASE("validator and grounder agree on random walks through every shared IPC 2023 domain (pfile1, pfile2)") {
  std::size_t domains = 0, walked = 0, steps = 0;
  std::vector<std::string> not_grounded;
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(kIpc)) {
    if (entry.is_directory()) folders.push_back(entry.path());
  }
  std::sort(folders.begin(), folders.end());
  for (const fs::path& folder : folders) {
    const Domain domain = read_domain_file((folder / "domain.pddl").string());
    for (int instance = 1; instance <= 2; ++instance) {
      const fs::path path = folder / "instances" / ("pfile" + std::to_string(instance) + ".pddl");
      INFO(path.string());
      std::optional<Problem> problem;
      std::optional<GroundTask> task;
      try {
        problem = read_problem_file(path.string(), domain);
        task = ground(domain, *problem);
      } catch (const InputError& e) {  // outside the grounder's fragment: nothing to compare with
        not_grounded.push_back(folder.filename().string() + " " + std::to_string(instance) + ": " + e.what());
        continue;
      }
      steps += walk(domain, *problem, *task, 12, 42 + static_cast<std::uint64_t>(instance)).steps;
      ++walked;
    }
    ++domains;
  }
  CHECK(domains == 10);
  for (const auto& why : not_grounded) MESSAGE("not grounded: " << why);
  MESSAGE("IPC random walks: " << steps << " steps over " << walked << " instances");
  CHECK(walked + not_grounded.size() == 20);
  CHECK(walked >= 16);
  CHECK(steps >= walked * 3);
}

// The grounder compiles goal disjunctions into goal propositions and auxiliary goal actions (docs/grounding.md step 6).
// Exhaustively over the reachable ground states of a small task: whenever the compiled goal holds, the validator,
// which reads the original goal, accepts the plan without its goal actions (sound); whenever the validator accepts
// it, firing the applicable goal actions reaches the compiled goal (complete).
TEST_CASE("goal actions: the compiled goal holds exactly when the original goal does (every reachable state)") {
  const Domain domain = auvplan::model::read_domain(
      "(define (domain grid) (:requirements :fluents :negative-preconditions :disjunctive-preconditions)\n"
      "  (:predicates (lit)) (:functions (x) (y))\n"
      "  (:action right :precondition (< (x) 2) :effect (increase (x) 1))\n"
      "  (:action left :precondition (> (x) -2) :effect (decrease (x) 1))\n"
      "  (:action up :precondition (< (y) 2) :effect (increase (y) 1))\n"
      "  (:action light :precondition (not (lit)) :effect (lit))\n"
      "  (:action dark :precondition (lit) :effect (not (lit))))",
      "grid.pddl");
  const Problem problem = auvplan::model::read_problem(
      "(define (problem p) (:domain grid) (:init (= (x) 0) (= (y) 0))\n"
      "  (:goal (and (not (= (x) (y))) (or (lit) (>= (x) 2)) (or (not (lit)) (= (y) 1)))))",
      domain, "p.pddl");
  const GroundTask task = ground(domain, problem);
  CHECK(task.statistics.goal_actions == 2 + 2 + 2);
  GroundState start;
  start.props.assign(task.propositions.size(), false);
  for (const PropositionId p : task.initial_true) start.props[static_cast<std::size_t>(p)] = true;
  for (const auto& v : task.initial_values) start.values.push_back(v ? std::optional<Rational>(Rational(*v)) : std::nullopt);
  auto key = [](const GroundState& s) {
    std::string k;
    for (const bool b : s.props) k += b ? '1' : '0';
    for (const auto& v : s.values) k += " " + (v ? v->to_string() : std::string("?"));
    return k;
  };
  std::vector<std::pair<GroundState, std::vector<std::string>>> frontier{{start, {}}};
  std::set<std::string> seen{key(start)};
  std::size_t states = 0, compiled_goal = 0, original_goal = 0;
  while (!frontier.empty()) {
    const auto [g, plan] = frontier.back();
    frontier.pop_back();
    ++states;
    const bool valid = validate(domain, problem, plan_from_action_strings(plan)).valid;
    const std::size_t steps = plan.size();  // INFO's lambda cannot name a structured binding in clang 14
    INFO("plan of " << steps << " steps");
    if (holds(task.goal, g)) {
      ++compiled_goal;
      CHECK(valid);
    }
    if (valid) {
      ++original_goal;
      GroundState finished = g;
      for (const auto& a : task.actions)
        if (a.auxiliary && holds(a.precondition, finished)) finished = *apply(a, finished);
      CHECK(holds(task.goal, finished));
    }
    for (const auto& a : task.actions) {
      if (!holds(a.precondition, g)) continue;
      const std::optional<GroundState> next = apply(a, g);
      if (!next || !seen.insert(key(*next)).second) continue;
      std::vector<std::string> longer = plan;
      if (!a.auxiliary) longer.push_back(a.to_string());
      frontier.emplace_back(*next, std::move(longer));
    }
  }
  MESSAGE(states << " ground states, compiled goal in " << compiled_goal << ", original goal in " << original_goal);
  CHECK(states > 100);
  CHECK(compiled_goal > 0);
  CHECK(original_goal > compiled_goal);  // states where the goal holds but the goal actions have not fired yet
}
