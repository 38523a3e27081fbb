// Grounder, part 4: the driver. Reads the initial state, instantiates the schemas, grounds goal and metric,
// prunes by relaxed reachability and renumbers into the final GroundTask.
#include "model/grounding.hpp"

#include <chrono>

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

std::string goal_text(const GroundConjunction& c, const Workspace& ws) {
  return to_string(c, GroundNames(ws.propositions.names(), ws.variables.names()));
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

  // The goal: one conjunction.
  int goal_slots = 0;
  const LCond goal = compile_goal(problem.goal, symbols, goal_slots);
  std::vector<int> env(static_cast<std::size_t>(std::max(goal_slots, 1)), -1);
  Dnf goal_dnf;
  try {
    goal_dnf = ground_condition(goal, env, ws, options.max_disjuncts, [] { return std::string("goal"); });
  } catch (const InputError&) {
    throw InputError("unsupported feature: disjunctive goal: its disjunctive normal form has more than " +
                     std::to_string(options.max_disjuncts) + " alternatives; the goal must be one conjunction");
  }
  if (goal_dnf.size() > 1)
    throw InputError("unsupported feature: disjunctive goal: it has " + std::to_string(goal_dnf.size()) +
                     " alternatives, e.g. " + goal_text(goal_dnf[0], ws) + " or " + goal_text(goal_dnf[1], ws) +
                     "; the goal must be one conjunction");
  GroundConjunction goal_conjunction;
  if (goal_dnf.empty()) {
    task.unsolvable =
        "the goal is statically false: it needs a static atom that is false initially, a static fluent the problem "
        "leaves undefined, or a comparison of constants that is false";
  } else {
    goal_conjunction = std::move(goal_dnf.front());
  }

  std::optional<GroundMetric> metric;
  if (problem.metric) {
    GroundMetric m;
    m.minimize = problem.metric->minimize;
    if (!ground_expression(compile_metric(problem.metric->expression, symbols), env, ws, m.expression))
      throw InputError("the metric reads a static fluent that the problem leaves undefined");
    metric = std::move(m);
  }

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
        task.unsolvable = "the goal atom " + ws.propositions.names()[static_cast<std::size_t>(p)] +
                          " is not reachable, even ignoring deletes and numeric limits";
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
  for (std::size_t a = 0; a < ws.actions.size(); ++a) {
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
  s.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return task;
}

}  // namespace auvplan::model
