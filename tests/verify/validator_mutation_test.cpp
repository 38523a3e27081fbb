// Mutation test of the validator (issue 7): valid plans (found by the planner on survey problems and IPC 2023
// instances, and the hand plan of tests/verify/data) are corrupted by swapping two adjacent steps, dropping a step or
// duplicating one. Each mutant is judged twice: by the lifted exact validator, and by an independent replay on the
// ground task (the planner's compiled semantics, doubles). They must agree: a mutant the replay finds inapplicable at
// step k is rejected by the validator at exactly step k; one that ends short of the goal is rejected at the goal; a
// mutant that is still a valid plan is accepted with the replay's metric.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "planner/compiled_task.hpp"
#include "planner/planner.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
namespace fs = std::filesystem;

namespace {

// What the ground replay says about a sequence of action strings.
struct Replay {
  std::size_t failed_step = 0;  // 1-based first inapplicable step; 0 when every step applied
  bool goal = false;            // the goal holds at the end (every step applied)
  double metric = 0.0;          // the metric at the end (plan length without a metric)
};

Replay ground_replay(const planner::CompiledTask& task, const model::GroundTask& ground,
                     const std::vector<std::string>& plan) {
  std::map<std::string, int> id;
  for (std::size_t a = 0; a < ground.actions.size(); ++a) id[ground.actions[a].to_string()] = static_cast<int>(a);
  std::vector<planner::Word> bits = task.initial_bits(), next_bits(bits.size());
  std::vector<double> values = task.initial_values(), next_values(values.size());
  planner::ApplyScratch scratch;
  double g = 0.0;
  Replay r;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto it = id.find(plan[i]);
    double c = 0.0;
    // An action the grounder pruned is unreachable, hence inapplicable wherever it occurs.
    if (it == id.end() || !task.applicable(it->second, bits.data(), values.data()) ||
        !task.apply(it->second, bits.data(), values.data(), next_bits.data(), next_values.data(), c, scratch)) {
      r.failed_step = i + 1;
      return r;
    }
    g += c;
    bits.swap(next_bits);
    values.swap(next_values);
  }
  r.goal = task.is_goal(bits.data(), values.data());
  r.metric = ground.metric ? task.metric_value(g) : static_cast<double>(plan.size());
  return r;
}

struct Instance {
  std::string name;
  model::Domain domain;
  model::Problem problem;
};

std::vector<std::string> planner_plan(const model::GroundTask& ground, const planner::CompiledTask& task) {
  planner::PlannerOptions o;
  o.algorithm = planner::Algorithm::Greedy;
  o.limits.time_limit_s = 60.0;
  const planner::SearchResult r = planner::solve(task, o);
  std::vector<std::string> plan;
  if (r.plan)
    for (int a : r.plan->actions) plan.push_back(ground.actions[a].to_string());
  return plan;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

model::SurveyProblemData three_legs() {
  model::SurveyProblemData d;
  d.name = "three_legs";
  d.waypoints = {"start", "a0", "a1", "b0", "b1", "c0", "c1"};
  d.areas = {"r0"};
  d.area_width = model::Number::parse("250");
  d.leg_length = model::Number::parse("300");
  d.uncertainty_survey = model::Number::parse("5.5");
  d.legs = {{"a0", "a1"}, {"b0", "b1"}, {"c0", "c1"}};
  auto n = [](const char* t) { return model::Number::parse(t); };
  d.transits = {{"start", "a0", n("40"), n("1.5")}, {"start", "c1", n("90.5"), n("3")}, {"a1", "b1", n("55"), n("2")},
                {"a0", "b0", n("60"), n("2.25")},   {"b0", "c0", n("52.5"), n("2")}, {"b1", "c1", n("50"), n("2")},
                {"c0", "b1", n("70"), n("2.5")},    {"a1", "c0", n("110"), n("4")}};
  d.revisits = {{"b1", "c0", "r0", n("130"), n("4.5")}};
  return d;
}

}  // namespace

TEST_CASE("mutated plans: the validator rejects each at the step an independent ground replay fails") {
  std::vector<Instance> instances;
  {
    const model::Domain d = model::read_domain_file(AUVPLAN_SOURCE_DIR "/tests/model/data/appendix_b_domain.pddl");
    instances.push_back({"two_legs", d,
                         model::read_problem(slurp(AUVPLAN_SOURCE_DIR "/tests/verify/data/two_legs.pddl"), d)});
    model::SurveyDomainOptions options;
    options.deadlock_free = true;
    instances.push_back({"three_legs", model::survey_domain(options), model::survey_problem(three_legs(), options)});
  }
  const fs::path ipc = fs::path(AUVPLAN_SHARED_DIR) / "benchmarks/ipc2023-numeric";
  for (const char* name : {"counters", "sailing", "farmland", "fo-counters", "zenotravel", "rover"}) {
    if (!fs::exists(ipc / name / "domain.pddl")) continue;
    const model::Domain d = model::read_domain_file((ipc / name / "domain.pddl").string());
    instances.push_back({name, d, model::read_problem_file((ipc / name / "instances/pfile1.pddl").string(), d)});
  }

  std::size_t mutants = 0, still_valid = 0, rejected_at_step = 0, rejected_at_goal = 0;
  for (const Instance& inst : instances) {
    INFO(inst.name);
    const model::GroundTask ground = model::ground(inst.domain, inst.problem);
    const planner::CompiledTask task(ground);
    std::vector<std::string> plan = planner_plan(ground, task);
    if (inst.name == "two_legs") {  // the hand plan of tests/verify/data, whose times and durations are ignored
      plan.clear();
      for (const auto& s : verify::read_plan_file(AUVPLAN_SOURCE_DIR "/tests/verify/data/two_legs.plan"))
        plan.push_back(s.to_string());
    }
    REQUIRE(plan.size() >= 2);
    const verify::ValidationResult original = verify::validate(inst.domain, inst.problem,
                                                               verify::plan_from_action_strings(plan));
    REQUIRE(original.valid);

    std::vector<std::vector<std::string>> corrupted;
    for (std::size_t i = 0; i < plan.size(); ++i) {
      std::vector<std::string> drop = plan, dup = plan;
      drop.erase(drop.begin() + static_cast<long>(i));
      dup.insert(dup.begin() + static_cast<long>(i), plan[i]);
      corrupted.push_back(drop);
      corrupted.push_back(dup);
      if (i + 1 < plan.size() && plan[i] != plan[i + 1]) {
        std::vector<std::string> swap = plan;
        std::swap(swap[i], swap[i + 1]);
        corrupted.push_back(swap);
      }
    }
    for (const auto& m : corrupted) {
      const Replay expect = ground_replay(task, ground, m);
      const verify::ValidationResult got = verify::validate(inst.domain, inst.problem, verify::plan_from_action_strings(m));
      ++mutants;
      CAPTURE(got.summary());
      if (expect.failed_step != 0) {
        ++rejected_at_step;
        REQUIRE_FALSE(got.valid);
        CHECK(got.failure->step == expect.failed_step);
        CHECK(got.failure->action == m[expect.failed_step - 1]);
      } else if (!expect.goal) {
        ++rejected_at_goal;
        REQUIRE_FALSE(got.valid);
        CHECK(got.failure->kind == verify::ValidationFailure::Kind::GoalFalse);
        CHECK(got.failure->step == 0);
      } else {
        ++still_valid;
        REQUIRE(got.valid);
        REQUIRE(got.metric_value().has_value() == ground.metric.has_value());
        const double metric = got.metric_value().value_or(static_cast<double>(m.size()));
        CHECK(metric == doctest::Approx(expect.metric).epsilon(1e-9));
      }
    }
  }
  MESSAGE(mutants << " mutants over " << instances.size() << " instances: " << rejected_at_step
                  << " rejected at a step, " << rejected_at_goal << " at the goal, " << still_valid << " still valid");
  // Every kind of verdict occurs, so none of the three branches above is vacuous.
  CHECK(rejected_at_step > 0);
  CHECK(rejected_at_goal > 0);
  CHECK(still_valid > 0);
}
