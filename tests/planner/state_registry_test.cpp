#include "planner/state_registry.hpp"

#include <doctest/doctest.h>

using namespace auvplan::planner;

TEST_CASE("the registry stores each distinct state once and survives growth") {
  StateRegistry reg(2, 1);
  for (int i = 0; i < 5000; ++i) {
    const Word bits[2] = {static_cast<Word>(i), static_cast<Word>(i % 7)};
    const double v[1] = {i * 0.5};
    const auto [id, inserted] = reg.insert(bits, v);
    CHECK(inserted);
    CHECK(id == static_cast<StateId>(i));
  }
  CHECK(reg.size() == 5000);
  for (int i = 0; i < 5000; i += 97) {
    const Word bits[2] = {static_cast<Word>(i), static_cast<Word>(i % 7)};
    const double v[1] = {i * 0.5};
    const auto [id, inserted] = reg.insert(bits, v);
    CHECK_FALSE(inserted);
    CHECK(id == static_cast<StateId>(i));
    CHECK(reg.get(id).values[0] == i * 0.5);
    CHECK(reg.get(id).bits[1] == static_cast<Word>(i % 7));
  }
  const Word bits[2] = {3, 3};  // same bits as state 3 but other value: a new state
  const double v[1] = {99.0};
  CHECK(reg.insert(bits, v).second);
  CHECK(reg.bytes() > 5000 * (2 * 8 + 8));
}

TEST_CASE("the registry's memory is the capacity of its arrays, and its growth what the next states would add") {
  StateRegistry reg(2, 1);
  for (int i = 0; i < 5001; ++i) {
    const Word bits[2] = {static_cast<Word>(i), 0};
    const double v[1] = {0.0};
    reg.insert(bits, v);
  }
  // 5001 states (libstdc++'s doubling): bits 16384 words, values and hashes 8192 each, table 8192 ids (load <= 0.7).
  const std::size_t held = 16384 * 8 + 8192 * 8 + 8192 * 8 + 8192 * 4;
  CHECK(reg.bytes() == held);
  CHECK(reg.memory(0).held == held);
  CHECK(reg.memory(0).growth == 0);
  CHECK(reg.memory(1).growth == 2 * 8 + 8 + 8);  // room for one more in every array
  // 4000 more: every array reallocates once (its old and new buffers held at the peak), the table too (load > 0.7).
  const std::size_t bits = 8000 * 8 + 32768 * 8, values = 4000 * 8 + 16384 * 8, table = 16384 * 4;
  CHECK(reg.memory(4000).growth == bits + 2 * values + table);
}

TEST_CASE("undefined values (NaN) are equal to themselves for duplicate detection") {
  StateRegistry reg(1, 1);
  const Word bits[1] = {1};
  const double v[1] = {std::numeric_limits<double>::quiet_NaN()};
  CHECK(reg.insert(bits, v).second);
  CHECK_FALSE(reg.insert(bits, v).second);
}
