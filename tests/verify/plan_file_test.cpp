#include "verify/plan_file.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "model/error.hpp"

using auvplan::model::InputError;
using auvplan::model::Number;
using auvplan::model::ParseError;
using auvplan::verify::parse_plan;
using auvplan::verify::plan_from_action_strings;
using auvplan::verify::PlanStep;
using auvplan::verify::read_plan_file;

namespace {
// The ParseError's "file:line:col: message" text, or "" when `text` parses.
std::string error_of(const std::string& text) {
  try {
    parse_plan(text, "p.plan");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("plain, timed and durative lines, comments and blank lines") {
  const auto steps = parse_plan(
      "; a plan\n"
      "(transit start wp0)\n"
      "\n"
      "1: (survey wp0 wp1)\n"
      "   2.500: ( Transit_GPS  WP1 wp2 ) [12.5] ; gps fix\n"
      "(finish)\n"
      "; cost = 42 (general cost)\n");
  REQUIRE(steps.size() == 4);
  CHECK(steps[0] == PlanStep{"transit", {"start", "wp0"}, 2, std::nullopt, std::nullopt});
  CHECK(steps[1].action == "survey");
  CHECK(steps[1].line == 4);
  CHECK(steps[1].time == Number::parse("1"));
  CHECK(steps[2].action == "transit_gps");
  CHECK(steps[2].arguments == std::vector<std::string>{"wp1", "wp2"});
  CHECK(steps[2].time == Number::parse("2.5"));
  CHECK(steps[2].duration == Number::parse("12.5"));
  CHECK(steps[2].line == 5);
  CHECK(steps[2].to_string() == "(transit_gps wp1 wp2)");
  CHECK(steps[3].arguments.empty());
  CHECK(steps[3].to_string() == "(finish)");
}

TEST_CASE("CRLF line ends, a byte-order mark, no final newline, an empty file") {
  const auto steps = parse_plan("\xEF\xBB\xBF(a x)\r\n0.0:(b y z)\r\n(c)");
  REQUIRE(steps.size() == 3);
  CHECK(steps[0].to_string() == "(a x)");
  CHECK(steps[1].to_string() == "(b y z)");
  CHECK(steps[1].line == 2);
  CHECK(steps[2].line == 3);
  CHECK(parse_plan("").empty());
  CHECK(parse_plan("\n\n ; only a comment\r\n").empty());
}

TEST_CASE("malformed lines are ParseErrors with file, line and column") {
  CHECK(error_of("(a x)\nsurvey wp0 wp1\n") == "p.plan:2:1: expected '(' or a time followed by ':'");
  CHECK(error_of("(a x") == "p.plan:1:5: expected ')' to close the action");
  CHECK(error_of("(a x) (b y)") == "p.plan:1:7: unexpected text after the action (one action per line)");
  CHECK(error_of("x1: (a)") == "p.plan:1:1: malformed time 'x1'");
  CHECK(error_of("0: (a) [abc]") == "p.plan:1:9: malformed duration 'abc'");
  CHECK(error_of("0: (a) [1.5") == "p.plan:1:12: expected ']' to close the duration");
  CHECK(error_of("( )") == "p.plan:1:3: expected an action name");
  CHECK(error_of("0:") == "p.plan:1:3: expected '(' to start an action");
  CHECK(error_of("(a (b))") == "p.plan:1:4: expected an object name");
}

TEST_CASE("reading a file; a missing file is an InputError") {
  const std::string path = "plan_file_test.tmp.plan";
  {
    std::ofstream out(path, std::ios::binary);
    out << "0.000: (survey wp0 wp1) [307.41]\n0.001: (transit wp1 wp2) [10]\n";
  }
  const auto steps = read_plan_file(path);
  std::remove(path.c_str());
  REQUIRE(steps.size() == 2);
  CHECK(steps[1].to_string() == "(transit wp1 wp2)");
  CHECK_THROWS_AS(read_plan_file("/nonexistent/dir/none.plan"), InputError);
  try {
    read_plan_file("/nonexistent/dir/none.plan");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "cannot read plan file '/nonexistent/dir/none.plan'");
  }
}

TEST_CASE("the planner's action strings become steps") {
  const auto steps = plan_from_action_strings({"(survey wp0 wp1)", "(transit wp1 wp2)"});
  REQUIRE(steps.size() == 2);
  CHECK(steps[0] == PlanStep{"survey", {"wp0", "wp1"}, 1, std::nullopt, std::nullopt});
  CHECK(steps[1].line == 2);
  CHECK_THROWS_AS(plan_from_action_strings({"(a)", ""}), ParseError);
  CHECK_THROWS_AS(plan_from_action_strings({"(a)\n(b)"}), ParseError);
  CHECK_THROWS_AS(plan_from_action_strings({"(a"}), ParseError);
}
