#include "verify/certificate_step.hpp"

#include <algorithm>
#include <functional>
#include <set>
#include <string>
#include <utility>

#include "verify/validator.hpp"

namespace auvplan::verify {

using model::ArithmeticOp;
using model::Comparison;
using model::NumericOp;

struct CompiledExpression {
  enum class Kind { Constant, Undefined, Fluent, Arithmetic };
  Kind kind = Kind::Constant;
  Rational constant;
  std::uint32_t fluent = 0;
  ArithmeticOp op = ArithmeticOp::Add;
  std::vector<CompiledExpression> operands;
};

struct CompiledCondition {
  enum class Kind { True, False, Atom, Compare, And, Or, Not, Imply };
  Kind kind = Kind::True;
  std::uint32_t atom = 0;
  Comparison comparison = Comparison::Equal;
  CompiledExpression lhs, rhs;
  std::vector<CompiledCondition> children;
};

struct CompiledEffect {
  enum class Kind { Add, Delete, Numeric, When };
  Kind kind = Kind::Add;
  std::uint32_t id = 0;  // the atom (Add / Delete) or the target fluent (Numeric)
  NumericOp op = NumericOp::Assign;
  CompiledExpression value;
  CompiledCondition condition;
  std::vector<CompiledEffect> children;  // When
};

struct CompiledSteps::Update {
  std::uint32_t fluent;
  NumericOp op;
  Rational value;
};

struct CompiledSteps::Collected {
  std::vector<std::uint32_t> adds, deletes;
  std::vector<Update> updates;
};

struct CompiledSteps::Candidate {
  bool compiled = false;
  CompiledCondition precondition;
  std::vector<CompiledEffect> effects;
};

using Update = CompiledSteps::Update;
using Collected = CompiledSteps::Collected;

namespace {

// An evaluation the validator would fail (or that this file does not mirror): the checker asks the validator.
struct Fallback {};

void collect_changed(const model::Effect& e, std::set<std::string>& predicates, std::set<std::string>& functions) {
  if (e.kind == model::Effect::Kind::Add || e.kind == model::Effect::Kind::Delete) predicates.insert(e.atom.predicate);
  if (e.kind == model::Effect::Kind::Numeric) functions.insert(e.target.function);
  for (const auto& child : e.children) collect_changed(child, predicates, functions);
}

// Grounds lifted formulas onto ids; what no action changes is read from the initial state's statics, as
// State::holds / State::value do.
class Compiler {
 public:
  Compiler(const model::Domain& domain, const Evaluator& ev, const State& initial, StateInterner& interner)
      : ev_(ev), statics_(*initial.statics), interner_(interner) {
    for (const auto& action : domain.actions)
      for (const auto& e : action.effects) collect_changed(e, predicates_, functions_);
  }

  CompiledExpression expression(const model::Expression& e, const Binding& b) {
    CompiledExpression c;
    switch (e.kind) {
      case model::Expression::Kind::Constant:
        c.constant = Rational(e.constant);
        return c;
      case model::Expression::Kind::Fluent: {
        const GroundName g = ev_.ground(e.fluent, b);
        if (functions_.contains(g.name)) {
          c.kind = CompiledExpression::Kind::Fluent;
          c.fluent = interner_.fluent_id(g);
          return c;
        }
        const auto it = statics_.fluents.find(g);
        if (it == statics_.fluents.end() || !it->second) {
          c.kind = CompiledExpression::Kind::Undefined;
        } else {
          c.constant = *it->second;
        }
        return c;
      }
      case model::Expression::Kind::Arithmetic:
        break;
    }
    if (e.operands.empty()) throw Fallback{};  // the evaluator's model error
    c.kind = CompiledExpression::Kind::Arithmetic;
    c.op = e.op;
    for (const auto& operand : e.operands) c.operands.push_back(expression(operand, b));
    return c;
  }

  CompiledCondition condition(const model::Condition& cond, const Binding& b) {
    using K = model::Condition::Kind;
    using CK = CompiledCondition::Kind;
    CompiledCondition c;
    auto constant = [&](bool v) {
      c.kind = v ? CK::True : CK::False;
      return c;
    };
    switch (cond.kind) {
      case K::True:
        return constant(true);
      case K::Atom: {
        if (cond.atom.predicate == "=" && cond.atom.arguments.size() == 2)
          return constant(ev_.ground(cond.atom.arguments[0], b) == ev_.ground(cond.atom.arguments[1], b));
        const GroundName g = ev_.ground(cond.atom, b);
        if (!predicates_.contains(g.name)) return constant(statics_.atoms.contains(g));
        c.kind = CK::Atom;
        c.atom = interner_.atom_id(g);
        return c;
      }
      case K::TermEqual:
        return constant(ev_.ground(cond.left, b) == ev_.ground(cond.right, b));
      case K::Compare:
        c.kind = CK::Compare;
        c.comparison = cond.comparison;
        c.lhs = expression(cond.lhs, b);
        c.rhs = expression(cond.rhs, b);
        return c;
      case K::And:
      case K::Or:
        c.kind = cond.kind == K::And ? CK::And : CK::Or;
        for (const auto& child : cond.children) c.children.push_back(condition(child, b));
        return c;
      case K::Not:
        c.kind = CK::Not;
        c.children.push_back(condition(cond.children.at(0), b));
        return c;
      case K::Imply:
        c.kind = CK::Imply;
        c.children.push_back(condition(cond.children.at(0), b));
        c.children.push_back(condition(cond.children.at(1), b));
        return c;
      case K::Exists:
      case K::Forall:
        // Or / And over the bindings, in the evaluator's order: the same short-circuit.
        c.kind = cond.kind == K::Exists ? CK::Or : CK::And;
        ev_.for_each_binding(cond.variables, b, [&](const Binding& inner) {
          c.children.push_back(condition(cond.children.at(0), inner));
          return true;
        });
        return c;
    }
    throw Fallback{};
  }

  void effect(const model::Effect& e, const Binding& b, std::vector<CompiledEffect>& out) {
    using K = model::Effect::Kind;
    CompiledEffect c;
    switch (e.kind) {
      case K::Add:
      case K::Delete:
        c.kind = e.kind == K::Add ? CompiledEffect::Kind::Add : CompiledEffect::Kind::Delete;
        c.id = interner_.atom_id(ev_.ground(e.atom, b));
        out.push_back(std::move(c));
        return;
      case K::Numeric:
        c.kind = CompiledEffect::Kind::Numeric;
        c.id = interner_.fluent_id(ev_.ground(e.target, b));
        c.op = e.op;
        c.value = expression(e.value, b);
        out.push_back(std::move(c));
        return;
      case K::When:
        c.kind = CompiledEffect::Kind::When;
        c.condition = condition(e.condition, b);
        for (const auto& child : e.children) effect(child, b, c.children);
        out.push_back(std::move(c));
        return;
      case K::Forall:
        ev_.for_each_binding(e.variables, b, [&](const Binding& inner) {
          for (const auto& child : e.children) effect(child, inner, out);
          return true;
        });
        return;
    }
  }

 private:
  const Evaluator& ev_;
  const Facts& statics_;
  StateInterner& interner_;
  std::set<std::string> predicates_, functions_;
};

Rational value(const CompiledExpression& e, const StateView& s) {
  using K = CompiledExpression::Kind;
  switch (e.kind) {
    case K::Constant:
      return e.constant;
    case K::Undefined:
      throw Fallback{};
    case K::Fluent: {
      const Rational* v = s.value(e.fluent);
      if (v == nullptr) throw Fallback{};
      return *v;
    }
    case K::Arithmetic:
      break;
  }
  Rational result = value(e.operands.front(), s);
  if (e.op == ArithmeticOp::Negate) return -result;
  for (std::size_t i = 1; i < e.operands.size(); ++i) {
    const Rational operand = value(e.operands[i], s);
    switch (e.op) {
      case ArithmeticOp::Add:
        result += operand;
        break;
      case ArithmeticOp::Subtract:
        result -= operand;
        break;
      case ArithmeticOp::Multiply:
        result *= operand;
        break;
      case ArithmeticOp::Divide:
        if (operand.is_zero()) throw Fallback{};
        result /= operand;
        break;
      case ArithmeticOp::Negate:
        break;
    }
  }
  return result;
}

bool holds(const CompiledCondition& c, const StateView& s) {
  using K = CompiledCondition::Kind;
  switch (c.kind) {
    case K::True:
      return true;
    case K::False:
      return false;
    case K::Atom:
      return s.holds(c.atom);
    case K::Compare:
      return compare(c.comparison, value(c.lhs, s), value(c.rhs, s));
    case K::And:
      return std::all_of(c.children.begin(), c.children.end(), [&](const auto& child) { return holds(child, s); });
    case K::Or:
      return std::any_of(c.children.begin(), c.children.end(), [&](const auto& child) { return holds(child, s); });
    case K::Not:
      return !holds(c.children[0], s);
    case K::Imply:
      return !holds(c.children[0], s) || holds(c.children[1], s);
  }
  return false;
}

void collect(const std::vector<CompiledEffect>& effects, const StateView& s, Collected& out) {
  for (const auto& e : effects) {
    switch (e.kind) {
      case CompiledEffect::Kind::Add:
        out.adds.push_back(e.id);
        break;
      case CompiledEffect::Kind::Delete:
        out.deletes.push_back(e.id);
        break;
      case CompiledEffect::Kind::Numeric:
        out.updates.push_back(Update{e.id, e.op, value(e.value, s)});
        break;
      case CompiledEffect::Kind::When:
        if (holds(e.condition, s)) collect(e.children, s, out);
        break;
    }
  }
}

// Stable, ascending by `less` (a step adds, deletes or updates a few: an insertion sort, no buffer).
template <typename T, typename Less = std::less<T>>
void sort_small(std::vector<T>& v, Less less = {}) {
  for (std::size_t i = 1; i < v.size(); ++i)
    for (std::size_t j = i; j > 0 && less(v[j], v[j - 1]); --j) std::swap(v[j], v[j - 1]);
}

bool additive(NumericOp op) {
  return op == NumericOp::Increase || op == NumericOp::Decrease;
}
bool scaling(NumericOp op) {
  return op == NumericOp::ScaleUp || op == NumericOp::ScaleDown;
}

// The validator's resolve(): one fluent's updates [first, last), in collection order.
Rational resolve(const Update* first, const Update* last, const StateView& s) {
  for (const Update* u = first; u != last; ++u) {
    if (additive(u->op) != additive(first->op) || scaling(u->op) != scaling(first->op)) throw Fallback{};
    if (first->op == NumericOp::Assign && u->value != first->value) throw Fallback{};
  }
  if (first->op == NumericOp::Assign) {
    if (first->value.bits() > kMaxNumberBits) throw Fallback{};  // the validator's size limit holds for assignments too
    return first->value;
  }
  const Rational* current = s.value(first->fluent);
  if (current == nullptr) throw Fallback{};
  Rational result = *current;
  for (const Update* u = first; u != last; ++u) {
    switch (u->op) {
      case NumericOp::Increase:
        result += u->value;
        break;
      case NumericOp::Decrease:
        result -= u->value;
        break;
      case NumericOp::ScaleUp:
        result *= u->value;
        break;
      case NumericOp::ScaleDown:
        if (u->value.is_zero()) throw Fallback{};
        result /= u->value;
        break;
      case NumericOp::Assign:
        break;
    }
  }
  if (result.bits() > kMaxNumberBits) throw Fallback{};
  return result;
}

}  // namespace

void StateView::load(const CompactStateRef& s, std::size_t atom_count, std::size_t fluent_count, bool atoms) {
  state_ = s;
  atoms_loaded_ = atoms;
  if (atom_true_.size() < atom_count) atom_true_.resize(atom_count, 0);
  if (slot_.size() < fluent_count) slot_.resize(fluent_count, -1);
  if (atoms)
    for (std::uint32_t a : s.atoms) atom_true_[a] = 1;
  for (std::size_t k = 0; k < s.fluents.size(); ++k) slot_[s.fluents[k]] = static_cast<std::int32_t>(k);
}

void StateView::unload() {
  if (atoms_loaded_)
    for (std::uint32_t a : state_.atoms) atom_true_[a] = 0;
  for (std::uint32_t f : state_.fluents) slot_[f] = -1;
  state_ = {};
}

CompiledSteps::CompiledSteps(const model::Domain& domain, const model::Problem& problem, const Evaluator& ev,
                             const std::vector<std::pair<const model::Action*, Binding>>& candidates,
                             const State& initial, StateInterner& interner) {
  scratch_ = std::make_unique<Collected>();
  Compiler compiler(domain, ev, initial, interner);
  candidates_.resize(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    Candidate& c = candidates_[k];
    try {
      const auto& [action, binding] = candidates[k];
      c.precondition = compiler.condition(action->precondition, binding);
      for (const auto& e : action->effects) compiler.effect(e, binding, c.effects);
      c.compiled = true;
    } catch (...) {  // a Fallback or the evaluator's own errors: the validator decides this candidate
      c = Candidate{};
    }
  }
  try {
    goal_ = std::make_unique<CompiledCondition>(compiler.condition(problem.goal, {}));
  } catch (...) {
    goal_.reset();
  }
  if (problem.metric) {
    try {
      metric_ = std::make_unique<CompiledExpression>(compiler.expression(problem.metric->expression, {}));
    } catch (...) {
      metric_.reset();
    }
  }
}

CompiledSteps::~CompiledSteps() = default;

StepOutcome CompiledSteps::apply(std::size_t k, const StateView& s, CompactState& next) const {
  const Candidate& c = candidates_[k];
  if (!c.compiled) return StepOutcome::Fallback;
  try {
    if (!holds(c.precondition, s)) return StepOutcome::NotApplicable;
    Collected& effects = *scratch_;
    effects.adds.clear();
    effects.deletes.clear();
    effects.updates.clear();
    collect(c.effects, s, effects);
    // By fluent, keeping each fluent's updates in collection order: an insertion sort (a step has a few updates,
    // and std::stable_sort would allocate a buffer per step).
    auto& u = effects.updates;
    sort_small(u, [](const Update& x, const Update& y) { return x.fluent < y.fluent; });
    // Each fluent's new value, into the first of its updates (resolve() reads the state, not the updates it
    // replaces).
    std::size_t resolved = 0;
    for (std::size_t i = 0; i < u.size();) {
      std::size_t j = i;
      while (j < u.size() && u[j].fluent == u[i].fluent) ++j;
      Rational v = resolve(&u[i], &u[0] + j, s);
      u[resolved].fluent = u[i].fluent;
      u[resolved].value = std::move(v);
      ++resolved;
      i = j;
    }
    // The successor in one merge of the state with its changes, instead of a copy and a sorted insert each: the
    // values the updates replace are never copied. The arrays keep their size from step to step and are written by
    // index (no push_back: its capacity check per element).
    const CompactStateRef& from = s.state();
    std::size_t fresh = 0;  // updated fluents the state does not have
    for (std::size_t r = 0, k = 0; r < resolved; ++r) {
      while (k < from.fluents.size() && from.fluents[k] < u[r].fluent) ++k;
      if (k == from.fluents.size() || from.fluents[k] != u[r].fluent) ++fresh;
    }
    const std::size_t fluent_count = from.fluents.size() + fresh;
    next.fluents.resize(fluent_count);
    next.values.resize(fluent_count);
    next.approx.resize(fluent_count);
    std::size_t out = 0, r = 0;
    auto put_update = [&](Update& update) {
      next.approx[out] = update.value.to_double();
      next.fluents[out] = update.fluent;
      next.values[out++] = std::move(update.value);
    };
    for (std::size_t k = 0; k < from.fluents.size(); ++k) {
      while (r < resolved && u[r].fluent < from.fluents[k]) put_update(u[r++]);
      if (r < resolved && u[r].fluent == from.fluents[k]) {
        put_update(u[r++]);
        continue;
      }
      next.fluents[out] = from.fluents[k];
      next.values[out] = from.values[k];
      next.approx[out++] = from.approx[k];
    }
    while (r < resolved) put_update(u[r++]);
    // Atoms: (state \ deletes) + adds, the validator's order (an atom both deleted and added stays), in one merge.
    sort_small(effects.adds);
    sort_small(effects.deletes);
    const auto& adds = effects.adds;
    const auto& deletes = effects.deletes;
    next.atoms.resize(from.atoms.size() + adds.size());  // at most
    std::uint32_t* atoms = next.atoms.data();
    std::size_t n = 0, a = 0, d = 0;
    for (const std::uint32_t atom : from.atoms) {
      for (; a < adds.size() && adds[a] <= atom; ++a)
        if (adds[a] < atom && (n == 0 || atoms[n - 1] != adds[a])) atoms[n++] = adds[a];
      while (d < deletes.size() && deletes[d] < atom) ++d;
      const bool deleted = d < deletes.size() && deletes[d] == atom;
      const bool added = a > 0 && adds[a - 1] == atom;
      if (!deleted || added) atoms[n++] = atom;
    }
    for (; a < adds.size(); ++a)
      if (n == 0 || atoms[n - 1] != adds[a]) atoms[n++] = adds[a];
    next.atoms.resize(n);
    return StepOutcome::Applied;
  } catch (const Fallback&) {
    return StepOutcome::Fallback;
  }
}

int CompiledSteps::goal(const StateView& s) const {
  if (!goal_) return -1;
  try {
    return holds(*goal_, s) ? 1 : 0;
  } catch (const Fallback&) {
    return -1;
  }
}

std::optional<Rational> CompiledSteps::metric(const StateView& s) const {
  if (!metric_) return std::nullopt;
  try {
    return value(*metric_, s);
  } catch (const Fallback&) {
    return std::nullopt;
  }
}

std::optional<Rational> CompiledSteps::metric_direct(const CompactStateRef& s, bool& handled) const {
  using K = CompiledExpression::Kind;
  handled = metric_ && (metric_->kind == K::Fluent || metric_->kind == K::Constant);
  if (!handled) return std::nullopt;
  if (metric_->kind == K::Constant) return metric_->constant;
  const auto it = std::lower_bound(s.fluents.begin(), s.fluents.end(), metric_->fluent);
  if (it == s.fluents.end() || *it != metric_->fluent) return std::nullopt;  // value(): no slot, Fallback
  return s.values[static_cast<std::size_t>(it - s.fluents.begin())];         // nullopt when undefined, as value()
}

}  // namespace auvplan::verify
