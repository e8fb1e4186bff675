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

// A gtest name of an algorithm ("rls-log" -> "rls_log").
inline std::string algorithm_test_name(std::string algorithm) {
  for (auto& c : algorithm)
    if (c == '-') c = '_';
  return algorithm;
}

inline std::string algorithm_and_exponent_name(
    const ::testing::TestParamInfo<AlgorithmAndExponent>& info) {
  return algorithm_test_name(std::get<0>(info.param) +
                             (std::get<1>(info.param) == 1.0 ? "_n1" : "_n1_5"));
}

// For suites parametrised by the algorithm alone.
inline std::string algorithm_name(const ::testing::TestParamInfo<std::string>& info) {
  return algorithm_test_name(info.param);
}

}  // namespace grindid::estimation::testing
