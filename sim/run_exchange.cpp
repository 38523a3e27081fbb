#include "sim/run_exchange.hpp"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace auvplan::sim {

namespace {

constexpr char kShareTag = 'M';  // first byte of a share: anything else is not one
constexpr char kKeyTag = 'K';    // first byte of a key

class Hasher {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ULL;
  }
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes(&v, sizeof v);
  }
  void text(const std::string& s) {
    value(s.size());
    bytes(s.data(), s.size());
  }
  std::uint64_t hash() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

class Writer {
 public:
  template <typename T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    out_.append(p, sizeof v);
  }
  void text(const std::string& s) {
    value(s.size());
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <typename T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string text() {
    const auto n = value<std::size_t>();
    need(n);
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool at_end() const { return at_ == in_.size(); }

 private:
  void need(std::size_t n) const {
    if (in_.size() - at_ < n) throw std::runtime_error("a rank's share of the runs is truncated");
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

void write_run(Writer& w, const RunResult& r) {
  w.value(r.seed);
  w.value(r.coverage);
  w.value(r.estimated_coverage);
  w.value(r.operation_time_s);
  w.value(r.completed);
  w.value(r.aborted);
  w.value(r.trace_bytes);
  w.value(r.coverage_s);
}

RunResult read_run(Reader& in) {
  RunResult r;
  r.seed = in.value<std::uint64_t>();
  r.coverage = in.value<double>();
  r.estimated_coverage = in.value<double>();
  r.operation_time_s = in.value<double>();
  r.completed = in.value<bool>();
  r.aborted = in.value<bool>();
  r.trace_bytes = in.value<std::size_t>();
  r.coverage_s = in.value<double>();
  return r;
}

}  // namespace

std::uint64_t monte_carlo_key(const std::vector<MonteCarloCase>& cases, int runs, std::uint64_t seed) {
  Hasher h;
  h.value(runs);
  h.value(seed);
  h.value(cases.size());
  for (const auto& c : cases) {
    h.text(c.name);
    h.value(c.path.segments.size());
    for (const auto& s : c.path.segments) {
      h.value(s.kind);
      h.value(s.activity);
      for (const double v :
           {s.start.x_m, s.start.y_m, s.start.heading_rad, s.end.x_m, s.end.y_m, s.end.heading_rad, s.start_depth_m,
            s.end_depth_m, s.centre_x_m, s.centre_y_m, s.signed_radius_m, s.length_m, s.speed_mps, s.duration_s})
        h.value(v);
      h.text(s.action);
    }
  }
  return h.hash();
}

std::string encode_key(std::uint64_t key) {
  Writer w;
  w.value(kKeyTag);
  w.value(key);
  return w.take();
}

std::optional<std::uint64_t> decode_key(const std::string& bytes) {
  if (bytes.size() != 1 + sizeof(std::uint64_t) || bytes[0] != kKeyTag) return std::nullopt;
  Reader in(bytes);
  in.value<char>();
  return in.value<std::uint64_t>();
}

std::string encode_share(const RankShare& share) {
  Writer w;
  w.value(kShareTag);
  w.value(share.key);
  w.value(share.out_of_memory);
  w.value(share.peak_accounted_bytes);
  w.value(share.runs_s);
  w.value(share.failed);
  w.value(share.input_error);
  w.text(share.failure);
  w.value(share.runs.size());
  for (const auto& [slot, run] : share.runs) {
    w.value(slot);
    write_run(w, run);
  }
  return w.take();
}

RankShare decode_share(const std::string& bytes) {
  Reader in(bytes);
  if (bytes.empty() || in.value<char>() != kShareTag) throw std::runtime_error("not a share of Monte Carlo runs");
  RankShare share;
  share.key = in.value<std::uint64_t>();
  share.out_of_memory = in.value<bool>();
  share.peak_accounted_bytes = in.value<std::size_t>();
  share.runs_s = in.value<double>();
  share.failed = in.value<bool>();
  share.input_error = in.value<bool>();
  share.failure = in.text();
  const auto n = in.value<std::size_t>();
  for (std::size_t i = 0; i < n; ++i) {
    const auto slot = in.value<std::size_t>();
    share.runs.emplace_back(slot, read_run(in));
  }
  if (!in.at_end()) throw std::runtime_error("a rank's share of the runs has trailing bytes");
  return share;
}

}  // namespace auvplan::sim
