// The optimality certificate's line format (verify/optimality_certificate_file.hpp): what is read, and malformed
// input named by line and field.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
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
  CHECK(std::isnan(c.values_of(0)[1]));  // undefined
  CHECK(c.values_of(1)[0] == 3.0);
  CHECK(c.states[1].parent == 0);
  CHECK_FALSE(c.states[1].expanded);
  CHECK(c.states[1].g == doctest::Approx(2.5));
  REQUIRE(c.states[1].action == 0);
  CHECK(c.actions.at(0).to_string() == "(drive a b)");
  CHECK(c.states[0].action == -1);
  CHECK(c.states[1].line == 8);
}

TEST_CASE("malformed certificates name the line and the field") {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = kGood;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  CHECK(error_of(with("certificate 1", "certificate 3")).find("c.cert:1:1: unsupported certificate version") == 0);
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

namespace {

// kGood in version 2: the header, the table of actions, and one record per state.
std::string f64(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof v);
  std::string out;
  for (int i = 0; i < 8; ++i) out += static_cast<char>((bits >> (8 * i)) & 0xff);
  return out;
}

const std::string kHeader2 =
    "auvplan-optimality-certificate 2\n"
    "domain Roads\n"
    "problem p\n"
    "claim optimal 10/3\n"
    "values (fuel) (load a b)\n"
    "actions 1\n"
    "(Drive a b)\n"
    "states 3\n";
// State 0: initial, expanded; 1: from 0 by action 1, an ancestor; 2: from 1 (one back) by action 1, expanded.
const std::string kRecords2 = std::string("\0e\0", 3) + f64(0) + f64(5) + f64(std::nan("")) +  //
                              std::string("\1r\1", 3) + f64(2.5) + f64(3) + f64(1) +           //
                              std::string("\1e\1", 3) + f64(5) + f64(1) + f64(2);
const std::string kGood2 = kHeader2 + kRecords2 + "end\n";

}  // namespace

TEST_CASE("a version 2 certificate is read with its table of actions and its records") {
  const auto c = read(kGood2);
  CHECK(c.version == 2);
  CHECK(c.domain == "roads");
  CHECK(c.bound == "10/3");
  REQUIRE(c.actions.size() == 1);
  CHECK(c.actions[0].to_string() == "(drive a b)");
  REQUIRE(c.states.size() == 3);
  CHECK(c.states[0].parent == -1);
  CHECK(c.states[0].action == -1);
  CHECK(c.states[0].expanded);
  CHECK(std::isnan(c.values_of(0)[1]));
  CHECK(c.states[1].parent == 0);
  CHECK_FALSE(c.states[1].expanded);
  CHECK(c.states[1].g == 2.5);
  CHECK(c.states[2].parent == 1);
  CHECK(c.states[2].action == 0);
  CHECK(c.values_of(2)[1] == 2.0);
}

TEST_CASE("malformed version 2 records name the byte offset") {
  const std::size_t records = kHeader2.size();
  const std::size_t record = 3 + 8 * 3;
  auto with_byte = [&](std::size_t at, char b) {
    std::string t = kGood2;
    t[at] = b;
    return t;
  };
  // The header's own lines as in version 1; the records from line 9 on. Cut at byte 40 of the records: the second
  // record's first value (from byte 27 + 3 + 8 = 38) is incomplete.
  CHECK(error_of(kHeader2.substr(0, kHeader2.find("actions")) + "actions x\n")
            .find("c.cert:6:1: malformed action count") == 0);
  CHECK(error_of(kHeader2 + kRecords2.substr(0, 40))
            .find("c.cert:9:1: at byte " + std::to_string(records + 38) +
                  " (state 1): the file ends inside a record") == 0);
  CHECK(error_of(with_byte(records + 1, 'x')).find("(state 0): kind: expected 'e' or 'r'") != std::string::npos);
  CHECK(error_of(with_byte(records + record, '\3'))
            .find("at byte " + std::to_string(records + record + 1) + " (state 1): parent: 3 states back") !=
        std::string::npos);
  CHECK(error_of(with_byte(records + record + 2, '\2')).find("(state 1): action: 2 beyond the 1 actions") !=
        std::string::npos);
  CHECK(error_of(with_byte(records + record + 2, '\0')).find("(state 1): the initial state") != std::string::npos);
  CHECK(error_of(kHeader2 + kRecords2 + "end!\n").find("expected 'end' after the states") != std::string::npos);
  CHECK(error_of(kHeader2 + kRecords2).find("expected 'end' after the states") != std::string::npos);
  CHECK(error_of(kHeader2 + kRecords2 + "x" + "end\n").find("expected 'end'") != std::string::npos);
  std::string infinite_g = kGood2;
  infinite_g.replace(records + 3, 8, f64(INFINITY));
  CHECK(error_of(infinite_g).find("(state 0): malformed g") != std::string::npos);
  CHECK(error_of(kGood2).empty());
}
