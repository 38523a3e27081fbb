#pragma once
// Internal to verify/ (includes z3++.h): the lifted SMT encoding of a model::Domain. Types become uninterpreted
// sorts (one per top-level type; subtypes are membership predicates "type.T"), predicates become Bool functions
// and fluents Real functions over the sorts, action parameters free constants. A state is a StateView: the
// symbolic state reads the functions; the successor state of an action rewrites every atom and fluent by the
// action's effects (an ite over the arguments, quantifier-free), so no post-state symbols and no frame
// quantifiers are needed. With a problem, the encoder is closed-world: the objects are the only elements and
// quantifiers expand over them.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <z3++.h>

#include "model/domain.hpp"
#include "model/problem.hpp"

namespace auvplan::verify::detail {

class LiftedEncoder;

class StateView {
public:
  virtual ~StateView() = default;
  virtual z3::expr atom(const std::string& predicate, const z3::expr_vector& args) const = 0;
  virtual z3::expr fluent(const std::string& function, const z3::expr_vector& args) const = 0;
};

using Bindings = std::map<std::string, z3::expr>;

class LiftedEncoder {
public:
  // `extra` are conditions (invariants, assumptions) whose quantified variables must also fit the sorts.
  // With `problem`, the encoding is closed-world over the problem's objects.
  LiftedEncoder(z3::context& ctx, const model::Domain& domain, const std::vector<model::Condition>& extra,
                const model::Problem* problem = nullptr);

  z3::context& ctx() const { return ctx_; }
  const model::Domain& domain() const { return domain_; }
  bool closed_world() const { return problem_ != nullptr; }

  // Type hierarchy, disjoint siblings, distinct objects, object types.
  z3::expr_vector axioms() const;
  const std::vector<z3::sort>& sorts() const { return sort_list_; }
  z3::sort sort_of(const std::vector<std::string>& types) const;
  // The membership test of element x in one of `types` (true when a type is the sort itself).
  z3::expr member(const z3::expr& x, const std::vector<std::string>& types) const;
  // Membership predicates "type.T" (types that are not sorts).
  const std::map<std::string, z3::func_decl>& memberships() const { return membership_; }

  z3::func_decl predicate(const std::string& name) const;
  z3::func_decl function(const std::string& name) const;
  bool is_static_predicate(const std::string& name) const;
  bool is_static_function(const std::string& name) const;

  // A free constant per action parameter, named "?x" -> "arg.x".
  Bindings parameters(const model::Action& action) const;

  z3::expr condition(const model::Condition& c, const StateView& s, const Bindings& b) const;
  z3::expr expression(const model::Expression& e, const StateView& s, const Bindings& b) const;
  z3::expr term(const model::Term& t, const Bindings& b) const;
  z3::expr number(const model::Number& n) const;

  // While a sink is set, every divisor the encoder builds is appended to it (PDDL: a division by zero makes the
  // action inapplicable; SMT-LIB's division is total, so the proofs add "divisor != 0" themselves).
  void collect_divisors(std::vector<z3::expr>* sink) const { divisors_ = sink; }

  // Objects (domain constants and, closed-world, problem objects) by name.
  const std::map<std::string, z3::expr>& objects() const { return objects_; }

private:
  std::string group_of(const std::string& type) const;
  z3::expr quantifier(const model::Condition& c, const StateView& s, const Bindings& b) const;

  z3::context& ctx_;
  const model::Domain& domain_;
  const model::Problem* problem_;
  bool single_sort_ = false;
  std::map<std::string, z3::sort> sorts_;  // by group root type (or "object")
  std::vector<z3::sort> sort_list_;
  std::map<std::string, z3::func_decl> membership_;
  std::map<std::string, z3::func_decl> predicates_, functions_;
  std::vector<std::string> dynamic_predicates_, dynamic_functions_;
  std::map<std::string, z3::expr> objects_;
  std::vector<std::pair<std::string, std::string>> object_types_;  // (name, type) in declaration order
  mutable std::vector<z3::expr>* divisors_ = nullptr;
};

// The state whose atoms and fluents are the encoder's functions themselves.
class SymbolicState : public StateView {
public:
  explicit SymbolicState(const LiftedEncoder& e) : e_(e) {}
  z3::expr atom(const std::string& p, const z3::expr_vector& args) const override;
  z3::expr fluent(const std::string& f, const z3::expr_vector& args) const override;

private:
  const LiftedEncoder& e_;
};

// The problem's initial state (closed world; an undefined fluent is the free function "undefined.f").
class InitialState : public StateView {
public:
  InitialState(const LiftedEncoder& e, const model::Problem& p) : e_(e), p_(p) {}
  z3::expr atom(const std::string& p, const z3::expr_vector& args) const override;
  z3::expr fluent(const std::string& f, const z3::expr_vector& args) const override;

private:
  const LiftedEncoder& e_;
  const model::Problem& p_;
};

// The state after `action` with `bindings` is applied to `before` (PDDL 2.1: every value is read before the
// action, an add wins over a delete of the same atom).
class SuccessorState : public StateView {
public:
  SuccessorState(const LiftedEncoder& e, const StateView& before, const model::Action& action,
                 const Bindings& bindings);
  z3::expr atom(const std::string& p, const z3::expr_vector& args) const override;
  z3::expr fluent(const std::string& f, const z3::expr_vector& args) const override;

private:
  struct Change {
    z3::expr condition;
    z3::expr_vector arguments;
    z3::expr_vector variables;  // forall-effect variables still free in condition/arguments
    z3::expr guard;             // their type guards
    model::NumericOp op;
    std::optional<z3::expr> value;
  };
  void collect(const std::vector<model::Effect>& effects, const z3::expr& cond, const Bindings& b,
               const z3::expr_vector& vars, const z3::expr& guard);
  z3::expr match(const Change& c, const z3::expr_vector& args) const;

  const LiftedEncoder& e_;
  const StateView& before_;
  std::map<std::string, std::vector<Change>> adds_, dels_, numeric_;
};

// "true"/"false", an exact rational ("-7/2"), an element name, or Z3's text.
std::string value_text(const z3::expr& v);

}  // namespace auvplan::verify::detail
