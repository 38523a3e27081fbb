#pragma once
// Tiny ground tasks built directly in C++, with optimal costs worked out by hand (see each function), and an
// exhaustive solver for admissibility checks. Shared by the planner tests.
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "model/error.hpp"
#include "model/ground_task.hpp"
#include "model/survey_problem.hpp"
#include "planner/compiled_task.hpp"

namespace auvplan::planner::test {

using model::GroundExpression;

inline GroundExpression num(double v) {
  GroundExpression e;
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  e.constant = model::Number::parse(text);
  return e;
}
inline GroundExpression var(int v) {
  GroundExpression e;
  e.kind = GroundExpression::Kind::Variable;
  e.variable = v;
  return e;
}
inline GroundExpression op(model::ArithmeticOp o, std::vector<GroundExpression> args) {
  GroundExpression e;
  e.kind = GroundExpression::Kind::Arithmetic;
  e.op = o;
  e.operands = std::move(args);
  return e;
}
inline GroundExpression add(GroundExpression a, GroundExpression b) {
  return op(model::ArithmeticOp::Add, {a, b});
}
inline GroundExpression sub(GroundExpression a, GroundExpression b) {
  return op(model::ArithmeticOp::Subtract, {a, b});
}
inline GroundExpression mul(GroundExpression a, GroundExpression b) {
  return op(model::ArithmeticOp::Multiply, {a, b});
}
inline GroundExpression div(GroundExpression a, GroundExpression b) {
  return op(model::ArithmeticOp::Divide, {a, b});
}

inline model::NumericCondition cmp(model::Comparison c, GroundExpression l, GroundExpression r) {
  return {c, l, r};
}
inline model::NumericEffect eff(model::NumericOp o, int target, GroundExpression value) {
  return {o, target, value};
}

// Names propositions and variables on first use.
class TaskBuilder {
 public:
  int prop(const std::string& name) {
    auto it = props_.find(name);
    if (it != props_.end()) return it->second;
    task.propositions.push_back("(" + name + ")");
    return props_[name] = static_cast<int>(task.propositions.size()) - 1;
  }
  int variable(const std::string& name, std::optional<double> initial) {
    task.numeric_variables.push_back("(" + name + ")");
    task.initial_values.push_back(initial ? std::optional(num(*initial).constant) : std::nullopt);
    return static_cast<int>(task.numeric_variables.size()) - 1;
  }
  model::GroundAction& action(const std::string& schema, std::vector<std::string> args = {}) {
    task.actions.push_back({});
    task.actions.back().schema = schema;
    task.actions.back().arguments = std::move(args);
    return task.actions.back();
  }
  void minimize(GroundExpression e) { task.metric = model::GroundMetric{true, std::move(e)}; }
  void maximize(GroundExpression e) { task.metric = model::GroundMetric{false, std::move(e)}; }
  model::GroundTask task;

 private:
  std::map<std::string, int> props_;
};

// Road map a-b (1), b-d (5), a-c (2), c-d (2), a-d (10), undirected, total-cost metric: optimal a-c-d = 4.
model::GroundTask road_task();
// Counter x from 0: inc2 (cost 1), inc3 (cost 2), both need x <= 10; goal x >= 7. Optimal cost 4.
model::GroundTask counter_task();
// A survey in miniature with state-dependent cost: three legs, survey leg i (once each, u < 10): time += 5 + 2u,
// u += 3, width += 10 - u; reset (u > 0): time += 4, u := 0; goal width >= 24. Optimal 23: s, reset, s, reset, s.
model::GroundTask mini_survey_task();
// Counter by 2 from 0 up to 8, goal x = 5: relaxed reachable, really unsolvable (states 0, 2, 4, 6, 8).
model::GroundTask parity_task();
// A grid walk n x n with unit costs (no metric): from corner to corner, optimal 2(n-1); large for limit tests.
model::GroundTask grid_task(int n);
// n counters x_i from 0, inc_i (x_i <= n): x_i += 1, total-cost += 1; goal x_i >= i + 1 for every i. Optimal cost
// n(n+1)/2 (= hadd = the LP of oc), hmax n; 2n numeric conditions: large for interrupt tests of the heuristics.
model::GroundTask counters_task(int n);
// Random small numeric tasks, each action usable once (a finite space where different orders meet with different
// values). "free": any effects, conditions and costs, where the analysis must find what is unordered; "survey-like":
// an uncertainty u that moves grow and fixes reset, a credit w += c - u, costs c + k u, u <= cap on the moves.
model::GroundTask random_numeric_task(std::mt19937& rng, bool survey_like);
// Two legs w0-w1 and w2-w3, 20 m apart, from a start point: plain transits (growth 1 from the start, 2 between the
// legs), GPS transits (the uncertainty set to 0.5, 140 s) from every leg end to the other leg, a survey growth of 5.
model::SurveyProblemData two_leg_survey();
// Calls of an interrupt callback: never fires when fire_at is 0, else returns true on call number fire_at.
struct CallCounter {
  int fire_at = 0;
  int calls = 0;
  Interrupt callback() {
    return [this] { return ++calls == fire_at; };
  }
};

// Exhaustive optimal cost-to-go (g-space, i.e. excluding M(s0)) of every reachable state, by explicit enumeration
// and Dijkstra on the reversed graph; infinity for dead ends. Also returns the states themselves.
struct ExhaustiveResult {
  std::vector<std::vector<Word>> bits;
  std::vector<std::vector<double>> values;
  std::vector<double> cost_to_go;
};
ExhaustiveResult solve_exhaustively(const CompiledTask& task);

}  // namespace auvplan::planner::test
