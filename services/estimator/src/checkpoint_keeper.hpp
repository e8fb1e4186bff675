// The estimator's checkpoint file (grindid/checkpoint): read at start-up and checked against the
// estimator, then rewritten every checkpoint_period_s while samples are answered and once more
// at the end (SIGTERM, or the stream finished). A checkpoint that cannot be used (damaged, of
// another estimator, algorithm or tuning) is reported with the reason and the estimator starts
// fresh; it is replaced by the first new checkpoint. A failed write is logged (rate-limited) and
// retried at the next period: checkpoints never stop the estimates.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "grindid/app/rate_limited_log.hpp"
#include "grindid/checkpoint/checkpoint.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::estimator {

class CheckpointKeeper {
 public:
  using Clock = std::chrono::steady_clock;

  // The file of this estimator id in the folder; an empty folder turns checkpoints off.
  CheckpointKeeper(const std::string& folder, const std::string& estimator_id, double period_s);

  bool enabled() const { return !path_.empty(); }
  const std::string& path() const { return path_; }

  // The usable checkpoint of this estimator, if there is one; every reason not to use one is
  // logged.
  std::optional<checkpoint::Checkpoint> load(const estimation::EstimatorConfig& config);

  // Saves when a period has passed since the last save and something was answered since.
  void maybe_save(const estimation::Estimator& estimator,
                  const checkpoint::StreamPosition& position, Clock::time_point now);
  // Saves now if something was answered since the last save (the end of the run).
  void save_final(const estimation::Estimator& estimator,
                  const checkpoint::StreamPosition& position);
  // Whether maybe_save(now) would write a checkpoint.
  bool due(Clock::time_point now) const { return enabled() && dirty_ && now >= next_save_; }
  // A sample was answered: the next save has something new.
  void answered() { dirty_ = true; }

  std::uint64_t saves() const { return saves_; }
  std::uint64_t failures() const { return failures_; }
  // Mean time of a save (state, format, write, fsync, rename), ms; 0 before the first.
  double mean_save_ms() const { return saves_ > 0 ? save_ms_ / static_cast<double>(saves_) : 0.0; }

 private:
  void save(const estimation::Estimator& estimator, const checkpoint::StreamPosition& position);

  std::string path_;
  Clock::duration period_;
  Clock::time_point next_save_;
  bool dirty_ = false;
  std::uint64_t saves_ = 0;
  std::uint64_t failures_ = 0;
  double save_ms_ = 0.0;
  app::RateLimitedLog errors_{std::chrono::seconds(10), 1};
};

}  // namespace grindid::estimator
