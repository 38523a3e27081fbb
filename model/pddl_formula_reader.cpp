// The formula half of the PDDL reader: terms, atoms, fluents, numeric expressions, conditions and effects, each
// checked with the shared rules of model/check.hpp and reported at the position of the offending text.
#include <map>

#include "model/pddl_reader_internal.hpp"

namespace auvplan::model::pddl_reading {

Term Reader::term(const SExpr& e) const {
  const std::string expected = "expected a term (object, constant or variable), got ";
  if (e.is_number()) fail(e, expected + describe(e));
  if (e.is_list()) fail(e, expected + describe(e) + " (nested terms and object fluents are not supported)");
  const char c = e.token.text.front();
  if (!(c == '?' || (c >= 'a' && c <= 'z'))) fail(e, expected + describe(e));
  return Term{e.token.text};
}

std::vector<Term> Reader::terms(const SExpr& l) const {
  std::vector<Term> out;
  for (std::size_t i = 1; i < l.items.size(); ++i) out.push_back(term(l.items[i]));
  return out;
}

Atom Reader::atom(const SExpr& e, const Scope& scope) const {
  const SExpr& l = list(e, "an atom (predicate ...)");
  const SExpr& head = item(l, 0, "a predicate name");
  Atom a{name(head, "a predicate name or a connective"), terms(l)};
  if (auto issue = rules::atom_issue(scope, a))
    fail(issue->argument < 0 ? head : l.items[issue->argument + 1], issue->message);
  return a;
}

FluentTerm Reader::fluent(const SExpr& e, const Scope& scope, bool in_metric) const {
  const SExpr& l = list(e, "a fluent (function ...)");
  const SExpr& head = item(l, 0, "a function name");
  FluentTerm f{name(head, "a function name"), terms(l)};
  if (auto issue = rules::fluent_issue(scope, f, in_metric))
    fail(issue->argument < 0 ? head : l.items[issue->argument + 1], issue->message);
  return f;
}

Expression Reader::expression(const SExpr& e, const Scope& scope, bool in_metric) const {
  const std::string expected = "expected a numeric expression (a number or '(fluent ...)'), got ";
  if (e.is_number()) return Expression::number(Number::parse(e.token.text));
  if (!e.is_list()) {
    if (e.is_symbol("?duration")) fail(e, "unsupported feature :durative-actions (?duration)");
    fail(e, expected + describe(e));
  }
  if (e.items.empty()) fail(e, expected + "'()'");
  const SExpr& head = e.items.front();
  if (!head.is_symbol()) fail(head, expected + describe(e));
  const std::string& h = head.token.text;
  if (h == "+" || h == "-" || h == "*" || h == "/") {
    std::vector<Expression> operands;
    for (std::size_t i = 1; i < e.items.size(); ++i) operands.push_back(expression(e.items[i], scope, in_metric));
    ArithmeticOp op = h == "+"   ? ArithmeticOp::Add
                      : h == "*" ? ArithmeticOp::Multiply
                      : h == "/" ? ArithmeticOp::Divide
                                 : ArithmeticOp::Subtract;
    if (op == ArithmeticOp::Subtract && operands.size() == 1) op = ArithmeticOp::Negate;
    Expression result = Expression::arithmetic(op, std::move(operands));
    if (auto issue = rules::arithmetic_issue(result)) fail(head, *issue);
    return result;
  }
  if (h == "is-violated") fail(head, "unsupported feature :preferences (is-violated)");
  if (!is_plain_name(head)) fail(head, expected + describe(e));
  return Expression::of(fluent(e, scope, in_metric));
}

void Reader::unsupported_timing(const SExpr& e) const {
  // (at start ...), (at end ...), (over all ...): the timed formulas of durative actions.
  if (e.items.size() == 3 && (e.items[0].is_symbol("at") || e.items[0].is_symbol("over")) &&
      (e.items[1].is_symbol("start") || e.items[1].is_symbol("end") || e.items[1].is_symbol("all"))) {
    fail(e.items[0],
         "unsupported feature :durative-actions (" + e.items[0].token.text + " " + e.items[1].token.text + ")");
  }
}

std::vector<TypedName> Reader::quantified(const SExpr& e, Scope& scope) const {
  const SExpr& vars = list(item(e, 1, "a variable list (?v - type ...)"), "a variable list (?v - type ...)");
  std::vector<TypedName> variables = typed_names(vars, 0, true, "variable", scope.domain());
  if (variables.empty()) fail(vars, "expected at least one variable in " + e.items[0].token.text);
  scope.push(variables);
  return variables;
}

Condition Reader::condition(const SExpr& e, Scope& scope) const {
  const SExpr& l = list(e, "a condition (...)");
  if (l.items.empty()) return Condition::truth();
  const SExpr& head = l.items.front();
  if (!head.is_symbol()) fail(head, "expected a predicate or a connective (and, or, not, ...), got " + describe(head));
  const std::string& h = head.token.text;
  unsupported_timing(l);
  if (h == "and" || h == "or") return junction(l, scope);
  if (h == "not" || h == "imply") return connective(l, scope);
  if (h == "exists" || h == "forall") return quantifier(l, scope);
  if (h == "=" || h == "<" || h == "<=" || h == ">" || h == ">=") return comparison(l, scope);
  if (h == "preference") fail(head, "unsupported feature :preferences");
  if (h == "when") fail(head, "expected a condition, got 'when' (an effect)");
  return Condition::of(atom(l, scope));
}

[[gnu::noinline]] Condition Reader::junction(const SExpr& l, Scope& scope) const {
  std::vector<Condition> children;
  for (std::size_t i = 1; i < l.items.size(); ++i) children.push_back(condition(l.items[i], scope));
  return l.items[0].is_symbol("and") ? Condition::all(std::move(children)) : Condition::any(std::move(children));
}

[[gnu::noinline]] Condition Reader::connective(const SExpr& l, Scope& scope) const {
  if (l.items[0].is_symbol("not")) {
    Condition inner = condition(item(l, 1, "a condition after 'not'"), scope);
    no_more(l, 2, "('not' takes one condition)");
    return Condition::negation(std::move(inner));
  }
  Condition antecedent = condition(item(l, 1, "the antecedent of 'imply'"), scope);
  Condition consequent = condition(item(l, 2, "the consequent of 'imply'"), scope);
  no_more(l, 3, "('imply' takes two conditions)");
  return Condition::implies(std::move(antecedent), std::move(consequent));
}

[[gnu::noinline]] Condition Reader::quantifier(const SExpr& l, Scope& scope) const {
  const bool exists = l.items[0].is_symbol("exists");
  std::vector<TypedName> variables = quantified(l, scope);
  Condition body = condition(item(l, 2, exists ? "the body of 'exists'" : "the body of 'forall'"), scope);
  no_more(l, 3, "(a quantifier takes a variable list and one condition)");
  scope.pop(variables.size());
  return exists ? Condition::exists(std::move(variables), std::move(body))
                : Condition::forall(std::move(variables), std::move(body));
}

[[gnu::noinline]] Condition Reader::comparison(const SExpr& l, Scope& scope) const {
  const std::string& h = l.items[0].token.text;
  const SExpr& a = item(l, 1, "two arguments");
  const SExpr& b = item(l, 2, "two arguments");
  no_more(l, 3, "(a comparison takes two arguments)");
  if (h == "=" && (a.is_symbol() || b.is_symbol())) {
    Condition c = Condition::equal(term(a), term(b));
    if (auto issue = rules::term_issue(scope, c.left)) fail(a, *issue);
    if (auto issue = rules::term_issue(scope, c.right)) fail(b, *issue);
    return c;
  }
  const Comparison cmp = h == "="    ? Comparison::Equal
                         : h == "<"  ? Comparison::Less
                         : h == "<=" ? Comparison::LessEqual
                         : h == ">"  ? Comparison::Greater
                                     : Comparison::GreaterEqual;
  return Condition::compare(cmp, expression(a, scope), expression(b, scope));
}

void Reader::effect(const SExpr& e, Scope& scope, std::vector<Effect>& out) const {
  const SExpr& l = list(e, "an effect (...)");
  if (l.items.empty()) return;
  const SExpr& head = l.items.front();
  if (!head.is_symbol())
    fail(head, "expected a predicate or an effect (and, not, increase, ...), got " + describe(head));
  const std::string& h = head.token.text;
  unsupported_timing(l);
  if (h == "and") {
    for (std::size_t i = 1; i < l.items.size(); ++i) effect(l.items[i], scope, out);
    return;
  }
  if (h == "not") {
    Atom a = atom(item(l, 1, "an atom after 'not'"), scope);
    no_more(l, 2, "('not' takes one atom)");
    out.push_back(Effect::remove(std::move(a)));
    return;
  }
  static const std::map<std::string_view, NumericOp> kOps = {{"assign", NumericOp::Assign},
                                                             {"increase", NumericOp::Increase},
                                                             {"decrease", NumericOp::Decrease},
                                                             {"scale-up", NumericOp::ScaleUp},
                                                             {"scale-down", NumericOp::ScaleDown}};
  if (const auto op = kOps.find(h); op != kOps.end()) {
    FluentTerm target = fluent(item(l, 1, "the fluent to " + h), scope);
    const SExpr& value = item(l, 2, "the value to " + h + " by");
    if (value.is_symbol("undefined")) fail(value, "unsupported feature: assigning 'undefined'");
    Expression v = expression(value, scope);
    no_more(l, 3, "('" + h + "' takes a fluent and an expression)");
    out.push_back(Effect::numeric(op->second, std::move(target), std::move(v)));
    return;
  }
  if (h == "when") {
    Condition c = condition(item(l, 1, "the condition of 'when'"), scope);
    std::vector<Effect> children;
    effect(item(l, 2, "the effect of 'when'"), scope, children);
    no_more(l, 3, "('when' takes a condition and an effect)");
    out.push_back(Effect::when(std::move(c), std::move(children)));
    return;
  }
  if (h == "forall") {
    std::vector<TypedName> variables = quantified(l, scope);
    std::vector<Effect> children;
    effect(item(l, 2, "the effect of 'forall'"), scope, children);
    no_more(l, 3, "('forall' takes a variable list and one effect)");
    scope.pop(variables.size());
    out.push_back(Effect::forall(std::move(variables), std::move(children)));
    return;
  }
  if (h == "or" || h == "imply" || h == "exists" || h == "=" || h == "<" || h == "<=" || h == ">" || h == ">=") {
    fail(head, "expected an effect, got '" + h + "' (a condition)");
  }
  out.push_back(Effect::add(atom(l, scope)));
}

}  // namespace auvplan::model::pddl_reading
