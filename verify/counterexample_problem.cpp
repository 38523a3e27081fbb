#include "verify/counterexample_problem.hpp"

#include <algorithm>

#include "model/error.hpp"

namespace auvplan::verify {

std::optional<model::Number> decimal_of(const std::string& text) {
  const auto slash = text.find('/');
  std::string num = text.substr(0, slash);
  if (slash == std::string::npos) return model::Number::parse(num);
  std::string den = text.substr(slash + 1);
  const bool negative = !num.empty() && num.front() == '-';
  if (negative) num.erase(0, 1);
  if (num.size() > 30 || den.size() > 18) return std::nullopt;
  unsigned long long d = std::stoull(den);
  // d = 2^a 5^b: multiply numerator and denominator up to a power of ten.
  int twos = 0, fives = 0;
  while (d % 2 == 0) d /= 2, ++twos;
  while (d % 5 == 0) d /= 5, ++fives;
  if (d != 1) return std::nullopt;
  const int digits = std::max(twos, fives);
  // Decimal digit-string multiplication by a small factor (the numerator may exceed 64 bits).
  auto times = [](std::string digits, int factor) {
    int carry = 0;
    for (auto it = digits.rbegin(); it != digits.rend(); ++it) {
      const int x = (*it - '0') * factor + carry;
      *it = static_cast<char>('0' + x % 10);
      carry = x / 10;
    }
    while (carry > 0) {
      digits.insert(digits.begin(), static_cast<char>('0' + carry % 10));
      carry /= 10;
    }
    return digits;
  };
  std::string s = num;
  for (int i = twos; i < digits; ++i) s = times(s, 2);
  for (int i = fives; i < digits; ++i) s = times(s, 5);
  if (digits > 0) {
    if (s.size() <= static_cast<std::size_t>(digits)) s.insert(0, static_cast<std::size_t>(digits) - s.size() + 1, '0');
    s.insert(s.size() - static_cast<std::size_t>(digits), ".");
  }
  return model::Number::parse((negative ? "-" : "") + s);
}

CounterexampleReplay counterexample_problem(const model::Domain& domain, const Counterexample& cx,
                                            const std::string& action) {
  CounterexampleReplay r;
  r.problem.name = "counterexample";
  r.problem.domain_name = domain.name;
  for (const auto& u : cx.universes)
    for (const auto& e : u.elements) {
      const bool is_constant = std::any_of(domain.constants.begin(), domain.constants.end(),
                                           [&](const model::TypedName& c) { return c.name == e; });
      if (is_constant) continue;
      // The element's most specific type: a membership "type.T" that holds and has no true subtype.
      std::string type = u.sort;
      for (const auto& v : cx.values) {
        if (v.name.rfind("type.", 0) != 0 || v.arguments != std::vector<std::string>{e} || v.before != "true")
          continue;
        const std::string t = v.name.substr(5);
        if (domain.is_subtype(t, type)) type = t;
      }
      r.problem.objects.push_back({e, {type}});
    }
  for (const auto& v : cx.values) {
    if (v.name.rfind("type.", 0) == 0) continue;
    if (domain.find_predicate(v.name)) {
      if (v.before == "true") {
        model::Atom a{v.name, {}};
        for (const auto& x : v.arguments) a.arguments.push_back(model::Term{x});
        r.problem.initial_atoms.push_back(std::move(a));
      }
      continue;
    }
    const std::optional<model::Number> n = decimal_of(v.before);
    if (!n) throw model::InputError("counterexample value " + v.before + " is not a finite decimal");
    model::FluentTerm f{v.name, {}};
    for (const auto& x : v.arguments) f.arguments.push_back(model::Term{x});
    r.problem.initial_values.push_back({std::move(f), *n});
  }
  if (!action.empty()) {
    PlanStep step;
    step.action = action;
    const model::Action* a = domain.find_action(action);
    if (a == nullptr) throw model::InputError("unknown action '" + action + "'");
    for (const auto& p : a->parameters) {
      const CounterexampleValue* v = cx.find(p.name);
      if (v == nullptr) throw model::InputError("counterexample has no value for " + p.name);
      step.arguments.push_back(v->before);
    }
    r.step = step;
  }
  return r;
}

}  // namespace auvplan::verify
