#include "verify/optimality_certificate_file.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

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
      offset_ += text.size() + 1;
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
  std::size_t offset() const { return offset_; }  // bytes read so far
  std::istream& stream() { return in_; }
  const std::string& file() const { return file_; }

 private:
  std::istream& in_;
  const std::string& file_;
  int line_ = 0;
  std::size_t offset_ = 0;
};

// Version 2's records, from the rest of the stream.
class RecordReader {
 public:
  // Reads the rest of the stream at once: into a string of its size where the stream can tell it (a file), so that
  // the bytes are copied once.
  RecordReader(Reader& r) : r_(r), line_(r.line() + 1), base_(r.offset()) {
    std::istream& in = r.stream();
    const std::istream::pos_type here = in.tellg();
    if (here != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
      const std::istream::pos_type end = in.tellg();
      in.seekg(here);
      if (end != std::istream::pos_type(-1) && end >= here) {
        bytes_.resize(static_cast<std::size_t>(end - here));
        in.read(bytes_.data(), static_cast<std::streamsize>(bytes_.size()));
        bytes_.resize(static_cast<std::size_t>(in.gcount()));
      }
    }
    in.clear();
    char chunk[1 << 16];  // what is left (all of it where the size is unknown)
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) bytes_.append(chunk, static_cast<std::size_t>(in.gcount()));
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw model::ParseError(
        r_.file(), line_, 1,
        "at byte " + std::to_string(base_ + at_) + " (state " + std::to_string(state_) + "): " + message);
  }
  void start(std::size_t state) { state_ = state; }
  std::uint8_t byte(const char* field) {
    if (at_ >= bytes_.size()) fail(std::string("the file ends inside a record, in ") + field);
    return static_cast<std::uint8_t>(bytes_[at_++]);
  }
  std::uint64_t varint(const char* field) {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 70; shift += 7) {
      const std::uint8_t b = byte(field);
      if (shift == 63 && b > 1) break;
      v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if ((b & 0x80) == 0) return v;
    }
    fail(std::string("malformed ") + field + " (a varint beyond 64 bits)");
  }
  double f64(const char* field) {
    if (bytes_.size() - at_ < 8) fail(std::string("the file ends inside a record, in ") + field);
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i)
      bits |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(bytes_[at_ + i])) << (8 * i);
    at_ += 8;
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  // After the last record: exactly "end" and a newline.
  void end() {
    state_ = 0;
    if (bytes_.compare(at_, std::string::npos, "end\n") != 0 && bytes_.compare(at_, std::string::npos, "end") != 0)
      throw model::ParseError(r_.file(), line_, 1,
                              "at byte " + std::to_string(base_ + at_) + ": expected 'end' after the states");
  }

 private:
  Reader& r_;
  int line_;
  std::size_t base_;
  std::string bytes_;
  std::size_t at_ = 0;
  std::size_t state_ = 0;
};

void read_records(Reader& r, OptimalityCertificate& c, std::size_t count) {
  RecordReader b(r);
  const std::size_t k = c.value_names.size();
  c.states.reserve(count);
  c.values.reserve(count * k);
  for (std::size_t id = 0; id < count; ++id) {
    b.start(id);
    CertificateState s;
    const std::uint64_t delta = b.varint("the parent");
    if (delta > id) b.fail("parent: " + std::to_string(delta) + " states back is before the first state");
    s.parent = delta == 0 ? -1 : static_cast<std::int64_t>(id - delta);
    const std::uint8_t kind = b.byte("the kind");
    if (kind != 'e' && kind != 'r') b.fail("kind: expected 'e' or 'r', got byte " + std::to_string(kind));
    s.expanded = kind == 'e';
    const std::uint64_t action = b.varint("the action");
    if (action > c.actions.size())
      b.fail("action: " + std::to_string(action) + " beyond the " + std::to_string(c.actions.size()) + " actions");
    s.action = static_cast<std::int32_t>(action) - 1;
    if ((s.parent < 0) != (s.action < 0)) b.fail("the initial state (parent none) and only it has no action");
    s.g = b.f64("g");
    if (!std::isfinite(s.g)) b.fail("malformed g (not a finite number)");
    for (std::size_t v = 0; v < k; ++v) {
      const double x = b.f64("a value");
      if (std::isinf(x)) b.fail("malformed value (infinite)");
      c.values.push_back(x);
    }
    c.states.push_back(s);
  }
  b.end();
}

}  // namespace

OptimalityCertificate read_optimality_certificate(std::istream& in, const std::string& file_name) {
  Reader r(in, file_name);
  OptimalityCertificate c;
  auto header = r.next("the header 'auvplan-optimality-certificate 2'");
  if (header.size() != 2 || header[0] != "auvplan-optimality-certificate")
    r.fail("not an auvplan optimality certificate (expected 'auvplan-optimality-certificate 2')");
  if (header[1] != "1" && header[1] != "2")
    r.fail("unsupported certificate version '" + header[1] + "' (this checker reads versions 1 and 2)");
  c.version = header[1] == "1" ? 1 : 2;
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
  } else if (claim.size() == 2 && claim[0] == "bound") {
    c.claim = OptimalityCertificate::Claim::Bound;
    c.bound = claim[1];
  } else if (claim.size() == 1 && claim[0] == "unsolvable") {
    c.claim = OptimalityCertificate::Claim::Unsolvable;
  } else {
    r.fail("claim: expected 'optimal BOUND', 'bound BOUND' or 'unsolvable'");
  }
  const auto values = r.keyed("values");
  for (std::size_t i = 0; i < values.size();) c.value_names.push_back(r.ground_name(values, i, "a value name"));
  if (c.version == 2) {
    const auto action_count = r.keyed("actions");
    if (action_count.size() != 1) r.fail("'actions' takes the number of actions");
    const auto m = static_cast<std::size_t>(r.integer(action_count[0], "action count"));
    for (std::size_t a = 0; a < m; ++a) {
      const auto t = r.next("an action line");
      std::size_t i = 0;
      const GroundName g = r.ground_name(t, i, "the action");
      if (i != t.size()) r.fail("unexpected text after the action");
      PlanStep step;
      step.action = g.name;
      step.arguments = g.arguments;
      step.line = r.line();
      c.actions.push_back(std::move(step));
    }
  }
  const auto count_tokens = r.keyed("states");
  if (count_tokens.size() != 1) r.fail("'states' takes the number of states");
  const auto count = static_cast<std::size_t>(r.integer(count_tokens[0], "state count"));
  if (c.version == 2) {
    read_records(r, c, count);
    return c;
  }
  const std::size_t k = c.value_names.size();
  std::unordered_map<std::string, std::int32_t> action_index;  // version 1: the table built from the lines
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
      c.values.push_back(text == "undefined" ? std::nan("") : r.real(text, "value"));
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
      const auto [it, added] = action_index.try_emplace(step.to_string(), static_cast<std::int32_t>(c.actions.size()));
      if (added) c.actions.push_back(std::move(step));
      s.action = it->second;
    }
    if ((s.parent < 0) != (s.action < 0)) r.fail("the initial state (parent '-') and only it has the action '-'");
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
