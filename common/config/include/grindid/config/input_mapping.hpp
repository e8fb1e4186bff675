// Which CSV columns hold which signal, and how to bring them to SI units. Shared by
// grindid-offline and the replay source:
//   input:
//     columns:                      # role: {name: CSV header, scale: factor to SI}
//       time:        {name: t,    scale: 1.0}
//       penetration: {name: x_mm, scale: 1.0e-3}   # a file in mm
//       velocity:    {name: xdot, scale: 1.0}      # optional: absent -> differentiated
//       force:       {name: F_N}
//       power:       {name: P_W}                   # optional
//       in_contact:  {name: contact}               # optional 0/1: absent -> x > x_min && F > F_min
//       true_stiffness: {name: h_true}             # optional truth (simulated files)
//       true_damping:   {name: b_true}
//       true_exponent:  {name: n_true}
//     on_malformed: skip                           # or fail
//     velocity_filter_cutoff_hz: 100               # low-pass of the differentiated velocity
//     contact_min_penetration_m: 1.0e-6            # contact rule when in_contact is absent
//     contact_min_force_n: 0.5
#pragma once

#include <optional>
#include <string>

#include "grindid/config/mapping_reader.hpp"

namespace grindid::config {

struct ColumnSpec {
  std::string name;
  double scale = 1.0;  // value in SI = value in file * scale
};

struct InputMapping {
  ColumnSpec time, penetration, force;
  std::optional<ColumnSpec> velocity, power, in_contact;
  std::optional<ColumnSpec> true_stiffness, true_damping, true_exponent;
  enum class OnMalformed { kSkip, kFail } on_malformed = OnMalformed::kSkip;
  double velocity_filter_cutoff_hz = 100.0;
  double contact_min_penetration_m = 1.0e-6;
  double contact_min_force_n = 0.5;
};

// The mapping for the simulator's CSV (t, x_m, xdot, F_N, P_W, contact, h_true, b_true, n_true).
InputMapping simulator_input_mapping();

// Parses the `input:` node. Unknown keys, missing required roles, empty names, zero or
// non-finite scales are ConfigErrors at their line.
InputMapping parse_input_mapping(const MappingReader& input);

}  // namespace grindid::config
