// libFuzzer entry point: see fuzz_targets.hpp. Any exception other than model::InputError is a finding.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "tests/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auvplan::fuzz::imc_packet(auvplan::fuzz::as_text(data, size));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imc_packet_fuzz: unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
