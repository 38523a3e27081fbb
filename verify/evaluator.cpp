#include "verify/evaluator.hpp"

#include <algorithm>

#include "model/error.hpp"
#include "model/pddl_symbols.hpp"

namespace auvplan::verify {

using model::ArithmeticOp;
using model::Comparison;
using model::Condition;
using model::Expression;

bool compare(Comparison c, const Rational& a, const Rational& b) {
  switch (c) {
    case Comparison::Less:
      return a < b;
    case Comparison::LessEqual:
      return a <= b;
    case Comparison::Equal:
      return a == b;
    case Comparison::GreaterEqual:
      return a >= b;
    case Comparison::Greater:
      return a > b;
  }
  return false;
}

namespace {

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i) s += (i ? separator : "") + parts[i];
  return s;
}

// The binding without the quantified variables, so that they print as themselves inside the quantifier.
Binding shadowed(const Binding& binding, const std::vector<model::TypedName>& variables) {
  Binding inner = binding;
  for (const auto& v : variables) inner.erase(v.name);
  return inner;
}

std::string variables_text(const std::vector<model::TypedName>& variables) {
  std::vector<std::string> parts;
  for (const auto& v : variables) parts.push_back(v.name + " - " + type_text(v.types));
  return "(" + join(parts, " ") + ")";
}

std::string binding_text(const std::vector<model::TypedName>& variables, const Binding& binding) {
  std::vector<std::string> parts;
  for (const auto& v : variables) parts.push_back(v.name + " = " + binding.at(v.name));
  return join(parts, ", ");
}

// Fluent heads in `e`, in order of first occurrence.
void collect_fluents(const Expression& e, std::vector<const model::FluentTerm*>& out) {
  if (e.kind == Expression::Kind::Fluent) {
    if (std::none_of(out.begin(), out.end(), [&](const model::FluentTerm* f) { return *f == e.fluent; })) {
      out.push_back(&e.fluent);
    }
  }
  for (const auto& operand : e.operands) collect_fluents(operand, out);
}

}  // namespace

std::string type_text(const std::vector<std::string>& types) {
  if (types.size() == 1) return types.front();
  return "(either " + join(types, " ") + ")";
}

Evaluator::Evaluator(const model::Domain& domain, const model::Problem& problem) : domain_(domain), problem_(problem) {
  for (const auto& c : domain.constants) object_types_.try_emplace(c.name, c.types);
  for (const auto& o : problem.objects) object_types_.try_emplace(o.name, o.types);
}

const std::vector<std::string>* Evaluator::types_of(std::string_view object) const {
  const auto it = object_types_.find(object);
  return it == object_types_.end() ? nullptr : &it->second;
}

bool Evaluator::has_type(std::string_view object, const std::vector<std::string>& types) const {
  const auto* own = types_of(object);
  if (own == nullptr) return false;
  for (const auto& mine : *own) {
    for (const auto& wanted : types) {
      if (domain_.is_subtype(mine, wanted)) return true;
    }
  }
  return false;
}

std::vector<std::string> Evaluator::objects_of_type(const std::vector<std::string>& types) const {
  std::vector<std::string> out;
  auto consider = [&](const std::string& name) {
    if (has_type(name, types) && std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  };
  for (const auto& c : domain_.constants) consider(c.name);
  for (const auto& o : problem_.objects) consider(o.name);
  return out;
}

std::string Evaluator::ground(const model::Term& term, const Binding& binding) const {
  if (!term.is_variable()) return term.name;
  const auto it = binding.find(term.name);
  if (it == binding.end()) throw model::ModelError("unbound variable " + term.name);
  return it->second;
}

GroundName Evaluator::ground(const model::Atom& atom, const Binding& binding) const {
  GroundName g{atom.predicate, {}};
  for (const auto& t : atom.arguments) g.arguments.push_back(ground(t, binding));
  return g;
}

GroundName Evaluator::ground(const model::FluentTerm& fluent, const Binding& binding) const {
  GroundName g{fluent.function, {}};
  for (const auto& t : fluent.arguments) g.arguments.push_back(ground(t, binding));
  return g;
}

Rational Evaluator::value(const Expression& e, const Binding& binding, const State& state) const {
  switch (e.kind) {
    case Expression::Kind::Constant:
      return Rational(e.constant);
    case Expression::Kind::Fluent: {
      const GroundName g = ground(e.fluent, binding);
      auto v = state.value(g);
      if (!v) throw EvaluationError(EvaluationError::Kind::UndefinedFluent, "undefined fluent " + g.to_string());
      return std::move(*v);
    }
    case Expression::Kind::Arithmetic:
      break;
  }
  if (e.operands.empty()) throw model::ModelError("arithmetic expression without operands");
  Rational result = value(e.operands.front(), binding, state);
  if (e.op == ArithmeticOp::Negate) return -result;
  for (std::size_t i = 1; i < e.operands.size(); ++i) {
    const Rational operand = value(e.operands[i], binding, state);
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
        if (operand.is_zero()) {
          std::string message = "division by zero in " + text(e, binding);
          if (e.operands[i].kind != Expression::Kind::Constant) message += ": " + text(e.operands[i], binding) + " = 0";
          throw EvaluationError(EvaluationError::Kind::DivisionByZero, message);
        }
        result /= operand;
        break;
      case ArithmeticOp::Negate:
        break;
    }
  }
  return result;
}

bool Evaluator::holds(const Condition& c, const Binding& binding, const State& state) const {
  switch (c.kind) {
    case Condition::Kind::True:
      return true;
    case Condition::Kind::Atom:
      if (c.atom.predicate == "=" && c.atom.arguments.size() == 2) {
        return ground(c.atom.arguments[0], binding) == ground(c.atom.arguments[1], binding);
      }
      return state.holds(ground(c.atom, binding));
    case Condition::Kind::TermEqual:
      return ground(c.left, binding) == ground(c.right, binding);
    case Condition::Kind::Compare:
      return compare(c.comparison, value(c.lhs, binding, state), value(c.rhs, binding, state));
    case Condition::Kind::And:
      return std::all_of(c.children.begin(), c.children.end(),
                         [&](const Condition& child) { return holds(child, binding, state); });
    case Condition::Kind::Or:
      return std::any_of(c.children.begin(), c.children.end(),
                         [&](const Condition& child) { return holds(child, binding, state); });
    case Condition::Kind::Not:
      return !holds(c.children.at(0), binding, state);
    case Condition::Kind::Imply:
      return !holds(c.children.at(0), binding, state) || holds(c.children.at(1), binding, state);
    case Condition::Kind::Exists:
      return !for_each_binding(c.variables, binding,
                               [&](const Binding& b) { return !holds(c.children.at(0), b, state); });
    case Condition::Kind::Forall:
      return for_each_binding(c.variables, binding,
                              [&](const Binding& b) { return holds(c.children.at(0), b, state); });
  }
  return false;
}

std::string Evaluator::compare_values(const Condition& c, const Binding& binding, const State& state) const {
  std::string s = value(c.lhs, binding, state).to_string() + " " + model::pddl_symbol(c.comparison) + " " +
                  value(c.rhs, binding, state).to_string();
  if (c.lhs.kind == Expression::Kind::Arithmetic || c.rhs.kind == Expression::Kind::Arithmetic) {
    std::vector<const model::FluentTerm*> fluents;
    collect_fluents(c.lhs, fluents);
    collect_fluents(c.rhs, fluents);
    std::vector<std::string> parts;
    for (const auto* f : fluents) {
      const GroundName g = ground(*f, binding);
      parts.push_back(g.to_string() + " = " + state.value(g)->to_string());
    }
    if (!parts.empty()) s += " where " + join(parts, ", ");
  }
  return s;
}

std::string Evaluator::explain_false(const Condition& c, const Binding& binding, const State& state) const {
  const std::string me = text(c, binding) + " is false";
  switch (c.kind) {
    case Condition::Kind::True:
    case Condition::Kind::Atom:
    case Condition::Kind::TermEqual:
      return me;
    case Condition::Kind::Compare:
      return me + ": " + compare_values(c, binding, state);
    case Condition::Kind::And:
      for (const auto& child : c.children) {
        if (!holds(child, binding, state)) return explain_false(child, binding, state);
      }
      return me;
    case Condition::Kind::Or: {
      if (c.children.empty()) return me + ": it has no disjuncts";
      std::vector<std::string> parts;
      for (const auto& child : c.children) parts.push_back(explain_false(child, binding, state));
      return me + ": none of: " + join(parts, "; ");
    }
    case Condition::Kind::Not:
      return me + ": " + explain_true(c.children.at(0), binding, state);
    case Condition::Kind::Imply:
      return me + ": " + explain_true(c.children.at(0), binding, state) + " and " +
             explain_false(c.children.at(1), binding, state);
    case Condition::Kind::Exists: {
      std::size_t count = 0;
      for_each_binding(c.variables, binding, [&](const Binding&) {
        ++count;
        return true;
      });
      if (count == 0) return me + ": no objects of the quantified types";
      return me + ": none of its " + std::to_string(count) + " bindings satisfies it";
    }
    case Condition::Kind::Forall: {
      std::string why = me;
      for_each_binding(c.variables, binding, [&](const Binding& b) {
        if (holds(c.children.at(0), b, state)) return true;
        why = me + " for " + binding_text(c.variables, b) + ": " + explain_false(c.children.at(0), b, state);
        return false;
      });
      return why;
    }
  }
  return me;
}

std::string Evaluator::explain_true(const Condition& c, const Binding& binding, const State& state) const {
  const std::string me = text(c, binding) + " is true";
  switch (c.kind) {
    case Condition::Kind::True:
    case Condition::Kind::Atom:
    case Condition::Kind::TermEqual:
      return me;
    case Condition::Kind::Compare:
      return me + ": " + compare_values(c, binding, state);
    case Condition::Kind::And: {
      std::vector<std::string> parts;
      for (const auto& child : c.children) parts.push_back(explain_true(child, binding, state));
      return parts.empty() ? me : me + ": all of: " + join(parts, "; ");
    }
    case Condition::Kind::Or:
      for (const auto& child : c.children) {
        if (holds(child, binding, state)) return me + ": " + explain_true(child, binding, state);
      }
      return me;
    case Condition::Kind::Not:
      return me + ": " + explain_false(c.children.at(0), binding, state);
    case Condition::Kind::Imply:
      if (!holds(c.children.at(0), binding, state)) return me + ": " + explain_false(c.children.at(0), binding, state);
      return me + ": " + explain_true(c.children.at(1), binding, state);
    case Condition::Kind::Exists: {
      std::string why = me;
      for_each_binding(c.variables, binding, [&](const Binding& b) {
        if (!holds(c.children.at(0), b, state)) return true;
        why = me + " for " + binding_text(c.variables, b) + ": " + explain_true(c.children.at(0), b, state);
        return false;
      });
      return why;
    }
    case Condition::Kind::Forall: {
      std::size_t count = 0;
      for_each_binding(c.variables, binding, [&](const Binding&) {
        ++count;
        return true;
      });
      return me + ": all of its " + std::to_string(count) + " bindings satisfy it";
    }
  }
  return me;
}

std::string Evaluator::text(const Expression& e, const Binding& binding) const {
  switch (e.kind) {
    case Expression::Kind::Constant:
      return e.constant.canonical();
    case Expression::Kind::Fluent: {
      std::string s = "(" + e.fluent.function;
      for (const auto& t : e.fluent.arguments) s += " " + (binding.contains(t.name) ? binding.at(t.name) : t.name);
      return s + ")";
    }
    case Expression::Kind::Arithmetic:
      break;
  }
  std::string s = std::string("(") + model::pddl_symbol(e.op);
  for (const auto& operand : e.operands) s += " " + text(operand, binding);
  return s + ")";
}

std::string Evaluator::text(const Condition& c, const Binding& binding) const {
  auto term = [&](const model::Term& t) { return binding.contains(t.name) ? binding.at(t.name) : t.name; };
  auto children = [&](const char* head, const Binding& b) {
    std::string s = std::string("(") + head;
    for (const auto& child : c.children) s += " " + text(child, b);
    return s + ")";
  };
  switch (c.kind) {
    case Condition::Kind::True:
      return "(and)";
    case Condition::Kind::Atom: {
      std::string s = "(" + c.atom.predicate;
      for (const auto& t : c.atom.arguments) s += " " + term(t);
      return s + ")";
    }
    case Condition::Kind::TermEqual:
      return "(= " + term(c.left) + " " + term(c.right) + ")";
    case Condition::Kind::Compare:
      return std::string("(") + model::pddl_symbol(c.comparison) + " " + text(c.lhs, binding) + " " +
             text(c.rhs, binding) + ")";
    case Condition::Kind::And:
    case Condition::Kind::Or:
    case Condition::Kind::Not:
    case Condition::Kind::Imply:
      return children(model::pddl_symbol(c.kind), binding);
    case Condition::Kind::Exists:
    case Condition::Kind::Forall: {
      const Binding inner = shadowed(binding, c.variables);
      return std::string("(") + model::pddl_symbol(c.kind) + " " + variables_text(c.variables) + " " +
             text(c.children.at(0), inner) + ")";
    }
  }
  return "?";
}

}  // namespace auvplan::verify
