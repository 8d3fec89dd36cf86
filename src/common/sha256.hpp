#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as lower-case hex: the fingerprint a run records of
// the policy it executes, so that two runs can be shown to have executed the same model.
#include <string>

namespace ilosa {

/// 64 lower-case hex digits of SHA-256(`bytes`).
std::string sha256_hex(const std::string& bytes);

}  // namespace ilosa
