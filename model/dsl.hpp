#pragma once
// A typed C++ DSL for numeric planning domains and problems that reads like the PDDL it stands for:
//
//   DomainBuilder d("auv_survey");
//   const Type waypoint = d.type("waypoint");
//   const Predicate auv_at = d.predicate("auv_at", {waypoint});
//   const Function total_time = d.function("total_time");
//   ActionBuilder survey = d.action("survey");
//   const Var from = survey.parameter("?from", waypoint), to = survey.parameter("?to", waypoint);
//   survey.precondition(auv_at(from) && sonar_range() > total_uncertainty());
//   survey.effect({!auv_at(from), auv_at(to), increase(total_time(), (leg_length() + 2 * total_uncertainty()) /
//                  survey_speed())});
//   Domain domain = d.build();  // checks types, arities and declarations; throws ModelError naming the culprit
//
// Numbers stay exact: integers convert implicitly, decimals are written num("1.2") (never a double).
#include <initializer_list>
#include <string>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"

namespace auvplan::model::dsl {

struct Type {
  std::string name;
};

// A named, typed parameter of a predicate or function declaration: {"?from", waypoint}.
struct Param {
  std::string name;
  Type type;
};

// A term: a variable ("?from") or an object / constant ("wp0"), with its declared type.
struct Var {
  std::string name;
  std::string type;
  operator Term() const { return Term{name}; }  // NOLINT(google-explicit-constructor): reads like PDDL
  operator TypedName() const { return TypedName{name, {type}}; }  // NOLINT(google-explicit-constructor)
};
using Obj = Var;

// A numeric expression.
struct Expr {
  Expression e;
  Expr(Expression expression) : e(std::move(expression)) {}  // NOLINT(google-explicit-constructor)
  Expr(int value) : e(Expression::number(Number::from_integer(value))) {}  // NOLINT(google-explicit-constructor)
};
Expr num(std::string_view decimal_text);

Expr operator+(const Expr& a, const Expr& b);
Expr operator-(const Expr& a, const Expr& b);
Expr operator*(const Expr& a, const Expr& b);
Expr operator/(const Expr& a, const Expr& b);
Expr operator-(const Expr& a);

// A condition; also usable as an effect when it is an atom (add) or a negated atom (delete).
struct Cond {
  Condition c;
  Cond(Condition condition) : c(std::move(condition)) {}  // NOLINT(google-explicit-constructor)
};

Cond operator&&(const Cond& a, const Cond& b);
Cond operator||(const Cond& a, const Cond& b);
Cond operator!(const Cond& a);
Cond operator<(const Expr& a, const Expr& b);
Cond operator<=(const Expr& a, const Expr& b);
Cond operator>(const Expr& a, const Expr& b);
Cond operator>=(const Expr& a, const Expr& b);
Cond equals(const Expr& a, const Expr& b);  // numeric (= a b)
Cond same(const Var& a, const Var& b);      // term equality (= ?a ?b)
Cond implies(const Cond& antecedent, const Cond& consequent);
Cond exists(std::initializer_list<Var> variables, const Cond& body);
Cond forall(std::initializer_list<Var> variables, const Cond& body);
Cond all_of(std::vector<Cond> conditions);  // (and ...) of any length, (and) when empty
Cond xor_of(const Cond& a, const Cond& b);  // (or (and a (not b)) (and (not a) b))

struct Eff {
  Effect e;
  Eff(Effect effect) : e(std::move(effect)) {}  // NOLINT(google-explicit-constructor)
  // An atom adds it, a negated atom deletes it; any other condition is a ModelError.
  Eff(const Cond& literal);  // NOLINT(google-explicit-constructor)
};
Eff assign(const Expr& target, const Expr& value);
Eff increase(const Expr& target, const Expr& value);
Eff decrease(const Expr& target, const Expr& value);
Eff scale_up(const Expr& target, const Expr& value);
Eff scale_down(const Expr& target, const Expr& value);
Eff when(const Cond& condition, std::vector<Eff> effects);
Eff forall_effect(std::initializer_list<Var> variables, std::vector<Eff> effects);

struct Predicate {
  std::string name;
  std::vector<std::string> parameter_types;
  template <typename... Terms>
  Cond operator()(const Terms&... terms) const {
    return apply({Term(terms)...});
  }
  Cond apply(std::vector<Term> arguments) const;
};

struct Function {
  std::string name;
  std::vector<std::string> parameter_types;
  template <typename... Terms>
  Expr operator()(const Terms&... terms) const {
    return apply({Term(terms)...});
  }
  Expr apply(std::vector<Term> arguments) const;
};

class DomainBuilder;

class ActionBuilder {
public:
  Var parameter(std::string name, const Type& type);
  ActionBuilder& precondition(const Cond& condition);
  ActionBuilder& effect(std::vector<Eff> effects);

private:
  friend class DomainBuilder;
  ActionBuilder(DomainBuilder& owner, std::size_t index) : owner_(&owner), index_(index) {}
  Action& action() const;
  DomainBuilder* owner_;
  std::size_t index_;
};

class DomainBuilder {
public:
  explicit DomainBuilder(std::string name);
  Type type(std::string name, const Type& parent = Type{"object"});
  Obj constant(std::string name, const Type& type);
  Predicate predicate(std::string name, std::vector<Param> parameters = {});
  Function function(std::string name, std::vector<Param> parameters = {});
  ActionBuilder action(std::string name);
  // A variable for quantifiers in invariants and conditions outside actions.
  static Var variable(std::string name, const Type& type) { return Var{std::move(name), type.name}; }
  // Checks the domain (check_domain) and returns it with the requirements it uses.
  Domain build() const;

private:
  friend class ActionBuilder;
  Domain domain_;
};

class ProblemBuilder {
public:
  ProblemBuilder(const Domain& domain, std::string name);
  Obj object(std::string name, const Type& type);
  ProblemBuilder& init(const Cond& atom);                        // a ground atom true initially
  ProblemBuilder& init(const Expr& fluent, const Number& value);  // (= (f objs) value)
  ProblemBuilder& init(const Expr& fluent, std::string_view decimal) { return init(fluent, Number::parse(decimal)); }
  ProblemBuilder& goal(const Cond& goal);
  ProblemBuilder& minimize(const Expr& metric);
  ProblemBuilder& maximize(const Expr& metric);
  // Checks the problem against the domain (check_problem) and returns it.
  Problem build() const;

private:
  const Domain* domain_;
  Problem problem_;
};

}  // namespace auvplan::model::dsl
