#include "model/requirements.hpp"

#include <algorithm>
#include <array>

namespace auvplan::model {

namespace {

constexpr std::array<std::string_view, 13> kSupported = {":strips",
                                                         ":typing",
                                                         ":negative-preconditions",
                                                         ":disjunctive-preconditions",
                                                         ":equality",
                                                         ":existential-preconditions",
                                                         ":universal-preconditions",
                                                         ":quantified-preconditions",
                                                         ":conditional-effects",
                                                         ":adl",
                                                         ":fluents",
                                                         ":numeric-fluents",
                                                         ":action-costs"};

// What a domain (and problem) uses; filled by walking every formula.
struct Usage {
  bool typing = false;
  bool negative = false;
  bool disjunctive = false;
  bool equality = false;
  bool existential = false;
  bool universal = false;
  bool conditional = false;

  void typed(const std::vector<TypedName>& names) {
    for (const TypedName& n : names) {
      if (n.types != std::vector<std::string>{"object"}) typing = true;
    }
  }

  void condition(const Condition& c) {
    using K = Condition::Kind;
    switch (c.kind) {
      case K::TermEqual:
        equality = true;
        break;
      case K::Not:
        if (!c.children.empty() && c.children.front().kind == K::Atom) {
          negative = true;
        } else if (!c.children.empty() && c.children.front().kind == K::TermEqual) {
          negative = true;  // (not (= ?a ?b)) is a negative literal of an equality atom
        } else {
          disjunctive = true;  // negation of a compound or numeric formula
        }
        break;
      case K::Or:
      case K::Imply:
        disjunctive = true;
        break;
      case K::Exists:
        existential = true;
        break;
      case K::Forall:
        universal = true;
        break;
      default:
        break;
    }
    if (c.kind == K::Exists || c.kind == K::Forall) typed(c.variables);
    for (const Condition& child : c.children) condition(child);
  }

  void effect(const Effect& e) {
    if (e.kind == Effect::Kind::When) {
      conditional = true;
      condition(e.condition);
    } else if (e.kind == Effect::Kind::Forall) {
      conditional = true;
      typed(e.variables);
    }
    for (const Effect& child : e.children) effect(child);
  }

  void domain(const Domain& d) {
    typing = typing || !d.types.empty();
    typed(d.constants);
    for (const auto& p : d.predicates) typed(p.parameters);
    for (const auto& f : d.functions) typed(f.parameters);
    for (const Action& a : d.actions) {
      typed(a.parameters);
      condition(a.precondition);
      for (const Effect& e : a.effects) effect(e);
    }
  }

  void problem(const Problem& p) {
    typed(p.objects);
    condition(p.goal);
  }
};

}  // namespace

std::vector<std::string> used_requirements(const Domain& domain, const Problem* problem) {
  Usage u;
  u.domain(domain);
  if (problem != nullptr) u.problem(*problem);
  std::vector<std::string> r{":strips"};
  if (u.typing) r.emplace_back(":typing");
  if (u.negative) r.emplace_back(":negative-preconditions");
  if (u.disjunctive) r.emplace_back(":disjunctive-preconditions");
  if (u.equality) r.emplace_back(":equality");
  if (u.existential) r.emplace_back(":existential-preconditions");
  if (u.universal) r.emplace_back(":universal-preconditions");
  if (u.conditional) r.emplace_back(":conditional-effects");
  if (!domain.functions.empty()) {
    const bool only_cost = std::all_of(domain.functions.begin(), domain.functions.end(), [](const FunctionDecl& f) {
      return f.name == "total-cost" && f.parameters.empty();
    });
    r.emplace_back(only_cost ? ":action-costs" : ":fluents");
  }
  return r;
}

bool is_supported_requirement(std::string_view requirement) {
  return std::find(kSupported.begin(), kSupported.end(), requirement) != kSupported.end();
}

}  // namespace auvplan::model
