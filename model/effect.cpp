#include "model/effect.hpp"

namespace auvplan::model {

Effect Effect::add(model::Atom a) {
  Effect e;
  e.kind = Kind::Add;
  e.atom = std::move(a);
  return e;
}

Effect Effect::remove(model::Atom a) {
  Effect e;
  e.kind = Kind::Delete;
  e.atom = std::move(a);
  return e;
}

Effect Effect::numeric(NumericOp op, FluentTerm target, Expression value) {
  Effect e;
  e.kind = Kind::Numeric;
  e.op = op;
  e.target = std::move(target);
  e.value = std::move(value);
  return e;
}

Effect Effect::when(Condition condition, std::vector<Effect> effects) {
  Effect e;
  e.kind = Kind::When;
  e.condition = std::move(condition);
  e.children = std::move(effects);
  return e;
}

Effect Effect::forall(std::vector<TypedName> variables, std::vector<Effect> effects) {
  Effect e;
  e.kind = Kind::Forall;
  e.variables = std::move(variables);
  e.children = std::move(effects);
  return e;
}

}  // namespace auvplan::model
