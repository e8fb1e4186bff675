// How grindid-acquisition batches its samples on the wire (ContactBatch_) and how many batches
// its history keeps. The history must hold at least the history_s of samples it promises late
// and restarted readers, without reserving room for 256-sample batches a real-time stream never
// fills (configs/qos.xml has the memory side).
#pragma once

#include <cstddef>

namespace grindid::acquisition {

struct BatchPlan {
  std::size_t max_batch = 1;        // samples per batch at most
  std::size_t history_batches = 1;  // KEEP_LAST depth of the samples writer
  std::size_t ack_window = 0;       // batches between acknowledgement waits (0: never wait)
};

// Real time (paced or live): a batch is what queued while the previous write went out, so a
// writer that keeps up sends each sample at once; after a stall the backlog goes out 16 at a
// time. Every batch holds at least one sample, so history_samples batches hold at least
// history_samples samples. Speed 0: the source runs ahead of the writer, batches fill to the
// IDL's 256, and history_samples / 256 batches hold the same samples; half of them form the
// acknowledgement window (AckWindow).
BatchPlan plan_batches(std::size_t history_samples, bool real_time);

}  // namespace grindid::acquisition
