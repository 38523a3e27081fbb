#include "planner/cli/resource_limits.hpp"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>

#include "model/error.hpp"
#include "verify/solver_limits.hpp"

namespace auvplan::cli {

namespace {
constexpr double kMiB = 1024.0 * 1024.0;
}

void add_limit_options(CLI::App& cmd, LimitOptions& options, const std::string& time_help,
                       const std::string& memory_help) {
  cmd.add_option("--time-limit", options.time_limit_s, time_help)->capture_default_str();
  cmd.add_option("--memory-limit", options.memory_limit_mib, memory_help)->capture_default_str();
}

std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

std::size_t peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      std::size_t kib = 0;
      status >> kib;
      return kib * 1024;
    }
    std::getline(status, key);
  }
  return resident_bytes();
}

std::string to_string(Stop s) {
  switch (s) {
    case Stop::None: return "none";
    case Stop::Timeout: return "timeout";
    case Stop::Memory: return "memory";
  }
  return "none";
}

ResourceLimits::ResourceLimits(const LimitOptions& options)
    : options_(options), start_(std::chrono::steady_clock::now()) {
  if (!(options.time_limit_s > 0.0) || !std::isfinite(options.time_limit_s))
    throw model::InputError("--time-limit must be a positive number of seconds");
  if (!(options.memory_limit_mib > 0.0) || !std::isfinite(options.memory_limit_mib))
    throw model::InputError("--memory-limit must be a positive number of MiB");
  deadline_ = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(options.time_limit_s));
}

double ResourceLimits::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double ResourceLimits::left_s() const { return options_.time_limit_s - elapsed_s(); }

std::size_t ResourceLimits::memory_limit_bytes() const {
  return static_cast<std::size_t>(options_.memory_limit_mib * kMiB);
}

std::size_t ResourceLimits::memory_before(double reserve) const {
  return static_cast<std::size_t>((1.0 - reserve) * options_.memory_limit_mib * kMiB);
}

std::size_t ResourceLimits::memory_left_bytes() const {
  const std::size_t used = resident_bytes(), limit = memory_limit_bytes();
  return used < limit ? limit - used : 0;
}

std::chrono::steady_clock::time_point ResourceLimits::deadline_before(double reserve) const {
  return deadline_ - std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(reserve * options_.time_limit_s));
}

void ResourceLimits::bound_solver(double reserve) const {
  verify::set_solver_limits({.deadline = deadline_before(reserve), .memory_limit_bytes = memory_limit_bytes(),
                             .memory_in_use = [] { return resident_bytes(); }});
}

nlohmann::json ResourceLimits::report(Stop stopped) const {
  return {{"stopped_by", to_string(stopped)},
          {"time_limit_s", options_.time_limit_s},
          {"memory_limit_mib", options_.memory_limit_mib},
          {"time_s", elapsed_s()},
          {"peak_rss_mib", static_cast<double>(peak_resident_bytes()) / kMiB}};
}

}  // namespace auvplan::cli
