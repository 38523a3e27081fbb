#include "test_tasks.hpp"

#include <limits>
#include <queue>
#include <random>

#include "planner/state_registry.hpp"

namespace auvplan::planner::test {

using model::Comparison;
using model::NumericOp;

model::GroundTask road_task() {
  TaskBuilder b;
  const int cost = b.variable("total-cost", 0.0);
  const std::vector<std::string> places = {"a", "b", "c", "d"};
  for (const auto& p : places) b.prop("at " + p);
  const std::vector<std::tuple<std::string, std::string, double>> roads = {
      {"a", "b", 1}, {"b", "d", 5}, {"a", "c", 2}, {"c", "d", 2}, {"a", "d", 10}};
  for (const auto& [x, y, c] : roads) {
    for (int dir = 0; dir < 2; ++dir) {
      const std::string& from = dir ? y : x;
      const std::string& to = dir ? x : y;
      auto& a = b.action("move", {from, to});
      a.precondition.positive = {b.prop("at " + from)};
      a.effects.del = {b.prop("at " + from)};
      a.effects.add = {b.prop("at " + to)};
      a.effects.numeric = {eff(NumericOp::Increase, cost, num(c))};
    }
  }
  b.task.initial_true = {b.prop("at a")};
  b.task.goal.positive = {b.prop("at d")};
  b.minimize(var(cost));
  return b.task;
}

model::GroundTask counter_task() {
  TaskBuilder b;
  const int x = b.variable("x", 0.0);
  const int cost = b.variable("total-cost", 0.0);
  for (auto [step, c] : {std::pair{2.0, 1.0}, std::pair{3.0, 2.0}}) {
    auto& a = b.action(step == 2.0 ? "inc2" : "inc3");
    a.precondition.numeric = {cmp(Comparison::LessEqual, var(x), num(10))};
    a.effects.numeric = {eff(NumericOp::Increase, x, num(step)), eff(NumericOp::Increase, cost, num(c))};
  }
  b.task.goal.numeric = {cmp(Comparison::GreaterEqual, var(x), num(7))};
  b.minimize(var(cost));
  return b.task;
}

model::GroundTask mini_survey_task() {
  TaskBuilder b;
  const int time = b.variable("total_time", 0.0);
  const int u = b.variable("u", 0.0);
  const int width = b.variable("width", 0.0);
  for (int i = 0; i < 3; ++i) {
    const int done = b.prop("done l" + std::to_string(i));
    auto& a = b.action("survey", {"l" + std::to_string(i)});
    a.precondition.negative = {done};
    a.precondition.numeric = {cmp(Comparison::Less, var(u), num(10))};
    a.effects.add = {done};
    a.effects.numeric = {eff(NumericOp::Increase, time, add(num(5), mul(num(2), var(u)))),
                         eff(NumericOp::Increase, u, num(3)), eff(NumericOp::Increase, width, sub(num(10), var(u)))};
  }
  auto& r = b.action("reset");
  r.precondition.numeric = {cmp(Comparison::Greater, var(u), num(0))};
  r.effects.numeric = {eff(NumericOp::Increase, time, num(4)), eff(NumericOp::Assign, u, num(0))};
  b.task.goal.numeric = {cmp(Comparison::GreaterEqual, var(width), num(24))};
  b.minimize(var(time));
  return b.task;
}

model::GroundTask parity_task() {
  TaskBuilder b;
  const int x = b.variable("x", 0.0);
  auto& a = b.action("inc2");
  a.precondition.numeric = {cmp(Comparison::LessEqual, var(x), num(6))};
  a.effects.numeric = {eff(NumericOp::Increase, x, num(2))};
  b.task.goal.numeric = {cmp(Comparison::Equal, var(x), num(5))};
  return b.task;
}

model::GroundTask grid_task(int n) {
  TaskBuilder b;
  auto cell = [&](int i, int j) { return b.prop("at c" + std::to_string(i) + "_" + std::to_string(j)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) cell(i, j);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (auto [di, dj] : {std::pair{0, 1}, std::pair{1, 0}, std::pair{0, -1}, std::pair{-1, 0}}) {
        const int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= n || nj >= n) continue;
        auto& a = b.action("move", {"c" + std::to_string(i) + "_" + std::to_string(j),
                                    "c" + std::to_string(ni) + "_" + std::to_string(nj)});
        a.precondition.positive = {cell(i, j)};
        a.effects.del = {cell(i, j)};
        a.effects.add = {cell(ni, nj)};
      }
  b.task.initial_true = {cell(0, 0)};
  b.task.goal.positive = {cell(n - 1, n - 1)};
  return b.task;
}

model::GroundTask counters_task(int n) {
  TaskBuilder b;
  const int cost = b.variable("total-cost", 0.0);
  for (int i = 0; i < n; ++i) {
    const int x = b.variable("x" + std::to_string(i), 0.0);
    auto& a = b.action("inc", {"c" + std::to_string(i)});
    a.precondition.numeric = {cmp(Comparison::LessEqual, var(x), num(n))};
    a.effects.numeric = {eff(NumericOp::Increase, x, num(1)), eff(NumericOp::Increase, cost, num(1))};
    b.task.goal.numeric.push_back(cmp(Comparison::GreaterEqual, var(x), num(i + 1)));
  }
  b.minimize(var(cost));
  return b.task;
}

model::SurveyProblemData two_leg_survey() {
  const auto n = [](const char* text) { return model::Number::parse(text); };
  model::SurveyProblemData d;
  d.name = "two";
  d.waypoints = {"start", "w0", "w1", "w2", "w3"};
  d.area_width = n("150");
  d.leg_length = n("60");
  d.uncertainty_survey = n("5");
  d.legs = {{"w0", "w1"}, {"w2", "w3"}};
  d.transits = {{"start", "w0", n("10"), n("1")},
                {"w1", "w3", n("15"), n("2")},
                {"w0", "w2", n("15"), n("2")},
                {"w3", "w1", n("15"), n("2")},
                {"w2", "w0", n("15"), n("2")}};
  for (const char* from : {"w0", "w1", "w2", "w3"})
    for (const char* to : {"w0", "w1", "w2", "w3"})
      if ((from[1] < '2') != (to[1] < '2')) d.gps_transits.push_back({from, to, n("140"), n("0.5")});
  return d;
}

ExhaustiveResult solve_exhaustively(const CompiledTask& task) {
  StateRegistry reg(task.words(), task.slots());
  std::vector<std::vector<std::pair<StateId, double>>> reverse;  // predecessor edges
  std::vector<bool> goal;
  std::vector<StateId> queue;
  auto visit = [&](const Word* b, const double* v) {
    auto [id, is_new] = reg.insert(b, v);
    if (is_new) {
      reverse.emplace_back();
      goal.push_back(task.is_goal(b, v));
      queue.push_back(id);
    }
    return id;
  };
  visit(task.initial_bits().data(), task.initial_values().data());
  std::vector<int> app;
  std::vector<Word> nb(task.words());
  std::vector<double> nv(task.slots());
  ApplyScratch scratch;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const StateId id = queue[q];
    StateBuffer state;
    reg.read(id, state);
    const std::vector<Word> b = state.bits;
    const std::vector<double> v = state.values;
    task.applicable_actions(b.data(), v.data(), app);
    for (int a : app) {
      double c = 0.0;
      if (!task.apply(a, b.data(), v.data(), nb.data(), nv.data(), c, scratch)) continue;
      const StateId to = visit(nb.data(), nv.data());
      reverse[to].emplace_back(id, c);
    }
  }
  ExhaustiveResult r;
  const std::size_t n = reg.size();
  r.cost_to_go.assign(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, StateId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> pq;
  for (StateId s = 0; s < n; ++s)
    if (goal[s]) {
      r.cost_to_go[s] = 0.0;
      pq.push({0.0, s});
    }
  while (!pq.empty()) {
    auto [d, s] = pq.top();
    pq.pop();
    if (d > r.cost_to_go[s]) continue;
    for (auto [p, c] : reverse[s])
      if (d + c < r.cost_to_go[p]) {
        r.cost_to_go[p] = d + c;
        pq.push({d + c, p});
      }
  }
  for (StateId s = 0; s < n; ++s) {
    StateBuffer state;
    reg.read(s, state);
    r.bits.push_back(state.bits);
    r.values.push_back(state.values);
  }
  return r;
}

model::GroundTask random_numeric_task(std::mt19937& rng, bool survey_like) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  TaskBuilder b;
  const int cost = b.variable("total-cost", 0.0);
  const int vars = survey_like ? 2 : pick(1, 2);
  std::vector<int> x;
  for (int i = 0; i < vars; ++i) x.push_back(b.variable("x" + std::to_string(i), pick(0, 2)));
  const auto any = [&] { return x[static_cast<std::size_t>(pick(0, vars - 1))]; };
  const int props = pick(1, 2);
  for (int p = 0; p < props; ++p) b.prop("p" + std::to_string(p));
  b.task.initial_true = {0};
  const int actions = pick(4, 7);
  for (int k = 0; k < actions; ++k) {
    auto& a = b.action("a" + std::to_string(k));
    const int used = b.prop("used a" + std::to_string(k));
    a.precondition.negative.push_back(used);
    a.effects.add.push_back(used);
    GroundExpression c = num(pick(1, 3));
    if (survey_like) {
      const int u = x[0], w = x[1];
      if (pick(0, 2) == 0) {  // a fix
        a.effects.numeric.push_back(eff(NumericOp::Assign, u, num(pick(0, 1))));
        c = num(pick(3, 6));
      } else {  // a leg
        a.precondition.numeric.push_back(cmp(Comparison::LessEqual, var(u), num(pick(4, 8))));
        a.effects.numeric.push_back(eff(NumericOp::Increase, u, num(pick(1, 3))));
        a.effects.numeric.push_back(eff(NumericOp::Increase, w, sub(num(10), var(u))));
        c = add(num(pick(1, 3)), mul(num(pick(0, 2)), var(u)));
      }
    } else {
      const int target = any(), source = any();
      switch (pick(0, 4)) {
        case 0:
          a.effects.numeric.push_back(eff(NumericOp::Increase, target, num(pick(1, 3))));
          break;
        case 1:
          a.effects.numeric.push_back(eff(NumericOp::Decrease, target, num(pick(1, 3))));
          break;
        case 2:
          a.effects.numeric.push_back(eff(NumericOp::Assign, target, num(pick(-3, 3))));
          break;
        case 3:
          if (source != target) a.effects.numeric.push_back(eff(NumericOp::Increase, target, var(source)));
          break;
        case 4:
          a.effects.numeric.push_back(eff(NumericOp::Assign, target, sub(num(pick(0, 4)), var(source))));
          break;
      }
      if (pick(0, 1)) {
        const Comparison cmp_kind = pick(0, 1) ? Comparison::LessEqual : Comparison::GreaterEqual;
        a.precondition.numeric.push_back(cmp(cmp_kind, var(any()), num(pick(-3, 3))));
      }
      // Seven actions at most keep |x| far below 1000: a cost of 1000 +- x stays positive.
      if (pick(0, 2) == 0) c = add(num(1000), mul(num(pick(0, 1) ? 1 : -1), var(any())));
    }
    if (pick(0, 2) == 0) a.precondition.positive.push_back(pick(0, props - 1));
    if (pick(0, 2) == 0) a.effects.add.push_back(pick(0, props - 1));
    if (pick(0, 3) == 0) a.effects.del.push_back(pick(0, props - 1));
    a.effects.numeric.push_back(eff(NumericOp::Increase, cost, c));
  }
  if (survey_like) {
    b.task.goal.numeric = {cmp(Comparison::GreaterEqual, var(x[1]), num(pick(10, 30)))};
  } else {
    const Comparison goal = pick(0, 1) ? Comparison::GreaterEqual : Comparison::LessEqual;
    b.task.goal.numeric = {cmp(goal, var(any()), num(pick(-5, 5)))};
  }
  b.minimize(var(cost));
  return b.task;
}

}  // namespace auvplan::planner::test
