#include "input_aligner.hpp"

#include <cmath>

namespace grindid::acquisition {

InputAligner::InputAligner(AlignerConfig config, std::size_t secondary_count)
    : config_(config), latest_(secondary_count) {}

void InputAligner::secondary(std::size_t index, const InputRecord& record) {
  latest_.at(index) = record;
}

std::optional<SourceSample> InputAligner::primary(const InputRecord& record) {
  if (!std::isfinite(record.time_s) || !std::isfinite(record.force_n)) {
    ++counters_.malformed;
    return std::nullopt;
  }
  if (last_time_s_ && !(record.time_s > *last_time_s_)) {
    ++counters_.time_backwards;
    return std::nullopt;
  }

  SourceSample out;
  out.time_s = record.time_s;
  out.utc_s = record.utc_s;
  out.force_n = record.force_n;
  out.penetration_m = record.penetration_m;
  out.velocity_mps = record.velocity_mps;
  out.power_w = record.power_w;
  out.in_contact = record.in_contact.value_or(false);

  if (!latest_.empty()) {
    // The freshest secondary with motion supplies it.
    const InputRecord* motion = nullptr;
    for (const auto& candidate : latest_) {
      if (!candidate || !std::isfinite(candidate->penetration_m)) continue;
      if (!motion || candidate->arrival > motion->arrival) motion = &*candidate;
    }
    for (const auto& candidate : latest_) {
      if (candidate && std::isnan(out.power_w)) out.power_w = candidate->power_w;
    }
    const double age_s =
        motion ? std::chrono::duration<double>(record.arrival - motion->arrival).count() : 0.0;
    if (!motion || age_s > config_.max_staleness_s) {
      ++counters_.stale;
      if (config_.on_stale == AlignerConfig::OnStale::kHoldBack) return std::nullopt;
      out.penetration_m = kUnknown;
      out.velocity_mps = kUnknown;
    } else {
      out.penetration_m = motion->penetration_m;
      out.velocity_mps = motion->velocity_mps;
      out.in_contact = out.in_contact && out.penetration_m > config_.contact_min_penetration_m;
    }
  }
  last_time_s_ = out.time_s;
  return out;
}

}  // namespace grindid::acquisition
