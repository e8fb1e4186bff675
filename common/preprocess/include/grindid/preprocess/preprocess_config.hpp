// What the preprocessing is told about a cell's channels and how to turn them into the
// estimator's (x, x-dot, F, in contact). Plain values: common/config fills this from YAML.
#pragma once

#include <limits>
#include <string>

namespace grindid::preprocess {

// Which channels a sample carries. Every channel is already in SI and along the contact normal
// (penetration/displacement/acceleration positive into the workpiece, force compressive).
struct ChannelSet {
  bool penetration = false;   // x itself, m (today's files)
  bool velocity = false;      // x-dot, m/s (only with penetration)
  bool displacement = false;  // tool depth gauge / robot position, m, low bandwidth
  bool acceleration = false;  // normal acceleration, m/s^2
  bool force = false;         // normal force, N
  bool in_contact = false;    // a 0/1 column decides contact instead of the detector
};

// Known delay of each sensor (s, >= 0): its sample at time t describes the process at t - delay.
// The preprocessing reads each channel that much later, so all describe the same instant.
struct ChannelDelays {
  double penetration_s = 0.0;
  double velocity_s = 0.0;
  double displacement_s = 0.0;
  double acceleration_s = 0.0;
  double force_s = 0.0;
};

// The motion path a channel set selects (see select_motion_path).
enum class MotionPath {
  kNone,                 // force only: x and x-dot are NaN
  kPenetration,          // x measured; x-dot measured or differentiated from x
  kDisplacement,         // x = gauge; x-dot its filtered derivative
  kFusion,               // low band from the gauge, high band from the acceleration
  kAccelerationNominal,  // x = nominal depth + high band of the acceleration
};
const char* motion_path_name(MotionPath path);

struct ForceOffset {
  enum class Mode { kNone, kAuto, kFixed } mode = Mode::kNone;
  double fixed_n = 0.0;  // kFixed: subtracted from every force sample
};

// Contact: on when the tared force exceeds min_force_n (and x > min_penetration_m when x is
// known), off when the force falls below release_force_n or x below min_penetration_m; either
// change only after its condition held for min_duration_s. With release_force_n ==
// min_force_n and min_duration_s == 0 this is the per-sample rule x > x_min && F > F_min.
struct ContactRule {
  double min_penetration_m = 1.0e-6;
  double min_force_n = 0.5;
  double release_force_n = std::numeric_limits<double>::quiet_NaN();  // NaN: = min_force_n
  double min_duration_s = 0.0;
};

struct PreprocessConfig {
  ChannelSet channels;
  ChannelDelays delays;
  // kAccelerationNominal: the static depth x0 the vibration rides on, m.
  double nominal_depth_m = std::numeric_limits<double>::quiet_NaN();
  // Crossover of the complementary pair (kFusion, kAccelerationNominal): below it x comes from
  // the gauge, above it from the acceleration. The transition spans 0.5x .. 1.5x this.
  double crossover_hz = 2.0;
  // kPenetration without velocity and kDisplacement: low-pass of the differentiated x.
  double velocity_filter_cutoff_hz = 100.0;
  // Rate of the output; 0 = the input rate. Else the input rate must be an integer multiple.
  double output_rate_hz = 0.0;
  ForceOffset force_offset;
  // force_offset auto: memory (s of out-of-contact samples) of the offset and drift tracker,
  // and the time after a contact ends before samples are used for the tare again.
  double tare_memory_s = 4.0;
  double tare_guard_s = 0.2;
  ContactRule contact;
};

// The path the channels select, or std::invalid_argument("ROLE: reason") naming the role
// ("columns.velocity", "nominal_depth_m", ...) that makes the set inconsistent.
MotionPath select_motion_path(const PreprocessConfig& config);

// Every check of a configuration (path, ranges); std::invalid_argument("KEY: reason").
void validate(const PreprocessConfig& config);

}  // namespace grindid::preprocess
