#pragma once
// The bodies of the libFuzzer targets, shared by the fuzzers (tests/fuzz/*_fuzz.cpp) and the regression replay test
// (regression_test.cpp). Each feeds one input to a reader; bad input must end in a model::InputError (a clean
// error), never a crash, a hang or another exception. An InputError is caught here; anything else propagates.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace auvplan::fuzz {

// The PDDL domain reader.
void pddl_domain(std::string_view input);
// The PDDL problem reader against the fixed survey domain of appendix B.
void pddl_problem(std::string_view input);
// Domain and problem both fuzzed: the input is DOMAIN, a line ";;;; problem", then PROBLEM.
void pddl_pair(std::string_view input);
// The IPC plan reader, then the validator on the fixed two-leg survey problem (tests/verify/data).
void plan_file(std::string_view input);
// The mission reader (JSON).
void mission(std::string_view input);
// The IMC decoder: the input as one packet (which, once decoded, must re-encode to the same bytes, and print as
// JSON), as a message id and its payload (past the CRC; must re-encode likewise), then as a stream of packets.
void imc_packet(std::string_view input);

// The separator of pddl_pair inputs.
inline constexpr std::string_view kPairSeparator = "\n;;;; problem\n";

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace auvplan::fuzz
