#pragma once
// Does a domain option lose plans? (issue 8, item 8; table 6-2's unsolvable problem 4.) For one problem, grounded
// twice (the original domain and the domain with the option), the check asks Z3:
//
//   is there a state s the option reaches within `prefix_bound` steps, and a plan suffix of the ORIGINAL domain
//   of at most `suffix_bound` steps from s reaching the goal with metric c, such that the option has no plan of
//   at most `suffix_bound` steps from s reaching the goal with metric <= c?
//
// That is a for-all/exists question; it is answered by counterexample-guided refinement: a candidate (s, suffix)
// from one solver, the option's plan from the concrete s (metric <= c) from a second; when there is one, the
// candidate solver learns "this action sequence does not work from s or costs more" and tries again. No
// candidate left: loss-free within the bounds; no option plan for a candidate: the counterexample.
//
// States are compared by name: the option state's propositions and variables of the same name as the
// original's; a name the option's grounding does not have (never changed under it) keeps the original's initial
// value; the option's own extra names (has_survey) are dropped. Costs are the metric at the end (minimised; a
// maximised metric negated); without a metric, the number of suffix steps.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/ground_task.hpp"
#include "verify/rational.hpp"

namespace auvplan::verify {

struct LossOptions {
  int prefix_bound = -1;        // states the option reaches within this many steps; -1: the option's
                                // execution-length bound (every reachable state)
  int suffix_bound = -1;        // original plan suffixes of at most this many steps; -1: the original's
                                // execution-length bound
  int max_depth = 200;          // for the execution-length bounds
  int max_iterations = 20000;   // refinement rounds before giving up (unknown)
  unsigned timeout_ms = 60000;  // per solver call
};

struct LossResult {
  enum class Status { LossFree, Lost, Unknown };
  Status status = Status::Unknown;
  int prefix_bound = 0;
  int suffix_bound = 0;
  // LossFree with both bounds the execution-length bounds: every state the option reaches, every original suffix.
  bool global = false;
  int iterations = 0;  // candidates examined (each one an option plan learnt, the last one the answer)

  // Lost: the state, how the option reaches it, the original suffix it forbids, and what the option can do.
  std::vector<std::string> option_prefix;                          // option actions from the initial state to s
  std::vector<std::string> state_true;                             // s: the propositions that hold
  std::vector<std::pair<std::string, Rational>> state_values;     // s: every numeric variable
  std::vector<std::string> original_suffix;                        // the original plan from s
  Rational original_cost;                                          // its cost from s (metric difference)
  std::optional<Rational> option_cost;  // the cheapest option plan from s within the bound, if any (costlier)
  std::vector<std::string> option_plan;

  std::string reason;  // Unknown
  double time_s = 0.0;
  // LossFree: the last candidate query, with every learnt "this option plan works from s" lemma; unsat (re-check
  // with `z3 FILE`) is the proof, since each lemma only removes candidates the option does answer.
  std::string smt2;
};

// "loss_free", "lost", "unknown".
std::string to_string(LossResult::Status s);

LossResult check_loss(const model::GroundTask& original, const model::GroundTask& option,
                      const LossOptions& options = {});

}  // namespace auvplan::verify
