#pragma once
// Effects: add / delete atoms, numeric updates, and (for :conditional-effects) when / forall.
#include <string>
#include <vector>

#include "model/condition.hpp"
#include "model/expression.hpp"

namespace auvplan::model {

enum class NumericOp { Assign, Increase, Decrease, ScaleUp, ScaleDown };

// A value type. Kind::When applies `children` if `condition` holds in the state before the action;
// Kind::Forall applies `children` for every binding of `variables`.
struct Effect {
  enum class Kind { Add, Delete, Numeric, When, Forall };
  Kind kind = Kind::Add;
  model::Atom atom;                     // Add / Delete
  NumericOp op = NumericOp::Assign;     // Numeric
  FluentTerm target;                    // Numeric
  Expression value;                     // Numeric
  Condition condition;                  // When
  std::vector<TypedName> variables;     // Forall
  std::vector<Effect> children;         // When / Forall

  static Effect add(model::Atom a);
  static Effect remove(model::Atom a);
  static Effect numeric(NumericOp op, FluentTerm target, Expression value);
  static Effect when(Condition condition, std::vector<Effect> effects);
  static Effect forall(std::vector<TypedName> variables, std::vector<Effect> effects);

  friend bool operator==(const Effect&, const Effect&) = default;
};

}  // namespace auvplan::model
