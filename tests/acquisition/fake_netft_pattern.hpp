// What the fake Net F/T sensor sends, shared with the tests that check what arrived: record k
// (k = 0, 1, ...) carries rdt_sequence k + 1, ft_sequence k * ft_step, and counts that are a
// fixed function of k, so a received force identifies its record.
#pragma once

#include <array>
#include <cstdint>

namespace grindid::test {

inline std::array<std::int32_t, 6> fake_netft_counts(std::uint64_t k) {
  // Spread over +-2e6 counts (+-2 N at 1e6 counts/N) with every digit in use.
  const auto mix = [k](std::uint64_t salt) {
    return static_cast<std::int32_t>(((k + salt) * 2654435761ull) % 4000001ull) - 2000000;
  };
  return {mix(1), mix(2), mix(3), mix(4), mix(5), mix(6)};
}

}  // namespace grindid::test
