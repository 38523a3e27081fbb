#pragma once
// SHA-256 (FIPS 180-4), for the digests in plan certificates.
#include <string>
#include <string_view>

namespace auvplan::verify {

// Lower-case hex digest of the bytes of `data`.
std::string sha256_hex(std::string_view data);

}  // namespace auvplan::verify
