#include "verify/validator.hpp"

#include <map>
#include <memory>
#include <set>
#include <utility>

#include "model/pddl_symbols.hpp"
#include "verify/evaluator.hpp"

namespace auvplan::verify {

using model::Effect;
using model::NumericOp;

namespace {

using Kind = ValidationFailure::Kind;

// The first failure of a step, thrown inside the replay and caught in validate().
struct Failure {
  Kind kind;
  std::string detail;
};

Kind kind_of(const EvaluationError& e) {
  return e.kind() == EvaluationError::Kind::UndefinedFluent ? Kind::UndefinedFluent : Kind::DivisionByZero;
}

struct Update {
  NumericOp op;
  Rational value;
  // The effect and its binding, for the text of a failure ("(increase (total_time) 10)"), made only then: a checker
  // replays a million steps that do not fail. A binding of a forall is owned; the step's own outlives the replay.
  const Effect* effect = nullptr;
  const Binding* binding = nullptr;
  std::shared_ptr<const Binding> owned;
};

// The effects of one step, all evaluated in the state before it.
struct Collected {
  std::vector<GroundName> adds;
  std::vector<GroundName> deletes;
  std::map<GroundName, std::vector<Update>> updates;
};

class StepReplay {
 public:
  StepReplay(const Evaluator& ev, const State& before) : ev_(ev), before_(before) {}

  void collect(const Effect& e, const Binding& b, Collected& out, bool owns_binding = false) const {
    switch (e.kind) {
      case Effect::Kind::Add:
        out.adds.push_back(ev_.ground(e.atom, b));
        return;
      case Effect::Kind::Delete:
        out.deletes.push_back(ev_.ground(e.atom, b));
        return;
      case Effect::Kind::Numeric: {
        Update u{e.op, Rational(), &e, &b, nullptr};
        try {
          u.value = ev_.value(e.value, b, before_);
        } catch (const EvaluationError& error) {
          throw Failure{kind_of(error), std::string(error.what()) + " in the effect " + text(u)};
        }
        if (owns_binding) {
          u.owned = std::make_shared<const Binding>(b);
          u.binding = u.owned.get();
        }
        out.updates[ev_.ground(e.target, b)].push_back(std::move(u));
        return;
      }
      case Effect::Kind::When: {
        bool applies = false;
        try {
          applies = ev_.holds(e.condition, b, before_);
        } catch (const EvaluationError& error) {
          throw Failure{kind_of(error),
                        std::string(error.what()) + " in the effect condition " + ev_.text(e.condition, b)};
        }
        if (applies) {
          for (const auto& child : e.children) collect(child, b, out, owns_binding);
        }
        return;
      }
      case Effect::Kind::Forall:
        ev_.for_each_binding(e.variables, b, [&](const Binding& inner) {
          for (const auto& child : e.children) collect(child, inner, out, true);
          return true;
        });
        return;
    }
  }

  // The ground effect of an update, "(increase (total_time) 10)".
  std::string text(const Update& u) const {
    return std::string("(") + model::pddl_symbol(u.effect->op) + " " +
           ev_.text(model::Expression::of(u.effect->target), *u.binding) + " " + ev_.text(u.effect->value, *u.binding) +
           ")";
  }

  // The fluent's value after all of its updates, within the size bound of exact numbers.
  Rational resolve(const GroundName& fluent, const std::vector<Update>& updates) const {
    Rational value = unbounded(fluent, updates);
    if (value.bits() > kMaxNumberBits) {
      std::string effects;
      for (const auto& u : updates) effects += (effects.empty() ? "" : ", ") + text(u);
      throw Failure{Kind::NumberTooLarge,
                    fluent.to_string() + " would get a value of " + std::to_string(value.bits()) + " bits (about " +
                        std::to_string(static_cast<std::size_t>(static_cast<double>(value.bits()) * 0.30103)) +
                        " decimal digits), beyond the validator's limit of " + std::to_string(kMaxNumberDigits) +
                        " decimal digits, in the effect " + effects};
    }
    return value;
  }

  Rational unbounded(const GroundName& fluent, const std::vector<Update>& updates) const {
    const Update& first = updates.front();
    const bool additive = first.op == NumericOp::Increase || first.op == NumericOp::Decrease;
    const bool scaling = first.op == NumericOp::ScaleUp || first.op == NumericOp::ScaleDown;
    for (const auto& u : updates) {
      const bool u_additive = u.op == NumericOp::Increase || u.op == NumericOp::Decrease;
      const bool u_scaling = u.op == NumericOp::ScaleUp || u.op == NumericOp::ScaleDown;
      if (u_additive != additive || u_scaling != scaling) {
        throw Failure{Kind::ConflictingEffects, text(first) + " and " + text(u) + " both update " + fluent.to_string() +
                                                    " and their result depends on an order PDDL leaves undefined"};
      }
      if (first.op == NumericOp::Assign && u.value != first.value) {
        throw Failure{Kind::ConflictingEffects, text(first) + " and " + text(u) + " assign different values to " +
                                                    fluent.to_string() + ": " + first.value.to_string() + " and " +
                                                    u.value.to_string()};
      }
    }
    if (first.op == NumericOp::Assign) return first.value;
    std::optional<Rational> current = before_.value(fluent);
    if (!current) {
      throw Failure{Kind::UndefinedFluent, "undefined fluent " + fluent.to_string() + " in the effect " + text(first)};
    }
    Rational result = std::move(*current);
    for (const auto& u : updates) {
      switch (u.op) {
        case NumericOp::Increase:
          result += u.value;
          break;
        case NumericOp::Decrease:
          result -= u.value;
          break;
        case NumericOp::ScaleUp:
          result *= u.value;
          break;
        case NumericOp::ScaleDown:
          if (u.value.is_zero()) throw Failure{Kind::DivisionByZero, "division by zero in the effect " + text(u)};
          result /= u.value;
          break;
        case NumericOp::Assign:
          break;
      }
    }
    return result;
  }

 private:
  const Evaluator& ev_;
  const State& before_;
};

// Binds the step's arguments to the action's parameters after checking arity, objects and types.
Binding bind(const Evaluator& ev, const model::Action& action, const PlanStep& step) {
  if (step.arguments.size() != action.parameters.size()) {
    std::string params;
    for (const auto& p : action.parameters) params += (params.empty() ? "" : " ") + p.name;
    throw Failure{Kind::WrongArity, "wrong number of arguments: " + action.name + " takes " +
                                        std::to_string(action.parameters.size()) + " (" + params + "), got " +
                                        std::to_string(step.arguments.size())};
  }
  Binding binding;
  for (std::size_t i = 0; i < action.parameters.size(); ++i) {
    const auto& parameter = action.parameters[i];
    const std::string& argument = step.arguments[i];
    const std::vector<std::string>* types = ev.types_of(argument);
    if (types == nullptr) {
      throw Failure{Kind::UnknownObject, "unknown object '" + argument + "' (argument " + std::to_string(i + 1) + ")"};
    }
    if (!ev.has_type(argument, parameter.types)) {
      throw Failure{Kind::WrongType, "argument " + std::to_string(i + 1) + " '" + argument + "' has type " +
                                         type_text(*types) + ", but " + parameter.name + " of " + action.name +
                                         " needs " + type_text(parameter.types)};
    }
    binding[parameter.name] = argument;
  }
  return binding;
}

// Throws Failure{PreconditionFalse, explanation} when `condition` is false; conjunct by conjunct, so that an
// undefined fluent or a division by zero names the conjunct it is in ("... in the precondition (> ...)").
void check(const Evaluator& ev, const model::Condition& condition, const Binding& binding, const State& state,
           const char* context) {
  std::vector<const model::Condition*> conjuncts;
  if (condition.kind == model::Condition::Kind::And) {
    for (const auto& child : condition.children) conjuncts.push_back(&child);
  } else {
    conjuncts.push_back(&condition);
  }
  for (const model::Condition* conjunct : conjuncts) {
    bool holds = false;
    try {
      holds = ev.holds(*conjunct, binding, state);
    } catch (const EvaluationError& error) {
      throw Failure{kind_of(error),
                    std::string(error.what()) + " in the " + context + " " + ev.text(*conjunct, binding)};
    }
    if (!holds) throw Failure{Kind::PreconditionFalse, ev.explain_false(*conjunct, binding, state)};
  }
}

// The effects of a step whose precondition holds; throws Failure.
State apply_effects(const Evaluator& ev, const model::Action& action, const Binding& binding, const State& before,
                    const std::string& where, std::vector<std::string>& notes) {
  const StepReplay replay(ev, before);
  Collected effects;
  for (const auto& e : action.effects) replay.collect(e, binding, effects);

  State after = before;
  for (const auto& [fluent, updates] : effects.updates) after.fluents[fluent] = replay.resolve(fluent, updates);
  for (const auto& atom : effects.deletes) after.atoms.erase(atom);
  for (const auto& atom : effects.adds) {
    after.atoms.insert(atom);
    for (const auto& deleted : effects.deletes) {
      if (deleted == atom) {
        notes.push_back(where + ": " + atom.to_string() +
                        " is both deleted and added; deletes apply first (as in VAL), so it is true after the step");
        break;
      }
    }
  }
  return after;
}

// The state after `step` from `before`; throws Failure.
State apply(const Evaluator& ev, const model::Action& action, const Binding& binding, const State& before,
            const std::string& where, std::vector<std::string>& notes) {
  check(ev, action.precondition, binding, before, "precondition");
  return apply_effects(ev, action, binding, before, where, notes);
}

}  // namespace

std::optional<State> successor(const Evaluator& ev, const model::Action& action, const Binding& binding,
                               const State& before) {
  // holds() gives what check() decides, without building the explanation of a false precondition.
  try {
    if (!ev.holds(action.precondition, binding, before)) return std::nullopt;
  } catch (const EvaluationError&) {
    return std::nullopt;
  }
  std::vector<std::string> notes;
  try {
    return apply_effects(ev, action, binding, before, "", notes);
  } catch (const Failure&) {
    return std::nullopt;
  }
}

std::optional<Binding> bind_step(const Evaluator& ev, const model::Action& action, const PlanStep& step) {
  try {
    return bind(ev, action, step);
  } catch (const Failure&) {
    return std::nullopt;
  }
}

std::string ValidationFailure::message() const {
  if (step == 0) return detail;
  return "step " + std::to_string(step) + " " + action + ": " + detail;
}

std::optional<double> ValidationResult::metric_value() const {
  if (!metric) return std::nullopt;
  return metric->to_double();
}

std::string ValidationResult::summary() const {
  if (!valid) return failure ? failure->message() : "invalid";
  if (!metric) return "valid";
  return "valid, metric = " + metric->to_string();
}

State initial_state(const model::Problem& problem) {
  State state;
  for (const auto& atom : problem.initial_atoms) {
    GroundName g{atom.predicate, {}};
    for (const auto& t : atom.arguments) g.arguments.push_back(t.name);
    state.atoms.insert(std::move(g));
  }
  for (const auto& fv : problem.initial_values) {
    GroundName g{fv.fluent.function, {}};
    for (const auto& t : fv.fluent.arguments) g.arguments.push_back(t.name);
    state.fluents[std::move(g)] = Rational(fv.value);
  }
  return state;
}

namespace {
// Predicates some effect adds or deletes, functions some effect updates.
void collect_changed(const Effect& e, std::set<std::string>& predicates, std::set<std::string>& functions) {
  if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete) predicates.insert(e.atom.predicate);
  if (e.kind == Effect::Kind::Numeric) functions.insert(e.target.function);
  for (const auto& child : e.children) collect_changed(child, predicates, functions);
}
}  // namespace

State initial_state(const model::Domain& domain, const model::Problem& problem) {
  std::set<std::string> predicates, functions;
  for (const auto& action : domain.actions) {
    for (const auto& e : action.effects) collect_changed(e, predicates, functions);
  }
  State state;
  auto statics = std::make_shared<Facts>();
  for (const auto& atom : problem.initial_atoms) {
    GroundName g{atom.predicate, {}};
    for (const auto& t : atom.arguments) g.arguments.push_back(t.name);
    (predicates.contains(g.name) ? state.atoms : statics->atoms).insert(std::move(g));
  }
  for (const auto& fv : problem.initial_values) {
    GroundName g{fv.fluent.function, {}};
    for (const auto& t : fv.fluent.arguments) g.arguments.push_back(t.name);
    auto& target = functions.contains(g.name) ? state.fluents : statics->fluents;
    target.insert_or_assign(std::move(g), Rational(fv.value));
  }
  state.statics = std::move(statics);
  return state;
}

ValidationResult validate(const model::Domain& domain, const model::Problem& problem, const std::vector<PlanStep>& plan,
                          const ValidationOptions& options) {
  const Evaluator ev(domain, problem);
  ValidationResult result;
  result.minimize = !problem.metric || problem.metric->minimize;
  result.trace.push_back(initial_state(domain, problem));
  if (options.on_state) options.on_state(0, result.trace.back());
  auto fail = [&](Kind kind, std::size_t step, std::string detail) {
    ValidationFailure f{kind, step, "", 0, std::move(detail)};
    if (step > 0) {
      f.action = plan[step - 1].to_string();
      f.line = plan[step - 1].line;
    }
    result.failure = std::move(f);
    return result;
  };
  if (!problem.domain_name.empty() && problem.domain_name != domain.name) {
    result.notes.push_back("the problem names domain '" + problem.domain_name + "', not '" + domain.name + "'");
  }

  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& step = plan[i];
    try {
      const model::Action* action = domain.find_action(step.action);
      if (action == nullptr) throw Failure{Kind::UnknownAction, "unknown action '" + step.action + "'"};
      const Binding binding = bind(ev, *action, step);
      const std::string where = "step " + std::to_string(i + 1) + " " + step.to_string();
      State next = apply(ev, *action, binding, result.trace.back(), where, result.notes);
      if (options.keep_trace || result.trace.size() == 1)
        result.trace.push_back(std::move(next));
      else
        result.trace.back() = std::move(next);
      if (options.on_state) options.on_state(i + 1, result.trace.back());
    } catch (const Failure& f) {
      return fail(f.kind, i + 1, f.detail);
    }
  }

  const State& final_state = result.trace.back();
  try {
    check(ev, problem.goal, {}, final_state, "goal");
  } catch (const Failure& f) {
    if (f.kind == Kind::PreconditionFalse) return fail(Kind::GoalFalse, 0, "goal not satisfied: " + f.detail);
    return fail(f.kind, 0, f.detail);
  }
  if (problem.metric) {
    State with_time = final_state;
    if (domain.find_function("total-time") == nullptr) {
      with_time.fluents[GroundName{"total-time", {}}] = Rational(static_cast<std::int64_t>(plan.size()));
    }
    try {
      result.metric = ev.value(problem.metric->expression, {}, with_time);
    } catch (const EvaluationError& error) {
      return fail(Kind::MetricUndefined, 0,
                  std::string(error.what()) + " in the metric " + ev.text(problem.metric->expression, {}));
    }
  }
  result.valid = true;
  return result;
}

}  // namespace auvplan::verify
