// The raw sensors of a grinding cell, fed with the true tool motion and contact force:
//   * a 3-axis accelerometer on the tool: the normal acceleration x'' along `sensor_normal`
//     plus the transverse circle of the spindle imbalance, white noise per axis;
//   * a depth gauge: the penetration through a first-order lag of gauge_bandwidth_hz (exact
//     for a signal linear between samples), plus white noise;
//   * a 3-axis dynamometer: the contact force along the normal plus the tangential grinding
//     force along the feed direction, plus each axis's slowly drifting offset and white noise.
// Everything is in SI in the sensor frame; the CSV writer converts to the file's units. The
// noise comes from a stream of its own, so adding these channels leaves the clean ones as they
// were for a given seed.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "grindid/sim/simulation_config.hpp"

namespace grindid::sim {

using Vector3 = std::array<double, 3>;

struct RawChannels {
  Vector3 acceleration_mps2{};  // sensor axes x, y, z
  double gauge_m = 0.0;         // depth gauge, along the normal
  Vector3 force_n{};            // sensor axes x, y, z
  double force_offset_n = 0.0;  // truth: the offsets' component along the normal
};

class RawSensorModel {
 public:
  explicit RawSensorModel(const SimulationConfig& config);

  // Samples must come in time order, one per sample period.
  RawChannels measure(double time_s, double penetration_m, double acceleration_mps2,
                      double force_n);

  const Vector3& normal() const { return normal_; }
  const Vector3& feed_direction() const { return tangent_; }  // where the grinding force acts
  // Offset of each dynamometer axis at time t (no noise).
  Vector3 force_offsets(double time_s) const;

 private:
  SimulationConfig config_;
  Vector3 normal_{};
  Vector3 tangent_{};   // first transverse direction (feed)
  Vector3 binormal_{};  // normal x tangent
  bool started_ = false;
  double last_time_ = 0.0;
  double last_penetration_ = 0.0;
  double gauge_state_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
};

}  // namespace grindid::sim
