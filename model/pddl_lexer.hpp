#pragma once
// The PDDL lexer: tokens with line and column, and their grouping into parenthesised lists (s-expressions).
// Iterative throughout; nesting is limited to kMaxNesting so that no later recursive pass can exhaust the stack.
#include <string>
#include <string_view>
#include <vector>

namespace auvplan::model::pddl {

// 1-based; columns count bytes (a tab is one column).
struct Position {
  int line = 1;
  int column = 1;
};

struct Token {
  enum class Kind { Open, Close, Symbol, Number };
  Kind kind = Kind::Symbol;
  // Symbols (names, ?variables, :keywords, operators) in lower case; numbers exactly as written.
  std::string text;
  Position position;
};

// Deeper nesting is a ParseError "nesting deeper than 500 levels"; real PDDL stays below 30. At 500 levels the
// recursive passes (reader, checks, writer, comparison) were measured to fit in a 4 MB stack under ASan (the default
// is 8 MB).
inline constexpr int kMaxNesting = 500;

// Splits `text` into tokens. Skips a UTF-8 byte-order mark, whitespace (CR, LF, CRLF line ends) and ';' comments (any
// bytes). Throws ParseError for a malformed number, an unexpected character, or a bare ':' / '?'. "-object" lexes as
// "-" "object".
std::vector<Token> tokenize(std::string_view text, const std::string& file);

// A single token, or a list: `token` is then its '(' and `end` the position of its ')'.
struct SExpr {
  Token token;
  std::vector<SExpr> items;
  Position end;

  bool is_list() const { return token.kind == Token::Kind::Open; }
  bool is_number() const { return token.kind == Token::Kind::Number; }
  bool is_symbol() const { return token.kind == Token::Kind::Symbol; }
  bool is_symbol(std::string_view text) const { return is_symbol() && token.text == text; }
  const Position& position() const { return token.position; }
};

struct SExprFile {
  std::vector<SExpr> items;  // top-level expressions
  Position end;              // just after the last byte
};

// Tokenizes and groups. Throws ParseError on unbalanced parentheses ("unbalanced parentheses: ')' without
// matching '('"), a missing ')' ("unexpected end of file: missing ')' for the '(' at L:C") and too deep nesting.
SExprFile parse_sexprs(std::string_view text, const std::string& file);

}  // namespace auvplan::model::pddl
