// auvplan ground: parse a PDDL domain and problem, ground them, and report the size of the ground task.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <iostream>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/output.hpp"

namespace auvplan::cli {

namespace {

struct GroundOptions {
  std::string domain;
  std::string problem;
  bool json = false;
};

int run_ground(const GroundOptions& o) {
  const model::Domain domain = model::read_domain_file(o.domain);
  const model::Problem problem = read_problem_noting(o.problem, domain);
  const model::GroundTask task = model::ground(domain, problem);
  const model::GroundingStatistics& s = task.statistics;
  if (o.json) {
    const nlohmann::json j{{"domain", task.domain_name},
                           {"problem", task.problem_name},
                           {"facts", s.facts},
                           {"numeric_variables", s.numeric_variables},
                           {"actions", s.actions},
                           {"actions_before_pruning", s.actions_before_pruning},
                           {"static_facts", s.static_facts},
                           {"static_fluents", s.static_fluents},
                           {"time_s", s.time_s}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "domain " << task.domain_name << ", problem " << task.problem_name << "\n"
              << "facts: " << s.facts << "\n"
              << "numeric variables: " << s.numeric_variables << "\n"
              << "actions: " << s.actions << " (of " << s.actions_before_pruning << " before pruning)\n"
              << "static facts folded: " << s.static_facts << ", static fluents folded: " << s.static_fluents << "\n"
              << "time: " << s.time_s << " s\n";
  }
  return kSuccess;
}

}  // namespace

void register_ground_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<GroundOptions>();
  CLI::App* cmd = app.add_subcommand("ground", "Parse and ground a PDDL domain and problem; print the task's size");
  cmd->add_option("domain", options->domain, "PDDL domain file")->required();
  cmd->add_option("problem", options->problem, "PDDL problem file")->required();
  cmd->add_flag("--json", options->json, "Print one JSON object");
  cmd->callback([options, &selected] { selected = [options] { return run_ground(*options); }; });
}

}  // namespace auvplan::cli
