#pragma once
// Invariant proof obligations generated from a domain (Rodin-style, automatic):
//   preservation (lifted, for every problem that satisfies the assumptions): for each invariant I and action a,
//     axioms ∧ assumptions ∧ all invariants ∧ a's precondition ⇒ I after a's effect, for all parameter values;
//   initialisation (for one problem, closed world over its objects): "assumptions/init", the problem's values
//     (the fluents it leaves undefined free) satisfy the assumptions; then per invariant, it holds in the initial
//     state (for every such completion of the undefined values).
// An obligation asserts the negation of its claim (unsat = proven, sat = refuted with a counterexample), except
// "assumptions/init" (see Obligation::proven_answer).
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"
#include "verify/obligation.hpp"

namespace auvplan::verify {

struct ProofOptions {
  unsigned timeout_ms = 10000;                 // per obligation
  std::size_t max_counterexample_values = 2000;
};

using NamedConditions = std::vector<model::NamedCondition>;

// One obligation per (invariant, action), invariant-major, actions in domain order.
std::vector<Obligation> preservation_obligations(const model::Domain& domain, const NamedConditions& invariants,
                                                 const NamedConditions& assumptions);
std::vector<ObligationResult> prove_preservation(const model::Domain& domain, const NamedConditions& invariants,
                                                 const NamedConditions& assumptions, const ProofOptions& options = {});

// "assumptions/init" (when there are assumptions), then one per invariant: "NAME/init".
std::vector<Obligation> initialisation_obligations(const model::Domain& domain, const model::Problem& problem,
                                                   const NamedConditions& invariants,
                                                   const NamedConditions& assumptions);
std::vector<ObligationResult> prove_initialisation(const model::Domain& domain, const model::Problem& problem,
                                                   const NamedConditions& invariants,
                                                   const NamedConditions& assumptions,
                                                   const ProofOptions& options = {});

}  // namespace auvplan::verify
