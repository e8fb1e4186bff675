// Where the acquisition's samples come from (the simulator, a recorded CSV, live inputs), as one
// stream.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "grindid/dds/conversions.hpp"

namespace grindid::acquisition {

struct SourceSample {
  double time_s = 0.0;
  double penetration_m = 0.0;
  double velocity_mps = 0.0;
  double force_n = 0.0;
  double power_w = 0.0;  // NaN when the source has none
  bool in_contact = false;
  double utc_s = std::nan("");  // absolute UTC seconds; NaN: the publication time is used
  // Simulation only: the contact segment (-1 outside contact) and its true parameters.
  int segment = -1;
  double true_stiffness = 0.0;
  double true_damping = 0.0;
  double true_exponent = 0.0;
};

class SampleSource {
 public:
  virtual ~SampleSource() = default;
  // The next sample in time order, or nullopt at the end.
  virtual std::optional<SourceSample> next() = 0;
  // "sim" or "replay", as published in SourceStatusV3_.source_kind.
  virtual std::string kind() const = 0;
  // sim-<seed> / replay-<file stem>.
  virtual std::string default_source_id() const = 0;
  // Known up front for the simulator; the replay only knows it at the end.
  virtual std::optional<std::uint64_t> total_samples() const = 0;
  // Whether segments carry truth worth publishing on rt/grindid/sim_truth.
  virtual bool has_truth() const = 0;
  // Logs what the source wants known at the end (e.g. skipped CSV rows).
  virtual void report_end() const {}
  // Called once right before the first next(), after the readers matched: a live sensor is
  // asked to stream only now, so nothing is lost while discovery runs.
  virtual void start() {}
  // Live sources deliver in real time: no pacing, and the stream ends on its own or on stop.
  virtual bool live() const { return false; }
  // Bad input counted so far (published in SourceStatusV3_).
  virtual dds::SourceCounters counters() const { return {}; }
  // Live sources call it about every 20 ms while they wait for data (status stays current).
  virtual void set_idle_callback(std::function<void()> /*on_idle*/) {}
  // Why the stream ended early ("" when it ended normally); the exit code is then non-zero.
  virtual std::string failure() const { return {}; }
};

}  // namespace grindid::acquisition
