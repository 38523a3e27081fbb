#include "test_tasks.hpp"

#include <limits>
#include <queue>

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
                         eff(NumericOp::Increase, u, num(3)),
                         eff(NumericOp::Increase, width, sub(num(10), var(u)))};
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
    std::vector<Word> b(reg.get(id).bits, reg.get(id).bits + task.words());
    std::vector<double> v(reg.get(id).values, reg.get(id).values + task.slots());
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
    r.bits.emplace_back(reg.get(s).bits, reg.get(s).bits + task.words());
    r.values.emplace_back(reg.get(s).values, reg.get(s).values + task.slots());
  }
  return r;
}

}  // namespace auvplan::planner::test
