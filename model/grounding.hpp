#pragma once
// Grounding: from a lifted Domain and Problem to the immutable GroundTask of model/ground_task.hpp.
//
// What it does, in order (docs/grounding.md has the details and the measurements):
//  1. Static atoms (predicates no action adds or deletes) and static fluents (functions no action updates) are
//     taken from the initial state; static atoms are folded to true/false, static fluents to their exact Number.
//  2. Each schema is instantiated over type-correct objects (constants included, `either` types, the type
//     hierarchy). Parameters are bound one at a time, joining the static atoms of the top-level precondition, so
//     bindings that violate a static atom, a static negative literal or an (in)equality are never enumerated.
//  3. Conditions are brought to negation normal form; quantifiers are expanded over the objects; a negated numeric
//     comparison becomes the opposite comparison ((not (= a b)) becomes a < b or a > b). A disjunctive
//     precondition is split into several ground actions with the same schema and arguments (at most
//     GroundingOptions::max_disjuncts, else an InputError). A comparison of two constants is decided exactly
//     (rational arithmetic) and dropped or prunes the action. Reading a static fluent the problem leaves undefined
//     makes a condition false; an effect reading one makes its action inapplicable (pruned).
//  4. Relaxed reachability from the initial state (delete relaxation for atoms, interval relaxation for numeric
//     variables: increases, decreases and scalings widen to infinity, assignments of constants join exactly)
//     removes the actions and propositions that can never be reached.
//
// Unsupported input raises InputError with a clear message: a goal part beyond max_disjuncts alternatives, a
// disjunctive `when` condition over numeric effects (over atoms it becomes one conditional effect per alternative),
// a disjunctive precondition that expands beyond the bound, or a grounding beyond max_ground_actions.
// A goal proved unsatisfiable (a false static atom, an undefined static fluent, a false constant comparison, or a
// part that is not relaxed-reachable) is not an error: the task is returned with GroundTask::unsolvable set.
#include <cstddef>
#include <functional>
#include <stdexcept>

#include "model/domain.hpp"
#include "model/ground_task.hpp"
#include "model/problem.hpp"

namespace auvplan::model {

struct GroundingOptions {
  // A precondition whose disjunctive normal form has more alternatives than this is an InputError
  // ("disjunctive precondition too large").
  std::size_t max_disjuncts = 64;
  // Safety bound on the ground actions built before reachability pruning; beyond it an InputError.
  std::size_t max_ground_actions = 2'000'000;
  // Relaxed reachability pruning; when off, every action that survives the static folding is kept.
  bool relaxed_reachability = true;
  // Polled while the schemas are instantiated (every 1024 candidate bindings), before reachability, and during
  // reachability and the renumbering (every 4096 actions); when it returns true, grounding stops with
  // GroundingInterrupted. solve uses it for --time-limit and --memory-limit.
  std::function<bool()> interrupt;
};

// Grounding stopped because GroundingOptions::interrupt returned true: not a fault of the input.
struct GroundingInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws InputError (ModelError for an undeclared predicate, function, object or variable, or an arity error).
GroundTask ground(const Domain& domain, const Problem& problem, const GroundingOptions& options = {});

}  // namespace auvplan::model
