#include "verify/optimality_certificate_file.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "model/error.hpp"

namespace auvplan::verify {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> tokens;
  std::istringstream in(line);
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

class Reader {
 public:
  Reader(std::istream& in, const std::string& file) : in_(in), file_(file) {}

  [[noreturn]] void fail(const std::string& message) const { throw model::ParseError(file_, line_, 1, message); }

  // The next non-blank line's tokens; fails at the end of the file, naming what was expected.
  std::vector<std::string> next(const char* expected) {
    for (std::string text; std::getline(in_, text);) {
      ++line_;
      auto tokens = split(text);
      if (!tokens.empty()) return tokens;
    }
    ++line_;
    fail(std::string("unexpected end of file, expected ") + expected);
  }
  // A line "KEY rest...": the rest.
  std::vector<std::string> keyed(const std::string& key) {
    auto tokens = next(key.c_str());
    if (tokens[0] != key) fail("expected '" + key + "', got '" + tokens[0] + "'");
    tokens.erase(tokens.begin());
    return tokens;
  }
  long long integer(const std::string& text, const char* field) const {
    long long v = 0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v < 0)
      fail(std::string("malformed ") + field + " '" + text + "'");
    return v;
  }
  double real(const std::string& text, const char* field) const {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      fail(std::string("malformed ") + field + " '" + text + "'");
    }
    if (used != text.size() || !std::isfinite(v)) fail(std::string("malformed ") + field + " '" + text + "'");
    return v;
  }
  // "(name a b)" split over tokens: the ground name; `tokens` from index i on, advanced past it.
  GroundName ground_name(const std::vector<std::string>& tokens, std::size_t& i, const char* field) const {
    if (i >= tokens.size() || tokens[i].empty() || tokens[i][0] != '(')
      fail(std::string("expected '(' to start ") + field);
    GroundName g;
    std::string t = tokens[i].substr(1);
    for (;;) {
      const bool last = !t.empty() && t.back() == ')';
      if (last) t.pop_back();
      if (t.empty() || t.find_first_of("()") != std::string::npos) fail(std::string("malformed ") + field);
      if (g.name.empty())
        g.name = lower(t);
      else
        g.arguments.push_back(lower(t));
      ++i;
      if (last) return g;
      if (i >= tokens.size()) fail(std::string("expected ')' to close ") + field);
      t = tokens[i];
    }
  }
  int line() const { return line_; }

 private:
  std::istream& in_;
  const std::string& file_;
  int line_ = 0;
};

}  // namespace

OptimalityCertificate read_optimality_certificate(std::istream& in, const std::string& file_name) {
  Reader r(in, file_name);
  OptimalityCertificate c;
  auto header = r.next("the header 'auvplan-optimality-certificate 1'");
  if (header.size() != 2 || header[0] != "auvplan-optimality-certificate")
    r.fail("not an auvplan optimality certificate (expected 'auvplan-optimality-certificate 1')");
  if (header[1] != "1") r.fail("unsupported certificate version '" + header[1] + "' (this checker reads version 1)");
  auto one = [&](const std::string& key) {
    auto rest = r.keyed(key);
    if (rest.size() != 1) r.fail("'" + key + "' takes one name");
    return rest[0];
  };
  c.domain = lower(one("domain"));
  c.problem = lower(one("problem"));
  const auto claim = r.keyed("claim");
  if (claim.size() == 2 && claim[0] == "optimal") {
    c.claim = OptimalityCertificate::Claim::Optimal;
    c.bound = claim[1];
  } else if (claim.size() == 1 && claim[0] == "unsolvable") {
    c.claim = OptimalityCertificate::Claim::Unsolvable;
  } else {
    r.fail("claim: expected 'optimal BOUND' or 'unsolvable'");
  }
  const auto values = r.keyed("values");
  for (std::size_t i = 0; i < values.size();) c.value_names.push_back(r.ground_name(values, i, "a value name"));
  const auto count_tokens = r.keyed("states");
  if (count_tokens.size() != 1) r.fail("'states' takes the number of states");
  const auto count = static_cast<std::size_t>(r.integer(count_tokens[0], "state count"));
  const std::size_t k = c.value_names.size();
  for (std::size_t id = 0; id < count; ++id) {
    const auto t = r.next("a state line");
    if (t.size() < 5 + k) r.fail("state line: expected ID PARENT KIND G, " + std::to_string(k) + " values and ACTION");
    CertificateState s;
    s.line = r.line();
    if (static_cast<std::size_t>(r.integer(t[0], "state id")) != id)
      r.fail("state id: expected " + std::to_string(id) + ", got '" + t[0] + "'");
    if (t[1] == "-") {
      s.parent = -1;
    } else {
      s.parent = r.integer(t[1], "parent");
      if (static_cast<std::size_t>(s.parent) >= id) r.fail("parent: " + t[1] + " does not come before state " + t[0]);
    }
    if (t[2] != "e" && t[2] != "r") r.fail("kind: expected 'e' or 'r', got '" + t[2] + "'");
    s.expanded = t[2] == "e";
    s.g = r.real(t[3], "g");
    for (std::size_t v = 0; v < k; ++v) {
      const std::string& text = t[4 + v];
      s.values.push_back(text == "undefined" ? std::nullopt : std::optional<double>(r.real(text, "value")));
    }
    std::size_t i = 4 + k;
    if (t[i] == "-") {
      if (i + 1 != t.size()) r.fail("unexpected text after the action '-'");
    } else {
      const GroundName a = r.ground_name(t, i, "the action");
      if (i != t.size()) r.fail("unexpected text after the action");
      PlanStep step;
      step.action = a.name;
      step.arguments = a.arguments;
      step.line = s.line;
      s.action = std::move(step);
    }
    if ((s.parent < 0) != !s.action) r.fail("the initial state (parent '-') and only it has the action '-'");
    c.states.push_back(std::move(s));
  }
  if (r.next("'end'") != std::vector<std::string>{"end"}) r.fail("expected 'end' after the states");
  return c;
}

OptimalityCertificate read_optimality_certificate_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw model::InputError("cannot read certificate file '" + path + "'");
  return read_optimality_certificate(in, path);
}

}  // namespace auvplan::verify
