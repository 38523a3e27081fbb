// Grounding the shared IPC 2023 numeric benchmarks: every instance that parses grounds, counts on a few are
// pinned, and the static join agrees with a naive enumeration of all type-correct bindings.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "model/error.hpp"
#include "model/ground_printing.hpp"
#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"

using namespace auvplan::model;
namespace fs = std::filesystem;

namespace {

const fs::path kIpc = fs::path(AUVPLAN_SHARED_DIR) / "benchmarks/ipc2023-numeric";

struct Loaded {
  Domain domain;
  Problem problem;
};

Loaded load(const std::string& domain, int instance) {
  Domain d = read_domain_file((kIpc / domain / "domain.pddl").string());
  Problem p =
      read_problem_file((kIpc / domain / "instances" / ("pfile" + std::to_string(instance) + ".pddl")).string(), d);
  return {std::move(d), std::move(p)};
}

// Every id in range, statistics consistent with the contents.
void check_well_formed(const GroundTask& t) {
  const auto props = static_cast<int>(t.propositions.size()), vars = static_cast<int>(t.numeric_variables.size());
  auto prop_ok = [&](const std::vector<PropositionId>& ids) {
    return std::all_of(ids.begin(), ids.end(), [&](int p) { return p >= 0 && p < props; });
  };
  std::function<bool(const GroundExpression&)> expr_ok = [&](const GroundExpression& e) {
    if (e.kind == GroundExpression::Kind::Variable) return e.variable >= 0 && e.variable < vars;
    return std::all_of(e.operands.begin(), e.operands.end(), expr_ok);
  };
  auto conj_ok = [&](const GroundConjunction& c) {
    return prop_ok(c.positive) && prop_ok(c.negative) &&
           std::all_of(c.numeric.begin(), c.numeric.end(),
                       [&](const NumericCondition& n) { return expr_ok(n.lhs) && expr_ok(n.rhs); });
  };
  auto effects_ok = [&](const GroundEffects& e) {
    return prop_ok(e.add) && prop_ok(e.del) &&
           std::all_of(e.numeric.begin(), e.numeric.end(),
                       [&](const NumericEffect& n) { return n.target >= 0 && n.target < vars && expr_ok(n.value); });
  };
  CHECK(t.statistics.facts == t.propositions.size());
  CHECK(t.statistics.numeric_variables == t.numeric_variables.size());
  CHECK(t.statistics.actions == t.actions.size());
  CHECK(t.statistics.actions <= t.statistics.actions_before_pruning);
  CHECK(t.initial_values.size() == t.numeric_variables.size());
  CHECK(prop_ok(t.initial_true));
  CHECK(conj_ok(t.goal));
  const bool actions_ok = std::all_of(t.actions.begin(), t.actions.end(), [&](const GroundAction& a) {
    return conj_ok(a.precondition) && effects_ok(a.effects) &&
           std::all_of(a.conditional_effects.begin(), a.conditional_effects.end(),
                       [&](const ConditionalEffect& ce) { return conj_ok(ce.condition) && effects_ok(ce.effects); });
  });
  CHECK(actions_ok);
}

// A naive count of the bindings that pass the static part of each precondition (static literals, and positive
// atoms no action adds): every type-correct binding is enumerated and checked against the initial state by name. For
// conjunctive domains this must equal the grounder's action count without reachability pruning.
class NaiveCount {
 public:
  NaiveCount(const Domain& d, const Problem& p) : d_(d) {
    for (const auto& a : d.actions)
      for (const auto& e : a.effects) updated(e);
    for (const auto& c : d.constants) objects_.push_back(c);
    for (const auto& o : p.objects) objects_.push_back(o);
    for (const auto& atom : p.initial_atoms) atoms_.insert(text(atom.predicate, atom.arguments, {}));
    for (const auto& v : p.initial_values) values_[text(v.fluent.function, v.fluent.arguments, {})] = v.value.value();
  }

  std::size_t count(const Action& a) {
    std::vector<std::vector<std::string>> domains;
    for (const auto& param : a.parameters) {
      std::vector<std::string> members;
      for (const auto& o : objects_)
        for (const auto& t : o.types)
          if (std::any_of(param.types.begin(), param.types.end(), [&](const auto& w) { return d_.is_subtype(t, w); })) {
            members.push_back(o.name);
            break;
          }
      domains.push_back(members);
    }
    std::size_t n = 0;
    std::map<std::string, std::string> binding;
    std::function<void(std::size_t)> rec = [&](std::size_t i) {
      if (i == a.parameters.size()) {
        n += passes(a, binding) ? 1 : 0;
        return;
      }
      for (const auto& o : domains[i]) {
        binding[a.parameters[i].name] = o;
        rec(i + 1);
      }
    };
    rec(0);
    return n;
  }

 private:
  void updated(const Effect& e) {
    if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete) fluent_predicates_.insert(e.atom.predicate);
    if (e.kind == Effect::Kind::Add) added_predicates_.insert(e.atom.predicate);
    if (e.kind == Effect::Kind::Numeric) fluent_functions_.insert(e.target.function);
    for (const auto& c : e.children) updated(c);
  }

  static std::string text(const std::string& head, const std::vector<Term>& args,
                          const std::map<std::string, std::string>& b) {
    std::string s = head;
    for (const auto& t : args) s += " " + (t.is_variable() ? b.at(t.name) : t.name);
    return s;
  }

  // The value of an expression over static fluents only; nullopt if it reads a changing or undefined fluent.
  std::optional<double> value(const Expression& e, const std::map<std::string, std::string>& b, bool& undefined) const {
    switch (e.kind) {
      case Expression::Kind::Constant:
        return e.constant.value();
      case Expression::Kind::Fluent: {
        if (fluent_functions_.count(e.fluent.function)) return std::nullopt;
        const auto it = values_.find(text(e.fluent.function, e.fluent.arguments, b));
        if (it == values_.end()) {
          undefined = true;
          return std::nullopt;
        }
        return it->second;
      }
      case Expression::Kind::Arithmetic:
        break;
    }
    std::vector<double> xs;
    bool constant = true;
    for (const auto& o : e.operands) {
      const auto v = value(o, b, undefined);
      if (!v)
        constant = false;
      else
        xs.push_back(*v);
    }
    if (!constant) return std::nullopt;
    double r = xs.front();
    for (std::size_t i = 1; i < xs.size(); ++i) {
      if (e.op == ArithmeticOp::Add) r += xs[i];
      if (e.op == ArithmeticOp::Subtract) r -= xs[i];
      if (e.op == ArithmeticOp::Multiply) r *= xs[i];
      if (e.op == ArithmeticOp::Divide) r /= xs[i];
    }
    return e.op == ArithmeticOp::Negate ? -r : r;
  }

  bool literal(const Condition& c, const std::map<std::string, std::string>& b, bool positive) const {
    switch (c.kind) {
      case Condition::Kind::Atom:
        // A changing atom is unknown, unless it is positive and never added: then it must hold initially.
        if (fluent_predicates_.count(c.atom.predicate) && (!positive || added_predicates_.count(c.atom.predicate)))
          return true;
        return atoms_.count(text(c.atom.predicate, c.atom.arguments, b)) == (positive ? 1u : 0u);
      case Condition::Kind::TermEqual: {
        auto v = [&](const Term& t) { return t.is_variable() ? b.at(t.name) : t.name; };
        return (v(c.left) == v(c.right)) == positive;
      }
      case Condition::Kind::Not:
        return literal(c.children.front(), b, !positive);
      case Condition::Kind::Compare: {
        bool undefined = false;
        const auto l = value(c.lhs, b, undefined), r = value(c.rhs, b, undefined);
        if (undefined) return false;
        if (!l || !r) return true;
        bool holds = false;
        switch (c.comparison) {
          case Comparison::Less:
            holds = *l < *r;
            break;
          case Comparison::LessEqual:
            holds = *l <= *r;
            break;
          case Comparison::Equal:
            holds = *l == *r;
            break;
          case Comparison::GreaterEqual:
            holds = *l >= *r;
            break;
          case Comparison::Greater:
            holds = *l > *r;
            break;
        }
        return holds == positive;
      }
      default:
        return true;
    }
  }

  bool effect_defined(const Effect& e, const std::map<std::string, std::string>& b) const {
    bool undefined = false;
    if (e.kind == Effect::Kind::Numeric) value(e.value, b, undefined);
    return !undefined;
  }

  bool passes(const Action& a, const std::map<std::string, std::string>& b) const {
    const Condition& pre = a.precondition;
    if (pre.kind == Condition::Kind::And) {
      for (const auto& c : pre.children)
        if (!literal(c, b, true)) return false;
    } else if (!literal(pre, b, true)) {
      return false;
    }
    return std::all_of(a.effects.begin(), a.effects.end(), [&](const Effect& e) { return effect_defined(e, b); });
  }

  const Domain& d_;
  std::vector<TypedName> objects_;
  std::set<std::string> fluent_predicates_, added_predicates_, fluent_functions_, atoms_;
  std::map<std::string, double> values_;
};

struct Expected {
  const char* domain;
  int instance;
  std::size_t facts, variables, actions, before, static_facts, static_fluents;
};

}  // namespace

TEST_CASE("IPC 2023 numeric: pinned grounding counts") {
  const Expected cases[] = {
      {"counters", 1, 0, 4, 8, 8, 0, 1},           {"expedition", 1, 12, 8, 44, 168, 5, 2},
      {"farmland", 1, 0, 3, 4, 8, 2, 0},           {"fo-counters", 1, 0, 5, 8, 8, 0, 1},
      {"markettrader", 1, 2, 15, 51, 73, 2, 70},   {"rover", 1, 27, 2, 55, 317, 38, 0},
      {"rover", 20, 479, 9, 4040, 423264, 778, 0}, {"sailing", 1, 1, 4, 16, 16, 0, 1},
      {"sugar", 1, 28, 38, 172, 338, 37, 9},       {"zenotravel", 1, 15, 3, 31, 37, 0, 13},
  };
  for (const auto& e : cases) {
    const std::string name = e.domain;
    CAPTURE(name);
    CAPTURE(e.instance);
    const Loaded l = load(e.domain, e.instance);
    const GroundTask t = ground(l.domain, l.problem);
    const auto& s = t.statistics;
    CHECK(s.facts == e.facts);
    CHECK(s.numeric_variables == e.variables);
    CHECK(s.actions == e.actions);
    CHECK(s.actions_before_pruning == e.before);
    CHECK(s.static_facts == e.static_facts);
    CHECK(s.static_fluents == e.static_fluents);
    CHECK(t.unsolvable.empty());
  }
}

TEST_CASE("IPC 2023 numeric: the static join equals a naive enumeration") {
  const std::pair<const char*, int> cases[] = {{"rover", 3}, {"rover", 8},        {"zenotravel", 1}, {"zenotravel", 8},
                                               {"sugar", 2}, {"markettrader", 6}, {"expedition", 5}, {"farmland", 10}};
  GroundingOptions no_reachability;
  no_reachability.relaxed_reachability = false;
  for (const auto& [domain, instance] : cases) {
    const std::string name = domain;
    const int number = instance;  // CAPTURE's lambda cannot name a structured binding in clang 14
    CAPTURE(name);
    CAPTURE(number);
    const Loaded l = load(domain, instance);
    NaiveCount naive(l.domain, l.problem);
    const GroundTask t = ground(l.domain, l.problem, no_reachability);
    for (const auto& a : l.domain.actions) {
      CAPTURE(a.name);
      const auto grounded = static_cast<std::size_t>(
          std::count_if(t.actions.begin(), t.actions.end(), [&](const GroundAction& g) { return g.schema == a.name; }));
      CHECK(grounded == naive.count(a));
    }
  }
}

// Regression: an ASan build once reported sample_soil 2 / 8 and sample_rock 6 / 8 on rover 3 here. The grounder was
// right; the test object was stale (compiled from the naive count before it learnt that a positive atom no action adds
// must hold initially, which ninja kept because the source changed mid-build). at_soil_sample / at_rock_sample are
// only deleted, so a sampling action needs a sample initially: the count is (samples) x (equipped rovers with a
// store), computed here from the problem itself and pinned from the instance files.
TEST_CASE("IPC 2023 numeric: sampling actions join on the only-deleted sample atoms (rover 3 and 8)") {
  struct Pinned {
    int instance;
    std::size_t soil, rock;
  };
  // rover 3: 1 soil sample, 3 rock samples, rovers 0 and 1 equipped for both, one store each.
  // rover 8: 3 soil samples x 2 soil rovers; 4 rock samples x 4 rock rovers.
  for (const Pinned& pinned : {Pinned{3, 2, 6}, Pinned{8, 6, 16}}) {
    CAPTURE(pinned.instance);
    const Loaded l = load("rover", pinned.instance);
    auto count_atoms = [&](const std::string& predicate) {
      return static_cast<std::size_t>(std::count_if(l.problem.initial_atoms.begin(), l.problem.initial_atoms.end(),
                                                    [&](const Atom& a) { return a.predicate == predicate; }));
    };
    auto equipped_with_store = [&](const std::string& equipment) {
      std::size_t n = 0;
      for (const Atom& store : l.problem.initial_atoms) {
        if (store.predicate != "store_of") continue;
        const Atom equipped{equipment, {store.arguments[1]}};
        n += static_cast<std::size_t>(
            std::count(l.problem.initial_atoms.begin(), l.problem.initial_atoms.end(), equipped));
      }
      return n;
    };
    const std::size_t soil = count_atoms("at_soil_sample") * equipped_with_store("equipped_for_soil_analysis");
    const std::size_t rock = count_atoms("at_rock_sample") * equipped_with_store("equipped_for_rock_analysis");
    CHECK(soil == pinned.soil);
    CHECK(rock == pinned.rock);
    GroundingOptions no_reachability;
    no_reachability.relaxed_reachability = false;
    const GroundTask t = ground(l.domain, l.problem, no_reachability);
    auto grounded = [&](const std::string& schema) {
      return static_cast<std::size_t>(
          std::count_if(t.actions.begin(), t.actions.end(), [&](const GroundAction& g) { return g.schema == schema; }));
    };
    CHECK(grounded("sample_soil") == soil);
    CHECK(grounded("sample_rock") == rock);
    NaiveCount naive(l.domain, l.problem);
    CHECK(naive.count(*l.domain.find_action("sample_soil")) == soil);
    CHECK(naive.count(*l.domain.find_action("sample_rock")) == rock);
  }
}

// The join must not depend on hash order or on the order of the input: reversing the objects, initial atoms and
// initial values gives the same ground actions (compared by their printed text, since ids follow the input order).
TEST_CASE("IPC 2023 numeric: grounding is independent of the order of objects and initial facts") {
  const std::pair<const char*, int> cases[] = {{"rover", 8}, {"sugar", 2}, {"expedition", 5}, {"markettrader", 6}};
  for (const auto& [domain, instance] : cases) {
    const std::string name = domain;
    const int number = instance;  // CAPTURE's lambda cannot name a structured binding in clang 14
    CAPTURE(name);
    CAPTURE(number);
    const Loaded l = load(domain, instance);
    Problem reversed = l.problem;
    std::reverse(reversed.objects.begin(), reversed.objects.end());
    std::reverse(reversed.initial_atoms.begin(), reversed.initial_atoms.end());
    std::reverse(reversed.initial_values.begin(), reversed.initial_values.end());
    // Ids follow the input order, so literals are sorted by name before comparing.
    auto texts = [&](const Problem& p) {
      const GroundTask t = ground(l.domain, p);
      const GroundNames names(t);
      auto sorted = [&](const std::vector<PropositionId>& ids) {
        std::set<std::string> out;
        for (const PropositionId id : ids) out.insert(t.propositions[static_cast<std::size_t>(id)]);
        std::string s;
        for (const auto& n : out) s += " " + n;
        return s;
      };
      std::multiset<std::string> out;
      for (const auto& a : t.actions) {
        std::string s = a.to_string() + " pre" + sorted(a.precondition.positive) + " not" +
                        sorted(a.precondition.negative) + " add" + sorted(a.effects.add) + " del" +
                        sorted(a.effects.del);
        for (const auto& n : a.precondition.numeric) s += " " + to_string(n, names);
        for (const auto& n : a.effects.numeric) s += " " + to_string(n, names);
        out.insert(s);
      }
      return out;
    };
    const auto forward = texts(l.problem), backward = texts(reversed);
    CHECK(!forward.empty());
    CHECK(forward == backward);
  }
}

TEST_CASE("IPC 2023 numeric: every instance grounds") {
  std::size_t grounded = 0, with_goal_actions = 0, with_total_time = 0;
  for (const auto& dir : fs::directory_iterator(kIpc)) {
    if (!dir.is_directory()) continue;
    const std::string domain = dir.path().filename().string();
    for (int i = 1; i <= 20; ++i) {
      CAPTURE(domain);
      CAPTURE(i);
      const Loaded l = load(domain, i);
      const GroundTask t = ground(l.domain, l.problem);
      check_well_formed(t);
      CHECK(t.unsolvable.empty());
      CHECK(t.statistics.actions > t.statistics.goal_actions);
      const auto auxiliary = static_cast<std::size_t>(
          std::count_if(t.actions.begin(), t.actions.end(), [](const GroundAction& a) { return a.auxiliary; }));
      CHECK(auxiliary == t.statistics.goal_actions);
      // block-grouping's goals are conjunctions of disjunctions of negated numeric equalities: goal actions.
      CHECK((t.statistics.goal_actions > 0) == (domain == "block-grouping"));
      with_goal_actions += t.statistics.goal_actions > 0 ? 1 : 0;
      // zenotravel's metrics (but pfile1 and pfile8) weigh (total-time): a plan-length counter every step increases.
      const auto tt = std::find(t.numeric_variables.begin(), t.numeric_variables.end(), "(total-time)");
      if (tt != t.numeric_variables.end()) {
        CHECK(domain == "zenotravel");
        const NumericEffect step{NumericOp::Increase, static_cast<VariableId>(tt - t.numeric_variables.begin()),
                                 GroundExpression{GroundExpression::Kind::Constant, Number::from_integer(1), -1,
                                                  ArithmeticOp::Add, {}}};
        const bool every = std::all_of(t.actions.begin(), t.actions.end(), [&](const GroundAction& a) {
          return std::count(a.effects.numeric.begin(), a.effects.numeric.end(), step) == (a.auxiliary ? 0 : 1);
        });
        CHECK(every);
        CHECK(t.initial_values[static_cast<std::size_t>(tt - t.numeric_variables.begin())] == Number::from_integer(0));
        ++with_total_time;
      }
      ++grounded;
    }
  }
  CHECK(grounded == 200);
  CHECK(with_goal_actions == 20);
  CHECK(with_total_time == 18);
}

// block-grouping pfile1: 4 goal clauses (or (not (= (x a) (x b))) (not (= (y a) (y b)))), each 4 alternatives
// (< and > for each coordinate); a move of a block deletes the goal propositions of the clauses that read it.
TEST_CASE("IPC 2023 numeric: block-grouping pfile1 grounds its disjunctive goal into 16 goal actions") {
  const Loaded l = load("block-grouping", 1);
  const GroundTask t = ground(l.domain, l.problem);
  const GroundNames names(t);
  CHECK(t.statistics.goal_actions == 16);
  CHECK(t.goal.positive.size() == 4);
  for (const auto& a : t.actions) {
    if (!a.auxiliary) continue;
    CHECK(a.schema == "#goal");
    REQUIRE(a.precondition.numeric.size() == 1);
    CHECK(a.precondition.positive.empty());
    CHECK(a.effects.add.size() == 1);
  }
}
