#pragma once
// A progress bar on stderr for long batches, drawn only when stderr is a terminal. Safe to tick from many threads.
#include <atomic>
#include <cstddef>
#include <mutex>

namespace auvplan::sim {

class ProgressBar {
 public:
  // `enabled` false, or stderr not a terminal: draws nothing.
  ProgressBar(std::size_t total, bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  void tick();

 private:
  void draw(std::size_t done);
  std::size_t total_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
};

}  // namespace auvplan::sim
