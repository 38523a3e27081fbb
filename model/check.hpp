#pragma once
// Semantic checks of domains and problems: names, types, declarations, arities, argument types.
// check_domain / check_problem walk a whole model (built by the DSL) and throw ModelError naming the action and
// parameter (or predicate / fluent) at fault. The PDDL reader applies the same item rules (namespace `rules`)
// while it reads, and reports their message at the position of the offending text.
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "model/domain.hpp"
#include "model/problem.hpp"

namespace auvplan::model {

// Throws ModelError on the first mistake, e.g. "action 'survey': precondition: undeclared predicate 'is_srvey'".
void check_domain(const Domain& domain);
// Checks the problem against `domain` (which is assumed to pass check_domain).
void check_problem(const Domain& domain, const Problem& problem);

namespace rules {

// A mistake found by a rule: the message, and which argument of the atom / fluent is at fault (-1: the whole).
struct Issue {
  std::string message;
  int argument = -1;
};

// The names a formula may use: the domain's constants, the problem's objects (if any), and the variables bound
// around it (innermost last). Keeps pointers into `domain` and `objects`: they must outlive the scope unchanged.
class Scope {
 public:
  explicit Scope(const Domain& domain, const std::vector<TypedName>* objects = nullptr);
  const Domain& domain() const { return domain_; }
  void push(const std::vector<TypedName>& variables);
  void pop(std::size_t count);
  const TypedName* find_variable(std::string_view name) const;
  const TypedName* find_object(std::string_view name) const;  // constant or problem object

 private:
  const Domain& domain_;
  std::unordered_map<std::string_view, const TypedName*> objects_;
  std::vector<TypedName> variables_;
};

// "invalid name" (syntax) or "reserved name" (a PDDL keyword such as 'and', 'either', 'total-time').
std::optional<std::string> name_issue(std::string_view name, std::string_view what);
// "unknown type 'x'".
std::optional<std::string> type_issue(const Domain& domain, std::string_view type);
// "undeclared variable '?x'" / "unknown object or constant 'x'".
std::optional<std::string> term_issue(const Scope& scope, const Term& term);
// Undeclared predicate, wrong arity, a bad argument term or an argument of the wrong type.
std::optional<Issue> atom_issue(const Scope& scope, const Atom& atom);
// The same for a fluent term; also "unsupported feature total-time". In a metric (`in_metric`), an undeclared
// nullary `(total-time)` is accepted: it is the plan length (docs/pddl.md, "total-time").
std::optional<Issue> fluent_issue(const Scope& scope, const FluentTerm& fluent, bool in_metric = false);
// Operand counts of + - * / (the operands themselves are not inspected).
std::optional<std::string> arithmetic_issue(const Expression& expression);
// Human-readable types: "waypoint" or "(either a b)".
std::string describe_types(const std::vector<std::string>& types);
// "duplicate object 'wp0'".
std::string duplicate_message(std::string_view what, std::string_view name);

}  // namespace rules
}  // namespace auvplan::model
