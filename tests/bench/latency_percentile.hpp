// The one percentile rule of the benchmarks: the nearest rank of p in the sorted values.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace grindid::bench {

// values must be sorted; 0 for none.
inline double sorted_percentile(const std::vector<double>& values, double p) {
  if (values.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(i, values.size() - 1)];
}

inline double percentile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return sorted_percentile(values, p);
}

}  // namespace grindid::bench
