#pragma once
// Conditions (preconditions, goals, invariants): atoms, term equality, numeric comparisons and their
// combination with and / or / not / imply / exists / forall.
#include <string>
#include <vector>

#include "model/expression.hpp"
#include "model/term.hpp"

namespace auvplan::model {

enum class Comparison { Less, LessEqual, Equal, GreaterEqual, Greater };

struct Atom {
  std::string predicate;
  std::vector<Term> arguments;
  friend bool operator==(const Atom&, const Atom&) = default;
};

// A value type. `children` holds the operands of And/Or (any count), Not (1), Imply (2: antecedent, consequent),
// Exists/Forall (1: the body, over `variables`).
struct Condition {
  enum class Kind { True, Atom, TermEqual, Compare, And, Or, Not, Imply, Exists, Forall };
  Kind kind = Kind::True;
  model::Atom atom;                  // Kind::Atom
  Term left, right;                  // Kind::TermEqual
  Comparison comparison = Comparison::Equal;  // Kind::Compare
  Expression lhs, rhs;               // Kind::Compare
  std::vector<TypedName> variables;  // Kind::Exists / Kind::Forall
  std::vector<Condition> children;

  static Condition truth();
  static Condition of(model::Atom a);
  static Condition equal(Term a, Term b);
  static Condition compare(Comparison c, Expression lhs, Expression rhs);
  static Condition all(std::vector<Condition> children);  // And
  static Condition any(std::vector<Condition> children);  // Or
  static Condition negation(Condition c);
  static Condition implies(Condition antecedent, Condition consequent);
  static Condition exists(std::vector<TypedName> variables, Condition body);
  static Condition forall(std::vector<TypedName> variables, Condition body);

  friend bool operator==(const Condition&, const Condition&) = default;
};

}  // namespace auvplan::model
