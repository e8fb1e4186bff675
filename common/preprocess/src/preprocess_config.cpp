#include "grindid/preprocess/preprocess_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grindid::preprocess {
namespace {

[[noreturn]] void invalid(const std::string& key, const std::string& message) {
  throw std::invalid_argument(key + ": " + message);
}

void require_delay(const char* key, double value) {
  if (!std::isfinite(value) || value < 0.0 || value > 1.0) {
    invalid(key, "must be within [0, 1] s");
  }
}

}  // namespace

const char* motion_path_name(MotionPath path) {
  switch (path) {
    case MotionPath::kNone:
      return "none (force only)";
    case MotionPath::kPenetration:
      return "penetration";
    case MotionPath::kDisplacement:
      return "displacement (filtered derivative)";
    case MotionPath::kFusion:
      return "acceleration + displacement fusion";
    case MotionPath::kAccelerationNominal:
      return "acceleration + nominal depth";
  }
  return "?";
}

MotionPath select_motion_path(const PreprocessConfig& c) {
  const ChannelSet& ch = c.channels;
  const bool nominal = !std::isnan(c.nominal_depth_m);
  if (ch.velocity && !ch.penetration) {
    invalid("columns.velocity", "a velocity column is only used with a penetration column");
  }
  if (ch.penetration) {
    if (ch.displacement) {
      invalid("columns.displacement",
              "penetration and displacement are alternative motion inputs: map one");
    }
    if (ch.acceleration) {
      invalid("columns.acceleration",
              "penetration and acceleration are alternative motion inputs: map one "
              "(acceleration is fused with a displacement)");
    }
    if (nominal) invalid("nominal_depth_m", "is only used with acceleration and no displacement");
    return MotionPath::kPenetration;
  }
  if (ch.acceleration) {
    if (ch.displacement) {
      if (nominal) invalid("nominal_depth_m", "is not used when a displacement is mapped");
      return MotionPath::kFusion;
    }
    if (!nominal) {
      invalid("columns.acceleration",
              "needs a displacement column or input.nominal_depth_m for the low band");
    }
    return MotionPath::kAccelerationNominal;
  }
  if (nominal) invalid("nominal_depth_m", "is only used with an acceleration column");
  if (ch.displacement) return MotionPath::kDisplacement;
  if (!ch.force) {
    invalid("columns", "no motion (penetration, displacement, acceleration) and no force role");
  }
  return MotionPath::kNone;
}

void validate(const PreprocessConfig& c) {
  select_motion_path(c);
  require_delay("columns.penetration.delay_s", c.delays.penetration_s);
  require_delay("columns.velocity.delay_s", c.delays.velocity_s);
  require_delay("columns.displacement.delay_s", c.delays.displacement_s);
  require_delay("columns.acceleration.delay_s", c.delays.acceleration_s);
  require_delay("columns.force.delay_s", c.delays.force_s);
  if (!std::isnan(c.nominal_depth_m) && !(c.nominal_depth_m > 0.0)) {
    invalid("nominal_depth_m", "must be > 0");
  }
  if (!(c.crossover_hz > 0.0) || !std::isfinite(c.crossover_hz)) {
    invalid("crossover_hz", "must be > 0");
  }
  if (!(c.velocity_filter_cutoff_hz > 0.0) || !std::isfinite(c.velocity_filter_cutoff_hz)) {
    invalid("velocity_filter_cutoff_hz", "must be > 0");
  }
  if (!(c.output_rate_hz >= 0.0) || !std::isfinite(c.output_rate_hz)) {
    invalid("output_rate_hz", "must be >= 0 (0: the input rate)");
  }
  if (!std::isfinite(c.force_offset.fixed_n)) invalid("force_offset", "must be finite");
  if (!(c.tare_memory_s > 0.0) || !std::isfinite(c.tare_memory_s)) {
    invalid("tare_memory_s", "must be > 0");
  }
  if (!(c.tare_guard_s >= 0.0) || !std::isfinite(c.tare_guard_s)) {
    invalid("tare_guard_s", "must be >= 0");
  }
  if (!std::isfinite(c.contact.min_penetration_m)) {
    invalid("contact_min_penetration_m", "must be finite");
  }
  if (!std::isfinite(c.contact.min_force_n)) invalid("contact_min_force_n", "must be finite");
  if (!std::isnan(c.contact.release_force_n) &&
      !(c.contact.release_force_n <= c.contact.min_force_n)) {
    invalid("contact_release_force_n", "must be <= contact_min_force_n");
  }
  if (!(c.contact.min_duration_s >= 0.0) || !std::isfinite(c.contact.min_duration_s)) {
    invalid("contact_min_duration_s", "must be >= 0");
  }
}

}  // namespace grindid::preprocess
