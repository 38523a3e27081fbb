#include "verify/invariant_file.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "model/error.hpp"
#include "model/pddl_reader.hpp"
#include "model/pddl_writer.hpp"

namespace auvplan::verify {

namespace {

struct Cursor {
  std::string_view text;
  std::size_t pos = 0;
  int line = 1, column = 1;
  const std::string& file;

  bool done() const { return pos >= text.size(); }
  char peek() const { return text[pos]; }
  void advance() {
    if (text[pos] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    ++pos;
  }
  void skip_space() {
    while (!done()) {
      if (peek() == ';') {
        while (!done() && peek() != '\n') advance();
      } else if (std::isspace(static_cast<unsigned char>(peek()))) {
        advance();
      } else {
        return;
      }
    }
  }
  [[noreturn]] void fail(const std::string& message) const { throw model::ParseError(file, line, column, message); }
  std::string word() {
    std::string w;
    while (!done() && !std::isspace(static_cast<unsigned char>(peek())) && peek() != '(' && peek() != ')' &&
           peek() != ';') {
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(peek())));
      advance();
    }
    return w;
  }
};

}  // namespace

InvariantFile read_invariants(std::string_view text, const model::Domain& domain, const std::string& file_name) {
  InvariantFile out;
  Cursor c{text, 0, 1, 1, file_name};
  while (true) {
    c.skip_space();
    if (c.done()) break;
    if (c.peek() != '(') c.fail("expected '(:invariant NAME CONDITION)' or '(:assumption NAME CONDITION)'");
    c.advance();
    c.skip_space();
    const std::string keyword = c.word();
    if (keyword != ":invariant" && keyword != ":assumption")
      c.fail("expected ':invariant' or ':assumption', got '" + keyword + "'");
    c.skip_space();
    const std::string name = c.word();
    if (name.empty()) c.fail("expected a name after '" + keyword + "'");
    c.skip_space();
    if (c.done() || c.peek() != '(') c.fail("expected a condition after '" + name + "'");
    // The condition: up to its matching parenthesis.
    const std::size_t start = c.pos;
    const int line = c.line, column = c.column;
    int depth = 0;
    do {
      if (c.peek() == ';') {
        c.skip_space();
        continue;
      }
      if (c.peek() == '(') ++depth;
      if (c.peek() == ')') --depth;
      c.advance();
    } while (!c.done() && depth > 0);
    if (depth > 0) c.fail("unbalanced parentheses in '" + name + "'");
    const std::string_view condition = text.substr(start, c.pos - start);
    // Read it as the goal of a problem over the domain, placed at its own line and column for error messages.
    std::string problem = "(define (problem invariants) (:domain " + domain.name + ") (:goal ";
    problem += std::string(static_cast<std::size_t>(line - 1), '\n');
    if (line > 1) problem += std::string(static_cast<std::size_t>(column - 1), ' ');
    problem += condition;
    problem += "))";
    model::Problem p = model::read_problem(problem, domain, file_name);
    (keyword == ":invariant" ? out.invariants : out.assumptions).push_back({name, std::move(p.goal)});
    c.skip_space();
    if (c.done() || c.peek() != ')') c.fail("expected ')' after the condition of '" + name + "'");
    c.advance();
  }
  return out;
}

InvariantFile read_invariants_file(const std::string& path, const model::Domain& domain) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw model::InputError("cannot read invariant file '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return read_invariants(s.str(), domain, path);
}

std::string write_invariants(const InvariantFile& f) {
  std::string s = "; invariants (proved for every problem satisfying the assumptions) and assumptions\n";
  for (const auto& i : f.invariants) s += "(:invariant " + i.name + " " + model::to_pddl(i.condition) + ")\n";
  for (const auto& a : f.assumptions) s += "(:assumption " + a.name + " " + model::to_pddl(a.condition) + ")\n";
  return s;
}

}  // namespace auvplan::verify
