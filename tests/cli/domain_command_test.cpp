#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "tests/cli/run_program.hpp"

using auvplan::cli_test::run_auvplan;
using auvplan::cli_test::temporary_file;
using namespace auvplan::model;

TEST_CASE("auvplan domain prints PDDL that reads back as the DSL's domain, for every option") {
  for (const bool deadlock_free : {false, true}) {
    for (const bool comm_guard : {false, true}) {
      std::vector<std::string> args{"domain", "--domain", deadlock_free ? "has_survey" : "original"};
      if (comm_guard) args.push_back("--comm-guard");
      const auto r = run_auvplan(args);
      CAPTURE(r.err);
      REQUIRE(r.exit_code == 0);
      const Domain read = read_domain(r.out, "auvplan-domain-output");
      CHECK(read ==
            survey_domain(
                SurveyDomainOptions{.deadlock_free = deadlock_free, .comm_guard = comm_guard}.with_navigation_model()));
      // --thesis-navigation: appendix B's navigation model (no cap, legs credited at their start).
      args.push_back("--thesis-navigation");
      const auto t = run_auvplan(args);
      REQUIRE(t.exit_code == 0);
      CHECK(read_domain(t.out, "auvplan-domain-output") ==
            survey_domain({.deadlock_free = deadlock_free, .comm_guard = comm_guard}));
    }
  }
}

TEST_CASE("auvplan domain without an option prints the default, repaired, the variant generate writes") {
  const auto r = run_auvplan({"domain"});
  REQUIRE(r.exit_code == 0);
  CHECK(read_domain(r.out, "auvplan-domain-output") ==
        survey_domain(SurveyDomainOptions{.deadlock_free_repaired = true}.with_navigation_model()));
  CHECK(run_auvplan({"domain", "--domain", "repaired"}).out == r.out);
  CHECK(run_auvplan({"domain", "--deadlock-free-repaired"}).out == r.out);
  CHECK(run_auvplan({"domain", "--deadlock-free"}).out == run_auvplan({"domain", "--domain", "has_survey"}).out);
  const auto j = nlohmann::json::parse(run_auvplan({"domain", "--json"}).out);
  CHECK(j["variant"] == "repaired");
  CHECK(j["default"] == true);
  const auto o = nlohmann::json::parse(run_auvplan({"domain", "--domain", "original", "--json"}).out);
  CHECK(o["variant"] == "original");
  CHECK(o["default"] == false);
  const auto bad = run_auvplan({"domain", "--domain", "fixed"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--domain: expected \"repaired\", \"has_survey\" or \"original\", got 'fixed'") !=
        std::string::npos);
  CHECK(run_auvplan({"domain", "--domain", "original", "--deadlock-free"}).exit_code == 2);
  CHECK(run_auvplan({"domain", "--deadlock-free", "--deadlock-free-repaired"}).exit_code == 2);
}

TEST_CASE("auvplan domain -o writes the file; --json summarises") {
  const std::string out = temporary_file("domain.pddl", "");
  const auto r = run_auvplan({"domain", "--deadlock-free", "-o", out, "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["actions"] == 5);
  CHECK(j["predicates"] == 9);
  CHECK(j["deadlock_free"] == true);
  CHECK(j["variant"] == "has_survey");
  CHECK(j["output"] == out);
}

TEST_CASE("unknown options and subcommands are bad input") {
  CHECK(run_auvplan({"domain", "--no-such-flag"}).exit_code == 2);
  CHECK(run_auvplan({"no-such-command"}).exit_code == 2);
  CHECK(run_auvplan({}).exit_code == 2);
  CHECK(run_auvplan({"--help"}).exit_code == 0);
}

TEST_CASE("auvplan domain --deadlock-free-repaired prints the repaired option (disjunctive transit guards)") {
  const auto r = run_auvplan({"domain", "--deadlock-free-repaired", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["deadlock_free_repaired"] == true);
  CHECK(j["predicates"] == 9);  // has_survey, as with --deadlock-free
  const Domain read = read_domain(j["pddl"].get<std::string>(), "auvplan-domain-output");
  CHECK(read == survey_domain(SurveyDomainOptions{.deadlock_free_repaired = true}.with_navigation_model()));
  CHECK(j["navigation_model"] == true);
  CHECK(j["pddl"].get<std::string>().find(":disjunctive-preconditions") != std::string::npos);
}

TEST_CASE(
    "auvplan domain --lanes prints the lane model, which reads back as the DSL's; not with the thesis's navigation") {
  for (const std::string variant : {"repaired", "has_survey", "original"}) {
    CAPTURE(variant);
    const auto r = run_auvplan({"domain", "--domain", variant, "--lanes"});
    REQUIRE(r.exit_code == 0);
    const Domain read = read_domain(r.out, "auvplan-domain-output");
    const SurveyDomainOptions options{.deadlock_free = variant == "has_survey",
                                      .deadlock_free_repaired = variant == "repaired"};
    CHECK(read == survey_domain(options.with_lanes()));
    CHECK(read.find_action("survey_fix_mid") != nullptr);
    CHECK(read.find_function("total_width") == nullptr);  // coverage is per lane, not a width sum
  }
  const auto both = run_auvplan({"domain", "--lanes", "--thesis-navigation"});
  CHECK(both.exit_code != 0);
  CHECK(both.err.find("--lanes") != std::string::npos);
}
