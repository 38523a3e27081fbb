#include "planner/group_queue.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <queue>
#include <random>
#include <tuple>

using namespace auvplan::planner;

namespace {
// The lazy search's former entry and order: least key, then greatest parent, then least action.
struct HeapEntry {
  double key;
  std::uint32_t parent;
  int action;
  bool operator>(const HeapEntry& o) const {
    if (key != o.key) return key > o.key;
    if (parent != o.parent) return parent < o.parent;
    return action > o.action;
  }
};
}  // namespace

TEST_CASE("the group queue pops what a binary heap of single entries pops") {
  for (const int keys : {1, 5, 1000}) {  // few keys (counters' integer h) to nearly all distinct (survey costs)
    CAPTURE(keys);
    GroupQueue queue;
    std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<>> heap;
    std::mt19937 rng(static_cast<unsigned>(keys));
    std::uniform_int_distribution<int> key(0, keys - 1), group_size(0, 12), action(0, 30), pops(0, 14);
    std::vector<int> actions;
    int differences = 0;
    std::size_t pushed = 0, popped = 0;
    for (std::uint32_t parent = 0; parent < 20000; ++parent) {
      const double k = key(rng) * 0.5;
      actions.clear();
      for (int i = group_size(rng); i > 0; --i) actions.push_back(action(rng));  // unsorted, duplicates too
      for (const int a : actions) heap.push({k, parent, a});
      pushed += actions.size();
      queue.push_group(k, parent, actions);
      for (int i = pops(rng); i > 0 && !heap.empty(); --i) {
        const GroupQueue::Entry e = queue.top();
        const HeapEntry& h = heap.top();
        if (e.key != h.key || e.parent != h.parent || e.action != h.action) ++differences;
        queue.pop();
        heap.pop();
        ++popped;
      }
      if (queue.size() != heap.size() || queue.empty() != heap.empty()) ++differences;
    }
    while (!heap.empty()) {
      const GroupQueue::Entry e = queue.top();
      const HeapEntry& h = heap.top();
      if (e.key != h.key || e.parent != h.parent || e.action != h.action) ++differences;
      queue.pop();
      heap.pop();
      ++popped;
    }
    CHECK(queue.empty());
    CHECK(popped == pushed);
    CHECK(pushed > 100000);
    CHECK(differences == 0);
  }
}

TEST_CASE("a NaN key sorts after every number and keeps the queue's order") {
  GroupQueue queue;
  std::vector<int> a{3, 1}, b{2}, c{5}, d{4};
  queue.push_group(std::numeric_limits<double>::quiet_NaN(), 0, a);
  queue.push_group(2.0, 1, b);
  queue.push_group(std::numeric_limits<double>::quiet_NaN(), 2, c);
  queue.push_group(1.0, 3, d);
  std::vector<std::pair<std::uint32_t, int>> popped;
  while (!queue.empty()) {
    popped.emplace_back(queue.top().parent, queue.top().action);
    queue.pop();
  }
  const std::vector<std::pair<std::uint32_t, int>> expected{{3, 4}, {1, 2}, {2, 5}, {0, 1}, {0, 3}};
  CHECK(popped == expected);
}

TEST_CASE("the group queue takes about 4 bytes an entry, and its growth bounds what the next groups add") {
  GroupQueue queue;
  std::vector<int> actions(50);
  for (int i = 0; i < 50; ++i) actions[i] = i;
  std::uint32_t parent = 0;
  for (const std::size_t groups : {1, 16, 256, 4096, 40000}) {
    CAPTURE(groups);
    const MemoryUse before = queue.memory(groups * 50, groups);
    for (std::size_t g = 0; g < groups; ++g, ++parent)
      queue.push_group(static_cast<double>(parent % 7), parent, actions);
    CHECK(queue.memory(0, 0).held <= before.held + before.growth);
  }
  const std::size_t entries = queue.size();
  REQUIRE(entries == 50 * (1 + 16 + 256 + 4096 + 40000));
  const double per_entry = static_cast<double>(queue.memory(0, 0).held) / static_cast<double>(entries);
  // 4 bytes an action, a 24-byte group per 50 entries, blocks of 1 MiB (16 bytes an entry in a heap of entries).
  CHECK(per_entry > 4.0);
  CHECK(per_entry < 5.5);
}
