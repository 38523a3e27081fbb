// Grounder, part 2: instantiating schemas over objects (static pruning by a parameter-by-parameter join), and
// grounding conditions (to disjunctive normal form) and effects under a binding.
#include <algorithm>
#include <limits>

#include "model/error.hpp"
#include "model/exact_arithmetic.hpp"
#include "model/grounding_internal.hpp"

namespace auvplan::model::grounding_detail {

namespace {

int value_of(const LTerm& t, const std::vector<int>& env) {
  return t.object >= 0 ? t.object : env[static_cast<std::size_t>(t.slot)];
}

Key make_key(int symbol, const std::vector<LTerm>& args, const std::vector<int>& env) {
  Key key;
  key.reserve(args.size() + 1);
  key.push_back(symbol);
  for (const auto& a : args) key.push_back(value_of(a, env));
  return key;
}

bool is_literal(LCond::Kind k) {
  return k != LCond::Kind::And && k != LCond::Kind::Or && k != LCond::Kind::Forall && k != LCond::Kind::Exists;
}

void append(GroundConjunction& into, const GroundConjunction& from) {
  into.positive.insert(into.positive.end(), from.positive.begin(), from.positive.end());
  into.negative.insert(into.negative.end(), from.negative.begin(), from.negative.end());
  into.numeric.insert(into.numeric.end(), from.numeric.begin(), from.numeric.end());
}

template <typename T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Sorts and deduplicates the literals; false when the conjunction contains p and (not p).
bool normalize(GroundConjunction& c) {
  sort_unique(c.positive);
  sort_unique(c.negative);
  std::vector<PropositionId> both;
  std::set_intersection(c.positive.begin(), c.positive.end(), c.negative.begin(), c.negative.end(),
                        std::back_inserter(both));
  if (!both.empty()) return false;
  std::vector<NumericCondition> numeric;
  for (auto& n : c.numeric)
    if (std::find(numeric.begin(), numeric.end(), n) == numeric.end()) numeric.push_back(std::move(n));
  c.numeric = std::move(numeric);
  return true;
}

bool subsumes(const GroundConjunction& a, const GroundConjunction& b) {  // every literal of a is in b
  auto contained = [](const auto& small, const auto& large) {
    return std::all_of(small.begin(), small.end(),
                       [&](const auto& x) { return std::find(large.begin(), large.end(), x) != large.end(); });
  };
  return contained(a.positive, b.positive) && contained(a.negative, b.negative) && contained(a.numeric, b.numeric);
}

// Normalizes every alternative, drops contradictory, duplicate and subsumed ones.
void simplify(Dnf& dnf) {
  Dnf kept;
  for (auto& c : dnf)
    if (normalize(c)) kept.push_back(std::move(c));
  std::vector<bool> redundant(kept.size(), false);
  for (std::size_t i = 0; i < kept.size(); ++i)
    for (std::size_t j = 0; j < kept.size() && !redundant[i]; ++j) {
      if (i == j || redundant[j] || !subsumes(kept[j], kept[i])) continue;
      redundant[i] = !subsumes(kept[i], kept[j]) || j < i;  // implied by a weaker one, or a later duplicate
    }
  Dnf out;
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (!redundant[i]) out.push_back(std::move(kept[i]));
  dnf = std::move(out);
}

class ConditionGrounder {
 public:
  ConditionGrounder(Workspace& ws, std::vector<int>& env, std::size_t limit,
                    const std::function<std::string()>& describe)
      : ws_(ws), env_(env), limit_(limit), describe_(describe) {}

  Dnf dnf(const LCond& c) {
    if (is_literal(c.kind)) {
      GroundConjunction conj;
      if (!literal(c, conj)) return {};
      return {std::move(conj)};
    }
    switch (c.kind) {
      case LCond::Kind::And: {
        Dnf result(1);
        for (const auto& child : c.children)
          if (!conjoin(result, child)) return {};
        return result;
      }
      case LCond::Kind::Or: {
        Dnf result;
        for (const auto& child : c.children)
          if (disjoin(result, dnf(child))) return Dnf(1);
        return result;
      }
      case LCond::Kind::Forall: {
        Dnf result(1);
        bool alive = true;
        for_each_binding(c, 0, [&] {
          if (alive && !conjoin(result, c.children.front())) alive = false;
        });
        return alive ? result : Dnf{};
      }
      case LCond::Kind::Exists: {
        Dnf result;
        bool always = false;
        for_each_binding(c, 0, [&] {
          if (!always && disjoin(result, dnf(c.children.front()))) always = true;
        });
        return always ? Dnf(1) : result;
      }
      default:
        break;
    }
    return {};
  }

  // Adds one literal to `conj`; false when the literal is false (the conjunction dies).
  bool literal(const LCond& c, GroundConjunction& conj) {
    switch (c.kind) {
      case LCond::Kind::True:
        return true;
      case LCond::Kind::False:
        return false;
      case LCond::Kind::Atom:
      case LCond::Kind::NotAtom: {
        const bool positive = c.kind == LCond::Kind::Atom;
        const Key key = make_key(c.predicate, c.arguments, env_);
        if (ws_.symbols.predicate_static[static_cast<std::size_t>(c.predicate)])
          return (ws_.init.static_atoms.count(key) > 0) == positive;
        const int id = ws_.propositions.intern(key, ws_.symbols.predicates, ws_.symbols.objects);
        (positive ? conj.positive : conj.negative).push_back(id);
        return true;
      }
      case LCond::Kind::Equal:
      case LCond::Kind::NotEqual:
        return (value_of(c.arguments[0], env_) == value_of(c.arguments[1], env_)) == (c.kind == LCond::Kind::Equal);
      case LCond::Kind::Compare: {
        NumericCondition n;
        n.comparison = c.comparison;
        if (!ground_expression(c.lhs, env_, ws_, n.lhs) || !ground_expression(c.rhs, env_, ws_, n.rhs)) return false;
        if (is_constant(n.lhs) && is_constant(n.rhs))
          return compare_exactly(n.comparison, n.lhs, n.rhs).value_or(false);  // x / 0 is undefined: false
        conj.numeric.push_back(std::move(n));
        return true;
      }
      default:
        break;
    }
    return false;
  }

  template <typename F>
  void for_each_binding(const LCond& q, std::size_t i, const F& f) {
    if (i == q.slots.size()) {
      f();
      return;
    }
    for (const int o : q.domains[i]) {
      env_[static_cast<std::size_t>(q.slots[i])] = o;
      for_each_binding(q, i + 1, f);
    }
  }

 private:
  // result := result AND child; false when the result became false.
  bool conjoin(Dnf& result, const LCond& child) {
    if (is_literal(child.kind)) {
      if (result.size() == 1) return literal(child, result.front());
      GroundConjunction lit;
      if (!literal(child, lit)) return false;
      for (auto& r : result) append(r, lit);
      return true;
    }
    Dnf d = dnf(child);
    if (d.empty()) return false;
    if (d.size() == 1) {
      for (auto& r : result) append(r, d.front());
      return true;
    }
    simplify(d);
    if (result.size() * d.size() > limit_) too_large(result.size() * d.size());
    Dnf product;
    product.reserve(result.size() * d.size());
    for (const auto& r : result)
      for (const auto& x : d) {
        product.push_back(r);
        append(product.back(), x);
      }
    simplify(product);
    result = std::move(product);
    return !result.empty();
  }

  // result := result OR d; true when an alternative is empty (the disjunction is always true).
  bool disjoin(Dnf& result, Dnf d) {
    for (auto& x : d) {
      if (x.positive.empty() && x.negative.empty() && x.numeric.empty()) return true;
      result.push_back(std::move(x));
    }
    if (result.size() > limit_) {
      simplify(result);
      if (result.size() > limit_) too_large(result.size());
    }
    return false;
  }

  [[noreturn]] void too_large(std::size_t size) const {
    throw InputError(describe_() + ": disjunctive condition too large: " + std::to_string(size) +
                     " alternatives, more than the limit of " + std::to_string(limit_) +
                     " (GroundingOptions::max_disjuncts)");
  }

  Workspace& ws_;
  std::vector<int>& env_;
  std::size_t limit_;
  const std::function<std::string()>& describe_;
};

void normalize(GroundEffects& e) {
  sort_unique(e.add);
  sort_unique(e.del);
  // PDDL 2.1 applies deletes before adds: an atom both added and deleted ends up true.
  std::vector<PropositionId> del;
  std::set_difference(e.del.begin(), e.del.end(), e.add.begin(), e.add.end(), std::back_inserter(del));
  e.del = std::move(del);
}

class EffectGrounder {
 public:
  EffectGrounder(Workspace& ws, std::vector<int>& env, const std::function<std::string()>& describe)
      : ws_(ws), env_(env), describe_(describe) {}

  // False when an effect reads an undefined static fluent: the action is inapplicable.
  bool ground(const std::vector<LEffect>& effects, const GroundConjunction* condition, GroundEffects& target) {
    for (const auto& e : effects)
      if (!ground(e, condition, target)) return false;
    return true;
  }

  std::vector<ConditionalEffect> conditionals;

 private:
  bool ground(const LEffect& e, const GroundConjunction* condition, GroundEffects& target) {
    switch (e.kind) {
      case Effect::Kind::Add:
      case Effect::Kind::Delete: {
        const int id = ws_.propositions.intern(make_key(e.predicate, e.arguments, env_), ws_.symbols.predicates,
                                               ws_.symbols.objects);
        (e.kind == Effect::Kind::Add ? target.add : target.del).push_back(id);
        return true;
      }
      case Effect::Kind::Numeric: {
        NumericEffect n;
        n.op = e.op;
        n.target =
            ws_.variables.intern(make_key(e.function, e.arguments, env_), ws_.symbols.functions, ws_.symbols.objects);
        if (!ground_expression(e.value, env_, ws_, n.value)) return false;
        target.numeric.push_back(std::move(n));
        return true;
      }
      case Effect::Kind::Forall:
        return forall(e, 0, condition, target);
      case Effect::Kind::When:
        break;
    }
    ConditionGrounder grounder(ws_, env_, ws_.options.max_disjuncts, describe_);
    Dnf dnf = grounder.dnf(e.condition);
    simplify(dnf);
    if (dnf.empty()) return true;  // never fires
    // A disjunctive condition becomes one conditional effect per alternative: when several alternatives hold, the
    // same atoms are added or deleted more than once, which changes nothing. A numeric effect would be applied once
    // per alternative that holds, so it stays unsupported.
    if (dnf.size() > 1 && has_numeric(e.children))
      throw InputError(describe_() + ": unsupported feature: a disjunctive 'when' condition (" +
                       std::to_string(dnf.size()) +
                       " alternatives) over numeric effects; write one conditional effect per alternative");
    for (GroundConjunction& alternative : dnf)
      if (!when(alternative, e.children, condition, target)) return false;
    return true;
  }

  static bool has_numeric(const std::vector<LEffect>& effects) {
    return std::any_of(effects.begin(), effects.end(), [](const LEffect& e) {
      return e.kind == Effect::Kind::Numeric || has_numeric(e.children);
    });
  }

  bool when(GroundConjunction& combined, const std::vector<LEffect>& children, const GroundConjunction* condition,
            GroundEffects& target) {
    if (condition != nullptr) append(combined, *condition);
    if (!normalize(combined)) return true;
    if (combined.positive.empty() && combined.negative.empty() && combined.numeric.empty())
      return ground(children, condition, target);
    GroundEffects local;
    if (!ground(children, &combined, local)) return false;
    normalize(local);
    if (!local.add.empty() || !local.del.empty() || !local.numeric.empty())
      conditionals.push_back(ConditionalEffect{std::move(combined), std::move(local)});
    return true;
  }

  bool forall(const LEffect& e, std::size_t i, const GroundConjunction* condition, GroundEffects& target) {
    if (i == e.slots.size()) return ground(e.children, condition, target);
    for (const int o : e.domains[i]) {
      env_[static_cast<std::size_t>(e.slots[i])] = o;
      if (!forall(e, i + 1, condition, target)) return false;
    }
    return true;
  }

  Workspace& ws_;
  std::vector<int>& env_;
  const std::function<std::string()>& describe_;
};

// The static atoms of each static predicate, indexed by (argument position, object).
struct StaticIndex {
  std::vector<std::vector<Key>> tuples;                        // per predicate: the argument tuples
  std::vector<std::vector<std::vector<std::vector<int>>>> at;  // [predicate][position][object] -> tuple ids
};

StaticIndex index_static_atoms(const Workspace& ws) {
  const std::size_t n_predicates = ws.symbols.predicates.size(), n_objects = ws.symbols.objects.size();
  StaticIndex index;
  index.tuples.resize(n_predicates);
  index.at.resize(n_predicates);
  for (std::size_t p = 0; p < n_predicates; ++p)
    index.at[p].assign(ws.symbols.predicate_arity[p], std::vector<std::vector<int>>(n_objects));
  for (const auto* atoms : {&ws.init.static_atoms, &ws.init.never_added_atoms})
    for (const auto& key : *atoms)
      index.tuples[static_cast<std::size_t>(key[0])].emplace_back(key.begin() + 1, key.end());
  // Deterministic enumeration whatever the hash order: sort each predicate's tuples, then index them.
  for (std::size_t p = 0; p < n_predicates; ++p) {
    std::sort(index.tuples[p].begin(), index.tuples[p].end());
    for (std::size_t t = 0; t < index.tuples[p].size(); ++t)
      for (std::size_t i = 0; i < index.tuples[p][t].size(); ++i)
        index.at[p][i][static_cast<std::size_t>(index.tuples[p][t][i])].push_back(static_cast<int>(t));
  }
  return index;
}

// Binds an action's parameters one at a time, in an order that joins the static atoms of its top-level
// precondition; each static literal is checked as soon as its parameters are bound.
class Instantiator {
 public:
  Instantiator(const LAction& action, Workspace& ws, const StaticIndex& index)
      : action_(action), ws_(ws), index_(index), n_(action.parameter_domains.size()) {
    if (action.precondition.kind == LCond::Kind::And) {
      for (const auto& c : action.precondition.children) classify(c);
    } else {
      classify(action.precondition);
    }
    plan();
  }

  void run() {
    env_.assign(static_cast<std::size_t>(std::max(action_.slots, 1)), -1);
    for (const std::size_t l : checks_before_)
      if (!holds(*literals_[l])) return;
    bind(0);
  }

 private:
  void classify(const LCond& c) {
    const bool atom = c.kind == LCond::Kind::Atom || c.kind == LCond::Kind::NotAtom;
    const bool equality = c.kind == LCond::Kind::Equal || c.kind == LCond::Kind::NotEqual;
    if (!atom && !equality) return;
    if (atom) {
      const auto p = static_cast<std::size_t>(c.predicate);
      // A static atom, or a positive atom no action adds (it must hold initially, like survey's is_survey).
      const bool never_added = c.kind == LCond::Kind::Atom && !ws_.symbols.predicate_added[p];
      if (!ws_.symbols.predicate_static[p] && !never_added) return;
    }
    literals_.push_back(&c);
  }

  std::vector<int> parameters_of(const LCond& c) const {
    std::vector<int> ps;
    for (const auto& a : c.arguments)
      if (a.slot >= 0 && static_cast<std::size_t>(a.slot) < n_) ps.push_back(a.slot);
    return ps;
  }

  void plan() {
    std::vector<bool> bound(n_, false);
    depth_.resize(n_);
    auto all_bound = [&](const LCond& c) {
      const auto ps = parameters_of(c);
      return std::all_of(ps.begin(), ps.end(), [&](int p) { return bound[static_cast<std::size_t>(p)]; });
    };
    std::vector<bool> checked(literals_.size(), false);
    for (std::size_t l = 0; l < literals_.size(); ++l)
      if (all_bound(*literals_[l])) {
        checks_before_.push_back(l);
        checked[l] = true;
      }
    for (std::size_t d = 0; d < n_; ++d) {
      // Next parameter: one that a static atom generates from bound arguments, else the smallest domain.
      int best = -1, best_generator = -1;
      std::size_t best_bound = 0, best_size = std::numeric_limits<std::size_t>::max();
      bool best_generated = false;
      for (std::size_t p = 0; p < n_; ++p) {
        if (bound[p]) continue;
        for (std::size_t l = 0; l < literals_.size(); ++l) {
          const LCond& c = *literals_[l];
          if (c.kind != LCond::Kind::Atom) continue;
          bool mentions = false;
          std::size_t known = 0;
          for (const auto& a : c.arguments) {
            if (a.slot == static_cast<int>(p)) mentions = true;
            if (a.object >= 0 ||
                (a.slot >= 0 && static_cast<std::size_t>(a.slot) < n_ && bound[static_cast<std::size_t>(a.slot)]))
              ++known;
          }
          if (!mentions) continue;
          const std::size_t size = index_.tuples[static_cast<std::size_t>(c.predicate)].size();
          if (!best_generated || known > best_bound || (known == best_bound && size < best_size)) {
            best = static_cast<int>(p), best_generator = static_cast<int>(l);
            best_bound = known, best_size = size, best_generated = true;
          }
        }
        const std::size_t size = action_.parameter_domains[p].size();
        if (!best_generated && size < best_size) best = static_cast<int>(p), best_size = size;
      }
      Depth& step = depth_[d];
      step.parameter = best;
      step.generator = best_generator;
      if (best_generator >= 0) {
        const LCond& g = *literals_[static_cast<std::size_t>(best_generator)];
        for (std::size_t i = 0; i < g.arguments.size(); ++i) {
          const LTerm& a = g.arguments[i];
          if (a.slot == best) step.positions.push_back(i);
          const bool known = a.object >= 0 || (a.slot >= 0 && static_cast<std::size_t>(a.slot) < n_ &&
                                               bound[static_cast<std::size_t>(a.slot)]);
          if (known && step.index_position < 0) step.index_position = static_cast<int>(i);
        }
      }
      step.allowed.assign(ws_.symbols.objects.size(), false);
      for (const int o : action_.parameter_domains[static_cast<std::size_t>(best)])
        step.allowed[static_cast<std::size_t>(o)] = true;
      step.stamp.assign(ws_.symbols.objects.size(), 0);
      bound[static_cast<std::size_t>(best)] = true;
      for (std::size_t l = 0; l < literals_.size(); ++l)
        if (!checked[l] && all_bound(*literals_[l])) {
          step.checks.push_back(l);
          checked[l] = true;
        }
    }
  }

  bool holds(const LCond& c) {
    switch (c.kind) {
      case LCond::Kind::Atom:
      case LCond::Kind::NotAtom: {
        const auto& atoms = ws_.symbols.predicate_static[static_cast<std::size_t>(c.predicate)]
                                ? ws_.init.static_atoms
                                : ws_.init.never_added_atoms;
        return (atoms.count(make_key(c.predicate, c.arguments, env_)) > 0) == (c.kind == LCond::Kind::Atom);
      }
      case LCond::Kind::Equal:
        return value_of(c.arguments[0], env_) == value_of(c.arguments[1], env_);
      case LCond::Kind::NotEqual:
        return value_of(c.arguments[0], env_) != value_of(c.arguments[1], env_);
      default:
        return true;
    }
  }

  void bind(std::size_t d) {
    if (d == n_) {
      emit();
      return;
    }
    Depth& step = depth_[d];
    const auto slot = static_cast<std::size_t>(step.parameter);
    auto try_value = [&](int o) {
      if ((++polls_ & 1023U) == 0 && ws_.options.interrupt && ws_.options.interrupt())
        throw GroundingInterrupted("grounding interrupted while instantiating " + action_.name);
      env_[slot] = o;
      for (const std::size_t l : step.checks)
        if (!holds(*literals_[l])) return;
      bind(d + 1);
    };
    if (step.generator < 0) {
      for (const int o : action_.parameter_domains[slot]) try_value(o);
      env_[slot] = -1;
      return;
    }
    const LCond& g = *literals_[static_cast<std::size_t>(step.generator)];
    const auto predicate = static_cast<std::size_t>(g.predicate);
    const auto& tuples = index_.tuples[predicate];
    const std::vector<int>* ids = nullptr;
    if (step.index_position >= 0) {
      const auto position = static_cast<std::size_t>(step.index_position);
      ids = &index_.at[predicate][position][static_cast<std::size_t>(value_of(g.arguments[position], env_))];
    }
    const int stamp = ++step.counter;
    // Candidates first (the recursion below reuses env_ and may revisit this depth's stamp array).
    std::vector<int> candidates;
    const std::size_t count = ids != nullptr ? ids->size() : tuples.size();
    for (std::size_t k = 0; k < count; ++k) {
      const Key& t = tuples[ids != nullptr ? static_cast<std::size_t>((*ids)[k]) : k];
      const int o = t[step.positions.front()];
      if (!step.allowed[static_cast<std::size_t>(o)] || step.stamp[static_cast<std::size_t>(o)] == stamp) continue;
      bool match = true;
      for (std::size_t i = 0; i < t.size() && match; ++i) {
        const LTerm& a = g.arguments[i];
        if (a.slot == step.parameter)
          match = t[i] == o;
        else if (a.object >= 0)
          match = t[i] == a.object;
        else if (env_[static_cast<std::size_t>(a.slot)] >= 0)
          match = t[i] == env_[static_cast<std::size_t>(a.slot)];
      }
      if (!match) continue;
      step.stamp[static_cast<std::size_t>(o)] = stamp;
      candidates.push_back(o);
    }
    for (const int o : candidates) try_value(o);
    env_[slot] = -1;
  }

  void emit() {
    const std::function<std::string()> describe = [&] {
      std::string s = "(" + action_.name;
      for (std::size_t p = 0; p < n_; ++p) s += " " + ws_.symbols.objects[static_cast<std::size_t>(env_[p])];
      return s + ")";
    };
    ConditionGrounder conditions(ws_, env_, ws_.options.max_disjuncts, describe);
    Dnf dnf = conditions.dnf(action_.precondition);
    simplify(dnf);
    if (dnf.empty()) return;
    EffectGrounder effects(ws_, env_, describe);
    GroundEffects main;
    if (!effects.ground(action_.effects, nullptr, main)) return;
    normalize(main);
    GroundAction a;
    a.schema = action_.name;
    for (std::size_t p = 0; p < n_; ++p) a.arguments.push_back(ws_.symbols.objects[static_cast<std::size_t>(env_[p])]);
    a.effects = std::move(main);
    a.conditional_effects = std::move(effects.conditionals);
    for (std::size_t k = 0; k < dnf.size(); ++k) {
      if (ws_.actions.size() >= ws_.options.max_ground_actions)
        throw InputError("grounding too large: more than " + std::to_string(ws_.options.max_ground_actions) +
                         " ground actions (GroundingOptions::max_ground_actions), at " + describe());
      ws_.actions.push_back(k + 1 < dnf.size() ? a : std::move(a));
      ws_.actions.back().precondition = std::move(dnf[k]);
    }
  }

  struct Depth {
    int parameter = -1;
    int generator = -1;                  // index into literals_ of the static atom that proposes values, or -1
    std::vector<std::size_t> positions;  // where the parameter occurs in the generator
    int index_position = -1;             // a generator argument already known, to look tuples up by
    std::vector<std::size_t> checks;     // literals fully bound at this depth
    std::vector<bool> allowed;           // the parameter's type domain
    std::vector<int> stamp;
    int counter = 0;
  };

  const LAction& action_;
  Workspace& ws_;
  const StaticIndex& index_;
  std::size_t n_;
  std::vector<const LCond*> literals_;
  std::vector<std::size_t> checks_before_;
  std::vector<Depth> depth_;
  std::vector<int> env_;
  unsigned polls_ = 0;
};

std::size_t saturating_product(const std::vector<std::vector<int>>& domains) {
  std::size_t product = 1;
  for (const auto& d : domains) {
    if (d.empty()) return 0;
    if (product > std::numeric_limits<std::size_t>::max() / d.size()) return std::numeric_limits<std::size_t>::max();
    product *= d.size();
  }
  return product;
}

}  // namespace

bool ground_expression(const LExpr& e, const std::vector<int>& env, Workspace& ws, GroundExpression& out) {
  out.kind = e.kind;
  switch (e.kind) {
    case GroundExpression::Kind::Constant:
      out.constant = e.constant;
      return true;
    case GroundExpression::Kind::Variable: {
      const Key key = make_key(e.function, e.arguments, env);
      if (ws.symbols.function_static[static_cast<std::size_t>(e.function)]) {
        const auto it = ws.init.static_values.find(key);
        if (it == ws.init.static_values.end()) return false;
        out.kind = GroundExpression::Kind::Constant;
        out.constant = it->second;
        return true;
      }
      out.variable = ws.variables.intern(key, ws.symbols.functions, ws.symbols.objects);
      return true;
    }
    case GroundExpression::Kind::Arithmetic:
      break;
  }
  out.op = e.op;
  out.operands.resize(e.operands.size());
  for (std::size_t i = 0; i < e.operands.size(); ++i)
    if (!ground_expression(e.operands[i], env, ws, out.operands[i])) return false;
  return true;
}

Dnf ground_condition(const LCond& condition, std::vector<int>& env, Workspace& ws, std::size_t limit,
                     const std::function<std::string()>& describe) {
  ConditionGrounder grounder(ws, env, limit, describe);
  Dnf dnf = grounder.dnf(condition);
  simplify(dnf);
  return dnf;
}

GoalClauses ground_goal(const LCond& goal, std::vector<int>& env, Workspace& ws, std::size_t limit) {
  const std::function<std::string()> describe = [] { return std::string("goal"); };
  ConditionGrounder grounder(ws, env, limit, describe);
  GoalClauses out;
  // A goal of tens of thousands of quantified parts takes a while too: polled every 1024 of them.
  unsigned polls = 0;
  std::function<void(const LCond&)> split = [&](const LCond& c) {
    if (!out.possible) return;
    if ((++polls & 1023U) == 0 && ws.options.interrupt && ws.options.interrupt())
      throw GroundingInterrupted("grounding interrupted while grounding the goal");
    if (c.kind == LCond::Kind::And) {
      for (const auto& child : c.children) split(child);
      return;
    }
    if (c.kind == LCond::Kind::Forall) {
      grounder.for_each_binding(c, 0, [&] { split(c.children.front()); });
      return;
    }
    Dnf dnf = grounder.dnf(c);
    simplify(dnf);
    if (dnf.empty()) {
      out.possible = false;
    } else if (dnf.size() == 1) {
      append(out.conjunction, dnf.front());
    } else {
      out.disjunctions.push_back(std::move(dnf));
    }
  };
  split(goal);
  if (out.possible && !normalize(out.conjunction)) out.possible = false;
  // A disjunction with an alternative the conjunction already contains holds whenever the goal does.
  std::erase_if(out.disjunctions, [&](const Dnf& d) {
    return std::any_of(d.begin(), d.end(), [&](const GroundConjunction& a) { return subsumes(a, out.conjunction); });
  });
  return out;
}

void instantiate_actions(const std::vector<LAction>& actions, Workspace& ws) {
  const StaticIndex index = index_static_atoms(ws);
  for (const auto& action : actions) {
    const std::size_t n = saturating_product(action.parameter_domains);
    ws.actions_before_pruning = n > std::numeric_limits<std::size_t>::max() - ws.actions_before_pruning
                                    ? std::numeric_limits<std::size_t>::max()
                                    : ws.actions_before_pruning + n;
    if (n == 0) continue;
    Instantiator(action, ws, index).run();
  }
}

}  // namespace auvplan::model::grounding_detail
