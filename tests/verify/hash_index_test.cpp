// The checker's frozen hash multimap (verify/hash_index.hpp): every value under its hash, in the order added, and
// nothing under a hash never added, also when many hashes collide on a slot.
#include "verify/hash_index.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

using auvplan::verify::HashIndex;

TEST_CASE("values are found under their hash in the order added") {
  HashIndex index;
  index.add(7, 1);
  index.add(3, 2);
  index.add(7, 3);
  index.add(0, 4);
  index.freeze();
  const auto seven = index.find(7);
  CHECK(std::vector<std::uint32_t>(seven.begin(), seven.end()) == std::vector<std::uint32_t>{1, 3});
  CHECK(index.find(3).size() == 1);
  CHECK(index.find(3)[0] == 2);
  CHECK(index.find(0).size() == 1);  // hash 0 is a key like any other
  CHECK(index.find(0)[0] == 4);
  CHECK(index.find(5).empty());
}

TEST_CASE("an empty index finds nothing") {
  HashIndex index;
  CHECK(index.find(1).empty());
  index.freeze();
  CHECK(index.find(1).empty());
}

TEST_CASE("ten thousand hashes, each with its own values") {
  HashIndex index;
  for (std::uint32_t i = 0; i < 10000; ++i) {
    index.add(static_cast<std::uint64_t>(i) << 32, i);  // equal low bits: the slot comes from the mixed hash
    if (i % 3 == 0) index.add(static_cast<std::uint64_t>(i) << 32, i + 1);
  }
  index.freeze();
  std::size_t found = 0;
  for (std::uint32_t i = 0; i < 10000; ++i) {
    const auto v = index.find(static_cast<std::uint64_t>(i) << 32);
    REQUIRE(v.size() == (i % 3 == 0 ? 2u : 1u));
    CHECK(v[0] == i);
    found += v.size();
  }
  CHECK(found == 10000 + 3334);
  CHECK(index.find(12345).empty());
}

TEST_CASE("values added out of order keep their order; sort_each reorders within each hash only") {
  HashIndex index;
  index.add(5, 9);
  index.add(2, 4);
  index.add(5, 1);  // below the value before: the index keeps the order added
  index.add(5, 6);
  index.add(2, 3);
  index.freeze();
  auto values = [&](std::uint64_t h) {
    const auto v = index.find(h);
    return std::vector<std::uint32_t>(v.begin(), v.end());
  };
  CHECK(values(5) == std::vector<std::uint32_t>{9, 1, 6});
  CHECK(values(2) == std::vector<std::uint32_t>{4, 3});
  index.sort_each([](std::uint32_t a, std::uint32_t b) { return a > b; });
  CHECK(values(5) == std::vector<std::uint32_t>{9, 6, 1});
  CHECK(values(2) == std::vector<std::uint32_t>{4, 3});
  index.sort_each([](std::uint32_t a, std::uint32_t b) { return a < b; });
  CHECK(values(5) == std::vector<std::uint32_t>{1, 6, 9});
  CHECK(values(2) == std::vector<std::uint32_t>{3, 4});
}
