#include "model/condition.hpp"

namespace auvplan::model {

namespace {
Condition with_children(Condition::Kind kind, std::vector<Condition> children) {
  Condition c;
  c.kind = kind;
  c.children = std::move(children);
  return c;
}
}  // namespace

Condition Condition::truth() { return Condition{}; }

Condition Condition::of(model::Atom a) {
  Condition c;
  c.kind = Kind::Atom;
  c.atom = std::move(a);
  return c;
}

Condition Condition::equal(Term a, Term b) {
  Condition c;
  c.kind = Kind::TermEqual;
  c.left = std::move(a);
  c.right = std::move(b);
  return c;
}

Condition Condition::compare(Comparison cmp, Expression lhs, Expression rhs) {
  Condition c;
  c.kind = Kind::Compare;
  c.comparison = cmp;
  c.lhs = std::move(lhs);
  c.rhs = std::move(rhs);
  return c;
}

Condition Condition::all(std::vector<Condition> children) { return with_children(Kind::And, std::move(children)); }
Condition Condition::any(std::vector<Condition> children) { return with_children(Kind::Or, std::move(children)); }
Condition Condition::negation(Condition inner) { return with_children(Kind::Not, {std::move(inner)}); }

Condition Condition::implies(Condition antecedent, Condition consequent) {
  return with_children(Kind::Imply, {std::move(antecedent), std::move(consequent)});
}

Condition Condition::exists(std::vector<TypedName> variables, Condition body) {
  Condition c = with_children(Kind::Exists, {std::move(body)});
  c.variables = std::move(variables);
  return c;
}

Condition Condition::forall(std::vector<TypedName> variables, Condition body) {
  Condition c = with_children(Kind::Forall, {std::move(body)});
  c.variables = std::move(variables);
  return c;
}

}  // namespace auvplan::model
