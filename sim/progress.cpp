#include "sim/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace auvplan::sim {

ProgressBar::ProgressBar(std::size_t total, bool enabled)
    : total_(total), enabled_(enabled && total > 0 && isatty(fileno(stderr)) == 1) {
  if (enabled_) draw(0);
}

ProgressBar::~ProgressBar() {
  if (enabled_) std::fputc('\n', stderr);
}

void ProgressBar::tick() {
  const std::size_t done = ++done_;
  if (enabled_) draw(done);
}

void ProgressBar::draw(std::size_t done) {
  const std::lock_guard<std::mutex> lock(mutex_);
  constexpr int kWidth = 40;
  const int filled = static_cast<int>(kWidth * done / total_);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = '\0';
  std::fprintf(stderr, "\rsimulating [%s] %zu/%zu", bar, done, total_);
  std::fflush(stderr);
}

}  // namespace auvplan::sim
