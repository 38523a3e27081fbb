#pragma once
// The independent checker of optimality certificates (docs/verification.md, "Optimality certificates"). It shares
// no code with the planner: states are recomputed from the lifted domain and problem with the validator's exact
// semantics (verify/validator.hpp: successor()), costs and bounds in exact rationals.
//
// A certificate lists states, each reached from an earlier one by a named action; those marked expanded form the set
// C. With g(s) the checker's exact cost of the listed path to s, and c the claimed bound (in minimisation form,
// relative to the initial state's metric; +infinity for "unsolvable"; the same for "optimal" and "bound"), the checker
// establishes:
//   1. the initial state is in C (or c <= 0);
//   2. for every s in C and every applicable ground action a, with s' = a(s) and cost k = M(s') - M(s):
//      s' matches (exactly, cost functions left out) some t in C with g(t) <= g(s) + k, or some t in C with
//      g(t) <= g(s) + k dominates s' (the checker's own relation, certificate_dominance.hpp), or g(s) + k >= c;
//   3. no goal state in C has g(s) < c;
//   4. every step cost is >= 0 in every reachable state (certificate_costs.hpp).
// By induction on a plan's steps, each state of the plan is dominated by (or is) a state of C with g <= the plan's
// cost so far, until a step puts that cost at >= c; a goal state is dominated only by goal states, so a plan ends
// dominated by a goal state of C; either way it costs >= c. The candidate ground actions come from the model's
// grounder (model/grounding.hpp) with relaxed reachability off (only static folding: an action whose static
// precondition is false initially is false in every state); applicability, successors and costs are the
// validator's own. The listed g and values are only cross-checked (within 1e-6 relative; g one-sided: the exact g
// may be lower): a mismatch means the certificate was not written for this task by a search that agrees with the
// validator.
#include <cstddef>
#include <optional>
#include <string>

#include "model/domain.hpp"
#include "model/problem.hpp"
#include "verify/optimality_certificate_file.hpp"

namespace auvplan::verify {

struct CertificateVerdict {
  enum class Kind { Certified, Rejected, Unsupported };
  Kind kind = Kind::Rejected;
  std::string claim;  // "optimal", "bound" (a lower bound only) or "unsolvable"
  std::string bound;  // the claimed optimum's (or lower bound's) metric value (exact), empty for "unsolvable"
  // Rejected: the first failing item. state: the certificate's state id (-1: the certificate as a whole); action:
  // the ground action ("" when none); condition: which check failed; detail: the values involved.
  long long state = -1;
  int line = 0;  // the state's line in the file (0: none)
  std::string action;
  std::string condition;
  std::string detail;
  std::string reason;  // Unsupported: why
  std::size_t states = 0, expanded = 0, candidate_actions = 0, successors = 0, dominance_comparisons = 0;
  // Successors the compiled step left to the validator (certificate_step.hpp: evaluation errors, conflicts).
  std::size_t fallbacks = 0;
  // Successors that are the listed child reached by that action (computed once, in the replay of the states).
  std::size_t tree_edges = 0;
  // Expanded states with g >= c (not for the claim "bound"): their successors all have g + cost >= c, so none is
  // computed.
  std::size_t beyond_bound = 0;
  std::string dominance;  // the checker's own dominance directions ("total_uncertainty less, ...", or "none")
  // The claim "bound", certified: the lower bound the certificate establishes (exact metric value, >= the claimed
  // one): the least g + cost + h over the frontier's steps and of the goal states in C (certificate_goal_bound.hpp).
  std::string derived_bound;
  double derived_bound_value = 0.0;  // its nearest double
  std::string goal_bound;            // h's description ("none" when it is 0)
  double time_s = 0.0;
  // "certified: ...", "rejected: state 12 (line 19), action (survey wp0 wp1): CONDITION: DETAIL" or
  // "unsupported: REASON".
  std::string summary() const;
};

struct CertificateCheckOptions {
  // The validator's own successor() recomputes every listed state too, and the checker answers unsupported where the
  // compiled step (certificate_step.hpp) disagrees. Off: the compiled step alone (the validator only for fallbacks).
  bool validator_replay = false;
};

CertificateVerdict check_optimality_certificate(const model::Domain& domain, const model::Problem& problem,
                                                const OptimalityCertificate& certificate,
                                                const CertificateCheckOptions& options = {});

}  // namespace auvplan::verify
