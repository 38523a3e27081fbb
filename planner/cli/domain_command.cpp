// auvplan domain: the survey domain, defined once in the DSL, printed as PDDL (and its invariants on request).
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <iostream>

#include "model/pddl_writer.hpp"
#include "model/survey_domain.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/output.hpp"
#include "verify/invariant_file.hpp"

namespace auvplan::cli {

namespace {

struct DomainOptions {
  bool deadlock_free = false;
  bool comm_guard = false;
  bool deadlock_free_repaired = false;
  bool json = false;
  std::string output;
  std::string invariants_out;
};

int run_domain(const DomainOptions& o) {
  const model::SurveyModel survey = model::survey_model({.deadlock_free = o.deadlock_free, .comm_guard = o.comm_guard,
                                                        .deadlock_free_repaired = o.deadlock_free_repaired});
  const model::Domain& domain = survey.domain;
  if (!o.invariants_out.empty())
    write_text_output(o.invariants_out, verify::write_invariants({survey.invariants, survey.assumptions}));
  const std::string pddl = model::write_domain(domain);
  if (o.json) {
    if (!o.output.empty()) write_text_output(o.output, pddl);
    nlohmann::json j{{"domain", domain.name},
                     {"requirements", domain.requirements},
                     {"predicates", domain.predicates.size()},
                     {"functions", domain.functions.size()},
                     {"actions", domain.actions.size()},
                     {"deadlock_free", o.deadlock_free},
                     {"comm_guard", o.comm_guard},
                     {"deadlock_free_repaired", o.deadlock_free_repaired}};
    if (o.output.empty()) {
      j["pddl"] = pddl;
    } else {
      j["output"] = o.output;
    }
    std::cout << j.dump(2) << "\n";
    return kSuccess;
  }
  write_text_output(o.output, pddl);
  return kSuccess;
}

}  // namespace

void register_domain_command(CLI::App& app, CommandAction& selected) {
  auto options = std::make_shared<DomainOptions>();
  CLI::App* cmd = app.add_subcommand("domain", "Print the survey domain (defined once in the DSL) as PDDL");
  cmd->add_flag("--deadlock-free", options->deadlock_free, "Add has_survey: no transit to a fully surveyed waypoint");
  cmd->add_flag("--deadlock-free-repaired", options->deadlock_free_repaired,
                "has_survey, and a transit must leave the next survey possible or end the mission (width covered, "
                "no data on board): deadlock_free without its lost plans");
  cmd->add_flag("--comm-guard", options->comm_guard, "Communicate only while the uncertainty is below comm_radius");
  cmd->add_option("-o,--output", options->output, "Write the PDDL to FILE instead of stdout");
  cmd->add_flag("--json", options->json, "Print a JSON summary (with the PDDL text unless -o is given)");
  cmd->add_option("--invariants-out", options->invariants_out,
                  "Also write the domain's invariants and assumptions ((:invariant NAME COND) lines) to FILE");
  cmd->callback([options, &selected] { selected = [options] { return run_domain(*options); }; });
}

}  // namespace auvplan::cli
