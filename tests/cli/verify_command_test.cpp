#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "model/pddl_writer.hpp"
#include "model/survey_domain.hpp"
#include "tests/cli/run_program.hpp"
#include "tests/cli/small_domains.hpp"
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
  CHECK(
      run_auvplan({"verify", "survey", problem, "--deadlock-free", "--loss-check", "/no/such/domain.pddl"}).exit_code ==
      2);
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

// Optimality certificates (docs/verification.md): solve --optimal --certificate writes one, verify
// --check-certificate checks it.
namespace {
constexpr const char* kRoadProblem = R"((define (problem two-routes) (:domain roads)
  (:objects a b c d - place)
  (:init (at a) (road a b) (road b d) (road a c) (road c d) (= (length a b) 2) (= (length b d) 5)
         (= (length a c) 3) (= (length c d) 3) (= (total-cost) 0))
  (:goal (at d)) (:metric minimize (total-cost))))";
}  // namespace

TEST_CASE("auvplan verify --check-certificate: certified (exit 0), rejected (exit 1), malformed (exit 2)") {
  const std::string domain = temporary_file("cert_roads_domain.pddl", cli_test::kRoadDomain);
  const std::string problem = temporary_file("cert_roads_problem.pddl", kRoadProblem);
  const std::string certificate = temporary_file("cert_roads.cert", "");
  const auto s = run_auvplan({"solve", domain, problem, "--optimal", "--certificate", certificate, "--json"});
  CAPTURE(s.err);
  REQUIRE(s.exit_code == 0);
  const auto sj = nlohmann::json::parse(s.out);
  CHECK(sj["cost_exact"] == "6");  // a-c-d: 3 + 3 (a-b-d costs 7)
  CHECK(sj["certificate"]["written"] == true);
  CHECK(sj["certificate"]["certifying_search"] == true);  // oc guided the A*; a blind search logged the proof

  const auto v = run_auvplan({"verify", domain, problem, "--check-certificate", certificate, "--json"});
  CAPTURE(v.err);
  CHECK(v.exit_code == 0);
  const auto vj = nlohmann::json::parse(v.out)["certificate_check"];
  CHECK(vj["result"] == "certified");
  CHECK(vj["claim"] == "optimal");
  CHECK(vj["bound"] == "6");
  CHECK(vj["failure"].is_null());

  // The same certificate claiming 7: the route a-c-d (6) is a goal state of C below the bound.
  std::string text;
  {
    std::ifstream in(certificate);
    std::ostringstream b;
    b << in.rdbuf();
    text = b.str();
  }
  std::string wrong_text = text;
  wrong_text.replace(wrong_text.find("claim optimal 6"), 15, "claim optimal 7");
  const std::string wrong = temporary_file("cert_roads_wrong.cert", wrong_text);
  const auto r = run_auvplan({"verify", domain, problem, "--check-certificate", wrong, "--json"});
  CHECK(r.exit_code == 1);
  const auto rj = nlohmann::json::parse(r.out)["certificate_check"];
  CHECK(rj["result"] == "rejected");
  CHECK(rj["failure"]["condition"].get<std::string>().find("bound") != std::string::npos);
  const auto rt = run_auvplan({"verify", domain, problem, "--check-certificate", wrong});
  CHECK(rt.exit_code == 1);
  CHECK(rt.out.find("rejected: state ") != std::string::npos);

  // Malformed: the error names the file, the line and the field.
  const std::string bad =
      temporary_file("cert_roads_bad.cert", std::string(text).replace(text.find("states "), 7, "states x"));
  const auto b = run_auvplan({"verify", domain, problem, "--check-certificate", bad});
  CHECK(b.exit_code == 2);
  CHECK(text.starts_with("auvplan-optimality-certificate 2\n"));  // solve writes version 2
  const auto states_line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find("states ")), '\n');
  CHECK(states_line > 6);  // after the table of actions
  CHECK(b.err.find("cert_roads_bad.cert:" + std::to_string(states_line) + ":") != std::string::npos);
  CHECK(b.err.find("state count") != std::string::npos);

  // Version 2's records cut short: the error names the byte offset.
  const std::string cut_text = text.substr(0, text.size() - 10);
  const std::string cut = temporary_file("cert_roads_cut.cert", cut_text);
  const auto t = run_auvplan({"verify", domain, problem, "--check-certificate", cut});
  CAPTURE(t.err);
  CHECK(t.exit_code == 2);
  CHECK(t.err.find("cert_roads_cut.cert:" + std::to_string(states_line + 1) + ":1: at byte ") != std::string::npos);
  CHECK(t.err.find("the file ends inside a record") != std::string::npos);

  // Version 1, written with --certificate-text, is read and certified as well.
  const std::string v1 = temporary_file("cert_roads_v1.cert", "");
  const auto written = run_auvplan({"solve", domain, problem, "--optimal", "--certificate", v1, "--certificate-text"});
  REQUIRE(written.exit_code == 0);
  const auto w = run_auvplan({"verify", domain, problem, "--check-certificate", v1});
  CHECK(w.exit_code == 0);
  CHECK(w.out.find("certified") != std::string::npos);
}

TEST_CASE(
    "auvplan solve --certificate stopped by its time limit writes the claim 'bound'; verify derives the optimum") {
  // x from 0 to 10^8 by 1 (cost 1) or 2 (cost 3): blind A* cannot finish in 0.5 s; the optimum is 10^8.
  const std::string domain = temporary_file("cert_far_domain.pddl", R"((define (domain counter) (:requirements :fluents)
    (:functions (x) (total-cost))
    (:action inc1 :parameters () :effect (and (increase (x) 1) (increase (total-cost) 1)))
    (:action inc2 :parameters () :effect (and (increase (x) 2) (increase (total-cost) 3)))))");
  const std::string problem = temporary_file("cert_far_problem.pddl", R"((define (problem far) (:domain counter)
    (:init (= (x) 0) (= (total-cost) 0)) (:goal (>= (x) 100000000)) (:metric minimize (total-cost))))");
  const std::string certificate = temporary_file("cert_far.cert", "");
  const auto s = run_auvplan({"solve", domain, problem, "--optimal", "--heuristic", "blind", "--time-limit", "0.5",
                              "--certificate", certificate, "--json"});
  CAPTURE(s.err);
  REQUIRE(s.exit_code != 0);  // no plan within the limit
  const auto sj = nlohmann::json::parse(s.out)["certificate"];
  CHECK(sj["written"] == true);
  CHECK(sj["claim"] == "bound");
  const std::string claimed = sj["bound"].get<std::string>();
  CHECK(std::stod(claimed) > 0.0);
  CHECK(std::stod(claimed) < 1e8);  // the least g the search left: far below the optimum

  const auto v = run_auvplan({"verify", domain, problem, "--check-certificate", certificate, "--json"});
  CAPTURE(v.err);
  CHECK(v.exit_code == 0);
  const auto vj = nlohmann::json::parse(v.out)["certificate_check"];
  CHECK(vj["result"] == "certified");
  CHECK(vj["claim"] == "bound");
  // Each frontier state x (g = its cost so far) needs 10^8 - x more, at least 1 per unit: g + h = 10^8 exactly.
  CHECK(vj["derived_bound"] == "100000000");
  CHECK(vj["goal_bound"] == "1 per unit of 1 * (x) short of 100000000");

  // The same states claiming one more than that: rejected (exit 1).
  std::string bytes;
  {
    std::ifstream in(certificate, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string line = "claim bound " + claimed + "\n";
  REQUIRE(bytes.find(line) != std::string::npos);
  bytes.replace(bytes.find(line), line.size(), "claim bound 100000001\n");
  const std::string raised = temporary_file("cert_far_raised.cert", bytes);
  const auto r = run_auvplan({"verify", domain, problem, "--check-certificate", raised, "--json"});
  CHECK(r.exit_code == 1);
  CHECK(nlohmann::json::parse(r.out)["certificate_check"]["result"] == "rejected");
}

TEST_CASE("auvplan solve --certificate needs --optimal (exit 2)") {
  const std::string domain = temporary_file("cert_opt_domain.pddl", cli_test::kRoadDomain);
  const std::string problem = temporary_file("cert_opt_problem.pddl", kRoadProblem);
  const auto r = run_auvplan({"solve", domain, problem, "--certificate", "x.cert"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--certificate needs --optimal") != std::string::npos);
}
