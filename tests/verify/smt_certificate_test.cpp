#include <doctest/doctest.h>


#include <nlohmann/json.hpp>

#include "model/pddl_writer.hpp"
#include "smt_problems.hpp"
#include "z3_binary.hpp"
#include "verify/certificate.hpp"
#include "verify/sha256.hpp"

using namespace auvplan;

TEST_CASE("sha256 matches the FIPS 180-4 test vectors") {
  CHECK(verify::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(verify::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(verify::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(verify::sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

namespace {
verify::PlanStep step(std::string action, std::vector<std::string> args) {
  verify::PlanStep s;
  s.action = std::move(action);
  s.arguments = std::move(args);
  return s;
}
}  // namespace

TEST_CASE("a certified plan: digests, validator verdict, global optimality, and a script z3 re-checks") {
  const model::Domain domain = model::survey_domain();
  const model::Problem problem = test::appendix_c_problem();
  const std::vector<verify::PlanStep> plan = {step("survey", {"wp0", "wp1"}), step("transit_gps", {"wp1", "wp3"}),
                                              step("survey", {"wp3", "wp2"})};
  const verify::Certificate c = verify::certify_plan(domain, problem, plan);
  CHECK(c.domain_sha256 == verify::sha256_hex(model::write_domain(domain)));
  CHECK(c.validation.valid);
  REQUIRE(c.optimality);
  CHECK(c.optimality->status == verify::OptimalityResult::Status::Proven);
  CHECK(c.global);
  CHECK(c.optimality->bound == 6);

  const nlohmann::json j = nlohmann::json::parse(verify::to_json(c));
  CHECK(j["format"] == "auvplan-certificate-1");
  CHECK(j["plan"].size() == 3);
  CHECK(j["validation"]["metric_exact"] == "12");
  CHECK(j["optimality"]["result"] == "proven");
  CHECK(j["optimality"]["global"] == true);
  CHECK(j["optimality"]["z3_version"] == "4.8.12");
#ifdef AUVPLAN_Z3_EXECUTABLE
  CHECK(test::z3_first_line(j["optimality"]["smt2"].get<std::string>()) == "unsat\n");
#endif
}

TEST_CASE("a certificate of a worse plan reports the better plan") {
  const model::Domain domain = model::survey_domain();
  const model::Problem problem = test::appendix_c_problem();
  // Three legs with plain transits: 5 + 1 + 7 + 1 + 9 = 23 > 12.
  const std::vector<verify::PlanStep> plan = {step("survey", {"wp0", "wp1"}), step("transit", {"wp1", "wp3"}),
                                              step("survey", {"wp3", "wp2"}), step("transit", {"wp2", "wp4"}),
                                              step("survey", {"wp4", "wp5"})};
  const verify::Certificate c = verify::certify_plan(domain, problem, plan);
  REQUIRE(c.validation.valid);
  CHECK(c.validation.metric->exact_string() == "23");
  REQUIRE(c.optimality);
  CHECK(c.optimality->status == verify::OptimalityResult::Status::Improved);
  CHECK(*c.optimality->better_cost < verify::Rational(23));
}
