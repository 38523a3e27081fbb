#include "planner/compiled_task.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>

#include "test_tasks.hpp"

using namespace auvplan::planner;
using namespace auvplan::planner::test;
using auvplan::model::Comparison;
using auvplan::model::NumericOp;

namespace {
struct Applied {
  bool ok;
  std::vector<Word> bits;
  std::vector<double> values;
  double cost;
};
Applied apply_to_initial(const CompiledTask& t, int a) {
  Applied r{false, std::vector<Word>(t.words()), std::vector<double>(t.slots()), 0.0};
  ApplyScratch s;
  REQUIRE(t.applicable(a, t.initial_bits().data(), t.initial_values().data()));
  r.ok = t.apply(a, t.initial_bits().data(), t.initial_values().data(), r.bits.data(), r.values.data(), r.cost, s);
  return r;
}
}  // namespace

TEST_CASE("effects read the state before the action; add wins over delete; conditional effects") {
  TaskBuilder b;
  const int p = b.prop("p"), q = b.prop("q"), r = b.prop("r");
  const int x = b.variable("x", 1.0), y = b.variable("y", 2.0);
  auto& a = b.action("swap");
  a.precondition.positive = {p};
  a.effects.del = {p};
  a.effects.add = {p};
  a.effects.numeric = {eff(NumericOp::Assign, x, var(y)), eff(NumericOp::Assign, y, var(x))};
  auto& ce = a.conditional_effects.emplace_back();
  ce.condition.numeric = {cmp(Comparison::Greater, var(x), num(0))};  // x = 1 before the action
  ce.effects.add = {q};
  auto& ce2 = a.conditional_effects.emplace_back();
  ce2.condition.numeric = {cmp(Comparison::Greater, var(x), num(1))};
  ce2.effects.add = {r};
  b.task.initial_true = {p};
  const CompiledTask t(b.task);
  const auto out = apply_to_initial(t, 0);
  REQUIRE(out.ok);
  CHECK(test_bit(out.bits.data(), p));
  CHECK(test_bit(out.bits.data(), q));
  CHECK_FALSE(test_bit(out.bits.data(), r));
  CHECK(out.values[t.slot_of(x)] == 2.0);
  CHECK(out.values[t.slot_of(y)] == 1.0);
  CHECK(out.cost == 1.0);  // no metric: plan length
  std::vector<int> app;
  t.applicable_actions(t.initial_bits().data(), t.initial_values().data(), app);
  CHECK(app == std::vector<int>{0});
}

TEST_CASE("reading an undefined variable or dividing by zero makes an action inapplicable") {
  TaskBuilder b;
  const int z = b.variable("z", std::nullopt), w = b.variable("w", 0.0);
  auto& inc = b.action("inc-z");
  inc.effects.numeric = {eff(NumericOp::Increase, z, num(1))};
  auto& set = b.action("set-z");
  set.effects.numeric = {eff(NumericOp::Assign, z, num(4))};
  auto& guard = b.action("guard");
  guard.precondition.numeric = {cmp(Comparison::GreaterEqual, var(z), num(0))};
  auto& divide = b.action("divide");
  divide.effects.numeric = {eff(NumericOp::Assign, w, div(num(1), var(w)))};
  const CompiledTask t(b.task);
  const double* v = t.initial_values().data();
  CHECK(std::isnan(v[t.slot_of(z)]));
  std::vector<int> app;
  t.applicable_actions(t.initial_bits().data(), v, app);
  CHECK(app == std::vector<int>{0, 1, 3});  // guard compares an undefined value
  CHECK_FALSE(apply_to_initial(t, 0).ok);
  const auto set_out = apply_to_initial(t, 1);
  CHECK(set_out.ok);
  CHECK(set_out.values[t.slot_of(z)] == 4.0);
  CHECK_FALSE(apply_to_initial(t, 3).ok);
  CHECK(t.applicable(2, set_out.bits.data(), set_out.values.data()));
}

TEST_CASE("a precondition that divides by zero does not hold") {
  // (>= (/ 2 w) 1) at w = 0: undefined, as the exact validator says; an infinity would make it hold.
  TaskBuilder b;
  const int w = b.variable("w", 0.0);
  auto& guard = b.action("guard");
  guard.precondition.numeric = {cmp(Comparison::GreaterEqual, div(num(2), var(w)), num(1))};
  auto& negative = b.action("negative");
  negative.precondition.numeric = {cmp(Comparison::Less, div(num(-2), var(w)), num(1))};
  const CompiledTask t(b.task);
  std::vector<int> app;
  t.applicable_actions(t.initial_bits().data(), t.initial_values().data(), app);
  CHECK(app.empty());
}

TEST_CASE("goal test and successor index on the road map") {
  const auto g = road_task();
  const CompiledTask t(g);
  CHECK(t.slots() == 0);  // total-cost is projected out of the state
  CHECK_FALSE(t.is_goal(t.initial_bits().data(), t.initial_values().data()));
  std::vector<int> app;
  t.applicable_actions(t.initial_bits().data(), t.initial_values().data(), app);
  std::vector<std::string> names;
  for (int a : app) names.push_back(g.actions[a].to_string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"(move a b)", "(move a c)", "(move a d)"});
  CHECK(t.goal_relaxed_reachable());
}

TEST_CASE("bad ids in a ground task are input errors") {
  TaskBuilder b;
  b.prop("p");
  b.task.initial_true = {3};
  CHECK_THROWS_AS(CompiledTask{b.task}, auvplan::model::InputError);
}

TEST_CASE("with a comparison tolerance, 0.1 added three times compares as 0.3; without, as 0.30000000000000004") {
  // In exact arithmetic the state holds 0.3; the exact validator rejected a plan that used (> x 0.3) here.
  TaskBuilder b;
  const int x = b.variable("x", 0.0);
  auto& inc = b.action("inc");
  inc.effects.numeric = {eff(NumericOp::Increase, x, num(0.1))};
  const Comparison kinds[] = {Comparison::Less, Comparison::LessEqual, Comparison::Equal, Comparison::GreaterEqual,
                              Comparison::Greater};
  for (const Comparison c : kinds) b.action("test").precondition.numeric = {cmp(c, var(x), num(0.3))};
  b.action("above").precondition.numeric = {cmp(Comparison::Greater, var(x), num(0.2999999))};
  auto applicable_after_three = [&](const CompileOptions& options) {
    const CompiledTask t(b.task, options);
    std::vector<Word> bits(t.initial_bits().begin(), t.initial_bits().end()), next(bits.size());
    std::vector<double> values(t.initial_values().begin(), t.initial_values().end()), after(values.size());
    ApplyScratch scratch;
    for (int k = 0; k < 3; ++k) {
      double cost = 0.0;
      REQUIRE(t.apply(0, bits.data(), values.data(), next.data(), after.data(), cost, scratch));
      bits.swap(next);
      values.swap(after);
    }
    CHECK(values[t.slot_of(x)] != 0.3);  // 0.30000000000000004
    std::vector<int> app;
    t.applicable_actions(bits.data(), values.data(), app);
    return app;
  };
  // inc, then <, <=, =, >=, >, above
  CHECK(applicable_after_three(CompileOptions{.comparison_tolerance = 1e-9}) == std::vector<int>{0, 2, 3, 4, 6});
  CHECK(applicable_after_three(CompileOptions{}) == std::vector<int>{0, 4, 5, 6});
}

TEST_CASE("CompileOptions::interrupt stops the compilation at any of its polls; one that never fires changes nothing") {
  const auto g = counters_task(3000);  // 3000 actions with numeric effects, 6000 numeric conditions
  const CompiledTask plain(g);
  CallCounter never;
  const CompiledTask polled(g, CompileOptions{.interrupt = never.callback()});
  // Polls: one as each phase starts (metric, compilation, reachability, cost bounds, successor index), then one per
  // 4096 actions of their loops.
  REQUIRE(never.calls > 5);
  CHECK(polled.actions().size() == 3000);
  CHECK(polled.slots() == plain.slots());
  CHECK(polled.monotone_cost() == plain.monotone_cost());
  CHECK(polled.goal_relaxed_reachable());
  for (int s = 0; s < plain.slots(); ++s) {
    CHECK(polled.bounds()[s].lo == plain.bounds()[s].lo);
    CHECK(polled.bounds()[s].hi == plain.bounds()[s].hi);
  }
  std::vector<int> a, b;
  plain.applicable_actions(plain.initial_bits().data(), plain.initial_values().data(), a);
  polled.applicable_actions(polled.initial_bits().data(), polled.initial_values().data(), b);
  CHECK(a.size() == 3000);
  CHECK(a == b);
  // What was built is handed over with the exception: nothing at the first poll, the cost model from within the
  // metric analysis, then the cost model and the compiled actions.
  std::vector<std::size_t> remains;
  for (int fire_at = 1; fire_at <= never.calls; ++fire_at) {
    CAPTURE(fire_at);
    CallCounter fires{fire_at};
    try {
      const CompiledTask stopped(g, CompileOptions{.interrupt = fires.callback()});
      FAIL("not interrupted");
    } catch (const Interrupted& e) {
      CHECK(fires.calls == fire_at);
      remains.push_back(e.remains.size());
    }
  }
  REQUIRE(remains.size() == static_cast<std::size_t>(never.calls));
  CHECK(remains.front() == 0);
  CHECK(std::count(remains.begin(), remains.end(), 1U) == 2);  // 9000 actions visited by the metric analysis
  CHECK(remains.back() == 2);
  CHECK(std::is_sorted(remains.begin(), remains.end()));
}
