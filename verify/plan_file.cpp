#include "verify/plan_file.hpp"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "model/error.hpp"

namespace auvplan::verify {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}
bool is_name_char(char c) {
  return !is_space(c) && c != '(' && c != ')' && c != '[' && c != ']' && c != ';' && c != ':' && c != '\n';
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Scans one line. Columns are 1-based.
class LineParser {
 public:
  LineParser(std::string_view line, const std::string& file, int number) : line_(line), file_(file), number_(number) {}

  // Returns nullopt for a blank or comment-only line.
  std::optional<PlanStep> parse() {
    skip_space();
    if (at_end()) return std::nullopt;
    PlanStep step;
    step.line = number_;
    if (peek() != '(') {
      const std::size_t start = pos_;
      const std::string text = take_while([](char c) { return !is_space(c) && c != ':' && c != '(' && c != ';'; });
      skip_space();
      if (text.empty() || at_end() || peek() != ':') fail(start, "expected '(' or a time followed by ':'");
      step.time = number(text, start, "time");
      ++pos_;  // ':'
      skip_space();
    }
    expect('(', "expected '(' to start an action");
    skip_space();
    step.action = name("an action name");
    for (skip_space(); !at_end() && peek() != ')'; skip_space()) step.arguments.push_back(name("an object name"));
    expect(')', "expected ')' to close the action");
    skip_space();
    if (!at_end() && peek() == '[') {
      ++pos_;
      skip_space();
      const std::size_t start = pos_;
      const std::string text = take_while([](char c) { return !is_space(c) && c != ']' && c != ';'; });
      step.duration = number(text, start, "duration");
      skip_space();
      expect(']', "expected ']' to close the duration");
      skip_space();
    }
    if (!at_end()) fail(pos_, "unexpected text after the action (one action per line)");
    return step;
  }

 private:
  bool at_end() const { return pos_ >= line_.size() || line_[pos_] == ';'; }
  char peek() const { return line_[pos_]; }
  void skip_space() {
    while (pos_ < line_.size() && is_space(line_[pos_])) ++pos_;
  }
  template <typename Pred>
  std::string take_while(Pred pred) {
    const std::size_t start = pos_;
    while (pos_ < line_.size() && pred(line_[pos_])) ++pos_;
    return std::string(line_.substr(start, pos_ - start));
  }
  void expect(char c, const char* message) {
    if (at_end() || peek() != c) fail(pos_, message);
    ++pos_;
  }
  std::string name(const char* what) {
    const std::size_t start = pos_;
    const std::string text = take_while(is_name_char);
    if (text.empty()) fail(start, std::string("expected ") + what);
    return lower(text);
  }
  model::Number number(const std::string& text, std::size_t start, const char* what) {
    try {
      return model::Number::parse(text);
    } catch (const std::invalid_argument&) {
      fail(start, std::string("malformed ") + what + " '" + text + "'");
    }
  }
  [[noreturn]] void fail(std::size_t column, const std::string& message) const {
    throw model::ParseError(file_, number_, static_cast<int>(column) + 1, message);
  }

  std::string_view line_;
  const std::string& file_;
  int number_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string PlanStep::to_string() const {
  std::string s = "(" + action;
  for (const auto& a : arguments) s += " " + a;
  return s + ")";
}

std::vector<PlanStep> parse_plan(std::string_view text, const std::string& file_name) {
  std::vector<PlanStep> steps;
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte-order mark
  int number = 0;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    if (auto step = LineParser(text.substr(begin, end - begin), file_name, number).parse()) {
      steps.push_back(std::move(*step));
    }
    begin = end + 1;
  }
  return steps;
}

std::vector<PlanStep> read_plan_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw model::InputError("cannot read plan file '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_plan(buffer.str(), path);
}

std::vector<PlanStep> plan_from_action_strings(const std::vector<std::string>& actions) {
  std::vector<PlanStep> steps;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const std::string file = "<actions>";
    const int line = static_cast<int>(i) + 1;
    if (actions[i].find('\n') != std::string::npos) throw model::ParseError(file, line, 1, "newline in action string");
    auto step = LineParser(actions[i], file, line).parse();
    if (!step) throw model::ParseError(file, line, 1, "empty action string");
    steps.push_back(std::move(*step));
  }
  return steps;
}

}  // namespace auvplan::verify
