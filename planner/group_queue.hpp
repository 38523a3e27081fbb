#pragma once
// The lazy greedy search's open lists (lazy_search.cpp): every successor of an expanded state is queued with the
// state's h, so one expansion's entries share their key and their parent. Stored as such a group (key, parent, and
// the actions in one run of 4-byte entries), a list of tens of millions of entries takes a quarter of the 16 bytes
// an entry of its own needs.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "planner/chunked_vector.hpp"

namespace auvplan::planner {

// Pops entries (key, parent, action) least key first; among equal keys the greatest parent first, then the least
// action: the order of a binary heap of such entries. Groups must be pushed in increasing order of their parent.
class GroupQueue {
 public:
  struct Entry {
    double key;
    std::uint32_t parent;
    int action;
  };

  bool empty() const { return buckets_.empty(); }
  std::size_t size() const { return size_; }
  // Queues an entry for each of `actions` (sorted here) with the same key and parent, a parent greater than every
  // parent pushed before.
  void push_group(double key, std::uint32_t parent, std::span<int> actions) {
    if (actions.empty()) return;
    std::sort(actions.begin(), actions.end());
    const auto it = buckets_.try_emplace(key, kNone).first;
    groups_.push_back({actions_.size(), static_cast<std::uint32_t>(actions.size()), 0, parent, it->second});
    it->second = static_cast<std::uint32_t>(groups_.size() - 1);
    for (const int a : actions) actions_.push_back(a);
    size_ += actions.size();
  }
  Entry top() const {
    const auto& [key, head] = *buckets_.begin();
    const Group& g = groups_[head];
    return {key, g.parent, actions_[g.start + g.next]};
  }
  void pop() {
    const auto it = buckets_.begin();
    Group& g = groups_[it->second];
    --size_;
    if (++g.next < g.count) return;
    if (g.below == kNone) {
      buckets_.erase(it);
    } else {
      it->second = g.below;
    }
  }

  // Held: the runs and groups (every one pushed: popped entries are not reclaimed, a few percent of the pushed where
  // an expansion queues tens of successors) and the keys' tree (an estimated 64 bytes a node). Growth if at most
  // `max_new` entries in at most `max_groups` groups are pushed before the next check.
  MemoryUse memory(std::size_t max_new, std::size_t max_groups) const {
    MemoryUse use = actions_.memory(max_new);
    use += groups_.memory(max_groups);
    use.held += buckets_.size() * kNodeBytes;
    use.growth += max_groups * kNodeBytes;
    return use;
  }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffU;
  static constexpr std::size_t kNodeBytes = 64;
  struct Group {
    std::uint64_t start;  // of its actions in actions_
    std::uint32_t count, next;
    std::uint32_t parent;
    std::uint32_t below;  // the group pushed before it with the same key, or kNone
  };
  // A total order on keys, NaN after every number (a NaN key would break std::map's order).
  struct KeyLess {
    bool operator()(double a, double b) const { return a < b || (!std::isnan(a) && std::isnan(b)); }
  };
  std::map<double, std::uint32_t, KeyLess> buckets_;  // key -> its latest group with entries left
  ChunkedVector<Group> groups_;
  ChunkedVector<int> actions_;
  std::size_t size_ = 0;
};

}  // namespace auvplan::planner
