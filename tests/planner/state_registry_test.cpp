#include "planner/state_registry.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using namespace auvplan::planner;

namespace {
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
}  // namespace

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
  StateBuffer state;
  for (int i = 0; i < 5000; i += 97) {
    const Word bits[2] = {static_cast<Word>(i), static_cast<Word>(i % 7)};
    const double v[1] = {i * 0.5};
    CHECK(reg.contains(bits, v));
    const auto [id, inserted] = reg.insert(bits, v);
    CHECK_FALSE(inserted);
    CHECK(id == static_cast<StateId>(i));
    const StateView s = reg.read(id, state);
    CHECK(s.values[0] == i * 0.5);
    CHECK(s.bits[0] == static_cast<Word>(i));
    CHECK(s.bits[1] == static_cast<Word>(i % 7));
  }
  const Word bits[2] = {3, 3};  // same bits as state 3 but other value: a new state
  const double v[1] = {99.0};
  CHECK_FALSE(reg.contains(bits, v));
  CHECK(reg.insert(bits, v).second);
  CHECK(reg.size() == 5001);
}

TEST_CASE("the registry returns every state exactly as inserted, past a full dictionary too") {
  // 3 words, 4 slots: slot 0 of few values, slot 1 of more distinct values than a dictionary holds (the later ones
  // stored as they are), slot 2 of arbitrary doubles, slot 3 signed zeros, NaN and infinities (bit patterns differ).
  const int n = static_cast<int>(StateRegistry::kMaxCodes) + 9000;
  StateRegistry reg(3, 4);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> real(-1e6, 1e6);
  const double specials[] = {0.0, -0.0, std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  std::vector<std::vector<Word>> bits;
  std::vector<std::vector<double>> values;
  for (int i = 0; i < n; ++i) {
    bits.push_back({rng(), static_cast<Word>(i), rng() & 0xff});
    values.push_back({static_cast<double>(i % 13), i * 0.25, real(rng), specials[i % 5]});
    const auto [id, inserted] = reg.insert(bits.back().data(), values.back().data());
    REQUIRE(inserted);
    REQUIRE(id == static_cast<StateId>(i));
  }
  StateBuffer state;
  int exact = 0;
  for (int i = 0; i < n; ++i) {
    const StateView s = reg.read(static_cast<StateId>(i), state);
    bool same = std::equal(s.bits, s.bits + 3, bits[i].begin());
    for (int k = 0; k < 4; ++k) same = same && same_bits(s.values[k], values[i][k]);
    exact += same ? 1 : 0;
    const auto [id, inserted] = reg.insert(bits[i].data(), values[i].data());
    CHECK(id == static_cast<StateId>(i));
    CHECK_FALSE(inserted);
  }
  CHECK(exact == n);
  // 0.0 and -0.0 are different states (values compare bitwise), NaN is equal to itself.
  StateRegistry zeros(1, 1);
  const Word w[1] = {1};
  const double pos[1] = {0.0}, neg[1] = {-0.0}, nan[1] = {std::numeric_limits<double>::quiet_NaN()};
  CHECK(zeros.insert(w, pos).second);
  CHECK(zeros.insert(w, neg).second);
  CHECK(zeros.insert(w, nan).second);
  CHECK_FALSE(zeros.insert(w, nan).second);
  CHECK(zeros.size() == 3);
}

TEST_CASE("a state of 40 small-integer values takes under 110 bytes (336 as doubles, without the table)") {
  // Like counters pfile20 (no facts, 40 numeric variables): values of a few hundred distinct integers per slot.
  StateRegistry reg(1, 40);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> value(0, 300);
  const std::size_t n = 200000;
  std::vector<double> v(40);
  const Word bits[1] = {0};
  for (std::size_t i = 0; i < n; ++i) {
    for (double& x : v) x = value(rng);
    reg.insert(bits, v.data());
  }
  REQUIRE(reg.size() == n);
  // A row: the word (8), 40 codes of 1 byte (codes 1-127) or 2 (128-301); its offset (8); the table's entries (8
  // bytes at a load of 0.35-0.7: 21 bytes a state here, 2^19 entries).
  const double per_state = static_cast<double>(reg.bytes()) / static_cast<double>(n);
  CHECK(per_state > 8 + 40 + 8);
  CHECK(per_state < 110);
}

TEST_CASE("the registry's memory is the capacity it holds, and its growth bounds what the next states add") {
  StateRegistry reg(2, 3);
  CHECK(reg.memory(0).growth == 0);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> value(0, 2000);
  auto insert_some = [&](std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
      const Word bits[2] = {rng(), rng()};
      const double v[3] = {static_cast<double>(value(rng)), static_cast<double>(value(rng)), rng() * 0.5};
      reg.insert(bits, v);
    }
  };
  for (const std::size_t batch : {1, 10, 1000, 4096, 4096, 20000, 70000}) {
    CAPTURE(batch);
    const MemoryUse before = reg.memory(batch);
    CHECK(before.held == reg.bytes());
    CHECK(before.growth > 0);
    insert_some(batch);
    // What is held after the batch is within what the accounting allowed for it.
    CHECK(reg.bytes() <= before.held + before.growth);
    CHECK(reg.bytes() >= before.held);
  }
  CHECK(reg.memory(0).growth == 0);
  // Rows in blocks of at most 1 MiB, no doubling of what is stored: the capacity held is near the bytes used.
  const double per_state = static_cast<double>(reg.bytes()) / static_cast<double>(reg.size());
  CHECK(per_state < 16 + 3 * 9 + 8 + 23 + 20);
}

TEST_CASE("the decoded-state cache gives each id's own state, also when two ids share a slot") {
  StateRegistry reg(1, 1);
  for (int i = 0; i < 10; ++i) {
    const Word bits[1] = {static_cast<Word>(100 + i)};
    const double v[1] = {i + 0.25};
    reg.insert(bits, v);
  }
  DecodedStateCache<4> cache;
  for (const StateId id : {StateId{1}, StateId{5}, StateId{1}, StateId{9}, StateId{2}, StateId{5}}) {
    CAPTURE(id);  // 1, 5 and 9 share slot 1
    const StateView s = cache.get(reg, id);
    CHECK(s.bits[0] == 100 + id);
    CHECK(s.values[0] == id + 0.25);
  }
  DecodedStateCache<1> one;
  CHECK(one.get(reg, 3).values[0] == 3.25);
  CHECK(one.get(reg, 7).values[0] == 7.25);
}
