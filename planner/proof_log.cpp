#include "planner/proof_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include "planner/varint.hpp"

namespace auvplan::planner {

namespace {

// The shortest text that reads back as the same double: the checker compares these with its exact values.
void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "undefined";
    return;
  }
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  out.append(b, r.ptr);
}

constexpr std::size_t kChunk = std::size_t{1} << 20;

// Version 2's records are put into a fixed buffer through a pointer (a record is at most 21 + 8 k bytes) and the
// buffer is written out a megabyte at a time: no per-byte append with its capacity check.
class RecordBuffer {
 public:
  RecordBuffer(std::ostream& sink, std::size_t record_max) : sink_(sink), buffer_(kChunk + record_max), at_(0) {}
  // Room for one more record of at most record_max bytes.
  void make_room() {
    if (at_ >= kChunk) flush();
  }
  void varint(std::uint64_t v) { at_ = static_cast<std::size_t>(put_varint(buffer_.data() + at_, v) - buffer_.data()); }
  void byte(char c) { buffer_[at_++] = c; }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof v);
    for (int i = 0; i < 8; ++i)
      buffer_[at_ + static_cast<std::size_t>(i)] = static_cast<char>((bits >> (8 * i)) & 0xff);
    at_ += 8;  // little-endian, whatever the machine's order
  }
  void flush() {
    sink_.write(buffer_.data(), static_cast<std::streamsize>(at_));
    at_ = 0;
  }

 private:
  std::ostream& sink_;
  std::vector<char> buffer_;
  std::size_t at_;
};

std::string header(const CompiledTask& task, const std::string& claim, const std::string& bound_exact, int version) {
  const model::GroundTask& ground = task.ground();
  std::string out = "auvplan-optimality-certificate " + std::to_string(version) + "\n";
  out += "domain " + ground.domain_name + "\n";
  out += "problem " + ground.problem_name + "\n";
  out += claim == "unsolvable" ? std::string("claim unsolvable\n") : "claim " + claim + " " + bound_exact + "\n";
  out += "values";
  for (int slot = 0; slot < task.slots(); ++slot) out += " " + ground.numeric_variables[task.variable_of(slot)];
  return out + "\n";
}

// Version 2: the actions the log names, numbered by first use, then one record per state.
void write_binary(std::ostream& sink, const CompiledTask& task, const ProofLog& log, const std::string& claim,
                  const std::string& bound_exact) {
  const model::GroundTask& ground = task.ground();
  std::vector<std::uint32_t> number(ground.actions.size(), 0);  // 0: not used; else its line + 1
  std::vector<int> used;
  for (const ProofLogEntry& e : log.entries) {
    if (e.action < 0 || number[static_cast<std::size_t>(e.action)] != 0) continue;
    used.push_back(e.action);
    number[static_cast<std::size_t>(e.action)] = static_cast<std::uint32_t>(used.size());
  }
  std::string out = header(task, claim, bound_exact, 2);
  out += "actions " + std::to_string(used.size()) + "\n";
  for (int a : used) out += ground.actions[static_cast<std::size_t>(a)].to_string() + "\n";
  out += "states " + std::to_string(log.entries.size()) + "\n";
  sink.write(out.data(), static_cast<std::streamsize>(out.size()));
  RecordBuffer records(sink, 10 + 1 + 10 + 8 * (1 + static_cast<std::size_t>(std::max(log.slots, 0))));
  for (std::size_t i = 0; i < log.entries.size(); ++i) {
    const ProofLogEntry& e = log.entries[i];
    records.make_room();
    records.varint(e.parent < 0 ? 0 : i - static_cast<std::size_t>(e.parent));
    records.byte(e.expanded ? 'e' : 'r');
    records.varint(e.action < 0 ? 0 : number[static_cast<std::size_t>(e.action)]);
    records.f64(e.g);
    for (double v : log.values_of(i)) records.f64(v);  // NaN: undefined
  }
  records.flush();
  sink.write("end\n", 4);
}

}  // namespace

void write_optimality_certificate(std::ostream& sink, const CompiledTask& task, const ProofLog& log,
                                  const std::string& claim, const std::string& bound_exact, CertificateFormat format) {
  if (format == CertificateFormat::Binary) {
    write_binary(sink, task, log, claim, bound_exact);
    return;
  }
  const model::GroundTask& ground = task.ground();
  std::string out = header(task, claim, bound_exact, 1);
  out += "states " + std::to_string(log.entries.size()) + "\n";
  // The action texts once each: a million states name a few hundred actions.
  std::vector<std::string> action_text(ground.actions.size());
  out.reserve(kChunk + 4096);
  for (std::size_t i = 0; i < log.entries.size(); ++i) {
    const ProofLogEntry& e = log.entries[i];
    out += std::to_string(i);
    out += ' ';
    out += e.parent < 0 ? std::string("-") : std::to_string(e.parent);
    out += e.expanded ? " e " : " r ";
    append_number(out, e.g);
    for (double v : log.values_of(i)) {
      out += ' ';
      append_number(out, v);
    }
    out += ' ';
    if (e.action < 0) {
      out += '-';
    } else {
      std::string& text = action_text[static_cast<std::size_t>(e.action)];
      if (text.empty()) text = ground.actions[static_cast<std::size_t>(e.action)].to_string();
      out += text;
    }
    out += '\n';
    if (out.size() >= kChunk) {
      sink.write(out.data(), static_cast<std::streamsize>(out.size()));
      out.clear();
    }
  }
  out += "end\n";
  sink.write(out.data(), static_cast<std::streamsize>(out.size()));
}

std::string stopped_bound_text(const CompiledTask& task, double bound_g) {
  // Lowered by a relative 1e-8: the search's g are sums of doubles, and it prunes within a relative 1e-9 of its
  // bounds (best_first_search.cpp); the exact g the checker computes may lie that much below. A lower bound only
  // claims less.
  const double metric = task.metric_value(bound_g);
  const double margin = 1e-8 * std::max(1.0, std::abs(metric));
  const bool maximize = task.cost_model().has_metric && !task.cost_model().minimize;
  std::string out;
  append_number(out, maximize ? metric + margin : metric - margin);
  return out;
}

std::string write_optimality_certificate(const CompiledTask& task, const ProofLog& log, const std::string& claim,
                                         const std::string& bound_exact) {
  std::ostringstream out;
  write_optimality_certificate(out, task, log, claim, bound_exact, CertificateFormat::Text);
  return std::move(out).str();
}

}  // namespace auvplan::planner
