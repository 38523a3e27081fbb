#include "model/pddl_writer.hpp"

#include <algorithm>

#include "model/check.hpp"
#include "model/pddl_symbols.hpp"
#include "model/requirements.hpp"

namespace auvplan::model {

namespace {

constexpr std::size_t kLineWidth = 100;

std::string pad(int indent) {
  return std::string(static_cast<std::size_t>(indent), ' ');
}

std::string types_text(const std::vector<std::string>& types) {
  if (types.size() == 1) return types.front();
  std::string s = "(either";
  for (const auto& t : types) s += " " + t;
  return s + ")";
}

// "?from ?to - waypoint ?via - area". Without :typing every name is untyped. With it, a group of type object is
// written untyped only at the end of the list (anywhere else the following type would capture it).
std::string typed_list(const std::vector<TypedName>& names, bool typing) {
  std::string s;
  for (std::size_t i = 0; i < names.size();) {
    std::size_t j = i;
    while (j < names.size() && names[j].types == names[i].types) {
      if (!s.empty()) s += ' ';
      s += names[j++].name;
    }
    const bool object = names[i].types == std::vector<std::string>{"object"};
    if (typing && (!object || j < names.size())) s += " - " + types_text(names[i].types);
    i = j;
  }
  return s;
}

std::string terms(const std::string& head, const std::vector<Term>& arguments) {
  std::string s = "(" + head;
  for (const Term& t : arguments) s += " " + t.name;
  return s + ")";
}

// A condition, broken over lines (children indented by 2) when it is an and/or that does not fit on one line.
std::string condition_block(const Condition& c, int indent, bool break_and) {
  const std::string flat = to_pddl(c);
  const bool junction = c.kind == Condition::Kind::And || c.kind == Condition::Kind::Or;
  if (!junction || c.children.empty() ||
      (!(break_and && c.children.size() > 1) && flat.size() + static_cast<std::size_t>(indent) <= kLineWidth)) {
    return flat;
  }
  std::string s = std::string("(") + pddl_symbol(c.kind) + "\n";
  for (const Condition& child : c.children) s += pad(indent + 2) + condition_block(child, indent + 2, false) + "\n";
  return s + pad(indent) + ")";
}

std::string effects_block(const std::vector<Effect>& effects, int indent) {
  std::string s = "(and";
  if (effects.empty()) return s + ")";
  s += "\n";
  for (const Effect& e : effects) s += pad(indent + 2) + to_pddl(e) + "\n";
  return s + pad(indent) + ")";
}

std::string requirements_line(const std::vector<std::string>& requirements) {
  std::string s = "(:requirements";
  for (const auto& r : requirements) s += " " + r;
  return s + ")";
}

void types_section(const Domain& d, std::string& out) {
  if (d.types.empty()) return;
  out += "  (:types\n";
  for (std::size_t i = 0; i < d.types.size();) {
    std::size_t j = i;
    std::string line;
    while (j < d.types.size() && d.types[j].parent == d.types[i].parent) {
      line += (line.empty() ? "" : " ") + d.types[j++].name;
    }
    if (d.types[i].parent != "object" || j < d.types.size()) line += " - " + d.types[i].parent;
    out += "    " + line + "\n";
    i = j;
  }
  out += "  )\n";
}

template <typename Decl>
void declarations(const char* keyword, const std::vector<Decl>& decls, bool typing, std::string& out) {
  if (decls.empty()) return;
  out += std::string("  (") + keyword + "\n";
  for (const Decl& d : decls) {
    const std::string params = typed_list(d.parameters, typing);
    out += "    (" + d.name + (params.empty() ? "" : " " + params) + ")\n";
  }
  out += "  )\n";
}

}  // namespace

std::string to_pddl(const Expression& e) {
  switch (e.kind) {
    case Expression::Kind::Constant:
      return e.constant.canonical();
    case Expression::Kind::Fluent:
      return terms(e.fluent.function, e.fluent.arguments);
    case Expression::Kind::Arithmetic: {
      std::string s = std::string("(") + pddl_symbol(e.op);
      for (const Expression& operand : e.operands) s += " " + to_pddl(operand);
      return s + ")";
    }
  }
  return "";
}

std::string to_pddl(const Condition& c) {
  using K = Condition::Kind;
  switch (c.kind) {
    case K::True:
      return "(and)";
    case K::Atom:
      return terms(c.atom.predicate, c.atom.arguments);
    case K::TermEqual:
      return "(= " + c.left.name + " " + c.right.name + ")";
    case K::Compare:
      return std::string("(") + pddl_symbol(c.comparison) + " " + to_pddl(c.lhs) + " " + to_pddl(c.rhs) + ")";
    case K::Exists:
    case K::Forall: {
      std::string s = std::string("(") + pddl_symbol(c.kind) + " (" + typed_list(c.variables, true) + ")";
      for (const Condition& child : c.children) s += " " + to_pddl(child);
      return s + ")";
    }
    case K::And:
    case K::Or:
    case K::Not:
    case K::Imply: {
      std::string s = std::string("(") + pddl_symbol(c.kind);
      for (const Condition& child : c.children) s += " " + to_pddl(child);
      return s + ")";
    }
  }
  return "";
}

std::string to_pddl(const Effect& e) {
  const auto list = [](const std::vector<Effect>& effects) {
    if (effects.size() == 1) return to_pddl(effects.front());
    std::string s = "(and";
    for (const Effect& child : effects) s += " " + to_pddl(child);
    return s + ")";
  };
  switch (e.kind) {
    case Effect::Kind::Add:
      return terms(e.atom.predicate, e.atom.arguments);
    case Effect::Kind::Delete:
      return "(not " + terms(e.atom.predicate, e.atom.arguments) + ")";
    case Effect::Kind::Numeric:
      return std::string("(") + pddl_symbol(e.op) + " " + terms(e.target.function, e.target.arguments) + " " +
             to_pddl(e.value) + ")";
    case Effect::Kind::When:
      return "(when " + to_pddl(e.condition) + " " + list(e.children) + ")";
    case Effect::Kind::Forall:
      return "(forall (" + typed_list(e.variables, true) + ") " + list(e.children) + ")";
  }
  return "";
}

std::string write_domain(const Domain& d) {
  check_domain(d);
  const std::vector<std::string> requirements = used_requirements(d);
  const bool typing = std::find(requirements.begin(), requirements.end(), ":typing") != requirements.end();
  std::string out = "(define (domain " + d.name + ")\n";
  out += "  " + requirements_line(requirements) + "\n";
  types_section(d, out);
  if (!d.constants.empty()) out += "  (:constants " + typed_list(d.constants, typing) + ")\n";
  declarations(":predicates", d.predicates, typing, out);
  declarations(":functions", d.functions, typing, out);
  for (const Action& a : d.actions) {
    out += "  (:action " + a.name + "\n";
    out += "    :parameters (" + typed_list(a.parameters, typing) + ")\n";
    if (a.precondition.kind != Condition::Kind::True) {
      out += "    :precondition " + condition_block(a.precondition, 4, true) + "\n";
    }
    out += "    :effect " + effects_block(a.effects, 4) + "\n";
    out += "  )\n";
  }
  return out + ")\n";
}

std::string write_problem(const Problem& p, const Domain& d) {
  check_problem(d, p);
  const std::vector<std::string> domain_requirements = used_requirements(d);
  const bool typing =
      std::find(domain_requirements.begin(), domain_requirements.end(), ":typing") != domain_requirements.end();
  // Requirements only the problem uses (a negative or disjunctive goal, say) are declared in the problem.
  std::vector<std::string> extra;
  for (const std::string& r : used_requirements(d, &p)) {
    if (std::find(domain_requirements.begin(), domain_requirements.end(), r) == domain_requirements.end()) {
      extra.push_back(r);
    }
  }
  std::string out = "(define (problem " + p.name + ")\n";
  out += "  (:domain " + p.domain_name + ")\n";
  if (!extra.empty()) out += "  " + requirements_line(extra) + "\n";
  if (!p.objects.empty()) {
    out += "  (:objects\n";
    for (std::size_t i = 0; i < p.objects.size();) {
      std::size_t j = i;
      while (j < p.objects.size() && p.objects[j].types == p.objects[i].types) ++j;
      const std::vector<TypedName> group(p.objects.begin() + static_cast<std::ptrdiff_t>(i),
                                         p.objects.begin() + static_cast<std::ptrdiff_t>(j));
      // Each group on its own line, typed unless it is an untyped tail.
      std::string line = typed_list(group, typing);
      if (typing && j < p.objects.size() && line.find(" - ") == std::string::npos) line += " - object";
      out += "    " + line + "\n";
      i = j;
    }
    out += "  )\n";
  }
  out += "  (:init\n";
  for (const Atom& a : p.initial_atoms) out += "    " + terms(a.predicate, a.arguments) + "\n";
  for (const FluentValue& v : p.initial_values) {
    out += "    (= " + terms(v.fluent.function, v.fluent.arguments) + " " + v.value.canonical() + ")\n";
  }
  out += "  )\n";
  out += "  (:goal " + condition_block(p.goal, 2, true) + ")\n";
  if (p.metric) {
    out += std::string("  (:metric ") + (p.metric->minimize ? "minimize " : "maximize ") +
           to_pddl(p.metric->expression) + ")\n";
  }
  return out + ")\n";
}

}  // namespace auvplan::model
