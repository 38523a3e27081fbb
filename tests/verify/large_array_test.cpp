// The checker's allocator for large arrays (verify/large_array.hpp): blocks above the threshold are mapped on their
// own, 2 MiB aligned; small ones come from operator new; either way a vector keeps its contents through growth.
#include "verify/large_array.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <numeric>

using auvplan::verify::LargeArrayAllocator;
using auvplan::verify::LargeVector;
namespace large_array = auvplan::verify::large_array;

TEST_CASE("a large vector keeps its contents while it grows across the threshold") {
  LargeVector<std::uint64_t> v;
  for (std::uint64_t i = 0; i < 3'000'000; ++i) v.push_back(i * 7);  // 24 MB at the end: mapped blocks
  REQUIRE(v.size() == 3'000'000);
  CHECK(v[0] == 0);
  CHECK(v[1'234'567] == 1'234'567 * 7);
  CHECK(v.back() == 2'999'999 * 7);
  CHECK(std::accumulate(v.begin(), v.end(), std::uint64_t{0}) == 7 * (2'999'999ULL * 3'000'000ULL / 2));
  LargeVector<std::uint64_t> copy = v;
  v.clear();
  v.shrink_to_fit();
  CHECK(copy[2'000'000] == 14'000'000);
}

TEST_CASE("blocks from the threshold on are 2 MiB aligned, smaller ones are not mapped") {
  LargeArrayAllocator<double> a;
  const std::size_t big = large_array::kThreshold / sizeof(double) + 3;
  double* p = a.allocate(big);
#if defined(__linux__)
  CHECK(reinterpret_cast<std::uintptr_t>(p) % large_array::kHugePage == 0);
#endif
  p[0] = 1.5;
  p[big - 1] = 2.5;  // the whole block is usable
  CHECK(p[0] + p[big - 1] == 4.0);
  a.deallocate(p, big);
  CHECK(large_array::map(large_array::kThreshold - 1) == nullptr);
  // Whole 4 KiB pages, not whole huge pages: the tail of a block is not cleared in 2 MiB steps.
  CHECK(large_array::mapped_length(1) == large_array::kSmallPage);
  CHECK(large_array::mapped_length(large_array::kHugePage + 1) == large_array::kHugePage + large_array::kSmallPage);
  CHECK(large_array::mapped_length(3 * large_array::kSmallPage) == 3 * large_array::kSmallPage);
  double* small = a.allocate(10);
  small[9] = 3.0;
  CHECK(small[9] == 3.0);
  a.deallocate(small, 10);
}
