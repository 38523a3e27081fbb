#include "model/pddl_lexer.hpp"

#include <cctype>
#include <cstdio>
#include <stdexcept>

#include "model/error.hpp"
#include "model/number.hpp"

namespace auvplan::model::pddl {

namespace {

bool is_delimiter(char c) {
  return c == '(' || c == ')' || c == ';' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_letter(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) != 0 && static_cast<unsigned char>(c) < 128;
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_name_char(char c) {
  return is_letter(c) || is_digit(c) || c == '_' || c == '-';
}

std::string describe_byte(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= 0x21 && byte < 0x7f) return std::string("'") + c + "'";
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "0x%02X", byte);
  return std::string("byte ") + buffer;
}

bool is_operator(std::string_view word) {
  return word == "=" || word == "<" || word == ">" || word == "<=" || word == ">=" || word == "+" || word == "-" ||
         word == "*" || word == "/";
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) {
    if (text_.starts_with("\xEF\xBB\xBF")) i_ = 3;  // a UTF-8 byte-order mark is not part of the text
  }

  // The next token, or false at the end of the text: the tokens one at a time, so that a file of tens of megabytes
  // is never held as a token list beside its s-expressions.
  bool next(Token& token) {
    skip_space_and_comments();
    if (i_ >= text_.size()) return false;
    const char c = text_[i_];
    if (c == '(' || c == ')') {
      token = {c == '(' ? Token::Kind::Open : Token::Kind::Close, std::string(1, c), here()};
      advance();
    } else {
      token = word();
    }
    return true;
  }

  std::vector<Token> run() {
    std::vector<Token> tokens;
    for (Token t; next(t);) tokens.push_back(std::move(t));
    return tokens;
  }

  Position here() const { return {line_, column_}; }

 private:
  void advance() {
    const char c = text_[i_++];
    if (c == '\n' || (c == '\r' && (i_ >= text_.size() || text_[i_] != '\n'))) {
      ++line_;
      column_ = 1;
    } else if (c != '\r') {
      ++column_;
    }
  }

  void skip_space_and_comments() {
    while (i_ < text_.size()) {
      const char c = text_[i_];
      if (c == ';') {
        while (i_ < text_.size() && text_[i_] != '\n' && text_[i_] != '\r') advance();
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        advance();
      } else {
        return;
      }
    }
  }

  [[noreturn]] void fail(Position p, const std::string& message) const {
    throw ParseError(file_, p.line, p.column, message);
  }

  Token word() {
    const Position start = here();
    const std::size_t begin = i_;
    const char first = text_[i_];
    // "-object" (as in "rover -object"): the '-' of a typed list glued to a type name.
    if (first == '-' && i_ + 1 < text_.size() && is_letter(text_[i_ + 1])) {
      advance();
      return {Token::Kind::Symbol, "-", start};
    }
    while (i_ < text_.size() && !is_delimiter(text_[i_])) advance();
    const std::string_view w = text_.substr(begin, i_ - begin);
    const bool starts_number = is_digit(first) || ((first == '-' || first == '+' || first == '.') && w.size() > 1 &&
                                                   (is_digit(w[1]) || (w[1] == '.' && w.size() > 2 && is_digit(w[2]))));
    if (starts_number) {
      try {
        (void)Number::parse(w);
      } catch (const std::invalid_argument&) {
        fail(start, "malformed number '" + std::string(w) + "'");
      }
      return {Token::Kind::Number, std::string(w), start};
    }
    if (is_operator(w)) return {Token::Kind::Symbol, std::string(w), start};
    if (w == "#t") fail(start, "unsupported feature #t (continuous effects)");
    std::size_t name_begin = 0;
    if (first == '?' || first == ':') {
      name_begin = 1;
      if (w.size() == 1 || !is_letter(w[1])) {
        const std::string what = first == '?' ? "a variable name after '?'" : "a keyword after ':'";
        fail(w.size() == 1 ? start : Position{start.line, start.column + 1},
             "expected " + what + (w.size() == 1 ? " (no space allowed)" : ", got " + describe_byte(w[1])));
      }
    } else if (!is_letter(first)) {
      fail(start, "unexpected character " + describe_byte(first) + " (names start with a letter)");
    }
    std::string lowered;
    lowered.reserve(w.size());
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (k >= name_begin && !is_name_char(w[k])) {
        fail({start.line, start.column + static_cast<int>(k)},
             "unexpected character " + describe_byte(w[k]) + " in name '" + std::string(w.substr(0, k)) + "...'");
      }
      lowered.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(w[k]))));
    }
    return {Token::Kind::Symbol, std::move(lowered), start};
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t i_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::vector<Token> tokenize(std::string_view text, const std::string& file) {
  return Lexer(text, file).run();
}

SExprFile parse_sexprs(std::string_view text, const std::string& file) {
  Lexer lexer(text, file);
  SExprFile result;
  std::vector<SExpr> open;  // the lists not yet closed, outermost first
  for (Token token; lexer.next(token);) {
    const Position p = token.position;
    switch (token.kind) {
      case Token::Kind::Open:
        if (static_cast<int>(open.size()) >= kMaxNesting) {
          throw ParseError(file, p.line, p.column, "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
        }
        open.push_back(SExpr{std::move(token), {}, {}});
        break;
      case Token::Kind::Close: {
        if (open.empty()) throw ParseError(file, p.line, p.column, "unbalanced parentheses: ')' without matching '('");
        SExpr done = std::move(open.back());
        open.pop_back();
        done.end = p;
        (open.empty() ? result.items : open.back().items).push_back(std::move(done));
        break;
      }
      default:
        (open.empty() ? result.items : open.back().items).push_back(SExpr{std::move(token), {}, {}});
    }
  }
  result.end = lexer.here();
  if (!open.empty()) {
    const Position p = open.back().token.position;
    throw ParseError(file, result.end.line, result.end.column,
                     "unexpected end of file: missing ')' for the '(' at " + std::to_string(p.line) + ":" +
                         std::to_string(p.column));
  }
  return result;
}

}  // namespace auvplan::model::pddl
