#pragma once
// An admissible cost-to-goal bound for the claim "bound" of the optimality certificate checker (docs/verification.md,
// "Lower bounds of unfinished searches"), derived from the ground task alone (no planner code). For each numeric goal
// condition that is linear in one function v (c * v + d >= 0 after folding statics; <=, <, = likewise), every step a
// changes p = c * v by at most delta(a) and costs at least k(a), both bounded over all reachable states by interval
// arithmetic with the sign analysis (certificate_costs.hpp: the functions proved >= 0). With r = the least k(a) /
// delta(a) over the steps with delta(a) > 0, every plan from a state s costs at least r * max(0, -d - p(s)): the
// goal needs p to grow by that much, each unit of growth costing at least r. r = 0 (no bound) when some step can
// change p without bound (an assignment, a scaling, an unbounded value) or grow it at no cost. h(s) is the largest of
// these bounds over the goal's conditions; it is 0 without numeric goal conditions.
//
// Stronger where the growing steps take turns with others: if every step that can grow p requires an atom q and
// deletes it (and none of them adds it), each of them after the first needs a step adding q first (costing at least
// t, the least cost of the steps that add q), and the first one too unless q holds in s. So every plan from s costs
// at least r' * shortfall - t * [q holds in s], with r' the least (k(a) + t) / delta(a) (the survey domain: each leg
// needs a transit first). The larger of the two is taken.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/ground_task.hpp"
#include "verify/certificate_costs.hpp"
#include "verify/rational.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

class GoalCostBound {
 public:
  GoalCostBound(const model::GroundTask& task, const CertificateCosts& costs);
  // The functions h reads (one per bounded condition), to be looked up by the caller.
  const std::vector<GroundName>& functions() const { return functions_; }
  // The atoms h reads (the q of each term that has one).
  const std::vector<GroundName>& atoms() const { return atoms_; }
  // h(s), given the values of functions() in s (nullopt: undefined, then that condition bounds nothing) and whether
  // each of atoms() holds in s.
  Rational operator()(const std::vector<std::optional<Rational>>& values, const std::vector<bool>& holds) const;
  bool enabled() const { return !terms_.empty(); }
  // "r * (W - p)" per condition, for the verdict.
  std::string describe() const;

 private:
  struct Term {
    std::size_t function = 0;  // index into functions_
    Rational c, d, rate;       // need c * v + d >= 0; each unit of c * v costs >= rate
    // The turns: atoms_[atom] (-1: none); each unit costs >= turn_rate, less turn_cost when the atom holds.
    int atom = -1;
    Rational turn_rate, turn_cost;
  };
  std::vector<GroundName> functions_, atoms_;
  std::vector<Term> terms_;
};

}  // namespace auvplan::verify
