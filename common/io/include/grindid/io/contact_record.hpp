// One row of a contact CSV, in SI units.
#pragma once

#include <cstddef>
#include <cstdint>

namespace grindid::io {

struct ContactRecord {
  std::uint64_t seq = 0;  // 0, 1, ... over the records (accepted rows, after decimation)
  double time_s = 0.0;
  // After preprocessing (fusion, alignment, ...); NaN for a force-only sample (no motion input).
  double penetration_m = 0.0;
  double velocity_mps = 0.0;    // measured, differentiated from x, or from the acceleration
  double force_n = 0.0;         // tared (input.force_offset); NaN without a force input
  double force_offset_n = 0.0;  // what the tare subtracted
  double power_w = 0.0;         // NaN when the file has no power column
  bool in_contact = false;
  // Truth columns of simulated files; NaN when not mapped.
  double true_stiffness = 0.0;
  double true_damping = 0.0;
  double true_exponent = 0.0;
  std::size_t line = 0;  // 1-based line in the file
};

}  // namespace grindid::io
