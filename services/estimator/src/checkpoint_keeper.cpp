#include "checkpoint_keeper.hpp"

#include <spdlog/spdlog.h>

#include "grindid/checkpoint/checkpoint_file.hpp"
#include "grindid/config/duration.hpp"

namespace grindid::estimator {

CheckpointKeeper::CheckpointKeeper(const std::string& folder, const std::string& estimator_id,
                                   double period_s)
    : path_(folder.empty() ? std::string() : checkpoint::checkpoint_path(folder, estimator_id)),
      period_(config::milliseconds_from_seconds(period_s)),
      next_save_(Clock::now() + period_) {}

std::optional<checkpoint::Checkpoint> CheckpointKeeper::load(
    const estimation::EstimatorConfig& config) {
  if (!enabled()) return std::nullopt;
  std::optional<checkpoint::Checkpoint> found;
  try {
    found = checkpoint::read_checkpoint_file(path_);
  } catch (const checkpoint::CheckpointError& error) {
    spdlog::error("{}: {}; starting fresh", config.id, error.what());
    return std::nullopt;
  }
  if (!found) {
    spdlog::info("{}: no checkpoint {}, starting fresh", config.id, path_);
    return std::nullopt;
  }
  if (found->estimator_id != config.id) {
    spdlog::error("{}: checkpoint {} is of estimator {}; starting fresh", config.id, path_,
                  found->estimator_id);
    return std::nullopt;
  }
  try {  // A trial restore: whether it fits is known before the first sample arrives.
    estimation::make_estimator(config)->restore_state(found->state);
  } catch (const estimation::StateMismatch& error) {
    spdlog::error("{}: checkpoint {} does not fit this estimator ({}); starting fresh", config.id,
                  path_, error.what());
    return std::nullopt;
  }
  spdlog::info("{}: checkpoint {}: source {} answered up to seq {}", config.id, path_,
               found->stream.source_id, found->stream.last_seq);
  return found;
}

void CheckpointKeeper::maybe_save(const estimation::Estimator& estimator,
                                  const checkpoint::StreamPosition& position,
                                  Clock::time_point now) {
  if (!enabled() || now < next_save_) return;
  next_save_ = now + period_;
  if (dirty_) save(estimator, position);
}

void CheckpointKeeper::save_final(const estimation::Estimator& estimator,
                                  const checkpoint::StreamPosition& position) {
  if (enabled() && dirty_) save(estimator, position);
}

void CheckpointKeeper::save(const estimation::Estimator& estimator,
                            const checkpoint::StreamPosition& position) {
  const auto started = Clock::now();
  checkpoint::Checkpoint c;
  c.estimator_id = estimator.config().id;
  c.stream = position;
  c.state = estimator.save_state();
  try {
    checkpoint::write_checkpoint_file(path_, c);
    dirty_ = false;
    ++saves_;
    save_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - started).count();
  } catch (const std::exception& error) {
    ++failures_;
    errors_.log(spdlog::level::err, "checkpoint",
                estimator.config().id + ": " + error.what() + " (" + std::to_string(failures_) +
                    " failed so far; the estimates go on)");
  }
}

}  // namespace grindid::estimator
