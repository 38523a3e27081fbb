#include "model/dsl.hpp"

#include "model/check.hpp"
#include "model/error.hpp"
#include "model/requirements.hpp"

namespace auvplan::model::dsl {

namespace {

Expr arithmetic(ArithmeticOp op, const Expr& a, const Expr& b) {
  // Flatten nested + and * so the tree matches what the PDDL reader builds from (+ a b c).
  std::vector<Expression> operands;
  for (const Expr* side : {&a, &b}) {
    const Expression& e = side->e;
    const bool flatten = (op == ArithmeticOp::Add || op == ArithmeticOp::Multiply) &&
                         e.kind == Expression::Kind::Arithmetic && e.op == op && side == &a;
    if (flatten) {
      operands.insert(operands.end(), e.operands.begin(), e.operands.end());
    } else {
      operands.push_back(e);
    }
  }
  return Expression::arithmetic(op, std::move(operands));
}

Cond compare(Comparison c, const Expr& a, const Expr& b) { return Condition::compare(c, a.e, b.e); }

std::vector<Condition> conjuncts_of(const Cond& c) {
  if (c.c.kind == Condition::Kind::And) return c.c.children;
  return {c.c};
}

std::vector<TypedName> typed(std::initializer_list<Var> variables) {
  std::vector<TypedName> out;
  for (const Var& v : variables) out.push_back(v);
  return out;
}

Eff numeric(NumericOp op, const Expr& target, const Expr& value) {
  if (target.e.kind != Expression::Kind::Fluent) {
    throw ModelError("the target of a numeric effect must be a fluent, not an arithmetic expression or constant");
  }
  return Effect::numeric(op, target.e.fluent, value.e);
}

std::vector<Effect> unwrap(std::vector<Eff> effects) {
  std::vector<Effect> out;
  out.reserve(effects.size());
  for (Eff& e : effects) out.push_back(std::move(e.e));
  return out;
}

std::vector<std::string> type_names(const std::vector<Param>& parameters) {
  std::vector<std::string> names;
  for (const Param& p : parameters) names.push_back(p.type.name);
  return names;
}

std::vector<TypedName> declared(const std::vector<Param>& parameters) {
  std::vector<TypedName> out;
  for (const Param& p : parameters) out.push_back({p.name, {p.type.name}});
  return out;
}

}  // namespace

Expr num(std::string_view decimal_text) { return Expression::number(Number::parse(decimal_text)); }

Expr operator+(const Expr& a, const Expr& b) { return arithmetic(ArithmeticOp::Add, a, b); }
Expr operator-(const Expr& a, const Expr& b) { return arithmetic(ArithmeticOp::Subtract, a, b); }
Expr operator*(const Expr& a, const Expr& b) { return arithmetic(ArithmeticOp::Multiply, a, b); }
Expr operator/(const Expr& a, const Expr& b) { return arithmetic(ArithmeticOp::Divide, a, b); }
Expr operator-(const Expr& a) { return Expression::arithmetic(ArithmeticOp::Negate, {a.e}); }

Cond operator&&(const Cond& a, const Cond& b) {
  std::vector<Condition> children = conjuncts_of(a);
  children.push_back(b.c);
  return Condition::all(std::move(children));
}
Cond operator||(const Cond& a, const Cond& b) {
  std::vector<Condition> children;
  if (a.c.kind == Condition::Kind::Or) {
    children = a.c.children;
  } else {
    children.push_back(a.c);
  }
  children.push_back(b.c);
  return Condition::any(std::move(children));
}
Cond operator!(const Cond& a) { return Condition::negation(a.c); }
Cond operator<(const Expr& a, const Expr& b) { return compare(Comparison::Less, a, b); }
Cond operator<=(const Expr& a, const Expr& b) { return compare(Comparison::LessEqual, a, b); }
Cond operator>(const Expr& a, const Expr& b) { return compare(Comparison::Greater, a, b); }
Cond operator>=(const Expr& a, const Expr& b) { return compare(Comparison::GreaterEqual, a, b); }
Cond equals(const Expr& a, const Expr& b) { return compare(Comparison::Equal, a, b); }
Cond same(const Var& a, const Var& b) { return Condition::equal(a, b); }
Cond implies(const Cond& antecedent, const Cond& consequent) { return Condition::implies(antecedent.c, consequent.c); }
Cond exists(std::initializer_list<Var> variables, const Cond& body) { return Condition::exists(typed(variables), body.c); }
Cond forall(std::initializer_list<Var> variables, const Cond& body) { return Condition::forall(typed(variables), body.c); }
Cond all_of(std::vector<Cond> conditions) {
  std::vector<Condition> children;
  for (Cond& c : conditions) children.push_back(std::move(c.c));
  return Condition::all(std::move(children));
}
Cond xor_of(const Cond& a, const Cond& b) { return (a && !b) || (!a && b); }

Eff::Eff(const Cond& literal) {
  const Condition& c = literal.c;
  if (c.kind == Condition::Kind::Atom) {
    e = Effect::add(c.atom);
  } else if (c.kind == Condition::Kind::Not && c.children.size() == 1 &&
             c.children[0].kind == Condition::Kind::Atom) {
    e = Effect::remove(c.children[0].atom);
  } else {
    throw ModelError("only an atom or a negated atom can be an effect");
  }
}

Eff assign(const Expr& target, const Expr& value) { return numeric(NumericOp::Assign, target, value); }
Eff increase(const Expr& target, const Expr& value) { return numeric(NumericOp::Increase, target, value); }
Eff decrease(const Expr& target, const Expr& value) { return numeric(NumericOp::Decrease, target, value); }
Eff scale_up(const Expr& target, const Expr& value) { return numeric(NumericOp::ScaleUp, target, value); }
Eff scale_down(const Expr& target, const Expr& value) { return numeric(NumericOp::ScaleDown, target, value); }
Eff when(const Cond& condition, std::vector<Eff> effects) { return Effect::when(condition.c, unwrap(std::move(effects))); }
Eff forall_effect(std::initializer_list<Var> variables, std::vector<Eff> effects) {
  return Effect::forall(typed(variables), unwrap(std::move(effects)));
}

Cond Predicate::apply(std::vector<Term> arguments) const {
  return Condition::of(Atom{name, std::move(arguments)});
}

Expr Function::apply(std::vector<Term> arguments) const {
  return Expression::of(FluentTerm{name, std::move(arguments)});
}

Var ActionBuilder::parameter(std::string name, const Type& type) {
  action().parameters.push_back(TypedName{name, {type.name}});
  return Var{std::move(name), type.name};
}

ActionBuilder& ActionBuilder::precondition(const Cond& condition) {
  action().precondition = condition.c;
  return *this;
}

ActionBuilder& ActionBuilder::effect(std::vector<Eff> effects) {
  for (Eff& e : effects) action().effects.push_back(std::move(e.e));
  return *this;
}

Action& ActionBuilder::action() const { return owner_->domain_.actions[index_]; }

DomainBuilder::DomainBuilder(std::string name) { domain_.name = std::move(name); }

Type DomainBuilder::type(std::string name, const Type& parent) {
  domain_.types.push_back(TypeDecl{name, parent.name});
  return Type{std::move(name)};
}

Obj DomainBuilder::constant(std::string name, const Type& type) {
  domain_.constants.push_back(TypedName{name, {type.name}});
  return Obj{std::move(name), type.name};
}

Predicate DomainBuilder::predicate(std::string name, std::vector<Param> parameters) {
  domain_.predicates.push_back(PredicateDecl{name, declared(parameters)});
  return Predicate{std::move(name), type_names(parameters)};
}

Function DomainBuilder::function(std::string name, std::vector<Param> parameters) {
  domain_.functions.push_back(FunctionDecl{name, declared(parameters)});
  return Function{std::move(name), type_names(parameters)};
}

ActionBuilder DomainBuilder::action(std::string name) {
  Action a;
  a.name = std::move(name);
  domain_.actions.push_back(std::move(a));
  return ActionBuilder(*this, domain_.actions.size() - 1);
}

Domain DomainBuilder::build() const {
  Domain d = domain_;
  d.requirements = used_requirements(d);
  check_domain(d);
  return d;
}

ProblemBuilder::ProblemBuilder(const Domain& domain, std::string name) : domain_(&domain) {
  problem_.name = std::move(name);
  problem_.domain_name = domain.name;
}

Obj ProblemBuilder::object(std::string name, const Type& type) {
  problem_.objects.push_back(TypedName{name, {type.name}});
  return Obj{std::move(name), type.name};
}

ProblemBuilder& ProblemBuilder::init(const Cond& atom) {
  if (atom.c.kind != Condition::Kind::Atom) throw ModelError("problem '" + problem_.name + "': :init takes atoms only");
  problem_.initial_atoms.push_back(atom.c.atom);
  return *this;
}

ProblemBuilder& ProblemBuilder::init(const Expr& fluent, const Number& value) {
  if (fluent.e.kind != Expression::Kind::Fluent) {
    throw ModelError("problem '" + problem_.name + "': (= ...) in :init takes a fluent");
  }
  problem_.initial_values.push_back(FluentValue{fluent.e.fluent, value});
  return *this;
}

ProblemBuilder& ProblemBuilder::goal(const Cond& goal) {
  problem_.goal = goal.c;
  return *this;
}

ProblemBuilder& ProblemBuilder::minimize(const Expr& metric) {
  problem_.metric = Metric{true, metric.e};
  return *this;
}

ProblemBuilder& ProblemBuilder::maximize(const Expr& metric) {
  problem_.metric = Metric{false, metric.e};
  return *this;
}

Problem ProblemBuilder::build() const {
  check_problem(*domain_, problem_);
  return problem_;
}

}  // namespace auvplan::model::dsl
