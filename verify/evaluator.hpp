#pragma once
// Evaluates lifted conditions and expressions of a domain under a variable binding on a validator State, with
// exact rationals, and explains why a condition is false (or true) with the values of its terms.
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "model/condition.hpp"
#include "model/domain.hpp"
#include "model/expression.hpp"
#include "model/problem.hpp"
#include "verify/rational.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

// "?from" -> "wp0".
using Binding = std::map<std::string, std::string>;

// a <comparison> b, exactly: how every numeric condition is decided (the evaluator and the checker's compiled step).
bool compare(model::Comparison comparison, const Rational& a, const Rational& b);

// A read of an undefined fluent or a division by zero; what() says which, e.g.
// "undefined fluent (total_uncertainty)" or "division by zero in (/ (total_data) (bit_rate c0)): (bit_rate c0) = 0".
class EvaluationError : public std::runtime_error {
 public:
  enum class Kind { UndefinedFluent, DivisionByZero };
  EvaluationError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

class Evaluator {
 public:
  // Keeps references: domain and problem must outlive the evaluator.
  Evaluator(const model::Domain& domain, const model::Problem& problem);

  const model::Domain& domain() const { return domain_; }
  // The declared types of a problem object or domain constant; nullptr when the name is neither.
  const std::vector<std::string>* types_of(std::string_view object) const;
  // True when one of the object's types is a subtype of one of `types` (an "either" list).
  bool has_type(std::string_view object, const std::vector<std::string>& types) const;
  // Constants then problem objects, in declaration order, that have one of `types`.
  std::vector<std::string> objects_of_type(const std::vector<std::string>& types) const;

  // Variables replaced by their binding; an unbound variable is a model::ModelError.
  std::string ground(const model::Term& term, const Binding& binding) const;
  GroundName ground(const model::Atom& atom, const Binding& binding) const;
  GroundName ground(const model::FluentTerm& fluent, const Binding& binding) const;

  // Throw EvaluationError on an undefined fluent or a division by zero (left to right, short-circuit).
  Rational value(const model::Expression& e, const Binding& binding, const State& state) const;
  bool holds(const model::Condition& c, const Binding& binding, const State& state) const;

  // For a condition that evaluates false (true): what is false (true) in it, e.g.
  // "(> (sonar_range) (total_uncertainty)) is false: 100 > 104.2". Never throws EvaluationError when holds()
  // did not throw on the same arguments.
  std::string explain_false(const model::Condition& c, const Binding& binding, const State& state) const;
  std::string explain_true(const model::Condition& c, const Binding& binding, const State& state) const;

  // PDDL text with bound variables replaced by their objects.
  std::string text(const model::Expression& e, const Binding& binding) const;
  std::string text(const model::Condition& c, const Binding& binding) const;

  // Calls `visit(binding)` for every binding of `variables` extending `base` (lexicographic in declaration order),
  // until it returns false; returns false when stopped early.
  template <typename Visit>
  bool for_each_binding(const std::vector<model::TypedName>& variables, const Binding& base, Visit visit) const {
    return enumerate(variables, 0, base, visit);
  }

 private:
  template <typename Visit>
  bool enumerate(const std::vector<model::TypedName>& variables, std::size_t i, const Binding& binding,
                 Visit& visit) const {
    if (i == variables.size()) return visit(binding);
    for (const auto& object : objects_of_type(variables[i].types)) {
      Binding next = binding;
      next[variables[i].name] = object;
      if (!enumerate(variables, i + 1, next, visit)) return false;
    }
    return true;
  }
  std::string compare_values(const model::Condition& c, const Binding& binding, const State& state) const;

  const model::Domain& domain_;
  const model::Problem& problem_;
  std::map<std::string, std::vector<std::string>, std::less<>> object_types_;
};

// "(either a b)" or "a".
std::string type_text(const std::vector<std::string>& types);

}  // namespace auvplan::verify
