#include "common/sha256.hpp"

#include <openssl/evp.h>

#include "common/errors.hpp"

namespace ilosa {

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  // OpenSSL's one-shot digest: the well-kept implementation, not one of our own.
  ILOSA_DEMAND(EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) ==
                   1 &&
               length == 32);
  static const char* const kHex = "0123456789abcdef";
  std::string hex(2 * length, '0');
  for (unsigned int i = 0; i < length; ++i) {
    hex[2 * i] = kHex[digest[i] >> 4];
    hex[2 * i + 1] = kHex[digest[i] & 0xF];
  }
  return hex;
}

}  // namespace ilosa
