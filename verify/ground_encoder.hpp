#pragma once
// Internal to verify/ (includes z3++.h): the step-unrolled SMT encoding of a model::GroundTask for bounded model
// checking. Step t has one Bool per proposition ("(auv_at wp0)@t") and one Real per numeric variable
// ("(total_time)@t"); step t's action is one Bool per ground action, "(survey wp0 wp1)@t", exactly one true
// (with stutter, "(end-of-plan)@t" may be chosen instead, and then repeats: plans of fewer steps). Sequential semantics: values are
// read at t, written at t + 1, adds win over deletes, and every proposition and variable an action does not touch
// keeps its value (explanatory frame axioms). Constants are exact rationals.
// The grounder's auxiliary goal actions ("(#goal i k)", model::GroundAction::auxiliary: one per alternative of a
// goal disjunction i, adding "(#goal i)") are never chosen: they are no plan steps. goal(t) reads each goal
// proposition "(#goal i)" as its disjunction instead (some goal action of i applicable at t), which is what a
// plan ending in state t followed by the goal actions reaches. So plan lengths, step bounds, execution lengths,
// dead states ("no action applicable": a real action) and traces count and show real actions only.
#include <string>
#include <vector>

#include <z3++.h>

#include "model/ground_task.hpp"

namespace auvplan::verify::detail {

class GroundEncoder {
public:
  // `prefix` starts every symbol name, so several encodings (of one task or two) can share a context.
  GroundEncoder(z3::context& ctx, const model::GroundTask& task, bool stutter, std::string prefix = "");

  z3::context& ctx() const { return ctx_; }
  const model::GroundTask& task() const { return task_; }
  int stutter_index() const { return static_cast<int>(task_.actions.size()); }

  z3::expr proposition(int id, int t);
  z3::expr variable(int id, int t);
  // Step t chooses action a (a == actions.size(): the end-of-plan marker).
  z3::expr chooses(int a, int t);

  z3::expr initial();                  // state 0 is the initial state
  z3::expr transition(int t);          // step t: state t -> state t + 1
  // Only the effects and frame axioms of transition(t), for whichever action is chosen (no "exactly one", no
  // precondition): with the choices tied to another encoding's, a replay of its plan in this task.
  z3::expr update(int t);
  z3::expr applicable(int a, int t);   // action a's precondition in state t
  z3::expr none_applicable(int t);     // no real (non-auxiliary) action applicable in state t
  bool auxiliary(int a) const { return task_.actions.at(static_cast<std::size_t>(a)).auxiliary; }
  // State t + 1 is state t changed by action a (its effects and the frame, no precondition): a definition that
  // is satisfiable for every state t, to ask whether a fixed action sequence works from a symbolic state.
  z3::expr apply(int a, int t);
  z3::expr goal(int t);                // the task's goal, goal propositions read as their disjunctions
  // The metric's expression in state t (negated when maximised); without a metric, the plan length up to t.
  z3::expr metric(int t);
  z3::expr conjunction(const model::GroundConjunction& c, int t);
  z3::expr expression(const model::GroundExpression& e, int t);

  // The actions of steps 0..length-1 in a model, without the trailing stutter steps.
  std::vector<int> plan(const z3::model& m, int length);

private:
  void index_effects();
  void ensure_step(int t);
  z3::expr touches(int a, int p, bool add, int t);
  z3::expr written(int a, int v, int t);
  void update(int t, z3::expr_vector& parts);

  z3::context& ctx_;
  const model::GroundTask& task_;
  bool stutter_;
  std::string prefix_;
  std::vector<std::vector<z3::expr>> props_, vars_;  // [t][id]
  std::vector<std::vector<z3::expr>> choices_;  // [t][action]
  // Per proposition / variable: the actions whose (conditional) effects touch it.
  std::vector<std::vector<int>> adders_, deleters_, writers_;
  // Per proposition: the auxiliary goal actions adding it (non-empty exactly for the goal propositions).
  std::vector<std::vector<int>> goal_adders_;
};

}  // namespace auvplan::verify::detail
