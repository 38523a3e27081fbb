#pragma once
// --time-limit and --memory-limit of solve, plan, verify and simulate (issue 7, docs/reliability.md): one parser, one
// clock, one process-memory probe and one JSON report for all four subcommands.
#include <chrono>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace CLI {
class App;
}

namespace auvplan::cli {

struct LimitOptions {
  double time_limit_s = 60.0;
  double memory_limit_mib = 4096.0;
};

// Adds --time-limit S and --memory-limit MIB to `cmd`, with `time_help` / `memory_help` as their descriptions.
void add_limit_options(CLI::App& cmd, LimitOptions& options, const std::string& time_help,
                       const std::string& memory_help);

// The process's resident set size now and its peak (/proc/self/statm, VmHWM), in bytes.
std::size_t resident_bytes();
std::size_t peak_resident_bytes();

// What stopped the work before it was complete.
enum class Stop { None, Timeout, Memory };
std::string to_string(Stop s);  // "none", "timeout", "memory"

// The limits of one command run, from its start (construction). Throws model::InputError for a limit that is not a
// positive number.
class ResourceLimits {
public:
  explicit ResourceLimits(const LimitOptions& options);
  double elapsed_s() const;
  double left_s() const;  // time left (may be negative)
  std::chrono::steady_clock::time_point deadline() const { return deadline_; }
  double time_limit_s() const { return options_.time_limit_s; }
  std::size_t memory_limit_bytes() const;
  // The memory limit minus the process's resident memory now (0 when none is left).
  std::size_t memory_left_bytes() const;
  // Bounds every Z3 query of verify/ from now on by the deadline less `reserve` of the limit (for freeing Z3's
  // memory and writing the outputs) and by the memory limit (verify/solver_limits.hpp).
  void bound_solver(double reserve = 0.03) const;
  // The memory limit less `reserve` of it.
  std::size_t memory_before(double reserve) const;
  // The deadline less `reserve` of the limit.
  std::chrono::steady_clock::time_point deadline_before(double reserve) const;
  // {"stopped_by", "time_limit_s", "memory_limit_mib", "time_s", "peak_rss_mib"}: merged into a command's JSON.
  nlohmann::json report(Stop stopped) const;

private:
  LimitOptions options_;
  std::chrono::steady_clock::time_point start_, deadline_;
};

}  // namespace auvplan::cli
