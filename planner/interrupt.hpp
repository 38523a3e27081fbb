#pragma once
// A stop request for the phases between grounding and search: compiling the task (CompileOptions::interrupt), its
// relaxed reachability and the heuristics' tables (make_heuristic; planner::solve derives it from its time and
// memory budget). On a task of millions of ground actions each of these takes seconds; the caller's callback (a
// deadline, a memory probe) is polled once when a phase starts and then every InterruptPoll::kStride items of its
// work, and a phase it stops throws Interrupted, leaving nothing half-built behind.
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace auvplan::planner {

// Returns true when the work should stop. Empty: never.
using Interrupt = std::function<bool()>;

// A phase was stopped because its Interrupt returned true: not a fault of the input.
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
  // What the stopped phase had built, moved here instead of being freed while the exception propagates: freeing the
  // tables of millions of actions takes about as long as building them, so a caller that ends the process right
  // after reporting the stop (auvplan solve) does not wait for it. Freed with the exception otherwise.
  std::vector<std::shared_ptr<void>> remains;
  template <class T>
  void keep(T&& built) {
    remains.push_back(std::make_shared<std::decay_t<T>>(std::forward<T>(built)));
  }
};

// Counts the work of one phase and polls the interrupt every kStride items. Keeps a reference to the interrupt.
class InterruptPoll {
public:
  static constexpr std::size_t kStride = 4096;
  // Polls once at once (a phase does not start after the request).
  InterruptPoll(const Interrupt& interrupt, const char* phase)
      : interrupt_(interrupt ? &interrupt : nullptr), phase_(phase) {
    check();
  }
  // `items` more of the phase's work: polls when kStride have accumulated since the last poll.
  void tick(std::size_t items = 1) {
    if (!interrupt_) return;
    done_ += items;
    if (done_ < kStride) return;
    done_ = 0;
    check();
  }
  // Polls now; throws Interrupted when the interrupt returns true.
  void check() const {
    if (interrupt_ && (*interrupt_)()) throw Interrupted(std::string(phase_) + " interrupted");
  }

private:
  const Interrupt* interrupt_;
  const char* phase_;
  std::size_t done_ = 0;
};

}  // namespace auvplan::planner
