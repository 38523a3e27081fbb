#include "verify/optimality_certificate_check.hpp"

#include <bit>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "model/error.hpp"
#include "model/grounding.hpp"
#include "verify/approx_order.hpp"
#include "verify/certificate_costs.hpp"
#include "verify/certificate_dominance.hpp"
#include "verify/certificate_goal_bound.hpp"
#include "verify/certificate_step.hpp"
#include "verify/compact_state.hpp"
#include "verify/evaluator.hpp"
#include "verify/hash_index.hpp"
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

// The checker's compiled step and the validator disagree on a listed state: the checker cannot decide.
struct Disagreement {
  std::string reason;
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
          const CertificateCosts& costs, CertificateVerdict& verdict, const CertificateCheckOptions& options)
      : domain_(domain),
        problem_(problem),
        cert_(certificate),
        costs_(costs),
        dominance_(analyse_certificate_dominance(domain, problem, costs)),
        ev_(domain, problem),
        v_(verdict),
        options_(options) {
    v_.dominance = dominance_.describe();
  }

  void run() {
    if (cert_.domain != domain_.name || cert_.problem != problem_.name)
      throw Rejection{-1, "", "task",
                      "the certificate is for domain '" + cert_.domain + "', problem '" + cert_.problem + "', not '" +
                          domain_.name + "', '" + problem_.name + "'"};
    if (cert_.states.empty()) throw Rejection{-1, "", "initial state", "the certificate lists no state"};
    if (cert_.states.size() >= 0xffffffffULL)
      throw Rejection{-1, "", "size", "more states than the checker numbers (2^32 - 1)"};
    initial_ = initial_state(domain_, problem_);
    interner_ = StateInterner(initial_.statics);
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
    // The claim "bound": a frontier step (a successor neither in C nor dominated by a state of C) is justified by
    // g + cost + h(successor) >= bound, h the admissible goal bound (certificate_goal_bound.hpp); the least such sum
    // over the frontier (and the g of goal states in C, and h of the initial state when it is not in C) is the bound
    // the certificate establishes (derived_bound), >= the claimed one.
    const bool bound_claim = cert_.claim == OptimalityCertificate::Claim::Bound;
    std::optional<Rational> derived;  // nullopt: +infinity
    auto lower = [&](const Rational& x) {
      if (!derived || x < *derived) derived = x;
    };
    if (bound_claim && !cert_.states[0].expanded) lower(goal_h(states_[0]));
    auto bound_text = [&] { return bound_g ? bound_g->to_string() : std::string("infinity (unsolvable)"); };
    if (!cert_.states[0].expanded && below(Rational(0)))
      throw Rejection{0, "", "initial state in C",
                      "the initial state is not expanded and the bound " + bound_text() + " exceeds 0"};
    CompactState compact;
    for (std::size_t i = 0; i < cert_.states.size(); ++i) {
      if (!cert_.states[i].expanded) continue;
      ++v_.expanded;
      std::optional<State> full;  // the validator's form of state i, built only for a fallback
      auto s = [&]() -> const State& {
        if (!full) full = interner_.expand(states_[i]);
        return *full;
      };
      const Rational& g = g_[i];
      const auto id = static_cast<long long>(i);
      view_.load(states_[i], interner_.atom_count(), interner_.fluent_count());
      int goal = steps_->goal(view_);
      if (goal < 0) goal = is_goal(ev_, problem_, s()) ? 1 : 0;
      if (below(g) && goal == 1)
        throw Rejection{id, "", "goal state below the bound",
                        "a goal state with g = " + g.to_string() + " < bound " + bound_text()};
      if (bound_claim && goal == 1) lower(g);
      if (!bound_claim && !below(g)) {
        // g >= c: every successor has g + cost >= c (costs are >= 0 in every reachable state, by the sign analysis
        // of certificate_costs.hpp), so condition 2 holds for each without computing it.
        ++v_.beyond_bound;
        view_.unload();
        continue;
      }
      applicable_candidates(states_[i], offered_);
      for (std::size_t c = child_begin_[i]; c < child_begin_[i + 1]; ++c)
        edge_[children_[c].candidate] = children_[c].state + 1;
      for (const std::size_t k : offered_) {
        const Candidate& a = candidates_[k];
        if (const std::uint32_t edge = edge_[k]; edge != 0) {
          // The successor is the listed state the replay computed from this one by this action: in C, with
          // g = g + cost exactly. Only the cost's sign is left to check.
          ++v_.successors;
          ++v_.tree_edges;
          // The cost M(child) - M(s) = g(child) - g(s) (a listed state's g is its metric less the initial one).
          if (!costs_.unit && g_[edge - 1] < g)
            throw Rejection{id, a.text, "step cost >= 0", "the step costs " + (g_[edge - 1] - g).to_string()};
          continue;
        }
        if (!requirements_hold(k)) continue;  // not applicable
        const StepOutcome outcome = steps_->apply(k, view_, compact);
        if (outcome == StepOutcome::NotApplicable) continue;
        // The two lookups' slots are fetched while the metric is computed (they are cache misses at this scale).
        std::uint64_t exact_hash = 0, group_hash = 0;
        if (outcome == StepOutcome::Applied) {
          hashes(compact.ref(), exact_hash, group_hash);
          expanded_.prefetch(exact_hash);
          if (dominance_.ordered()) groups_.prefetch(group_hash);
        }
        std::optional<Rational> next_metric;
        if (outcome == StepOutcome::Applied && !costs_.unit) next_metric = compiled_metric(compact);
        if (outcome == StepOutcome::Fallback || (!costs_.unit && !next_metric)) {
          ++v_.fallbacks;
          std::optional<State> next = successor(ev_, *a.action, a.binding, s());
          if (!next) continue;
          if (!costs_.unit) next_metric = metric(*next, id, a.text);
          compact = interner_.compact(*next);
          hashes(compact.ref(), exact_hash, group_hash);
          view_.unload();  // the interner may have grown
          view_.load(states_[i], interner_.atom_count(), interner_.fluent_count());
        }
        ++v_.successors;
        // The cost is M(s') - M(s); a listed state's g is its metric less the initial one (the costs telescope
        // along its path: replay_states), so g + cost = M(s') - M(s0), one subtraction, and the cost is < 0 exactly
        // when g + cost < g.
        Rational ng = costs_.unit ? g + Rational(1) : *next_metric - m0_;
        if (!costs_.unit && ng < g)
          throw Rejection{id, a.text, "step cost >= 0", "the step costs " + (ng - g).to_string()};
        // g + cost >= c justifies the step whatever the successor is (for the claim "bound", h may lower the
        // derived bound: below).
        if (!bound_claim && !below(ng)) continue;
        const std::optional<std::size_t> match = find_expanded(compact.ref(), exact_hash);
        const double ng_approx = ng.to_double();
        if (match && exact_less_equal(g_[*match], g_approx_[*match], ng, ng_approx)) continue;
        if (bound_claim) {
          Rational total = ng + goal_h(compact.ref());
          if (derived && total >= *derived) continue;  // lowers nothing, justified or not
          if (dominated(compact.ref(), group_hash, ng, ng_approx)) continue;
          if (!below(total)) {
            lower(total);
            continue;
          }
          ng = std::move(total);  // rejected below, with h included
        }
        if (!below(ng)) continue;
        if (dominated(compact.ref(), group_hash, ng, ng_approx)) continue;
        throw Rejection{
            id, a.text,
            !match ? "successor in C (or dominated by a state of C) with g <= g + cost, "
                     "or g + cost >= bound"
                   : "successor's g <= g + cost, or g + cost >= bound",
            (!match ? std::string("the successor is no expanded state of the certificate, "
                                  "nor dominated by one with g <= g + cost")
                    : "the successor is state " + std::to_string(*match) + " with g = " + g_[*match].to_string()) +
                "; g + cost = " + g.to_string() + " + " + (costs_.unit ? Rational(1) : ng - g).to_string() + " = " +
                ng.to_string() + " < bound " + bound_text()};
      }
      for (std::size_t c = child_begin_[i]; c < child_begin_[i + 1]; ++c) edge_[children_[c].candidate] = 0;
      view_.unload();
    }
    if (bound_claim) {
      // No frontier and no goal state: no plan at all; the claimed bound is what is stated.
      const Rational d = derived ? *derived : *bound_g;
      const Rational metric_min = d + m0_;
      const Rational b = costs_.unit || costs_.minimize ? metric_min : -metric_min;
      v_.derived_bound = b.exact_string();
      v_.derived_bound_value = b.to_double();
      v_.goal_bound = goal_bound_ ? goal_bound_->describe() : "none";
    }
  }

  // h of a state for the claim "bound" (0 without a goal bound).
  Rational goal_h(const CompactStateRef& s) {
    if (!goal_bound_ || !goal_bound_->enabled()) return Rational(0);
    goal_values_.clear();
    for (const std::uint32_t f : goal_fluents_) {
      const auto it = std::lower_bound(s.fluents.begin(), s.fluents.end(), f);
      goal_values_.push_back(it != s.fluents.end() && *it == f
                                 ? s.values[static_cast<std::size_t>(it - s.fluents.begin())]
                                 : std::nullopt);
    }
    goal_holds_.clear();
    for (const std::uint32_t a : goal_atoms_)
      goal_holds_.push_back(std::binary_search(s.atoms.begin(), s.atoms.end(), a));
    return (*goal_bound_)(goal_values_, goal_holds_);
  }

  // Per listed state, its expanded children reached by a candidate action (their successors need no recomputing).
  void index_children() {
    const std::size_t n = cert_.states.size();
    child_begin_.assign(n + 1, 0);
    auto edge_candidate = [&](std::size_t j) -> std::int64_t {
      const CertificateState& cs = cert_.states[j];
      if (cs.parent < 0 || !cs.expanded) return -1;
      return action_candidates_[static_cast<std::size_t>(cs.action)];
    };
    for (std::size_t j = 1; j < n; ++j)
      if (edge_candidate(j) >= 0) ++child_begin_[static_cast<std::size_t>(cert_.states[j].parent) + 1];
    for (std::size_t i = 0; i < n; ++i) child_begin_[i + 1] += child_begin_[i];
    children_.resize(child_begin_[n]);
    std::vector<std::uint32_t> next(child_begin_.begin(), child_begin_.end() - 1);
    for (std::size_t j = 1; j < n; ++j) {
      const std::int64_t c = edge_candidate(j);
      if (c < 0) continue;
      children_[next[static_cast<std::size_t>(cert_.states[j].parent)]++] =
          Child{static_cast<std::uint32_t>(c), static_cast<std::uint32_t>(j)};
    }
    edge_.assign(candidates_.size(), 0);
  }

 private:
  Rational metric(const State& s, long long id, const std::string& action) const {
    try {
      return min_form_metric(costs_, ev_, problem_, s);
    } catch (const EvaluationError& e) {
      throw Rejection{id, action, "metric defined", e.what()};
    }
  }

  // The metric in minimisation form of a compiled successor; nullopt where the validator must decide.
  std::optional<Rational> compiled_metric(const CompactState& next) {
    bool handled = false;
    if (std::optional<Rational> v = steps_->metric_direct(next.ref(), handled); handled) {
      if (v && !costs_.minimize) v = -*v;
      return v;
    }
    next_view_.load(next.ref(), interner_.atom_count(), interner_.fluent_count(), false);
    std::optional<Rational> v = steps_->metric(next_view_);
    next_view_.unload();
    if (v && !costs_.minimize) v = -*v;
    return v;
  }

  // Per fluent id: 0 cost function (no part of the search state), 1 Equal, 2 Less, 3 More.
  int role(std::uint32_t fluent) { return fluent < roles_.size() ? roles_[fluent] : new_role(fluent); }
  int new_role(std::uint32_t fluent) {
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
  bool pairwise(const CompactStateRef& a, const CompactStateRef& b, Same same) {
    std::size_t i = 0, j = 0;
    for (;;) {
      while (i < a.fluents.size() && role(a.fluents[i]) == 0) ++i;
      while (j < b.fluents.size() && role(b.fluents[j]) == 0) ++j;
      if (i == a.fluents.size() || j == b.fluents.size()) return i == a.fluents.size() && j == b.fluents.size();
      if (a.fluents[i] != b.fluents[j] || !same(role(a.fluents[i]), a.values[i], a.approx[i], b.values[j], b.approx[j]))
        return false;
      ++i;
      ++j;
    }
  }

  // In one pass, the hash of the search state (cost functions left out) and, in `group`, of what dominance needs
  // equal (the same as before session 8's single pass: the ordered functions' values read as 2).
  void hashes(const CompactStateRef& c, std::uint64_t& exact, std::uint64_t& group) {
    // The atoms two at a time (ids are 32 bits): half the combining steps.
    std::uint64_t h = 0;
    std::size_t n = 0;
    for (; n + 1 < c.atoms.size(); n += 2) h = hash_combine(h, std::uint64_t{c.atoms[n]} << 32 | c.atoms[n + 1]);
    if (n < c.atoms.size()) h = hash_combine(h, c.atoms[n]);
    std::uint64_t g = h;
    for (std::size_t k = 0; k < c.fluents.size(); ++k) {
      const int r = role(c.fluents[k]);
      if (r == 0) continue;
      // Equal rationals have equal doubles (the same bits: one canonical form, one correctly rounded double).
      // The fluent's id is mixed into its value: one combining step per fluent and hash.
      const std::uint64_t v = !c.values[k] ? 1 : std::bit_cast<std::uint64_t>(c.approx[k]);
      const std::uint64_t id = (std::uint64_t{c.fluents[k]} + 1) * 0x9e3779b97f4a7c15ULL;
      h = hash_combine(h, id ^ v);
      g = hash_combine(g, id ^ (!c.values[k] ? 1 : r != 1 ? 2 : v));
    }
    exact = h;
    group = g;
  }

  // Some expanded state dominates `s` (certificate_dominance.hpp) with g <= `g`.
  // `group_hash`: hash(s, true).
  bool dominated(const CompactStateRef& s, std::uint64_t group_hash, const Rational& g, double g_approx) {
    if (!dominance_.ordered()) return false;
    const std::span<const std::uint32_t> members = groups_.find(group_hash);
    if (members.empty()) return false;
    dominance_key(s, g_approx, key_);
    const double* keys = group_keys_.data() + (members.data() - groups_.values().data()) * key_stride_;
    // The members are in descending order of g's doubles. The search ends at `first` with beyond_from true for
    // member first - 1 (when first > 0: `first` only moves past a member where it holds); every member before it has a
    // double >= that one's, so its exact g exceeds g too (approx_order.hpp), and none can dominate with g(t) <= g.
    std::size_t first = 0, hi = members.size();
    while (first < hi) {
      const std::size_t mid = first + (hi - first) / 2;
      if (beyond_from(keys[mid * key_stride_], g_approx))
        first = mid + 1;
      else
        hi = mid;
    }
    for (std::size_t m = first; m < members.size(); ++m) {
      const std::size_t t = members[m];
      ++v_.dominance_comparisons;
      if (!may_dominate(keys + m * key_stride_)) continue;
      if (!exact_less_equal(g_[t], g_approx_[t], g, g_approx) || !std::ranges::equal(states_[t].atoms, s.atoms))
        continue;
      const bool dominates = pairwise(states_[t], s, [](int r, const auto& a, double da, const auto& b, double db) {
        if (a.has_value() != b.has_value()) return false;
        if (!a) return true;
        return r == 1   ? exact_equal(*a, da, *b, db)
               : r == 2 ? exact_less_equal(*a, da, *b, db)
                        : exact_less_equal(*b, db, *a, da);
      });
      if (dominates) return true;
    }
    return false;
  }

  // What the doubles say of dominance, in one row per state: g, then each ordered value (negated for More), so that
  // t can dominate s only if no entry of t's row is definitely greater than s's (approx_order.hpp). States of one
  // group have the same fluents, so their rows line up; rows are padded with NaN, which decides nothing.
  std::size_t ordered_count(const CompactStateRef& s) {
    std::size_t n = 0;
    for (const std::uint32_t f : s.fluents) n += role(f) >= 2 ? 1 : 0;
    return n;
  }
  void dominance_key(const CompactStateRef& s, double g_approx, std::vector<double>& out) {
    out.assign(key_stride_, std::nan(""));
    out[0] = g_approx;
    std::size_t k = 1;
    for (std::size_t i = 0; i < s.fluents.size() && k < key_stride_; ++i) {
      const int r = role(s.fluents[i]);
      if (r >= 2) out[k++] = r == 2 ? s.approx[i] : -s.approx[i];
    }
  }
  bool may_dominate(const double* t_row) const {
    for (std::size_t k = 0; k < key_stride_; ++k)
      if (approx_order(t_row[k], key_[k]) > 0) return false;
    return true;
  }
  // The rows of the group index's members, in its order: a group's rows are adjacent.
  void build_group_keys() {
    key_stride_ = 1;
    for (const std::uint32_t t : groups_.values()) key_stride_ = std::max(key_stride_, 1 + ordered_count(states_[t]));
    group_keys_.resize(groups_.values().size() * key_stride_);
    std::vector<double> row;
    for (std::size_t p = 0; p < groups_.values().size(); ++p) {
      const std::uint32_t t = groups_.values()[p];
      dominance_key(states_[t], g_approx_[t], row);
      std::copy(row.begin(), row.end(), group_keys_.begin() + static_cast<std::ptrdiff_t>(p * key_stride_));
    }
  }

  // The expanded state equal to `s` (cost functions left out) with the least g.
  // `exact_hash`: hash(s, false).
  std::optional<std::size_t> find_expanded(const CompactStateRef& s, std::uint64_t exact_hash) {
    std::optional<std::size_t> best;
    for (const std::size_t t : expanded_.find(exact_hash)) {
      if (!std::ranges::equal(states_[t].atoms, s.atoms)) continue;
      const bool same = pairwise(states_[t], s, [](int, const auto& a, double da, const auto& b, double db) {
        return a.has_value() == b.has_value() && (!a || exact_equal(*a, da, *b, db));
      });
      if (!same) continue;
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
    std::vector<std::pair<const model::Action*, Binding>> ground;
    for (std::size_t k = 0; k < candidates_.size(); ++k) {
      ground.emplace_back(candidates_[k].action, candidates_[k].binding);
      candidate_index_.emplace(candidates_[k].text, k);
    }
    steps_ = std::make_unique<CompiledSteps>(domain_, problem_, ev_, ground, initial_, interner_);
    if (cert_.claim == OptimalityCertificate::Claim::Bound) {
      goal_bound_.emplace(task, costs_);
      for (const GroundName& f : goal_bound_->functions()) goal_fluents_.push_back(interner_.fluent_id(f));
      for (const GroundName& a : goal_bound_->atoms()) goal_atoms_.push_back(interner_.atom_id(a));
    }
    for (const PlanStep& step : cert_.actions) {  // each of the certificate's actions: its candidate, or none
      const auto it = candidate_index_.find(step.to_string());
      action_candidates_.push_back(it == candidate_index_.end() ? -1 : static_cast<std::int64_t>(it->second));
    }
    index_candidates();
  }

  // Each candidate under one dynamic atom its precondition requires (a top-level positive conjunct): a state offers
  // only the candidates of its true atoms, and those requiring none. Candidates requiring a static atom that is false
  // are never applicable. Every dynamic atom so required is listed (required_): a candidate offered with one of them
  // false is not applicable either (its precondition is false, or fails on an evaluation error: the validator's
  // successor() is nullopt both ways), so it is skipped before its step is tried.
  void index_candidates() {
    std::set<std::string> changed;
    auto collect = [&](const model::Effect& e, auto& self) -> void {
      if (e.kind == model::Effect::Kind::Add || e.kind == model::Effect::Kind::Delete) changed.insert(e.atom.predicate);
      for (const auto& child : e.children) self(child, self);
    };
    for (const auto& action : domain_.actions)
      for (const auto& e : action.effects) collect(e, collect);
    const State& initial = initial_;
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
        if (conjunct->atom.predicate == "=") continue;  // the evaluator's equality of terms, no atom of a state
        const GroundName atom = ev_.ground(conjunct->atom, c.binding);
        if (!changed.contains(atom.name)) {
          never = !initial.holds(atom);  // static: as in the initial state
          if (never) break;
          continue;
        }
        const std::uint32_t atom_id = interner_.atom_id(atom);
        required_.push_back(atom_id);
        if (indexed) continue;
        if (by_atom_.size() <= atom_id) by_atom_.resize(atom_id + 1);
        by_atom_[atom_id].push_back(k);
        indexed = true;
      }
      required_end_.push_back(static_cast<std::uint32_t>(required_.size()));
      if (!indexed && !never) unindexed_.push_back(k);
    }
  }

  // Every dynamic atom candidate k's precondition requires holds in the loaded state.
  bool requirements_hold(std::size_t k) const {
    for (std::size_t r = k == 0 ? 0 : required_end_[k - 1]; r < required_end_[k]; ++r)
      if (!view_.holds(required_[r])) return false;
    return true;
  }

  // The candidates a state offers, in `out`.
  void applicable_candidates(const CompactStateRef& s, std::vector<std::size_t>& out) const {
    out.assign(unindexed_.begin(), unindexed_.end());
    for (const std::uint32_t atom : s.atoms)
      if (atom < by_atom_.size()) out.insert(out.end(), by_atom_[atom].begin(), by_atom_[atom].end());
  }

  // Recomputes every listed state from its parent, with the compiled step and (validator_replay) the validator's;
  // cross-checks the listed g and values.
  void replay_states() {
    m0_ = metric(initial_, 0, "");
    value_ids_.clear();
    for (const auto& name : cert_.value_names) value_ids_.push_back(interner_.fluent_id(name));
    const std::size_t n = cert_.states.size();  // no regrowth (and no double peak) of a million entries
    {
      const CompactState c0 = interner_.compact(initial_);  // states of its size: a hint
      states_.reserve(n, c0.atoms.size(), c0.fluents.size());
    }
    g_.reserve(n);
    g_approx_.reserve(n);
    expanded_.reserve(n);
    if (dominance_.ordered()) groups_.reserve(n);
    for (std::size_t i = 0; i < cert_.states.size(); ++i) {
      const CertificateState& cs = cert_.states[i];
      const auto id = static_cast<long long>(i);
      CompactState& current = replayed_;
      if (cs.parent < 0) {
        if (i != 0) throw Rejection{id, "", "one initial state", "only state 0 may have no parent"};
        current = interner_.compact(initial_);
        g_.emplace_back(0);
      } else {
        if (i == 0) throw Rejection{0, "", "initial state", "state 0 must be the initial state (parent '-')"};
        const auto p = static_cast<std::size_t>(cs.parent);
        replay_step(id, p, static_cast<std::size_t>(cs.action), current);
        // g_[p] + (M(state) - M(p)) = M(state) - M(s0), g_[p] being M(p) - M(s0) (by induction from g_[0] = 0).
        g_.push_back(costs_.unit ? g_[p] + Rational(1) : replayed_metric_ - m0_);
      }
      // One-sided: a parent reached more cheaply after its expansion gives its children an exact g below the
      // listed one, which only helps the proof; an exact g above the listed one means the search and the validator
      // disagree on the costs.
      if (!(g_[i].to_double() <= cs.g + 1e-6 * std::max(1.0, std::abs(cs.g))))
        throw Rejection{id, "", "listed g",
                        "the certificate says g = " + std::to_string(cs.g) + ", the exact cost of its path is " +
                            g_[i].to_string()};
      const std::span<const double> listed = cert_.values_of(i);
      for (std::size_t k = 0; k < listed.size(); ++k) {
        const std::optional<Rational> exact = listed_value(current.ref(), k);
        const bool undefined = std::isnan(listed[k]);
        const bool same = exact ? !undefined && close(listed[k], *exact) : undefined;
        if (!same)
          throw Rejection{id, "", "listed values",
                          cert_.value_names[k].to_string() + " is listed as " +
                              (undefined ? std::string("undefined") : std::to_string(listed[k])) + ", exactly " +
                              (exact ? exact->to_string() : std::string("undefined"))};
      }
      states_.add(current.ref());
      g_approx_.push_back(g_[i].to_double());
      if (cs.expanded) {
        std::uint64_t exact_hash = 0, group_hash = 0;
        hashes(states_[i], exact_hash, group_hash);
        expanded_.add(exact_hash, static_cast<std::uint32_t>(i));
        if (dominance_.ordered()) groups_.add(group_hash, static_cast<std::uint32_t>(i));
      }
    }
    v_.states = cert_.states.size();
    expanded_.freeze();
    groups_.freeze();
    // Each group by g, descending: dominated() skips the members whose g is beyond the successor's by a binary
    // search, and then meets those of the nearest g first.
    groups_.sort_each([&](std::uint32_t a, std::uint32_t b) {
      return g_approx_[a] > g_approx_[b] || (g_approx_[a] == g_approx_[b] && a < b);
    });
    build_group_keys();
    index_children();
  }

  // State `id`, in `out`: the certificate's action `action` applied in listed state `p`; its metric in
  // replayed_metric_.
  void replay_step(long long id, std::size_t p, std::size_t action, CompactState& out) {
    const PlanStep& step = cert_.actions[action];
    bool compiled = false;  // `out` holds the compiled step's successor
    std::optional<Rational> compiled_m;
    bool not_applicable = false;
    if (const std::int64_t k = action_candidates_[action]; k >= 0) {
      view_.load(states_[p], interner_.atom_count(), interner_.fluent_count());
      const StepOutcome outcome = steps_->apply(static_cast<std::size_t>(k), view_, out);
      view_.unload();
      not_applicable = outcome == StepOutcome::NotApplicable;
      if (outcome == StepOutcome::Applied) {
        compiled_m = costs_.unit ? std::optional<Rational>(Rational(0)) : compiled_metric(out);
        compiled = compiled_m.has_value();
      }
    }
    if (compiled && !options_.validator_replay) {
      replayed_metric_ = std::move(*compiled_m);
      return;
    }
    const std::string text = step.to_string();
    const std::optional<Candidate> a = bind(ev_, domain_, step);
    if (!a) throw Rejection{id, text, "known action", "no such ground action in the domain"};
    std::optional<State> next = successor(ev_, *a->action, a->binding, interner_.expand(states_[p]));
    if (!next) {
      if (compiled)
        throw Disagreement{"the compiled step applies " + text + " in state " + std::to_string(p) +
                           ", the validator does not"};
      throw Rejection{id, a->text, "applicable in the parent",
                      "the action is not applicable in state " + std::to_string(p)};
    }
    if (not_applicable)
      throw Disagreement{"the validator applies " + text + " in state " + std::to_string(p) +
                         ", the compiled step does not"};
    replayed_metric_ = costs_.unit ? Rational(0) : metric(*next, id, a->text);
    CompactState exact = interner_.compact(*next);
    if (compiled && (out != exact || *compiled_m != replayed_metric_))
      throw Disagreement{"the compiled step and the validator compute different states for " + text + " in state " +
                         std::to_string(p)};
    out = std::move(exact);
  }

  // The k-th listed value of a state: its own fluent, or a static one.
  std::optional<Rational> listed_value(const CompactStateRef& s, std::size_t k) const {
    const auto it = std::lower_bound(s.fluents.begin(), s.fluents.end(), value_ids_[k]);
    if (it != s.fluents.end() && *it == value_ids_[k])
      return s.values[static_cast<std::size_t>(it - s.fluents.begin())];
    return initial_.statics->fluents.contains(cert_.value_names[k]) ? initial_.statics->fluents.at(cert_.value_names[k])
                                                                    : std::nullopt;
  }

  const model::Domain& domain_;
  const model::Problem& problem_;
  const OptimalityCertificate& cert_;
  const CertificateCosts& costs_;
  const CertificateDominance dominance_;
  const Evaluator ev_;
  CertificateVerdict& v_;
  const CertificateCheckOptions options_;
  std::vector<Candidate> candidates_;
  std::vector<std::uint32_t> value_ids_;     // per listed value name
  std::optional<GoalCostBound> goal_bound_;  // the claim "bound": h
  std::vector<std::uint32_t> goal_fluents_;  // the fluent ids of goal_bound_->functions()
  std::vector<std::optional<Rational>> goal_values_;
  std::vector<std::uint32_t> goal_atoms_;  // the atom ids of goal_bound_->atoms()
  std::vector<bool> goal_holds_;
  std::vector<std::vector<std::size_t>> by_atom_;  // by atom id
  std::vector<std::uint32_t> required_;            // per candidate, the dynamic atoms its precondition requires,
  std::vector<std::uint32_t> required_end_;        // in required_[required_end_[k - 1], required_end_[k])
  std::unordered_map<std::string, std::size_t> candidate_index_;  // by text
  std::vector<std::int64_t> action_candidates_;
  struct Child {
    std::uint32_t candidate;
    std::uint32_t state;
  };
  LargeVector<std::uint32_t> child_begin_;  // children_[child_begin_[i], child_begin_[i + 1]): state i's
  LargeVector<Child> children_;
  std::vector<std::uint32_t> edge_;  // per candidate: its child's state + 1 while that state is checked, else 0 // per
                                     // certificate action: its candidate or -1
  std::unique_ptr<CompiledSteps> steps_;
  State initial_;
  StateView view_, next_view_;
  std::vector<std::size_t> offered_;
  std::vector<std::size_t> unindexed_;
  StateInterner interner_{nullptr};
  StateStore states_;
  CompactState replayed_;  // replay_states()' scratch
  std::vector<int> roles_;
  LargeVector<Rational> g_;
  LargeVector<double> g_approx_;  // g_'s doubles (approx_order.hpp)
  Rational replayed_metric_;      // replay_step()'s state's metric in minimisation form (0 for unit costs)
  Rational m0_;
  HashIndex expanded_;              // expanded states by hash(s, false)
  HashIndex groups_;                // by hash(s, true)
  LargeVector<double> group_keys_;  // dominance_key() rows of groups_' members, in its order
  std::size_t key_stride_ = 1;
  std::vector<double> key_;  // the row of the state dominated() looks at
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
             (claim == "bound" ? " (a lower bound; with h the frontier establishes " +
                                     (derived_bound.empty() ? readable : parse_bound(derived_bound).to_string()) +
                                     "; h: " + goal_bound + ")"
                               : std::string()) +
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
                                                const OptimalityCertificate& certificate,
                                                const CertificateCheckOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CertificateVerdict v;
  v.claim = certificate.claim == OptimalityCertificate::Claim::Optimal ? "optimal"
            : certificate.claim == OptimalityCertificate::Claim::Bound ? "bound"
                                                                       : "unsolvable";
  if (certificate.claim != OptimalityCertificate::Claim::Unsolvable) v.bound = certificate.bound;
  const CertificateCosts costs = analyse_certificate_costs(domain, problem);
  if (!costs.supported) {
    v.kind = Kind::Unsupported;
    v.reason = costs.reason;
  } else {
    try {
      Checker(domain, problem, certificate, costs, v, options).run();
      v.kind = Kind::Certified;
    } catch (const Disagreement& d) {
      v.kind = Kind::Unsupported;
      v.reason = "the checker's compiled step disagrees with the validator: " + d.reason;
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
