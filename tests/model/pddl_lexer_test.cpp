#include "model/pddl_lexer.hpp"

#include <doctest/doctest.h>

#include <string>

#include "model/error.hpp"

using auvplan::model::ParseError;
using auvplan::model::pddl::parse_sexprs;
using auvplan::model::pddl::Token;
using auvplan::model::pddl::tokenize;

namespace {

ParseError lex_error(const std::string& text) {
  try {
    (void)parse_sexprs(text, "t.pddl");
  } catch (const ParseError& e) {
    return e;
  }
  FAIL("no ParseError for: " << text);
  return ParseError("", 0, 0, "");
}

}  // namespace

TEST_CASE("tokens carry kind, lower-cased text and line:column") {
  const auto tokens = tokenize("(Define (DOMAIN Auv_Survey)\n  (:Requirements :STRIPS) ?From 12.50 -3)", "t.pddl");
  REQUIRE(tokens.size() == 14);
  CHECK(tokens[0].kind == Token::Kind::Open);
  CHECK(tokens[1].text == "define");
  CHECK(tokens[3].text == "domain");
  CHECK(tokens[4].text == "auv_survey");
  CHECK(tokens[4].position.line == 1);
  CHECK(tokens[4].position.column == 17);
  CHECK(tokens[7].text == ":requirements");
  CHECK(tokens[7].position.line == 2);
  CHECK(tokens[7].position.column == 4);
  CHECK(tokens[8].text == ":strips");
  CHECK(tokens[10].text == "?from");
  CHECK(tokens[11].kind == Token::Kind::Number);
  CHECK(tokens[11].text == "12.50");  // numbers keep their text
  CHECK(tokens[12].kind == Token::Kind::Number);
  CHECK(tokens[12].text == "-3");
}

TEST_CASE("comments, CRLF line ends and non-ASCII bytes in comments are skipped") {
  const auto tokens = tokenize(
      "; Thi\xc3\xa9"
      "baux \xe2\x80\x94 comment\r\n(a ; x (\r\n b)\r\n",
      "t.pddl");
  REQUIRE(tokens.size() == 4);
  CHECK(tokens[1].text == "a");
  CHECK(tokens[1].position.line == 2);
  CHECK(tokens[2].text == "b");
  CHECK(tokens[2].position.line == 3);
  CHECK(tokens[2].position.column == 2);
}

TEST_CASE("a UTF-8 byte-order mark is skipped") {
  const auto tokens = tokenize("\xEF\xBB\xBF(a)", "t.pddl");
  REQUIRE(tokens.size() == 3);
  CHECK(tokens[1].text == "a");
  CHECK(tokens[1].position.column == 2);
}

TEST_CASE("'-' glued to a type name splits; operators are symbols") {
  const auto tokens = tokenize("rover -object (<= (- x) 1) (>= a b)", "t.pddl");
  REQUIRE(tokens.size() == 16);
  CHECK(tokens[1].text == "-");
  CHECK(tokens[1].position.column == 7);
  CHECK(tokens[2].text == "object");
  CHECK(tokens[2].position.column == 8);
  CHECK(tokens[4].text == "<=");
  CHECK(tokens[6].text == "-");
  CHECK(tokens[12].text == ">=");
}

TEST_CASE("lexical errors name the position") {
  ParseError e = lex_error("(a\n  1.2.3)");
  CHECK(e.line() == 2);
  CHECK(e.column() == 3);
  CHECK(e.message() == "malformed number '1.2.3'");

  e = lex_error("(a\n b$c)");
  CHECK(e.line() == 2);
  CHECK(e.column() == 3);
  CHECK(e.message().starts_with("unexpected character '$'"));

  e = lex_error("(p caf\xc3\xa9)");
  CHECK(e.column() == 7);
  CHECK(e.message().starts_with("unexpected character byte 0xC3"));

  e = lex_error("(: parameters)");
  CHECK(e.column() == 2);
  CHECK(e.message().starts_with("expected a keyword after ':'"));

  e = lex_error("(increase (x) #t)");
  CHECK(e.column() == 15);
  CHECK(e.message() == "unsupported feature #t (continuous effects)");
}

TEST_CASE("parentheses: unbalanced, unclosed, and nesting far too deep") {
  ParseError e = lex_error("(a (b))\n)");
  CHECK(e.line() == 2);
  CHECK(e.column() == 1);
  CHECK(e.message() == "unbalanced parentheses: ')' without matching '('");

  e = lex_error("(a\n (b c)\n (d");
  CHECK(e.line() == 3);
  CHECK(e.column() == 4);
  CHECK(e.message() == "unexpected end of file: missing ')' for the '(' at 3:2");

  // 100,000 nested parentheses: a clean error, not a stack overflow.
  std::string deep(100000, '(');
  deep += std::string(100000, ')');
  e = lex_error(deep);
  CHECK(e.line() == 1);
  CHECK(e.column() == 501);
  CHECK(e.message() == "nesting deeper than 500 levels");
}

TEST_CASE("lists group tokens and record where they end") {
  const auto file = parse_sexprs("(a (b 1)\n ()) c", "t.pddl");
  REQUIRE(file.items.size() == 2);
  const auto& a = file.items[0];
  REQUIRE(a.is_list());
  REQUIRE(a.items.size() == 3);
  CHECK(a.items[0].is_symbol("a"));
  CHECK(a.items[1].items[1].is_number());
  CHECK(a.items[2].items.empty());
  CHECK(a.end.line == 2);
  CHECK(a.end.column == 4);
  CHECK(file.items[1].is_symbol("c"));
  CHECK(file.end.column == 7);
}
