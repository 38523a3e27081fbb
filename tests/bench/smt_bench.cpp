// smt_bench: the verification targets of issue 8, measured (docs/verification.md has the results).
//   1. every lifted invariant obligation of the survey domain (original, deadlock_free, comm_guard);
//   2. deadlock search on the original domain, thesis-size problem (5 legs, all action types); the loss check
//      of both deadlock options on 2 and 3 legs;
//   3. bounded optimality certificates of the heuristic planner's plans, 2, 3, ... legs with every action type,
//      bound = the proven execution-length bound (so each certificate covers every plan), until the total time
//      passes the budget (default 600 s).
// Usage: smt_bench [budget_s]
#include <chrono>
#include <ctime>
#include <cstdlib>
#include <iostream>

#include "model/grounding.hpp"
#include "model/survey_domain.hpp"
#include "planner/planner.hpp"
#include "survey_bench_problems.hpp"
#include "verify/deadlock.hpp"
#include "verify/invariants.hpp"
#include "verify/loss.hpp"
#include "verify/optimality.hpp"

using namespace auvplan;

int main(int argc, char** argv) {
  const double budget = argc > 1 ? std::atof(argv[1]) : 600.0;
  const int first_legs = argc > 2 ? std::atoi(argv[2]) : 2;
  const bool only_certificates = argc > 3;
  if (!only_certificates)
  for (const auto& [name, options] : {std::pair{"original", model::SurveyDomainOptions{}},
                                      std::pair{"deadlock_free", model::SurveyDomainOptions{.deadlock_free = true}},
                                      std::pair{"deadlock_free_repaired",
                                                model::SurveyDomainOptions{.deadlock_free_repaired = true}},
                                      std::pair{"comm_guard", model::SurveyDomainOptions{.comm_guard = true}}}) {
    const model::SurveyModel m = model::survey_model(options);
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu = std::clock();
    const auto results = verify::prove_preservation(m.domain, m.invariants, m.assumptions);
    const double cpu_s = double(std::clock() - cpu) / CLOCKS_PER_SEC;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    int proven = 0;
    for (const auto& r : results) proven += r.verdict == verify::Verdict::Proven;
    std::cout << "invariants " << name << ": " << proven << "/" << results.size() << " proven, " << wall
              << " s wall, " << cpu_s << " s CPU (generation + solving)\n";
  }

  const bench::SurveyShape all{.legs = 5, .gps = true, .revisit = true, .comm = true};
  if (!only_certificates) {
    const model::Domain domain = model::survey_domain();
    const model::GroundTask task = model::ground(domain, model::survey_problem(bench::survey_bench_problem(all)));
    const std::clock_t cpu = std::clock();
    const verify::DeadlockResult r = verify::find_deadlock(task, {.bound = 12});
    std::cout << "deadlock original " << all.name() << " (" << task.actions.size() << " actions): "
              << verify::to_string(r.status) << " at depth " << r.bound << " in " << r.time_s << " s wall, "
              << double(std::clock() - cpu) / CLOCKS_PER_SEC << " s CPU\n";
    const model::SurveyDomainOptions fixed{.deadlock_free = true};
    const model::GroundTask t2 =
        model::ground(model::survey_domain(fixed), model::survey_problem(bench::survey_bench_problem(all), fixed));
    const verify::DeadlockResult r2 = verify::find_deadlock(t2, {.bound = 12});
    std::cout << "deadlock deadlock_free " << all.name() << ": " << verify::to_string(r2.status) << " at depth "
              << r2.bound << " in " << r2.time_s << " s\n";
    // Item 8: does an option lose plans? Two and three legs, every action type; both options against the original.
    for (const int legs : {2, 3}) {
      bench::SurveyShape shape = all;
      shape.legs = legs;
      const model::GroundTask original = model::ground(model::survey_domain(),
                                                       model::survey_problem(bench::survey_bench_problem(shape)));
      for (const auto& [name, options] :
           {std::pair{"deadlock_free", model::SurveyDomainOptions{.deadlock_free = true}},
            std::pair{"deadlock_free_repaired", model::SurveyDomainOptions{.deadlock_free_repaired = true}}}) {
        const model::GroundTask with = model::ground(model::survey_domain(options),
                                                     model::survey_problem(bench::survey_bench_problem(shape), options));
        const std::clock_t c = std::clock();
        const verify::LossResult l = verify::check_loss(original, with, {.timeout_ms = 120000});
        const verify::DeadlockResult d = verify::find_deadlock(with, {.bound = 4 * legs + 4});
        std::cout << "loss " << name << " " << shape.name() << ": " << verify::to_string(l.status)
                  << (l.global ? " (global)" : "") << ", " << l.iterations << " candidates, " << l.time_s
                  << " s wall; deadlock " << verify::to_string(d.status) << " at depth " << d.bound << "; "
                  << double(std::clock() - c) / CLOCKS_PER_SEC << " s CPU for both\n";
      }
    }
  }

  double spent = 0;
  for (int legs = first_legs; spent < budget; ++legs) {
    bench::SurveyShape shape = all;
    shape.legs = legs;
    const model::GroundTask task =
        model::ground(model::survey_domain(), model::survey_problem(bench::survey_bench_problem(shape)));
    const planner::CompiledTask compiled(task);
    planner::PlannerOptions po;
    po.limits.time_limit_s = 60;
    const auto start = std::chrono::steady_clock::now();
    const planner::SearchResult plan = planner::solve(compiled, po);
    const double plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!plan.plan) {
      std::cout << shape.name() << ": no plan from the heuristic planner\n";
      break;
    }
    const auto bound = verify::execution_length_bound(task, 4 * legs + 4);
    const double bound_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - plan_s;
    // The planner's double cost, rounded to 6 decimals, minus the tolerance 1e-6: exact enough for a claim.
    char text[64];
    std::snprintf(text, sizeof text, "%.6f", plan.plan->cost);
    const verify::Rational claimed(model::Number::parse(text));
    const std::clock_t certificate_cpu = std::clock();
    const verify::OptimalityResult r = verify::certify_cost(
        task, claimed,
        {.bound = bound ? *bound : 2 * legs + 1, .tolerance = verify::Rational(model::Number::parse("0.001")),
         .timeout_ms = static_cast<unsigned>((budget - spent) * 1000) + 1000});
    spent += plan_s + bound_s + r.time_s;
    std::cout << shape.name() << " (" << task.actions.size() << " actions): planner cost " << text
              << (plan.optimal ? " (optimal)" : "") << " in " << plan_s << " s; length bound "
              << (bound ? std::to_string(*bound) : "?") << " in " << bound_s << " s; certificate "
              << verify::to_string(r.status) << " in " << r.time_s << " s wall, "
              << double(std::clock() - certificate_cpu) / CLOCKS_PER_SEC << " s CPU"
              << (r.better_cost ? " better " + r.better_cost->to_string() : "")
              << (r.reason.empty() ? "" : " (" + r.reason + ")") << "\n";
    if (r.status == verify::OptimalityResult::Status::Unknown) break;
  }
  return 0;
}
