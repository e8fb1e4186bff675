// Which CSV columns hold which signal, how to bring them to SI units, and how to preprocess
// them. Shared by grindid-offline and the acquisition's replay and stream sources:
//   input:
//     columns:                      # role: {name: CSV header, scale: factor to SI, delay_s: s}
//       time:        {name: t,    scale: 1.0}
//       # motion: one consistent subset of
//       penetration: {name: x_mm, scale: 1.0e-3}   # x itself [+ velocity]
//       velocity:    {name: xdot, scale: 1.0}      # optional: absent -> differentiated
//       displacement: {name: depth_um, scale: 1.0e-6}    # slow depth gauge / robot position
//       acceleration: {name: az_g, scale: 9.80665}       # along the normal (or _x/_y/_z)
//       # force: along the normal, or force_x/_y/_z with `normal`
//       force:       {name: F_N}
//       power:       {name: P_W}                   # optional
//       in_contact:  {name: contact}               # optional 0/1: absent -> contact detector
//       true_stiffness: {name: h_true}             # optional truth (simulated files)
//       true_damping:   {name: b_true}
//       true_exponent:  {name: n_true}
//     normal: [0, 0, 1]                            # with the _x/_y/_z roles
//     nominal_depth_m: 1.0e-3                      # acceleration without displacement
//     force_offset: auto                           # auto | none | <newtons>
//     crossover_hz: 2.0                            # of the complementary fusion pair
//     output_rate_hz: 512                          # decimate a faster sensor (0: input rate)
//     on_malformed: skip                           # or fail
//     velocity_filter_cutoff_hz: 100               # low-pass of a differentiated velocity
//     contact_min_penetration_m: 1.0e-6            # contact detector (no in_contact column)
//     contact_min_force_n: 0.5
//     contact_release_force_n: 0.5                 # hysteresis: off below this
//     contact_min_duration_s: 0.0                  # a change must last this long
#pragma once

#include <array>
#include <optional>
#include <string>

#include "grindid/config/mapping_reader.hpp"
#include "grindid/preprocess/preprocess_config.hpp"

namespace grindid::config {

struct ColumnSpec {
  std::string name;
  double scale = 1.0;    // value in SI = value in file * scale
  double delay_s = 0.0;  // known sensor delay, compensated by the preprocessing
};

struct InputMapping {
  ColumnSpec time;
  std::optional<ColumnSpec> penetration, velocity, displacement, force, acceleration;
  std::optional<ColumnSpec> force_x, force_y, force_z;
  std::optional<ColumnSpec> acceleration_x, acceleration_y, acceleration_z;
  std::array<double, 3> normal{0.0, 0.0, 1.0};  // unit vector; used by the _x/_y/_z roles
  std::optional<ColumnSpec> power, in_contact;
  std::optional<ColumnSpec> true_stiffness, true_damping, true_exponent;
  enum class OnMalformed { kSkip, kFail } on_malformed = OnMalformed::kSkip;
  double velocity_filter_cutoff_hz = 100.0;
  double contact_min_penetration_m = 1.0e-6;
  double contact_min_force_n = 0.5;
  // The rest of the preprocessing (force offset, crossover, rates, nominal depth, hysteresis).
  // Its channels/delays/contact fields are filled from the roles and keys above by
  // preprocess_config().
  preprocess::PreprocessConfig preprocess;
};

// The preprocessing configuration the mapping describes (channels from the roles, delays from
// their delay_s, contact rule from the contact_* keys).
preprocess::PreprocessConfig preprocess_config(const InputMapping& mapping);

// The mapping for the simulator's CSV (t, x_m, xdot, F_N, P_W, contact, h_true, b_true, n_true).
InputMapping simulator_input_mapping();

// Parses the `input:` node. Unknown keys, missing required roles, an inconsistent set of roles,
// empty names, zero or non-finite scales are ConfigErrors at their line.
InputMapping parse_input_mapping(const MappingReader& input);

}  // namespace grindid::config
