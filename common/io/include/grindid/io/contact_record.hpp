// One row of a contact CSV, in SI units.
#pragma once

#include <cstddef>
#include <cstdint>

namespace grindid::io {

struct ContactRecord {
  std::uint64_t seq = 0;  // 0, 1, ... over the accepted rows
  double time_s = 0.0;
  double penetration_m = 0.0;
  double velocity_mps = 0.0;  // measured, or differentiated from penetration
  double force_n = 0.0;
  double power_w = 0.0;  // NaN when the file has no power column
  bool in_contact = false;
  // Truth columns of simulated files; NaN when not mapped.
  double true_stiffness = 0.0;
  double true_damping = 0.0;
  double true_exponent = 0.0;
  std::size_t line = 0;  // 1-based line in the file
};

}  // namespace grindid::io
