#pragma once
// The lifted planning domain, as built by the DSL (model/dsl.hpp) or read from PDDL (model/pddl_reader.hpp).
#include <optional>
#include <string>
#include <vector>

#include "model/condition.hpp"
#include "model/effect.hpp"
#include "model/term.hpp"

namespace auvplan::model {

struct TypeDecl {
  std::string name;
  std::string parent = "object";
  friend bool operator==(const TypeDecl&, const TypeDecl&) = default;
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> parameters;
  friend bool operator==(const PredicateDecl&, const PredicateDecl&) = default;
};

// A numeric fluent ("function" in PDDL 2.1); its value type is always number.
struct FunctionDecl {
  std::string name;
  std::vector<TypedName> parameters;
  friend bool operator==(const FunctionDecl&, const FunctionDecl&) = default;
};

struct Action {
  std::string name;
  std::vector<TypedName> parameters;
  Condition precondition;        // Kind::True when absent
  std::vector<Effect> effects;   // the top-level conjunction
  friend bool operator==(const Action&, const Action&) = default;
};

struct Domain {
  std::string name;
  std::vector<std::string> requirements;  // as declared, lower case with ':' ("":typing")
  std::vector<TypeDecl> types;            // declaration order; "object" is implicit
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<Action> actions;

  const PredicateDecl* find_predicate(std::string_view name) const;
  const FunctionDecl* find_function(std::string_view name) const;
  const Action* find_action(std::string_view name) const;
  const TypeDecl* find_type(std::string_view name) const;
  // True when `type` equals `ancestor` or descends from it ("object" is everyone's ancestor).
  bool is_subtype(std::string_view type, std::string_view ancestor) const;

  friend bool operator==(const Domain&, const Domain&) = default;
};

// A named condition over states: an invariant to prove, or an assumption a proof may use.
struct NamedCondition {
  std::string name;
  Condition condition;
  friend bool operator==(const NamedCondition&, const NamedCondition&) = default;
};

}  // namespace auvplan::model
