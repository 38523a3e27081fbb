// auvplan validate: replay a plan on the lifted PDDL domain and problem with exact arithmetic (verify/validator.hpp)
// and print "valid, metric = X" or the first failure. Exit 0 valid, 1 invalid, 2 unreadable input.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <iostream>

#include "model/pddl_reader.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/output.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

namespace auvplan::cli {

namespace {

struct ValidateOptions {
  std::string domain;
  std::string problem;
  std::string plan;
  bool json = false;
};

int run_validate(const ValidateOptions& o) {
  const model::Domain domain = model::read_domain_file(o.domain);
  const model::Problem problem = read_problem_noting(o.problem, domain);
  const std::vector<verify::PlanStep> plan = verify::read_plan_file(o.plan);
  const verify::ValidationResult r = verify::validate(domain, problem, plan, {.keep_trace = false, .on_state = {}});
  if (o.json) {
    nlohmann::json j{{"valid", r.valid},   {"cost", nullptr},      {"cost_exact", nullptr},
                     {"failure", nullptr}, {"steps", plan.size()}, {"notes", r.notes}};
    if (r.metric) {
      j["cost"] = *r.metric_value();
      j["cost_exact"] = r.metric->exact_string();
    }
    if (r.failure) {
      j["failure"] = {{"step", r.failure->step},
                      {"action", r.failure->action},
                      {"line", r.failure->line},
                      {"message", r.failure->message()}};
    }
    std::cout << j.dump(2) << "\n";
  } else {
    for (const auto& note : r.notes) std::cout << "note: " << note << "\n";
    std::cout << (r.valid ? r.summary() : "invalid: " + r.summary()) << "\n";
  }
  return r.valid ? kSuccess : kNo;
}

}  // namespace

void register_validate_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Check a plan against a PDDL domain and problem with exact arithmetic (like VAL); print the metric");
  cmd->add_option("domain", options->domain, "PDDL domain file")->required();
  cmd->add_option("problem", options->problem, "PDDL problem file")->required();
  cmd->add_option("plan", options->plan, "IPC plan file ('(a x)' or 'T: (a x) [D]' lines, ';' comments)")->required();
  cmd->add_flag("--json", options->json, "Print one JSON object: valid, cost, cost_exact, failure, steps, notes");
  cmd->callback([options, &selected] { selected = [options] { return run_validate(*options); }; });
}

}  // namespace auvplan::cli
