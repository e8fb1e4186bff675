#include "grindid/sim/raw_sensors.hpp"

#include <cmath>
#include <cstdlib>

namespace grindid::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kStandardGravity = 9.80665;
// Separates the raw channels' noise stream from the clean channels' one (same seed).
constexpr std::uint64_t kRawStreamSalt = 0x9e3779b97f4a7c15ull;
// Relative offset and drift of the dynamometer axes x, y, z.
constexpr Vector3 kAxisOffsetWeights{0.5, -0.8, 1.0};

double dot(const Vector3& a, const Vector3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vector3 scaled(const Vector3& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}

Vector3 unit(const Vector3& a) {
  return scaled(a, 1.0 / std::sqrt(dot(a, a)));
}

Vector3 cross(const Vector3& a, const Vector3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

RawSensorModel::RawSensorModel(const SimulationConfig& config)
    : config_(config), rng_(config.seed ^ kRawStreamSalt) {
  normal_ = unit(config.sensor_normal);
  // Feed direction: the sensor axis least aligned with the normal, made orthogonal to it.
  std::size_t axis = 0;
  for (std::size_t i = 1; i < 3; ++i) {
    if (std::abs(normal_[i]) < std::abs(normal_[axis])) axis = i;
  }
  Vector3 e{0.0, 0.0, 0.0};
  e[axis] = 1.0;
  const Vector3 n_part = scaled(normal_, dot(e, normal_));
  tangent_ = unit({e[0] - n_part[0], e[1] - n_part[1], e[2] - n_part[2]});
  binormal_ = cross(normal_, tangent_);
}

Vector3 RawSensorModel::force_offsets(double t) const {
  Vector3 offsets{};
  for (std::size_t i = 0; i < 3; ++i) {
    offsets[i] =
        kAxisOffsetWeights[i] * (config_.force_offset_n + config_.force_drift_n_per_s * t) +
        config_.force_wander_n * std::sin(kTwoPi * t / config_.force_wander_period_s +
                                          kTwoPi * static_cast<double>(i) / 3.0);
  }
  return offsets;
}

RawChannels RawSensorModel::measure(double t, double x, double xddot, double force) {
  // Depth gauge: tau y' + y = x, x linear between samples (first-order hold, exact).
  const double tau = 1.0 / (kTwoPi * config_.gauge_bandwidth_hz);
  if (!started_) {
    gauge_state_ = x;  // at rest on its input when the recording starts
    started_ = true;
  } else {
    const double dt = t - last_time_;
    const double decay = std::exp(-dt / tau);
    const double slope = (x - last_penetration_) / dt;
    gauge_state_ = x - tau * slope + (gauge_state_ - last_penetration_ + tau * slope) * decay;
  }
  last_time_ = t;
  last_penetration_ = x;

  // Always seven draws in the same order: the noise depends only on the seed.
  Vector3 acceleration_noise{};
  for (double& n : acceleration_noise) n = unit_normal_(rng_);
  const double gauge_noise = unit_normal_(rng_);
  Vector3 force_noise{};
  for (double& n : force_noise) n = unit_normal_(rng_);

  const double w = kTwoPi * config_.wheel_rpm / 60.0;
  const double r = config_.transverse_amplitude_m;
  const double radial = -w * w * r;  // acceleration of a point on a circle of radius r
  const Vector3 offsets = force_offsets(t);
  RawChannels raw;
  for (std::size_t i = 0; i < 3; ++i) {
    const double transverse =
        radial * (std::cos(w * t) * tangent_[i] + std::sin(w * t) * binormal_[i]);
    raw.acceleration_mps2[i] =
        xddot * normal_[i] + transverse +
        config_.acceleration_noise_sd_g * kStandardGravity * acceleration_noise[i];
    raw.force_n[i] = force * (normal_[i] + config_.tangential_force_ratio * tangent_[i]) +
                     offsets[i] + config_.force_noise_sd_n * force_noise[i];
  }
  raw.gauge_m = gauge_state_ + config_.gauge_noise_sd_m * gauge_noise;
  raw.force_offset_n = dot(offsets, normal_);
  return raw;
}

}  // namespace grindid::sim
