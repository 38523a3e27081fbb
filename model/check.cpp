#include "model/check.hpp"

#include <algorithm>
#include <array>
#include <unordered_set>

#include "model/error.hpp"

namespace auvplan::model {

namespace rules {

namespace {

constexpr std::array<std::string_view, 24> kReserved = {
    "and",      "or",         "not",      "imply",    "exists",     "forall",    "when",       "either",
    "define",   "domain",     "problem",  "object",   "number",     "assign",    "increase",   "decrease",
    "scale-up", "scale-down", "minimize", "maximize", "total-time", "undefined", "preference", "is-violated"};

bool is_lower_letter(char c) {
  return c >= 'a' && c <= 'z';
}
bool is_name_char(char c) {
  return is_lower_letter(c) || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

bool fits(const Domain& domain, const std::vector<std::string>& argument_types,
          const std::vector<std::string>& parameter_types) {
  return std::all_of(argument_types.begin(), argument_types.end(), [&](const std::string& t) {
    return std::any_of(parameter_types.begin(), parameter_types.end(),
                       [&](const std::string& p) { return domain.is_subtype(t, p); });
  });
}

std::optional<Issue> arguments_issue(const Scope& scope, std::string_view kind, std::string_view name,
                                     const std::vector<TypedName>& parameters, const std::vector<Term>& arguments) {
  if (parameters.size() != arguments.size()) {
    return Issue{std::string(kind) + " '" + std::string(name) + "' takes " + std::to_string(parameters.size()) +
                     " argument" + (parameters.size() == 1 ? "" : "s") + ", got " + std::to_string(arguments.size()),
                 -1};
  }
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const int index = static_cast<int>(i);
    if (auto problem = term_issue(scope, arguments[i])) return Issue{*problem, index};
    const Term& term = arguments[i];
    const TypedName* declared = term.is_variable() ? scope.find_variable(term.name) : scope.find_object(term.name);
    if (!fits(scope.domain(), declared->types, parameters[i].types)) {
      return Issue{"argument " + std::to_string(i + 1) + " of " + std::string(kind) + " '" + std::string(name) +
                       "' is '" + term.name + "' of type " + describe_types(declared->types) + ", expected " +
                       describe_types(parameters[i].types),
                   index};
    }
  }
  return std::nullopt;
}

}  // namespace

Scope::Scope(const Domain& domain, const std::vector<TypedName>* objects) : domain_(domain) {
  for (const TypedName& c : domain.constants) objects_.emplace(c.name, &c);
  if (objects != nullptr) {
    for (const TypedName& o : *objects) objects_.emplace(o.name, &o);
  }
}

void Scope::push(const std::vector<TypedName>& variables) {
  variables_.insert(variables_.end(), variables.begin(), variables.end());
}

void Scope::pop(std::size_t count) {
  variables_.resize(variables_.size() - std::min(count, variables_.size()));
}

const TypedName* Scope::find_variable(std::string_view name) const {
  for (auto it = variables_.rbegin(); it != variables_.rend(); ++it) {
    if (it->name == name) return &*it;
  }
  return nullptr;
}

const TypedName* Scope::find_object(std::string_view name) const {
  const auto it = objects_.find(name);
  return it == objects_.end() ? nullptr : it->second;
}

std::optional<std::string> name_issue(std::string_view name, std::string_view what) {
  const std::string_view bare = (!name.empty() && name.front() == '?') ? name.substr(1) : name;
  const bool valid =
      !bare.empty() && is_lower_letter(bare.front()) && std::all_of(bare.begin(), bare.end(), is_name_char);
  if (!valid) {
    return "invalid " + std::string(what) + " name '" + std::string(name) +
           "' (a lower-case letter, then letters, digits, '-' or '_')";
  }
  if (std::find(kReserved.begin(), kReserved.end(), bare) != kReserved.end()) {
    return "reserved name '" + std::string(name) + "' used as a " + std::string(what) + " name";
  }
  return std::nullopt;
}

std::optional<std::string> type_issue(const Domain& domain, std::string_view type) {
  if (type == "object" || domain.find_type(type) != nullptr) return std::nullopt;
  return "unknown type '" + std::string(type) + "'";
}

std::optional<std::string> term_issue(const Scope& scope, const Term& term) {
  if (term.is_variable()) {
    if (scope.find_variable(term.name) == nullptr) return "undeclared variable '" + term.name + "'";
  } else if (scope.find_object(term.name) == nullptr) {
    return "unknown object or constant '" + term.name + "'";
  }
  return std::nullopt;
}

std::optional<Issue> atom_issue(const Scope& scope, const Atom& atom) {
  const PredicateDecl* decl = scope.domain().find_predicate(atom.predicate);
  if (decl == nullptr) {
    if (scope.domain().find_function(atom.predicate) != nullptr) {
      return Issue{"'" + atom.predicate + "' is a function, not a predicate", -1};
    }
    return Issue{"undeclared predicate '" + atom.predicate + "'", -1};
  }
  return arguments_issue(scope, "predicate", atom.predicate, decl->parameters, atom.arguments);
}

std::optional<Issue> fluent_issue(const Scope& scope, const FluentTerm& fluent, bool in_metric) {
  const FunctionDecl* decl = scope.domain().find_function(fluent.function);
  if (decl == nullptr) {
    if (fluent.function == "total-time") {
      if (!in_metric) return Issue{"unsupported feature total-time (it needs durative actions)", -1};
      if (fluent.arguments.empty()) return std::nullopt;
      return Issue{"total-time takes no arguments, got " + std::to_string(fluent.arguments.size()), 0};
    }
    if (scope.domain().find_predicate(fluent.function) != nullptr) {
      return Issue{"'" + fluent.function + "' is a predicate, not a function", -1};
    }
    return Issue{"undeclared function '" + fluent.function + "'", -1};
  }
  return arguments_issue(scope, "function", fluent.function, decl->parameters, fluent.arguments);
}

std::optional<std::string> arithmetic_issue(const Expression& e) {
  if (e.kind != Expression::Kind::Arithmetic) return std::nullopt;
  const std::size_t n = e.operands.size();
  switch (e.op) {
    case ArithmeticOp::Add:
    case ArithmeticOp::Multiply:
      if (n < 2)
        return std::string(e.op == ArithmeticOp::Add ? "'+'" : "'*'") + " needs at least 2 operands, got " +
               std::to_string(n);
      break;
    case ArithmeticOp::Subtract:
    case ArithmeticOp::Divide:
      if (n != 2)
        return std::string(e.op == ArithmeticOp::Subtract ? "'-'" : "'/'") + " needs 2 operands, got " +
               std::to_string(n);
      break;
    case ArithmeticOp::Negate:
      if (n != 1) return "unary '-' needs 1 operand, got " + std::to_string(n);
      break;
  }
  return std::nullopt;
}

std::string describe_types(const std::vector<std::string>& types) {
  if (types.size() == 1) return "'" + types.front() + "'";
  std::string s = "(either";
  for (const auto& t : types) s += " " + t;
  return s + ")";
}

std::string duplicate_message(std::string_view what, std::string_view name) {
  return "duplicate " + std::string(what) + " '" + std::string(name) + "'";
}

}  // namespace rules

namespace {

using rules::Scope;

// Walks a model and throws ModelError with a context such as "action 'survey': precondition".
class Checker {
 public:
  explicit Checker(const Domain& domain) : domain_(domain) {}

  void domain() {
    name(domain_.name, "domain", "domain");
    types();
    typed_list(domain_.constants, "constant", "constants", true);
    declarations(domain_.predicates, "predicate");
    declarations(domain_.functions, "function");
    std::unordered_set<std::string_view> actions;
    for (const Action& a : domain_.actions) {
      const std::string where = "action '" + a.name + "'";
      name(a.name, "action", where);
      if (!actions.insert(a.name).second) fail(where, rules::duplicate_message("action", a.name));
      typed_list(a.parameters, "parameter", where, false);
      Scope scope(domain_);
      scope.push(a.parameters);
      condition(scope, a.precondition, where + ": precondition");
      for (const Effect& e : a.effects) effect(scope, e, where + ": effect");
    }
  }

  void problem(const Problem& p) {
    const std::string where = "problem '" + p.name + "'";
    name(p.name, "problem", where);
    if (p.domain_name != domain_.name) {
      fail(where, "is for domain '" + p.domain_name + "', not '" + domain_.name + "'");
    }
    typed_list(p.objects, "object", where + ": objects", true);
    std::unordered_set<std::string_view> constants;
    for (const TypedName& c : domain_.constants) constants.insert(c.name);
    for (const TypedName& o : p.objects) {
      if (constants.contains(o.name)) fail(where + ": objects", rules::duplicate_message("object", o.name));
    }
    Scope scope(domain_, &p.objects);
    for (const Atom& a : p.initial_atoms) atom(scope, a, where + ": init");
    std::unordered_set<std::string> assigned;
    for (const FluentValue& v : p.initial_values) {
      fluent(scope, v.fluent, where + ": init");
      if (!assigned.insert(key(v.fluent)).second) {
        fail(where + ": init", "fluent " + key(v.fluent) + " is given an initial value twice");
      }
    }
    condition(scope, p.goal, where + ": goal");
    if (p.metric) expression(scope, p.metric->expression, where + ": metric", true);
  }

 private:
  [[noreturn]] static void fail(const std::string& where, const std::string& message) {
    throw ModelError(where + ": " + message);
  }

  static std::string key(const FluentTerm& f) {
    std::string s = "(" + f.function;
    for (const Term& t : f.arguments) s += " " + t.name;
    return s + ")";
  }

  void name(const std::string& n, std::string_view what, const std::string& where) const {
    if (auto issue = rules::name_issue(n, what)) fail(where, *issue);
  }

  void types() const {
    std::unordered_set<std::string_view> seen;
    for (const TypeDecl& t : domain_.types) {
      const std::string where = "type '" + t.name + "'";
      name(t.name, "type", where);
      if (!seen.insert(t.name).second) fail(where, rules::duplicate_message("type", t.name));
      if (auto issue = rules::type_issue(domain_, t.parent)) fail(where, "parent: " + *issue);
    }
    // A cycle: walking up from a type never reaches "object".
    for (const TypeDecl& t : domain_.types) {
      std::string current = t.name;
      for (std::size_t steps = 0; current != "object"; ++steps) {
        if (steps > domain_.types.size()) fail("type '" + t.name + "'", "the type hierarchy has a cycle");
        current = domain_.find_type(current)->parent;
      }
    }
  }

  void typed_list(const std::vector<TypedName>& names, std::string_view what, const std::string& where,
                  bool single_type) const {
    std::unordered_set<std::string_view> seen;
    for (const TypedName& n : names) {
      const std::string here = where + ", " + std::string(what) + " '" + n.name + "'";
      name(n.name, what, here);
      if (single_type == n.name.starts_with('?')) {
        fail(here, single_type ? "expected a name, not a variable" : "expected a variable (?name)");
      }
      if (!seen.insert(n.name).second) fail(where, rules::duplicate_message(what, n.name));
      if (n.types.empty()) fail(here, "has no type");
      if (single_type && n.types.size() != 1) fail(here, "must have exactly one type");
      for (const std::string& t : n.types) {
        if (auto issue = rules::type_issue(domain_, t)) fail(here, *issue);
      }
    }
  }

  template <typename Decl>
  void declarations(const std::vector<Decl>& decls, std::string_view what) const {
    std::unordered_set<std::string_view> seen;
    for (const Decl& d : decls) {
      const std::string where = std::string(what) + " '" + d.name + "'";
      name(d.name, what, where);
      if (!seen.insert(d.name).second) fail(where, rules::duplicate_message(what, d.name));
      typed_list(d.parameters, "parameter", where, false);
    }
  }

  void atom(const Scope& scope, const Atom& a, const std::string& where) const {
    if (auto issue = rules::atom_issue(scope, a)) fail(where, issue->message);
  }

  void fluent(const Scope& scope, const FluentTerm& f, const std::string& where, bool in_metric = false) const {
    if (auto issue = rules::fluent_issue(scope, f, in_metric)) fail(where, issue->message);
  }

  void term(const Scope& scope, const Term& t, const std::string& where) const {
    if (auto issue = rules::term_issue(scope, t)) fail(where, *issue);
  }

  void expression(const Scope& scope, const Expression& e, const std::string& where, bool in_metric = false) const {
    switch (e.kind) {
      case Expression::Kind::Constant:
        return;
      case Expression::Kind::Fluent:
        fluent(scope, e.fluent, where, in_metric);
        return;
      case Expression::Kind::Arithmetic:
        if (auto issue = rules::arithmetic_issue(e)) fail(where, *issue);
        for (const Expression& operand : e.operands) expression(scope, operand, where, in_metric);
        return;
    }
  }

  void quantified(Scope& scope, const std::vector<TypedName>& variables, const std::string& where) const {
    if (variables.empty()) fail(where, "a quantifier needs at least one variable");
    typed_list(variables, "variable", where, false);
    scope.push(variables);
  }

  void condition(Scope& scope, const Condition& c, const std::string& where) const {
    using K = Condition::Kind;
    switch (c.kind) {
      case K::True:
        return;
      case K::Atom:
        atom(scope, c.atom, where);
        return;
      case K::TermEqual:
        term(scope, c.left, where);
        term(scope, c.right, where);
        return;
      case K::Compare:
        expression(scope, c.lhs, where);
        expression(scope, c.rhs, where);
        return;
      case K::Not:
      case K::Imply: {
        const std::size_t want = c.kind == K::Not ? 1 : 2;
        if (c.children.size() != want) {
          fail(where, std::string(c.kind == K::Not ? "'not'" : "'imply'") + " needs " + std::to_string(want) +
                          " operand" + (want == 1 ? "" : "s") + ", got " + std::to_string(c.children.size()));
        }
        break;
      }
      case K::Exists:
      case K::Forall:
        if (c.children.size() != 1) fail(where, "a quantifier needs exactly one body");
        quantified(scope, c.variables, where);
        condition(scope, c.children.front(), where);
        scope.pop(c.variables.size());
        return;
      case K::And:
      case K::Or:
        break;
    }
    for (const Condition& child : c.children) condition(scope, child, where);
  }

  void effect(Scope& scope, const Effect& e, const std::string& where) const {
    switch (e.kind) {
      case Effect::Kind::Add:
      case Effect::Kind::Delete:
        atom(scope, e.atom, where);
        return;
      case Effect::Kind::Numeric:
        fluent(scope, e.target, where);
        expression(scope, e.value, where);
        return;
      case Effect::Kind::When:
        condition(scope, e.condition, where);
        for (const Effect& child : e.children) effect(scope, child, where);
        return;
      case Effect::Kind::Forall:
        quantified(scope, e.variables, where);
        for (const Effect& child : e.children) effect(scope, child, where);
        scope.pop(e.variables.size());
        return;
    }
  }

  const Domain& domain_;
};

}  // namespace

void check_domain(const Domain& domain) {
  Checker(domain).domain();
}

void check_problem(const Domain& domain, const Problem& problem) {
  Checker(domain).problem(problem);
}

}  // namespace auvplan::model
