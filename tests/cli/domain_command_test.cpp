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
      std::vector<std::string> args{"domain"};
      if (deadlock_free) args.push_back("--deadlock-free");
      if (comm_guard) args.push_back("--comm-guard");
      const auto r = run_auvplan(args);
      CAPTURE(r.err);
      REQUIRE(r.exit_code == 0);
      const Domain read = read_domain(r.out, "auvplan-domain-output");
      CHECK(read == survey_domain({.deadlock_free = deadlock_free, .comm_guard = comm_guard}));
    }
  }
}

TEST_CASE("auvplan domain -o writes the file; --json summarises") {
  const std::string out = temporary_file("domain.pddl", "");
  const auto r = run_auvplan({"domain", "--deadlock-free", "-o", out, "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["actions"] == 5);
  CHECK(j["predicates"] == 9);
  CHECK(j["deadlock_free"] == true);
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
  CHECK(read == survey_domain({.deadlock_free_repaired = true}));
  CHECK(j["pddl"].get<std::string>().find(":disjunctive-preconditions") != std::string::npos);
}
