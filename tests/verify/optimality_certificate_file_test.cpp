// The optimality certificate's line format (verify/optimality_certificate_file.hpp): what is read, and malformed
// input named by line and field.
#include <doctest/doctest.h>

#include <sstream>
#include <string>

#include "model/error.hpp"
#include "verify/optimality_certificate_file.hpp"

using namespace auvplan;

namespace {

verify::OptimalityCertificate read(const std::string& text) {
  std::istringstream in(text);
  return verify::read_optimality_certificate(in, "c.cert");
}

// The parse error's text for malformed input, "" when it reads.
std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const model::ParseError& e) {
    return e.what();
  }
  return "";
}

const std::string kGood =
    "auvplan-optimality-certificate 1\n"
    "domain Roads\n"
    "problem p\n"
    "claim optimal 10/3\n"
    "values (fuel) (load a b)\n"
    "states 2\n"
    "0 - e 0 5 undefined -\n"
    "1 0 r 2.5 3 1 (Drive a b)\n"
    "end\n";

}  // namespace

TEST_CASE("a certificate is read with its claim, value names and states") {
  const auto c = read(kGood);
  CHECK(c.domain == "roads");  // names are case-insensitive, as in PDDL
  CHECK(c.claim == verify::OptimalityCertificate::Claim::Optimal);
  CHECK(c.bound == "10/3");
  REQUIRE(c.value_names.size() == 2);
  CHECK(c.value_names[1].to_string() == "(load a b)");
  REQUIRE(c.states.size() == 2);
  CHECK(c.states[0].parent == -1);
  CHECK(c.states[0].expanded);
  CHECK_FALSE(c.states[0].values[1].has_value());
  CHECK(c.states[1].parent == 0);
  CHECK_FALSE(c.states[1].expanded);
  CHECK(c.states[1].g == doctest::Approx(2.5));
  REQUIRE(c.states[1].action.has_value());
  CHECK(c.states[1].action->to_string() == "(drive a b)");
  CHECK(c.states[1].line == 8);
}

TEST_CASE("malformed certificates name the line and the field") {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kGood;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  CHECK(error_of(with("certificate 1", "certificate 2")).find("c.cert:1:1: unsupported certificate version") == 0);
  CHECK(error_of(with("claim optimal 10/3", "claim best 3")).find("c.cert:4:") == 0);
  CHECK(error_of(with("1 0 r 2.5", "1 1 r 2.5")).find("c.cert:8:1: parent: 1 does not come before") == 0);
  CHECK(error_of(with("r 2.5", "x 2.5")).find("kind: expected 'e' or 'r'") != std::string::npos);
  CHECK(error_of(with("2.5 3 1", "2.5 3")).find("malformed value") != std::string::npos);
  CHECK(error_of(with("2.5 3", "2.5x 3")).find("malformed g") != std::string::npos);
  CHECK(error_of(with("(Drive a b)", "-")).find("c.cert:8:") == 0);
  CHECK(error_of(with("end\n", "")).find("expected 'end'") != std::string::npos);
  CHECK(error_of(with("states 2", "states 3")).find("c.cert:9:1: state line: expected ID PARENT KIND G") == 0);
  CHECK(error_of(kGood).empty());
}
