// Streaming multi-channel FIR with centred (linear-phase) kernels that all share one
// half-width W, so every output is delayed by exactly W input samples: channels that go
// through it together leave it aligned, whatever each kernel does.
//   output_o[i] = sum over its terms (channel c, kernel k): sum_j k[j] * in_c[i + j - W]
// Beyond the data, a channel repeats its first/last value (kRepeat) or reads 0 (kZero).
// With step s > 1 only every s-th sample (0, s, 2s, ...) is computed: decimation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "grindid/preprocess/fir_design.hpp"

namespace grindid::preprocess {

class CenteredFirBank {
 public:
  enum class Edge { kRepeat, kZero };
  struct Term {
    std::size_t channel;
    Kernel kernel;
  };
  using Output = std::vector<Term>;

  // Kernels shorter than the widest are padded, so all share its half-width.
  CenteredFirBank(std::vector<Edge> channel_edges, std::vector<Output> outputs,
                  std::size_t step = 1);

  void push(const std::vector<double>& channel_values);
  void finish();
  // (input index, outputs) of the next computed sample.
  std::optional<std::pair<std::uint64_t, std::vector<double>>> pop();

  std::size_t half_width() const { return half_width_; }
  std::size_t step() const { return step_; }

 private:
  double value(std::size_t channel, std::int64_t index) const;

  std::vector<Edge> edges_;
  std::vector<Output> outputs_;
  std::size_t step_;
  std::size_t half_width_ = 0;
  bool finished_ = false;
  std::uint64_t pushed_ = 0;
  std::uint64_t next_ = 0;  // next input index to compute
  std::uint64_t base_ = 0;  // input index of samples_.front()
  std::deque<std::vector<double>> samples_;
  std::vector<double> first_;
};

}  // namespace grindid::preprocess
