// What the advisor and the controller feed read: a sample of a stream, an estimate answering
// one and a source's status, as plain values (services/advisor converts the wire types).
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "grindid/estimation/estimator.hpp"

namespace grindid::advisor {

// (source_id, epoch): one start of one source.
using StreamKey = std::pair<std::string, std::uint64_t>;

struct SampleInput {
  StreamKey stream;
  std::uint64_t seq = 0;
  double stamp_s = 0.0;
  double force_n = 0.0;
  double power_w = 0.0;
  bool in_contact = false;
};

// An estimate, or a run of samples the estimator skipped out of contact (a SkippedRun_): then
// the answer to the run's last sample with the run's flags, and no sample time or values (NaN):
// the run carries none. Out of contact, no rule uses them; the silence rule hears the estimator.
struct EstimateInput {
  std::string estimator_id;
  StreamKey stream;
  std::uint64_t seq = 0;
  double stamp_s = 0.0;
  estimation::Estimate estimate;  // h, b, n, their sds, innovation, flags
};

// What the silence rule reads of a source's status (SourceStatusV3_, about 1 Hz while the
// acquisition runs, and once more when it finishes).
struct SourceStatusInput {
  StreamKey stream;
  bool finished = false;
  std::uint64_t silences = 0;  // input silences the acquisition counted since its start
};

}  // namespace grindid::advisor
