// Parameters shared by the suites that run every algorithm at n = 1 and n = 1.5, and the test
// names gtest gives them ("rls_log_n1_5").
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <tuple>

namespace grindid::estimation::testing {

using AlgorithmAndExponent = std::tuple<std::string, double>;

inline auto every_algorithm_at_both_exponents() {
  return ::testing::Combine(::testing::Values("ukf", "ukf-n", "rls", "rls-log"),
                            ::testing::Values(1.0, 1.5));
}

inline std::string algorithm_and_exponent_name(
    const ::testing::TestParamInfo<AlgorithmAndExponent>& info) {
  std::string name = std::get<0>(info.param) + (std::get<1>(info.param) == 1.0 ? "_n1" : "_n1_5");
  for (auto& c : name)
    if (c == '-') c = '_';
  return name;
}

}  // namespace grindid::estimation::testing
