#include "planner/plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auvplan::planner {

std::optional<double> replay(const CompiledTask& task, std::span<const int> actions) {
  std::vector<Word> bits = task.initial_bits(), next_bits(bits.size());
  std::vector<double> values = task.initial_values(), next_values(values.size());
  ApplyScratch scratch;
  double g = 0.0;
  for (int a : actions) {
    if (a < 0 || static_cast<std::size_t>(a) >= task.actions().size()) return std::nullopt;
    if (!task.applicable(a, bits.data(), values.data())) return std::nullopt;
    double c = 0.0;
    if (!task.apply(a, bits.data(), values.data(), next_bits.data(), next_values.data(), c, scratch))
      return std::nullopt;
    g += c;
    bits.swap(next_bits);
    values.swap(next_values);
  }
  if (!task.is_goal(bits.data(), values.data())) return std::nullopt;
  return task.metric_value(g);
}

std::string_view to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Unsolvable: return "unsolvable";
    case SearchStatus::Timeout: return "timeout";
    case SearchStatus::Memory: return "memory";
    case SearchStatus::NodeLimit: return "node_limit";
  }
  return "?";
}

Budget::Budget(const SearchLimits& limits) : limits_(limits), start_(std::chrono::steady_clock::now()) {
  if (std::isfinite(limits.time_limit_s) && limits.time_limit_s < 1e7) {
    deadline_ = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(std::max(0.0, limits.time_limit_s)));
  } else {
    deadline_ = std::chrono::steady_clock::time_point::max();
  }
}

Budget::TimePoint Budget::begin_phase(double share_of_time_left) {
  const TimePoint enclosing = phase_deadline_, end = std::min(deadline_, phase_deadline_);
  if (end == TimePoint::max()) return enclosing;
  const TimePoint now = std::chrono::steady_clock::now();
  const double left = std::max(0.0, std::chrono::duration<double>(end - now).count());
  phase_deadline_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(std::clamp(share_of_time_left, 0.0, 1.0) * left));
  return enclosing;
}

MemoryUse vector_use(std::size_t size, std::size_t capacity, std::size_t element_bytes, std::size_t max_new,
                     std::size_t piece) {
  MemoryUse use{capacity * element_bytes, max_new * element_bytes};
  const std::size_t needed = size + max_new;
  if (needed <= capacity) return use;
  std::size_t before = capacity, after = capacity;
  while (after < needed) {
    before = after;
    after += std::max({after, piece, std::size_t{1}});
  }
  use.growth += (before + after - capacity) * element_bytes;  // the last reallocation's peak: old and new buffers
  return use;
}

bool Budget::out_of_memory(const MemoryUse& use) const {
  if (use.held > limits_.memory_limit_bytes || use.growth > limits_.memory_limit_bytes - use.held) return true;
  if (!limits_.resident_bytes) return false;
  const std::size_t resident = limits_.resident_bytes();
  return resident >= limits_.process_memory_limit_bytes || use.growth > limits_.process_memory_limit_bytes - resident;
}

double Budget::seconds_left() const {
  const TimePoint end = std::min(deadline_, phase_deadline_);
  if (end == TimePoint::max()) return std::numeric_limits<double>::infinity();
  return std::max(0.0, std::chrono::duration<double>(end - std::chrono::steady_clock::now()).count());
}

double Budget::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace auvplan::planner
