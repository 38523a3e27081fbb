// Grounder, part 4: the driver. Reads the initial state, instantiates the schemas, grounds goal and metric,
// prunes by relaxed reachability and renumbers into the final GroundTask.
#include "model/grounding.hpp"

#include <algorithm>
#include <chrono>
#include <set>

#include "model/error.hpp"
#include "model/ground_printing.hpp"
#include "model/grounding_internal.hpp"

namespace auvplan::model {

using namespace grounding_detail;

namespace {

// Renumbers the temporary ids to the kept ones; -1 for dropped.
struct Renumbering {
  std::vector<int> proposition, variable;
  std::vector<std::string> proposition_names, variable_names;
};

// Calls f(id) for every numeric variable an expression, conjunction or effect list mentions.
template <typename F>
void visit_variables(const GroundExpression& e, const F& f) {
  if (e.kind == GroundExpression::Kind::Variable) f(e.variable);
  for (const auto& operand : e.operands) visit_variables(operand, f);
}
template <typename F>
void visit_variables(const GroundConjunction& c, const F& f) {
  for (const auto& n : c.numeric) {
    visit_variables(n.lhs, f);
    visit_variables(n.rhs, f);
  }
}
template <typename F>
void visit_variables(const GroundEffects& e, const F& f) {
  for (const auto& n : e.numeric) {
    f(n.target);
    visit_variables(n.value, f);
  }
}

class Remapper {
 public:
  explicit Remapper(const Renumbering& numbering) : n_(numbering) {}

  void expression(GroundExpression& e) {
    if (e.kind == GroundExpression::Kind::Variable) e.variable = n_.variable[static_cast<std::size_t>(e.variable)];
    for (auto& operand : e.operands) expression(operand);
  }

  // Literals of dropped propositions: a positive one cannot occur (its action was unreachable), a negative one is
  // always true.
  void conjunction(GroundConjunction& c) {
    propositions(c.positive);
    propositions(c.negative);
    for (auto& n : c.numeric) {
      expression(n.lhs);
      expression(n.rhs);
    }
  }

  void effects(GroundEffects& e) {
    propositions(e.add);
    propositions(e.del);
    for (auto& n : e.numeric) {
      n.target = n_.variable[static_cast<std::size_t>(n.target)];
      expression(n.value);
    }
  }

 private:
  void propositions(std::vector<PropositionId>& ids) {
    std::vector<PropositionId> kept;
    kept.reserve(ids.size());
    for (const PropositionId p : ids) {
      const int id = n_.proposition[static_cast<std::size_t>(p)];
      if (id >= 0) kept.push_back(id);
    }
    ids = std::move(kept);
  }

  const Renumbering& n_;
};

// Compiles each goal disjunction i into a proposition "(#goal i)" and one auxiliary action "(#goal i k)" per
// alternative k that adds it. An ordinary action that changes an atom or a variable the disjunction reads deletes
// the proposition, so it holds at the end only if the disjunction does.
void add_goal_actions(const std::vector<Dnf>& disjunctions, Workspace& ws, GroundConjunction& goal) {
  if (disjunctions.empty()) return;
  // Tens of thousands of disjunctions take a while: polled every 1024 of them and every 4096 actions updated.
  const auto poll = [&](std::size_t i, std::size_t mask) {
    if ((i & mask) == mask && ws.options.interrupt && ws.options.interrupt())
      throw GroundingInterrupted("grounding interrupted while compiling the goal's disjunctions");
  };
  const std::size_t ordinary = ws.actions.size();
  std::vector<std::vector<PropositionId>> by_proposition(ws.propositions.size()), by_variable(ws.variables.size());
  std::vector<PropositionId> goal_propositions;
  for (std::size_t i = 0; i < disjunctions.size(); ++i) {
    poll(i, 1023U);
    const std::string number = std::to_string(i + 1);
    const PropositionId g = ws.propositions.intern_named(Key{-1, static_cast<int>(i)}, "(#goal " + number + ")");
    goal_propositions.push_back(g);
    std::set<PropositionId> read_propositions;
    std::set<VariableId> read_variables;
    for (std::size_t k = 0; k < disjunctions[i].size(); ++k) {
      const GroundConjunction& alternative = disjunctions[i][k];
      read_propositions.insert(alternative.positive.begin(), alternative.positive.end());
      read_propositions.insert(alternative.negative.begin(), alternative.negative.end());
      visit_variables(alternative, [&](VariableId v) { read_variables.insert(v); });
      GroundAction a;
      a.schema = "#goal";
      a.arguments = {number, std::to_string(k + 1)};
      a.precondition = alternative;
      a.effects.add = {g};
      a.auxiliary = true;
      ws.actions.push_back(std::move(a));
      ++ws.actions_before_pruning;
    }
    for (const PropositionId p : read_propositions) by_proposition[static_cast<std::size_t>(p)].push_back(g);
    for (const VariableId v : read_variables) by_variable[static_cast<std::size_t>(v)].push_back(g);
  }
  auto touched = [&](const GroundEffects& e, std::vector<PropositionId>& out) {
    auto add = [&](const std::vector<PropositionId>& gs) { out.insert(out.end(), gs.begin(), gs.end()); };
    for (const PropositionId p : e.add) add(by_proposition[static_cast<std::size_t>(p)]);
    for (const PropositionId p : e.del) add(by_proposition[static_cast<std::size_t>(p)]);
    for (const auto& n : e.numeric) add(by_variable[static_cast<std::size_t>(n.target)]);
  };
  for (std::size_t a = 0; a < ordinary; ++a) {
    poll(a, 4095U);
    GroundAction& action = ws.actions[a];
    std::vector<PropositionId> deletes;
    touched(action.effects, deletes);
    for (const auto& ce : action.conditional_effects) touched(ce.effects, deletes);
    if (deletes.empty()) continue;
    auto& del = action.effects.del;
    del.insert(del.end(), deletes.begin(), deletes.end());
    std::sort(del.begin(), del.end());
    del.erase(std::unique(del.begin(), del.end()), del.end());
  }
  goal.positive.insert(goal.positive.end(), goal_propositions.begin(), goal_propositions.end());
}

}  // namespace

GroundTask ground(const Domain& domain, const Problem& problem, const GroundingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Symbols symbols = make_symbols(domain, problem);
  Workspace ws{symbols, options, {}, {}, {}, {}, 0};
  ws.init = read_initial_state(problem, symbols, ws.propositions, ws.variables);

  std::vector<LAction> schemas;
  schemas.reserve(domain.actions.size());
  for (const auto& action : domain.actions) schemas.push_back(compile_action(action, symbols));
  instantiate_actions(schemas, ws);

  GroundTask task;
  task.domain_name = domain.name;
  task.problem_name = problem.name;

  // total-time in the metric of a domain without durative actions: a variable, 0 initially, that every step
  // increases by 1 (so it is the plan length; docs/pddl.md).
  if (symbols.total_time >= 0) {
    const int v = ws.variables.intern(Key{symbols.total_time}, symbols.functions, symbols.objects);
    ws.init.variable_values.try_emplace(v, Number::from_integer(0));
    NumericEffect step;
    step.op = NumericOp::Increase;
    step.target = v;
    step.value.constant = Number::from_integer(1);
    for (auto& a : ws.actions) a.effects.numeric.push_back(step);
  }

  // The goal: a conjunction, plus one goal proposition per top-level disjunction, achieved by goal actions.
  int goal_slots = 0;
  const LCond goal = compile_goal(problem.goal, symbols, goal_slots);
  std::vector<int> env(static_cast<std::size_t>(std::max(goal_slots, 1)), -1);
  GoalClauses clauses;
  try {
    clauses = ground_goal(goal, env, ws, options.max_disjuncts);
  } catch (const InputError&) {
    throw InputError("unsupported feature: disjunctive goal: a part of it has more than " +
                     std::to_string(options.max_disjuncts) +
                     " alternatives in disjunctive normal form (GroundingOptions::max_disjuncts)");
  }
  GroundConjunction goal_conjunction;
  if (!clauses.possible) {
    task.unsolvable =
        "the goal is statically false: it needs a static atom that is false initially, a static fluent the problem "
        "leaves undefined, or a comparison of constants that is false";
  } else {
    goal_conjunction = std::move(clauses.conjunction);
    add_goal_actions(clauses.disjunctions, ws, goal_conjunction);
  }
  std::optional<GroundMetric> metric;
  if (problem.metric) {
    GroundMetric m;
    m.minimize = problem.metric->minimize;
    if (!ground_expression(compile_metric(problem.metric->expression, symbols), env, ws, m.expression))
      throw InputError("the metric reads a static fluent that the problem leaves undefined");
    metric = std::move(m);
  }

  if (options.interrupt && options.interrupt()) throw GroundingInterrupted("grounding interrupted before reachability");
  // Relaxed reachability.
  Reachability reach;
  if (options.relaxed_reachability) {
    reach = explore(ws);
  } else {
    reach.action_reachable.assign(ws.actions.size(), true);
    reach.effect_reachable.resize(ws.actions.size());
    for (std::size_t a = 0; a < ws.actions.size(); ++a)
      reach.effect_reachable[a].assign(ws.actions[a].conditional_effects.size(), true);
    reach.proposition_reached.assign(ws.propositions.size(), true);
  }
  if (task.unsolvable.empty() && options.relaxed_reachability) {
    for (const PropositionId p : goal_conjunction.positive)
      if (!reach.proposition_reached[static_cast<std::size_t>(p)]) {
        const std::string& name = ws.propositions.names()[static_cast<std::size_t>(p)];
        task.unsolvable = name.starts_with("(#goal ")
                              ? "no alternative of the goal disjunction " + name + " is reachable"
                              : "the goal atom " + name + " is not reachable";
        task.unsolvable += ", even ignoring deletes and numeric limits";
        break;
      }
  }
  if (task.unsolvable.empty() && options.relaxed_reachability) {
    const GroundNames names(ws.propositions.names(), ws.variables.names());
    for (const auto& n : goal_conjunction.numeric)
      if (!reach.possible(n)) {
        task.unsolvable =
            "the goal condition " + to_string(n, names) +
            " cannot be satisfied: the reachable values of its variables (interval relaxation) exclude it";
        break;
      }
  }

  // Renumber: reached propositions in order of first appearance (the initial state first); unreached goal atoms
  // are kept too, so an unsolvable goal stays visibly unsatisfiable.
  Renumbering numbering;
  numbering.proposition.assign(ws.propositions.size(), -1);
  numbering.variable.assign(ws.variables.size(), -1);
  std::vector<bool> keep = reach.proposition_reached;
  for (const PropositionId p : goal_conjunction.positive) keep[static_cast<std::size_t>(p)] = true;
  for (std::size_t p = 0; p < keep.size(); ++p)
    if (keep[p]) {
      numbering.proposition[p] = static_cast<int>(numbering.proposition_names.size());
      numbering.proposition_names.push_back(ws.propositions.names()[p]);
    }
  // Numeric variables: those the kept actions, the goal or the metric mention, in order of first appearance.
  std::vector<bool> used(ws.variables.size(), false);
  const auto mark = [&](int v) { used[static_cast<std::size_t>(v)] = true; };
  // Polled every 4096 actions while the kept actions are renumbered (seconds for millions of actions).
  const auto poll = [&](std::size_t a) {
    if ((a & 4095U) == 4095U && options.interrupt && options.interrupt())
      throw GroundingInterrupted("grounding interrupted while renumbering");
  };
  for (std::size_t a = 0; a < ws.actions.size(); ++a) {
    poll(a);
    if (!reach.action_reachable[a]) continue;
    visit_variables(ws.actions[a].precondition, mark);
    visit_variables(ws.actions[a].effects, mark);
    for (std::size_t k = 0; k < ws.actions[a].conditional_effects.size(); ++k)
      if (reach.effect_reachable[a][k]) {
        visit_variables(ws.actions[a].conditional_effects[k].condition, mark);
        visit_variables(ws.actions[a].conditional_effects[k].effects, mark);
      }
  }
  visit_variables(goal_conjunction, mark);
  if (metric) visit_variables(metric->expression, mark);
  for (std::size_t v = 0; v < used.size(); ++v)
    if (used[v]) {
      numbering.variable[v] = static_cast<int>(numbering.variable_names.size());
      numbering.variable_names.push_back(ws.variables.names()[v]);
    }
  Remapper remap(numbering);
  for (std::size_t a = 0; a < ws.actions.size(); ++a) {
    poll(a);
    if (!reach.action_reachable[a]) continue;
    GroundAction action = std::move(ws.actions[a]);
    remap.conjunction(action.precondition);
    remap.effects(action.effects);
    std::vector<ConditionalEffect> conditionals;
    for (std::size_t k = 0; k < action.conditional_effects.size(); ++k) {
      if (!reach.effect_reachable[a][k]) continue;
      ConditionalEffect ce = std::move(action.conditional_effects[k]);
      remap.conjunction(ce.condition);
      remap.effects(ce.effects);
      conditionals.push_back(std::move(ce));
    }
    action.conditional_effects = std::move(conditionals);
    task.actions.push_back(std::move(action));
  }
  remap.conjunction(goal_conjunction);
  task.goal = std::move(goal_conjunction);
  if (metric) {
    remap.expression(metric->expression);
    task.metric = std::move(metric);
  }
  for (const int p : ws.init.true_propositions)
    task.initial_true.push_back(numbering.proposition[static_cast<std::size_t>(p)]);
  task.propositions = std::move(numbering.proposition_names);
  task.numeric_variables = numbering.variable_names;
  task.initial_values.resize(task.numeric_variables.size());
  for (const auto& [v, value] : ws.init.variable_values) {
    const int id = numbering.variable[static_cast<std::size_t>(v)];
    if (id >= 0) task.initial_values[static_cast<std::size_t>(id)] = value;
  }

  auto& s = task.statistics;
  s.facts = task.propositions.size();
  s.numeric_variables = task.numeric_variables.size();
  s.actions = task.actions.size();
  s.actions_before_pruning = ws.actions_before_pruning;
  s.static_facts = ws.init.static_atoms.size();
  s.static_fluents = ws.init.static_values.size();
  s.goal_actions = static_cast<std::size_t>(
      std::count_if(task.actions.begin(), task.actions.end(), [](const GroundAction& a) { return a.auxiliary; }));
  s.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return task;
}

}  // namespace auvplan::model
