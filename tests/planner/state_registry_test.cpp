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

TEST_CASE("undefined values (NaN) are equal to themselves for duplicate detection") {
  StateRegistry reg(1, 1);
  const Word bits[1] = {1};
  const double v[1] = {std::numeric_limits<double>::quiet_NaN()};
  CHECK(reg.insert(bits, v).second);
  CHECK_FALSE(reg.insert(bits, v).second);
}
