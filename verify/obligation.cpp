#include "verify/obligation.hpp"

#include <algorithm>

namespace auvplan::verify {

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::Proven: return "proven";
    case Verdict::Refuted: return "refuted";
    case Verdict::Unknown: return "unknown";
  }
  return "unknown";
}

const CounterexampleValue* Counterexample::find(const std::string& name,
                                                const std::vector<std::string>& args) const {
  for (const auto* list : {&arguments, &values}) {
    const auto it = std::find_if(list->begin(), list->end(),
                                 [&](const CounterexampleValue& v) { return v.name == name && v.arguments == args; });
    if (it != list->end()) return &*it;
  }
  return nullptr;
}

namespace {
std::string head(const CounterexampleValue& v) {
  if (v.arguments.empty()) return v.name;
  std::string s = "(" + v.name;
  for (const auto& a : v.arguments) s += " " + a;
  return s + ")";
}
}  // namespace

std::string describe(const Counterexample& c) {
  std::string s;
  for (const auto& u : c.universes) {
    s += u.sort + " = {";
    for (std::size_t i = 0; i < u.elements.size(); ++i) s += (i ? ", " : "") + u.elements[i];
    s += "}\n";
  }
  for (const auto& a : c.arguments) s += a.name + " = " + a.before + "\n";
  for (const auto& v : c.values) {
    s += head(v) + ": " + v.before;
    if (!v.after.empty() && v.after != v.before) s += " -> " + v.after;
    s += "\n";
  }
  if (c.truncated) s += "(further values omitted)\n";
  return s;
}

}  // namespace auvplan::verify
