#include "planner/chunked_vector.hpp"

#include <doctest/doctest.h>

#include <queue>
#include <random>
#include <tuple>

using namespace auvplan::planner;

TEST_CASE("a chunked vector keeps its elements across blocks, and its growth bounds what pushes add") {
  ChunkedVector<std::uint64_t> v;
  CHECK(v.memory(0).held == 0);
  const std::size_t n = 3 * ChunkedVector<std::uint64_t>::kBlock + 17;
  for (const std::size_t batch : {std::size_t{1}, std::size_t{100}, n}) {
    const MemoryUse before = v.memory(batch);
    for (std::size_t i = 0; i < batch; ++i) v.push_back(v.size() * 3);
    CHECK(v.memory(0).held <= before.held + before.growth);
  }
  REQUIRE(v.size() == n + 101);
  bool all = true;
  for (std::size_t i = 0; i < v.size(); ++i) all = all && v[i] == i * 3;
  CHECK(all);
  // Full blocks of 1 MiB and the last one's capacity: never more than a block above what is stored.
  CHECK(v.memory(0).held <= v.size() * sizeof(std::uint64_t) + (std::size_t{1} << 20) + 4096);
  // A std::vector that full would reallocate everything at once (three times the bytes at the peak); here the next
  // push costs one new block at most.
  CHECK(v.memory(1).growth <= (std::size_t{1} << 20));
  while (v.size() > 5) v.pop_back();
  CHECK(v.back() == 12);
  v.push_back(7);
  CHECK(v[5] == 7);
}

TEST_CASE("the chunked heap pops what std::priority_queue pops, for distinct elements") {
  using Item = std::tuple<double, std::uint32_t, int>;  // like the greedy searches' entries: key, parent, action
  ChunkedHeap<Item> heap;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> reference;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> key(0, 40), op(0, 2);
  std::uint32_t next = 0;
  int differences = 0;
  std::size_t popped = 0;
  for (int step = 0; step < 400000; ++step) {
    if (op(rng) > 0 || reference.empty()) {
      const Item x{key(rng), next++, step % 7};
      heap.push(x);
      reference.push(x);
    } else {
      if (heap.top() != reference.top()) ++differences;
      heap.pop();
      reference.pop();
      ++popped;
    }
    if (heap.size() != reference.size()) ++differences;
  }
  while (!reference.empty()) {
    if (heap.top() != reference.top()) ++differences;
    heap.pop();
    reference.pop();
    ++popped;
  }
  CHECK(heap.empty());
  CHECK(popped == next);
  CHECK(differences == 0);
}
