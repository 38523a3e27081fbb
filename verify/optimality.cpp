#include "verify/optimality.hpp"

#include <algorithm>
#include <chrono>

#include "verify/ground_encoder.hpp"
#include "verify/z3_run.hpp"

namespace auvplan::verify {

std::string to_string(OptimalityResult::Status s) {
  switch (s) {
    case OptimalityResult::Status::Proven: return "proven";
    case OptimalityResult::Status::Improved: return "improved";
    case OptimalityResult::Status::Unknown: return "unknown";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

z3::expr real(z3::context& ctx, const Rational& r) {
  const std::string den = r.denominator();
  return ctx.real_val((den == "1" ? r.numerator() : r.numerator() + "/" + den).c_str());
}

Rational rational_of(const z3::expr& v) {
  const std::string s = Z3_get_numeral_string(v.ctx(), v);
  const auto slash = s.find('/');
  if (slash == std::string::npos) return Rational::fraction(s, "1");
  return Rational::fraction(s.substr(0, slash), s.substr(slash + 1));
}

// Solver holding "a plan of at most `bound` steps reaching the goal"; cost = the metric at the last step.
struct PlanQuery {
  z3::context ctx;
  detail::GroundEncoder enc;
  z3::solver solver;
  z3::expr cost;
  int bound;

  PlanQuery(const model::GroundTask& task, int k)
      : enc(ctx, task, true), solver(ctx), cost(ctx.real_val(0)), bound(k) {
    // Z3 4.8.12's older arithmetic solver: 4.7 s instead of 18.3 s CPU on the four-leg bench certificate, 35 s
    // instead of more than 200 s on five legs (docs/verification.md). The script says so for `z3 FILE` re-checks.
    z3::params p(ctx);
    p.set("arith.solver", 2u);
    solver.set(p);
    solver.add(enc.initial());
    for (int t = 0; t < k; ++t) solver.add(enc.transition(t));
    solver.add(enc.goal(k));
    cost = enc.metric(k);
  }

  // The plan and its cost from the solver's model.
  std::pair<std::vector<int>, Rational> read() {
    const z3::model m = solver.get_model();
    return {enc.plan(m, bound), rational_of(m.eval(cost, true))};
  }
};

std::vector<std::string> names(const model::GroundTask& task, const std::vector<int>& ids) {
  std::vector<std::string> out;
  for (int id : ids) out.push_back(task.actions[static_cast<std::size_t>(id)].to_string());
  return out;
}

// cost < claimed - tolerance within the query's bound.
OptimalityResult cheaper_than(PlanQuery& q, const model::GroundTask& task, const Rational& claimed,
                              const CostOptions& options) {
  const auto start = Clock::now();
  OptimalityResult r;
  r.bound = q.bound;
  r.tolerance = options.tolerance;
  r.claimed = claimed;
  q.solver.push();
  q.solver.add(q.cost < real(q.ctx, claimed - options.tolerance));
  r.smt2 = "; auvplan optimality: no plan of at most " + std::to_string(q.bound) + " steps with cost < " +
           claimed.to_string() + " - " + options.tolerance.to_string() + " (unsat = proven)\n" +
           "(set-option :smt.arith.solver 2)\n" + q.solver.to_smt2();
  const detail::SolverAnswer a = detail::run_solver(q.solver, options.timeout_ms);
  if (a.result == z3::unsat) r.status = OptimalityResult::Status::Proven;
  if (a.result == z3::unknown) r.reason = a.reason;
  if (a.result == z3::sat) {
    r.status = OptimalityResult::Status::Improved;
    auto [plan, cost] = q.read();
    r.better_actions = plan;
    r.better_plan = names(task, plan);
    r.better_cost = cost;
  }
  q.solver.pop();
  r.time_s = since(start);
  return r;
}

}  // namespace

OptimalityResult certify_cost(const model::GroundTask& task, const Rational& claimed, const CostOptions& options) {
  const auto start = Clock::now();
  PlanQuery q(task, options.bound);
  OptimalityResult r = cheaper_than(q, task, claimed, options);
  r.time_s = since(start);
  return r;
}

SmtPlanResult smt_cheapest_plan(const model::GroundTask& task, const CostOptions& options) {
  const auto start = Clock::now();
  SmtPlanResult r;
  PlanQuery q(task, options.bound);
  auto finish = [&]() {
    r.time_s = since(start);
    return r;
  };
  const detail::SolverAnswer first = detail::run_solver(q.solver, options.timeout_ms);
  ++r.queries;
  if (first.result == z3::unsat) {
    r.status = SmtPlanResult::Status::NoPlanWithinBound;
    return finish();
  }
  if (first.result == z3::unknown) {
    r.reason = first.reason;
    return finish();
  }
  auto [plan, cost] = q.read();
  r.actions = plan;
  r.cost = cost;
  // Bisection on "cost <= mid": sat lowers hi to the plan found, unsat raises lo to mid.
  std::optional<Rational> lo;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Rational& hi = *r.cost;
    // Bisect down to the tolerance, or (tolerance 0) to about 1/1024 of the cost: the strict queries below close it.
    const Rational scale = (hi.sign() < 0 ? -hi : hi) + Rational(1);
    const Rational gap = std::max(options.tolerance, scale / Rational(1024));
    if (lo && hi - *lo <= gap) break;
    Rational mid;
    if (lo) {
      mid = (*lo + hi) / Rational(2);
    } else {
      mid = hi.sign() > 0 ? Rational(0) : hi - (hi.sign() < 0 ? -hi : Rational(1));
    }
    q.solver.push();
    q.solver.add(q.cost <= real(q.ctx, mid));
    const detail::SolverAnswer a = detail::run_solver(q.solver, options.timeout_ms);
    ++r.queries;
    if (a.result == z3::sat) {
      auto [p, c] = q.read();
      r.actions = p;
      r.cost = c;
    }
    q.solver.pop();
    if (a.result == z3::unsat) lo = mid;
    if (a.result == z3::unknown) {
      r.reason = a.reason;
      r.plan = names(task, r.actions);
      return finish();
    }
  }
  // Close with the certificate query; a strictly cheaper plan (possible with tolerance 0) restarts it.
  while (true) {
    OptimalityResult c = cheaper_than(q, task, *r.cost, options);
    ++r.queries;
    if (c.status == OptimalityResult::Status::Improved) {
      r.actions = c.better_actions;
      r.cost = *c.better_cost;
      continue;
    }
    r.certificate = c;
    if (c.status == OptimalityResult::Status::Proven) r.status = SmtPlanResult::Status::Optimal;
    else r.reason = c.reason;
    break;
  }
  r.plan = names(task, r.actions);
  return finish();
}

}  // namespace auvplan::verify
