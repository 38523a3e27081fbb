// auvplan domain: the survey domain, defined once in the DSL, printed as PDDL (and its invariants on request).
// Without an option it prints the default variant with the navigation model of issue 14 (the horizon's cap, legs
// credited at their end): the domain `generate` writes for a mission without generator.domain.
// --thesis-navigation drops the navigation model: the thesis's appendix B (with the variant's deadlock fix);
// --lanes adds the lane model of issue 15 to the navigation model.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <iostream>

#include "model/error.hpp"
#include "model/pddl_writer.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_domain_variant.hpp"
#include "planner/cli/commands.hpp"
#include "planner/cli/output.hpp"
#include "verify/invariant_file.hpp"

namespace auvplan::cli {

namespace {

struct DomainOptions {
  std::string variant;  // --domain NAME; "" = the flags below, or the default
  bool deadlock_free = false;
  bool comm_guard = false;
  bool deadlock_free_repaired = false;
  bool thesis_navigation = false;
  bool lanes = false;
  bool json = false;
  std::string output;
  std::string invariants_out;
};

model::SurveyDomainVariant chosen_variant(const DomainOptions& o) {
  if (!o.variant.empty()) {
    if (o.deadlock_free || o.deadlock_free_repaired)
      throw model::InputError(
          "--domain and --deadlock-free / --deadlock-free-repaired choose the same thing: give one");
    const auto v = model::survey_domain_variant(o.variant);
    if (!v)
      throw model::InputError("--domain: expected " + model::survey_domain_variant_names() + ", got '" + o.variant +
                              "'");
    return *v;
  }
  if (o.deadlock_free && o.deadlock_free_repaired)
    throw model::InputError("--deadlock-free and --deadlock-free-repaired are two variants: give one");
  if (o.deadlock_free) return model::SurveyDomainVariant::HasSurvey;
  if (o.deadlock_free_repaired) return model::SurveyDomainVariant::Repaired;
  return model::kDefaultSurveyDomainVariant;
}

int run_domain(const DomainOptions& o) {
  const model::SurveyDomainVariant variant = chosen_variant(o);
  const model::SurveyDomainOptions variant_options = model::domain_options(variant, o.comm_guard);
  if (o.lanes && o.thesis_navigation)
    throw model::InputError("--lanes builds on the navigation model: it cannot go with --thesis-navigation");
  const model::SurveyDomainOptions options = o.lanes               ? variant_options.with_lanes()
                                             : o.thesis_navigation ? variant_options
                                                                   : variant_options.with_navigation_model();
  const model::SurveyModel survey = model::survey_model(options);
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
                     {"variant", model::name(variant)},
                     {"default", variant == model::kDefaultSurveyDomainVariant},
                     {"deadlock_free", options.deadlock_free},
                     {"comm_guard", options.comm_guard},
                     {"deadlock_free_repaired", options.deadlock_free_repaired},
                     {"navigation_model", options.uncertainty_horizon},
                     {"lanes", options.lanes}};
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
  CLI::App* cmd = app.add_subcommand(
      "domain",
      "Print the survey domain (defined once in the DSL) as PDDL; by default the repaired variant, the one "
      "`generate` writes for a mission without generator.domain");
  cmd->add_option("--domain", options->variant,
                  "Variant: repaired (default; has_survey, and a transit must leave the next survey possible or end "
                  "the mission: width covered, no data on board), has_survey (the thesis's fix, section 6-2; loses "
                  "every plan that ends with a data hand-over) or original (appendix B, no fix)");
  cmd->add_flag("--deadlock-free", options->deadlock_free, "The same as --domain has_survey");
  cmd->add_flag("--deadlock-free-repaired", options->deadlock_free_repaired, "The same as --domain repaired");
  cmd->add_flag("--comm-guard", options->comm_guard, "Communicate only while the uncertainty is below comm_radius");
  cmd->add_flag("--thesis-navigation", options->thesis_navigation,
                "Without the navigation model of issue 14 (no max_uncertainty cap, legs credited at their start)");
  cmd->add_flag("--lanes", options->lanes,
                "The lane model of issue 15: coverage per lane with each leg's error relative to its neighbour, and "
                "GPS fixes in the middle of a leg (survey_fix_mid); docs/verification.md");
  cmd->add_option("-o,--output", options->output, "Write the PDDL to FILE instead of stdout");
  cmd->add_flag("--json", options->json, "Print a JSON summary (with the PDDL text unless -o is given)");
  cmd->add_option("--invariants-out", options->invariants_out,
                  "Also write the domain's invariants and assumptions ((:invariant NAME COND) lines) to FILE");
  cmd->callback([options, &selected] { selected = [options] { return run_domain(*options); }; });
}

}  // namespace auvplan::cli
