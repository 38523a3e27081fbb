#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "model/pddl_writer.hpp"
#include "model/survey_domain.hpp"
#include "tests/cli/run_program.hpp"
#include "tests/verify/smt_problems.hpp"

using auvplan::cli_test::run_auvplan;
using auvplan::cli_test::temporary_file;
using namespace auvplan;

namespace {
// The two-leg hand-over problem (tests/verify/smt_problems.hpp) as a PDDL file for the given options.
std::string handover_file(const model::SurveyDomainOptions& options, const std::string& name) {
  return temporary_file(name, model::write_problem(test::handover_problem(options), model::survey_domain(options)));
}
}  // namespace

TEST_CASE("auvplan verify --loss-check: has_survey loses the hand-over plan (exit 1, the counterexample)") {
  const std::string problem = handover_file({.deadlock_free = true}, "verify_loss_deadlock_free.pddl");
  const auto r = run_auvplan({"verify", "survey", problem, "--deadlock-free", "--loss-check", "survey", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 1);
  const auto j = nlohmann::json::parse(r.out)["loss"];
  CHECK(j["result"] == "lost");
  CHECK(j["global"] == true);
  CHECK(j["prefix_bound"] == 4);
  CHECK(j["suffix_bound"] == 5);
  const auto& c = j["counterexample"];
  REQUIRE(c["original_suffix"].is_array());
  REQUIRE_FALSE(c["original_suffix"].empty());
  CHECK(c["original_suffix"].back().get<std::string>().rfind("(transit_comm ", 0) == 0);
  CHECK(c["option_cost"].is_null());
  CHECK(c["values"].contains("(total_data)"));

  // The text form names the state and the forbidden suffix.
  const auto t = run_auvplan({"verify", "survey", problem, "--deadlock-free", "--loss-check", "survey"});
  CHECK(t.exit_code == 1);
  CHECK(t.out.find("loss check: lost") != std::string::npos);
  CHECK(t.out.find("the option cannot reach the goal from there within 5 steps") != std::string::npos);
}

TEST_CASE("auvplan verify --loss-check: the repaired option loses nothing and is deadlock-free (exit 0)") {
  const std::string problem = handover_file({.deadlock_free_repaired = true}, "verify_loss_repaired.pddl");
  const auto r = run_auvplan(
      {"verify", "survey", problem, "--deadlock-free-repaired", "--loss-check", "survey", "--deadlock", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["loss"]["result"] == "loss_free");
  CHECK(j["loss"]["global"] == true);
  CHECK(j["deadlock"]["result"] == "proven_free");
  CHECK(j["deadlock"]["longest_execution"] == 5);
}

TEST_CASE("auvplan verify --loss-check: bad input exits 2") {
  const std::string problem = handover_file({.deadlock_free = true}, "verify_loss_bad.pddl");
  CHECK(run_auvplan({"verify", "survey", "--deadlock-free", "--loss-check", "survey"}).exit_code == 2);
  CHECK(run_auvplan({"verify", "survey", problem, "--deadlock-free", "--loss-check", "/no/such/domain.pddl"})
            .exit_code == 2);
  CHECK(run_auvplan({"verify", "survey", problem, "--deadlock-free", "--loss-check"}).exit_code == 2);
}

TEST_CASE("auvplan verify --deadlock: a domain whose executions never end is proven free by k-induction") {
  // A token on a ring of three places: no execution-length bound exists, so only the induction step can prove
  // freedom for every bound; the JSON and the text say which proof it was.
  const std::string d = temporary_file("ring-domain.pddl", R"((define (domain ring) (:requirements :typing)
  (:types place) (:predicates (at ?p - place) (next ?a ?b - place))
  (:action move :parameters (?a ?b - place) :precondition (and (at ?a) (next ?a ?b))
    :effect (and (not (at ?a)) (at ?b)))))");
  const std::string p = temporary_file("ring-problem.pddl", R"((define (problem three) (:domain ring)
  (:objects p0 p1 p2 - place) (:init (at p0) (next p0 p1) (next p1 p2) (next p2 p0)) (:goal (at p2))))");
  const auto r = run_auvplan({"verify", d, p, "--deadlock", "--bound", "4", "--json"});
  CAPTURE(r.out);
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["deadlock"]["result"] == "proven_free");
  CHECK(j["deadlock"]["induction_depth"] == 1);
  CHECK_FALSE(j["deadlock"].contains("longest_execution"));
  const auto text = run_auvplan({"verify", d, p, "--deadlock", "--bound", "4"});
  CHECK(text.out.find("by 1-induction") != std::string::npos);
}
