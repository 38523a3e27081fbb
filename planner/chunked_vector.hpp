#pragma once
// Search lists that grow in blocks: a std::vector reallocates to twice its capacity when full, so at that moment the
// process holds three times what it stores (old and new buffers); a million-element list of 1 MiB blocks holds at most
// one block more than it stores, and no element is ever moved.
#include <bit>
#include <cstddef>
#include <functional>
#include <vector>

#include "planner/plan.hpp"

namespace auvplan::planner {

// A sequence of T in blocks of about 1 MiB; each block is a std::vector that grows (doubles) up to kBlock elements,
// so a small list stays small. Blocks emptied by pop_back keep their capacity, as a std::vector does.
template <class T>
class ChunkedVector {
 public:
  static constexpr std::size_t kBlock = std::bit_floor((std::size_t{1} << 20) / sizeof(T));  // elements per block
  static constexpr int kShift = std::countr_zero(kBlock);

  T& operator[](std::size_t i) { return blocks_[i >> kShift][i & (kBlock - 1)]; }
  const T& operator[](std::size_t i) const { return blocks_[i >> kShift][i & (kBlock - 1)]; }
  T& back() { return (*this)[size_ - 1]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void push_back(const T& x) {
    const std::size_t b = size_ >> kShift;
    if (b == blocks_.size()) blocks_.emplace_back();
    blocks_[b].push_back(x);
    ++size_;
  }
  void pop_back() {
    --size_;
    blocks_[size_ >> kShift].pop_back();
  }

  // The capacity held (bytes), and what at most `max_new` more elements would add before the next check: the elements,
  // and for a block that reallocates, its new buffer while the old one is held (vector_use).
  MemoryUse memory(std::size_t max_new) const {
    MemoryUse use;
    for (const std::vector<T>& block : blocks_) use.held += block.capacity() * sizeof(T);
    use.held += blocks_.capacity() * sizeof(std::vector<T>);
    std::size_t b = size_ >> kShift, left = max_new, new_blocks = 0;
    while (left > 0) {
      const std::size_t in_block = b < blocks_.size() ? blocks_[b].size() : 0;
      const std::size_t take = std::min(left, kBlock - in_block);
      if (b < blocks_.size()) {
        use.growth += vector_use(blocks_[b], take).growth;
      } else {
        use.growth += vector_use(0, 0, sizeof(T), take).growth;
        ++new_blocks;
      }
      left -= take;
      ++b;
    }
    use.growth += vector_use(blocks_, new_blocks).growth;
    return use;
  }

 private:
  std::vector<std::vector<T>> blocks_;
  std::size_t size_ = 0;
};

// A binary heap over a ChunkedVector, the least element on top (as std::priority_queue<T, std::vector<T>,
// std::greater<>>). Where the order is total (no two elements compare equal), it pops the same sequence as that.
template <class T, class Greater = std::greater<>>
class ChunkedHeap {
 public:
  bool empty() const { return c_.empty(); }
  std::size_t size() const { return c_.size(); }
  const T& top() const { return c_[0]; }
  void push(const T& x) {
    std::size_t i = c_.size();
    c_.push_back(x);
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!greater_(c_[parent], x)) break;
      c_[i] = c_[parent];
      i = parent;
    }
    c_[i] = x;
  }
  void pop() {
    const T x = c_.back();
    c_.pop_back();
    const std::size_t n = c_.size();
    if (n == 0) return;
    std::size_t i = 0;
    for (;;) {
      std::size_t child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && greater_(c_[child], c_[child + 1])) ++child;
      if (!greater_(x, c_[child])) break;
      c_[i] = c_[child];
      i = child;
    }
    c_[i] = x;
  }
  MemoryUse memory(std::size_t max_new) const { return c_.memory(max_new); }

 private:
  ChunkedVector<T> c_;
  [[no_unique_address]] Greater greater_;
};

}  // namespace auvplan::planner
