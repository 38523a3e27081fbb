#include "verify/optimality_certificate_check.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include "model/error.hpp"
#include "model/grounding.hpp"
#include "verify/certificate_costs.hpp"
#include "verify/certificate_dominance.hpp"
#include "verify/compact_state.hpp"
#include "verify/evaluator.hpp"
#include "verify/state_hash.hpp"
#include "verify/validator.hpp"

namespace auvplan::verify {

namespace {

using Kind = CertificateVerdict::Kind;

struct Candidate {
  const model::Action* action = nullptr;
  Binding binding;
  std::string text;  // "(survey wp0 wp1)"
};

// Thrown on the first failing item, caught in check_optimality_certificate().
struct Rejection {
  long long state;
  std::string action;
  std::string condition;
  std::string detail;
};

bool close(double claimed, const Rational& exact) {
  const double e = exact.to_double();
  return std::abs(claimed - e) <= 1e-6 * std::max(1.0, std::abs(e));
}

Rational parse_bound(const std::string& text) {
  const auto slash = text.find('/');
  if (slash != std::string::npos) return Rational::fraction(text.substr(0, slash), text.substr(slash + 1));
  return Rational(model::Number::parse(text));
}

// Binds a step's arguments as the validator does (arity and types checked); nullopt when it names no valid ground
// action.
std::optional<Candidate> bind(const Evaluator& ev, const model::Domain& domain, const PlanStep& step) {
  const model::Action* action = domain.find_action(step.action);
  if (action == nullptr) return std::nullopt;
  std::optional<Binding> binding = bind_step(ev, *action, step);
  if (!binding) return std::nullopt;
  return Candidate{action, std::move(*binding), step.to_string()};
}

bool is_goal(const Evaluator& ev, const model::Problem& problem, const State& s) {
  try {
    return ev.holds(problem.goal, {}, s);
  } catch (const EvaluationError&) {
    return false;  // the validator fails such a plan
  }
}

class Checker {
 public:
  Checker(const model::Domain& domain, const model::Problem& problem, const OptimalityCertificate& certificate,
          const CertificateCosts& costs, CertificateVerdict& verdict)
      : domain_(domain),
        problem_(problem),
        cert_(certificate),
        costs_(costs),
        dominance_(analyse_certificate_dominance(domain, problem, costs)),
        ev_(domain, problem),
        v_(verdict) {
    v_.dominance = dominance_.describe();
  }

  void run() {
    if (cert_.domain != domain_.name || cert_.problem != problem_.name)
      throw Rejection{-1, "", "task",
                      "the certificate is for domain '" + cert_.domain + "', problem '" + cert_.problem + "', not '" +
                          domain_.name + "', '" + problem_.name + "'"};
    if (cert_.states.empty()) throw Rejection{-1, "", "initial state", "the certificate lists no state"};
    candidates();
    replay_states();
    const bool unsolvable = cert_.claim == OptimalityCertificate::Claim::Unsolvable;
    std::optional<Rational> bound_g;  // nullopt: +infinity
    if (!unsolvable) {
      Rational b;
      try {
        b = parse_bound(cert_.bound);
      } catch (const std::exception&) {
        throw Rejection{-1, "", "claim", "malformed bound '" + cert_.bound + "'"};
      }
      const Rational claimed_min = costs_.unit || costs_.minimize ? b : -b;
      bound_g = claimed_min - m0_;
    }
    auto below = [&](const Rational& g) { return !bound_g || g < *bound_g; };
    auto bound_text = [&] { return bound_g ? bound_g->to_string() : std::string("infinity (unsolvable)"); };
    if (!cert_.states[0].expanded && below(Rational(0)))
      throw Rejection{0, "", "initial state in C",
                      "the initial state is not expanded and the bound " + bound_text() + " exceeds 0"};
    for (std::size_t i = 0; i < cert_.states.size(); ++i) {
      if (!cert_.states[i].expanded) continue;
      ++v_.expanded;
      const State s = interner_.expand(states_[i]);
      const Rational& g = g_[i];
      const auto id = static_cast<long long>(i);
      if (below(g) && is_goal(ev_, problem_, s))
        throw Rejection{id, "", "goal state below the bound",
                        "a goal state with g = " + g.to_string() + " < bound " + bound_text()};
      const Rational& m = metric_[i];
      for (const Candidate* candidate : applicable_candidates(s)) {
        const Candidate& a = *candidate;
        std::optional<State> next = successor(ev_, *a.action, a.binding, s);
        if (!next) continue;
        ++v_.successors;
        Rational cost = costs_.unit ? Rational(1) : metric(*next, id, a.text) - m;
        if (cost.sign() < 0) throw Rejection{id, a.text, "step cost >= 0", "the step costs " + cost.to_string()};
        Rational ng = g + cost;
        const CompactState compact = interner_.compact(*next);
        const std::optional<std::size_t> match = find_expanded(compact);
        if (match && g_[*match] <= ng) continue;
        if (!below(ng)) continue;
        if (dominated(compact, ng)) continue;
        throw Rejection{
            id, a.text,
            !match ? "successor in C (or dominated by a state of C) with g <= g + cost, "
                     "or g + cost >= bound"
                   : "successor's g <= g + cost, or g + cost >= bound",
            (!match ? std::string("the successor is no expanded state of the certificate, "
                                  "nor dominated by one with g <= g + cost")
                    : "the successor is state " + std::to_string(*match) + " with g = " + g_[*match].to_string()) +
                "; g + cost = " + g.to_string() + " + " + cost.to_string() + " = " + ng.to_string() + " < bound " +
                bound_text()};
      }
    }
  }

 private:
  Rational metric(const State& s, long long id, const std::string& action) const {
    try {
      return min_form_metric(costs_, ev_, problem_, s);
    } catch (const EvaluationError& e) {
      throw Rejection{id, action, "metric defined", e.what()};
    }
  }

  // Per fluent id: 0 cost function (no part of the search state), 1 Equal, 2 Less, 3 More.
  int role(std::uint32_t fluent) {
    while (roles_.size() <= fluent) {
      const std::string& name = interner_.fluent(static_cast<std::uint32_t>(roles_.size())).name;
      const auto it = dominance_.directions.find(name);
      roles_.push_back(costs_.cost_functions.contains(name)     ? 0
                       : it == dominance_.directions.end()      ? 1
                       : it->second == DominanceDirection::Less ? 2
                       : it->second == DominanceDirection::More ? 3
                                                                : 1);
    }
    return roles_[fluent];
  }

  // Calls same(role, a's value, b's value) for the fluents of a and b that are no cost functions; false when they
  // are not the same fluents, or when `same` says so.
  template <typename Same>
  bool pairwise(const CompactState& a, const CompactState& b, Same same) {
    std::size_t i = 0, j = 0;
    for (;;) {
      while (i < a.fluents.size() && role(a.fluents[i]) == 0) ++i;
      while (j < b.fluents.size() && role(b.fluents[j]) == 0) ++j;
      if (i == a.fluents.size() || j == b.fluents.size()) return i == a.fluents.size() && j == b.fluents.size();
      if (a.fluents[i] != b.fluents[j] || !same(role(a.fluents[i]), a.values[i], b.values[j])) return false;
      ++i;
      ++j;
    }
  }

  // Hash of the search state (cost functions left out); with `group`, of what dominance needs equal.
  std::uint64_t hash(const CompactState& c, bool group) {
    std::uint64_t h = 0;
    for (std::uint32_t a : c.atoms) h = hash_combine(h, a);
    for (std::size_t k = 0; k < c.fluents.size(); ++k) {
      const int r = role(c.fluents[k]);
      if (r == 0) continue;
      h = hash_combine(h, c.fluents[k]);
      h = hash_combine(h, !c.values[k] ? 1 : (group && r != 1) ? 2 : rational_hash(*c.values[k]));
    }
    return h;
  }

  // Some expanded state dominates `s` (certificate_dominance.hpp) with g <= `g`.
  bool dominated(const CompactState& s, const Rational& g) {
    if (!dominance_.ordered()) return false;
    const auto it = groups_.find(hash(s, true));
    if (it == groups_.end()) return false;
    for (std::size_t t : it->second) {
      ++v_.dominance_comparisons;
      if (!(g_[t] <= g) || states_[t].atoms != s.atoms) continue;
      const bool dominates = pairwise(states_[t], s, [](int r, const auto& a, const auto& b) {
        if (a.has_value() != b.has_value()) return false;
        if (!a) return true;
        return r == 1 ? *a == *b : r == 2 ? *a <= *b : *a >= *b;
      });
      if (dominates) return true;
    }
    return false;
  }

  // The expanded state equal to `s` (cost functions left out) with the least g.
  std::optional<std::size_t> find_expanded(const CompactState& s) {
    const auto it = expanded_.find(hash(s, false));
    if (it == expanded_.end()) return std::nullopt;
    std::optional<std::size_t> best;
    for (std::size_t t : it->second) {
      if (states_[t].atoms != s.atoms) continue;
      if (!pairwise(states_[t], s, [](int, const auto& a, const auto& b) { return a == b; })) continue;
      if (!best || g_[t] < g_[*best]) best = t;
    }
    return best;
  }

  // Every ground action the model's grounder instantiates (relaxed reachability off), once per schema and arguments.
  void candidates() {
    model::GroundingOptions o;
    o.relaxed_reachability = false;
    const model::GroundTask task = model::ground(domain_, problem_, o);
    std::set<std::string> seen;
    for (const auto& a : task.actions) {
      if (a.auxiliary) continue;
      PlanStep step;
      step.action = a.schema;
      step.arguments = a.arguments;
      if (!seen.insert(step.to_string()).second) continue;
      if (auto c = bind(ev_, domain_, step)) candidates_.push_back(std::move(*c));
    }
    v_.candidate_actions = candidates_.size();
    index_candidates();
  }

  // Each candidate under one dynamic atom its precondition requires (a top-level positive conjunct): a state offers
  // only the candidates of its true atoms, and those requiring none. Candidates requiring a static atom that is false
  // are never applicable.
  void index_candidates() {
    std::set<std::string> changed;
    auto collect = [&](const model::Effect& e, auto& self) -> void {
      if (e.kind == model::Effect::Kind::Add || e.kind == model::Effect::Kind::Delete) changed.insert(e.atom.predicate);
      for (const auto& child : e.children) self(child, self);
    };
    for (const auto& action : domain_.actions)
      for (const auto& e : action.effects) collect(e, collect);
    const State initial = initial_state(domain_, problem_);
    for (std::size_t k = 0; k < candidates_.size(); ++k) {
      const Candidate& c = candidates_[k];
      std::vector<const model::Condition*> conjuncts;
      if (c.action->precondition.kind == model::Condition::Kind::And) {
        for (const auto& child : c.action->precondition.children) conjuncts.push_back(&child);
      } else {
        conjuncts.push_back(&c.action->precondition);
      }
      bool indexed = false, never = false;
      for (const model::Condition* conjunct : conjuncts) {
        if (conjunct->kind != model::Condition::Kind::Atom) continue;
        const GroundName atom = ev_.ground(conjunct->atom, c.binding);
        if (!changed.contains(atom.name)) {
          never = !initial.holds(atom);  // static: as in the initial state
          if (never) break;
          continue;
        }
        by_atom_[atom].push_back(k);
        indexed = true;
        break;
      }
      if (!indexed && !never) unindexed_.push_back(k);
    }
  }

  std::vector<const Candidate*> applicable_candidates(const State& s) const {
    std::vector<const Candidate*> out;
    for (std::size_t k : unindexed_) out.push_back(&candidates_[k]);
    for (const auto& atom : s.atoms) {
      const auto it = by_atom_.find(atom);
      if (it == by_atom_.end()) continue;
      for (std::size_t k : it->second) out.push_back(&candidates_[k]);
    }
    return out;
  }

  // Recomputes every listed state from its parent with the validator's step; cross-checks the listed g and values.
  void replay_states() {
    const State initial = initial_state(domain_, problem_);
    interner_ = StateInterner(initial.statics);
    m0_ = metric(initial, 0, "");
    for (std::size_t i = 0; i < cert_.states.size(); ++i) {
      const CertificateState& cs = cert_.states[i];
      const auto id = static_cast<long long>(i);
      State current;
      if (cs.parent < 0) {
        if (i != 0) throw Rejection{id, "", "one initial state", "only state 0 may have no parent"};
        current = initial;
        g_.emplace_back(0);
        metric_.push_back(m0_);
      } else {
        if (i == 0) throw Rejection{0, "", "initial state", "state 0 must be the initial state (parent '-')"};
        const auto p = static_cast<std::size_t>(cs.parent);
        const std::optional<Candidate> a = bind(ev_, domain_, *cs.action);
        if (!a) throw Rejection{id, cs.action->to_string(), "known action", "no such ground action in the domain"};
        const State parent = interner_.expand(states_[p]);
        std::optional<State> next = successor(ev_, *a->action, a->binding, parent);
        if (!next)
          throw Rejection{id, a->text, "applicable in the parent",
                          "the action is not applicable in state " + std::to_string(p)};
        metric_.push_back(costs_.unit ? Rational(0) : metric(*next, id, a->text));
        const Rational cost = costs_.unit ? Rational(1) : metric_.back() - metric_[p];
        g_.push_back(g_[p] + cost);
        current = std::move(*next);
      }
      // One-sided: a parent reached more cheaply after its expansion gives its children an exact g below the
      // listed one, which only helps the proof; an exact g above the listed one means the search and the validator
      // disagree on the costs.
      if (!(g_[i].to_double() <= cs.g + 1e-6 * std::max(1.0, std::abs(cs.g))))
        throw Rejection{id, "", "listed g",
                        "the certificate says g = " + std::to_string(cs.g) + ", the exact cost of its path is " +
                            g_[i].to_string()};
      if (cs.values.size() != cert_.value_names.size())
        throw Rejection{id, "", "listed values", "wrong number of values"};
      for (std::size_t k = 0; k < cs.values.size(); ++k) {
        const std::optional<Rational> exact = current.value(cert_.value_names[k]);
        const bool same = exact ? cs.values[k] && close(*cs.values[k], *exact) : !cs.values[k];
        if (!same)
          throw Rejection{id, "", "listed values",
                          cert_.value_names[k].to_string() + " is listed as " +
                              (cs.values[k] ? std::to_string(*cs.values[k]) : std::string("undefined")) + ", exactly " +
                              (exact ? exact->to_string() : std::string("undefined"))};
      }
      states_.push_back(interner_.compact(current));
      if (cs.expanded) {
        expanded_[hash(states_[i], false)].push_back(i);
        if (dominance_.ordered()) groups_[hash(states_[i], true)].push_back(i);
      }
    }
    v_.states = cert_.states.size();
  }

  const model::Domain& domain_;
  const model::Problem& problem_;
  const OptimalityCertificate& cert_;
  const CertificateCosts& costs_;
  const CertificateDominance dominance_;
  const Evaluator ev_;
  CertificateVerdict& v_;
  std::vector<Candidate> candidates_;
  std::map<GroundName, std::vector<std::size_t>> by_atom_;
  std::vector<std::size_t> unindexed_;
  StateInterner interner_{nullptr};
  std::vector<CompactState> states_;
  std::vector<int> roles_;
  std::vector<Rational> g_;
  std::vector<Rational> metric_;  // per listed state, its metric in minimisation form (0 for unit costs)
  Rational m0_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> expanded_;  // by state_hash
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> groups_;    // by dominance_group_hash
};

}  // namespace

std::string CertificateVerdict::summary() const {
  switch (kind) {
    case Kind::Certified: {
      std::string readable = bound;  // "254299/150 (~1695.33)" for a fraction
      try {
        readable = parse_bound(bound).to_string();
      } catch (const std::exception&) {
      }
      return "certified: " +
             (claim == "unsolvable" ? std::string("no plan exists")
                                    : "every plan has metric " + readable + " or worse") +
             " (" + std::to_string(states) + " states, " + std::to_string(expanded) + " expanded, " +
             std::to_string(successors) + " successors checked; dominance: " + dominance + ")";
    }
    case Kind::Unsupported:
      return "unsupported: " + reason;
    case Kind::Rejected:
      break;
  }
  std::string s = "rejected: ";
  if (state >= 0) {
    s += "state " + std::to_string(state);
    if (line > 0) s += " (line " + std::to_string(line) + ")";
    if (!action.empty()) s += ", action " + action;
    s += ": ";
  }
  return s + condition + ": " + detail;
}

CertificateVerdict check_optimality_certificate(const model::Domain& domain, const model::Problem& problem,
                                                const OptimalityCertificate& certificate) {
  const auto start = std::chrono::steady_clock::now();
  CertificateVerdict v;
  v.claim = certificate.claim == OptimalityCertificate::Claim::Optimal ? "optimal" : "unsolvable";
  if (certificate.claim == OptimalityCertificate::Claim::Optimal) v.bound = certificate.bound;
  const CertificateCosts costs = analyse_certificate_costs(domain, problem);
  if (!costs.supported) {
    v.kind = Kind::Unsupported;
    v.reason = costs.reason;
  } else {
    try {
      Checker(domain, problem, certificate, costs, v).run();
      v.kind = Kind::Certified;
    } catch (const Rejection& r) {
      v.kind = Kind::Rejected;
      v.state = r.state;
      if (r.state >= 0 && static_cast<std::size_t>(r.state) < certificate.states.size())
        v.line = certificate.states[static_cast<std::size_t>(r.state)].line;
      v.action = r.action;
      v.condition = r.condition;
      v.detail = r.detail;
    } catch (const model::InputError& e) {
      v.kind = Kind::Unsupported;
      v.reason = std::string("grounding for the candidate actions failed: ") + e.what();
    }
  }
  v.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return v;
}

}  // namespace auvplan::verify
