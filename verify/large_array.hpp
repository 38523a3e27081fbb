#pragma once
// An allocator for the certificate checker's large flat arrays (its states, hash tables, g values): a block of
// 1 MiB or more is mapped on its own, 2 MiB aligned, and marked for transparent huge pages (Linux
// madvise(MADV_HUGEPAGE)), so that filling a few hundred megabytes takes a few hundred page faults instead of a
// hundred thousand (on the shared test machine a fault of 4 KiB costs about 4 us: a tenth of the check of a million
// states). The mapping ends at the block's last 4 KiB page, not at a whole huge page: the kernel puts huge pages
// only where a whole aligned 2 MiB lies inside it, and small pages in the tail, so a block's first touch of its
// end does not clear up to 2 MiB the block never uses (session 8: about a fifth of the fresh memory of a check of
// 40k states). Smaller blocks, and every block where huge pages are not offered, come from operator new. Nothing
// about the contents changes: this is only where the bytes live.
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace auvplan::verify {

namespace large_array {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;
inline constexpr std::size_t kSmallPage = std::size_t{4} << 10;
inline constexpr std::size_t kThreshold = std::size_t{1} << 20;

// The mapping's length for `bytes` (a whole number of 4 KiB pages).
inline std::size_t mapped_length(std::size_t bytes) {
  return (bytes + kSmallPage - 1) / kSmallPage * kSmallPage;
}

// nullptr where no mapping is made (small, or not Linux): the caller uses operator new.
inline void* map(std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < kThreshold) return nullptr;
  const std::size_t length = mapped_length(bytes);
  // Map one huge page more and cut it to a 2 MiB aligned range of `length`.
  void* raw = mmap(nullptr, length + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
  if (aligned > start) munmap(raw, aligned - start);
  const std::uintptr_t tail = start + length + kHugePage - (aligned + length);
  if (tail > 0) munmap(reinterpret_cast<void*>(aligned + length), tail);
  void* p = reinterpret_cast<void*>(aligned);
  madvise(p, length, MADV_HUGEPAGE);  // a hint: without it the pages are ordinary ones
  return p;
#else
  (void)bytes;
  return nullptr;
#endif
}

inline bool unmap(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < kThreshold) return false;
  munmap(p, mapped_length(bytes));
  return true;
#else
  (void)p;
  (void)bytes;
  return false;
#endif
}

}  // namespace large_array

template <typename T>
struct LargeArrayAllocator {
  using value_type = T;
  LargeArrayAllocator() = default;
  template <typename U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept {}  // NOLINT(google-explicit-constructor)

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    if (void* p = large_array::map(n * sizeof(T))) return static_cast<T*>(p);
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{alignof(T)}));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (!large_array::unmap(p, n * sizeof(T))) ::operator delete (p, std::align_val_t{alignof(T)});
  }
  friend bool operator==(const LargeArrayAllocator&, const LargeArrayAllocator&) { return true; }
};

template <typename T>
using LargeVector = std::vector<T, LargeArrayAllocator<T>>;

}  // namespace auvplan::verify
