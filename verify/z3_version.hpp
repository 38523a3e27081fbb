#pragma once
#include <string>

namespace auvplan::verify {

// The linked Z3's version, "4.8.12".
std::string z3_version();

}  // namespace auvplan::verify
