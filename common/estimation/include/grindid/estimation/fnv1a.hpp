// 64-bit FNV-1a: the hash of the config fingerprint (config_fingerprint.cpp) and the checksum of
// checkpoint files. Not cryptographic: it tells a changed or damaged input, not a forged one.
#pragma once

#include <cstdint>
#include <string_view>

namespace grindid::estimation {

class Fnv1a {
 public:
  void add(std::string_view bytes) {
    for (const char c : bytes) {
      hash_ ^= static_cast<unsigned char>(c);
      hash_ *= 0x100000001b3ull;
    }
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

}  // namespace grindid::estimation
