#pragma once
// The bytes DUNE produced, as kept in tests/generator/imc/data/ (README.md there says how they were captured).
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <doctest/doctest.h>

namespace auvplan::imc::testing {

using Bytes = std::vector<std::uint8_t>;

inline Bytes captured(const std::string& name) {
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/tests/generator/imc/data/" + name, std::ios::binary);
  REQUIRE(in.good());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace auvplan::imc::testing
