#include "batch_plan.hpp"

#include <algorithm>

#include "grindid/dds/batches.hpp"

namespace grindid::acquisition {
namespace {

// The largest real-time batch: what a stalled writer's backlog goes out in. Small, so the
// history of history_samples batches stays a few MB even if every batch were full.
constexpr std::size_t kRealTimeMaxBatch = 16;

}  // namespace

BatchPlan plan_batches(std::size_t history_samples, bool real_time) {
  const std::size_t samples = std::max<std::size_t>(1, history_samples);
  BatchPlan plan;
  if (real_time) {
    plan.max_batch = kRealTimeMaxBatch;
    plan.history_batches = samples;
    plan.ack_window = 0;
  } else {
    plan.max_batch = dds::kMaxBatchPoints;
    // At least two batches, so that the window (half of them) is at least one.
    plan.history_batches =
        std::max<std::size_t>(2, (samples + plan.max_batch - 1) / plan.max_batch);
    plan.ack_window = plan.history_batches / 2;
  }
  return plan;
}

}  // namespace grindid::acquisition
