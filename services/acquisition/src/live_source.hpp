// The acquisition's live source: one or more LiveInputs (netft, stream) polled on one thread and
// aligned onto the primary input's clock (input_aligner.hpp has the rule). next() blocks until
// the next sample, the primary input's end, a stop request, or a failure under a stop policy.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "input_aligner.hpp"
#include "live_input.hpp"
#include "sample_source.hpp"

namespace grindid::acquisition {

class LiveSource : public SampleSource {
 public:
  // inputs[primary] sets the clock; stop_requested is polled at least every poll period.
  LiveSource(std::vector<std::unique_ptr<LiveInput>> inputs, std::size_t primary,
             AlignerConfig aligner, std::string kind, std::string default_id,
             std::function<bool()> stop_requested);

  std::optional<SourceSample> next() override;
  std::string kind() const override { return kind_; }
  std::string default_source_id() const override { return default_id_; }
  std::optional<std::uint64_t> total_samples() const override { return std::nullopt; }
  bool has_truth() const override { return false; }
  bool live() const override { return true; }
  void start() override;
  dds::SourceCounters counters() const override;
  std::string failure() const override { return failure_; }
  void report_end() const override;
  void set_idle_callback(std::function<void()> on_idle) override { on_idle_ = std::move(on_idle); }

  LiveInput& input(std::size_t index) { return *inputs_.at(index); }

 private:
  void poll_once();
  void collect();

  std::vector<std::unique_ptr<LiveInput>> inputs_;
  std::size_t primary_;
  InputAligner aligner_;
  std::string kind_;
  std::string default_id_;
  std::function<bool()> stop_requested_;
  std::function<void()> on_idle_;
  std::deque<SourceSample> ready_;
  std::string failure_;
};

}  // namespace grindid::acquisition
