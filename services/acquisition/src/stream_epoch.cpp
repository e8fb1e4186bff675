#include "stream_epoch.hpp"

#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "grindid/estimation/fnv1a.hpp"
#include "grindid/io/epoch_column.hpp"

namespace grindid::acquisition {
namespace {

constexpr std::uint64_t kEpochMask = (std::uint64_t{1} << 63) - 1;

// 63 bits, never 0 (the epoch of rows recorded before epochs existed).
std::uint64_t epoch_of_hash(std::uint64_t hash) {
  const std::uint64_t epoch = hash & kEpochMask;
  return epoch == 0 ? 1 : epoch;
}

// Adds values by their bytes: the same config always hashes the same on one platform.
class ConfigHash {
 public:
  template <class T>
  ConfigHash& add(const T& value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    hash_.add(std::string_view(bytes, sizeof(T)));
    return *this;
  }
  std::uint64_t value() const { return hash_.value(); }

 private:
  estimation::Fnv1a hash_;
};

}  // namespace

std::uint64_t start_time_epoch(std::chrono::system_clock::time_point start) {
  const auto us =
      std::chrono::duration_cast<std::chrono::microseconds>(start.time_since_epoch()).count();
  return us > 0 ? static_cast<std::uint64_t>(us) & kEpochMask : 1;
}

std::uint64_t recording_epoch(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read to choose its stream epoch");
  estimation::Fnv1a hash;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    hash.add(std::string_view(buffer, static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad()) throw std::runtime_error(path + ": read failed while choosing its stream epoch");
  return epoch_of_hash(hash.value());
}

std::uint64_t replay_epoch(const std::string& path) {
  if (const auto recorded = io::read_epoch_column(path)) return *recorded;
  return recording_epoch(path);
}

std::uint64_t simulation_epoch(const sim::SimulationConfig& c) {
  ConfigHash hash;
  hash.add(c.levels.size());
  for (const auto& level : c.levels) {
    hash.add(level.power_w).add(level.stiffness).add(level.damping).add(level.target_force_n);
  }
  hash.add(c.exponent).add(c.sample_rate_hz);
  hash.add(c.approach_s).add(c.engagement_s).add(c.contact_s).add(c.disengagement_s).add(c.gap_s);
  hash.add(c.clearance_m).add(c.lead_in_s).add(c.depth_variation).add(c.depth_variation_hz);
  hash.add(c.wheel_rpm).add(c.wheel_amplitude_m).add(c.robot_mode_hz);
  hash.add(c.robot_mode_amplitude_m).add(c.robot_mode_modulation).add(c.robot_mode_modulation_hz);
  hash.add(c.force_noise_sd_n).add(c.penetration_noise_sd_m).add(c.velocity_noise_sd_mps);
  hash.add(c.flexible_manipulator).add(c.tool_mass_kg).add(c.robot_damping_ratio);
  hash.add(c.sensor_normal).add(c.gauge_bandwidth_hz).add(c.gauge_noise_sd_m);
  hash.add(c.acceleration_noise_sd_g).add(c.transverse_amplitude_m);
  hash.add(c.tangential_force_ratio).add(c.force_offset_n).add(c.force_drift_n_per_s);
  hash.add(c.force_wander_n).add(c.force_wander_period_s);
  hash.add(c.seed);
  return epoch_of_hash(hash.value());
}

std::uint64_t stream_epoch(const AcquisitionOptions& options,
                           std::chrono::system_clock::time_point start) {
  if (options.source == "sim") return simulation_epoch(options.simulation);
  if (options.source == "replay") return replay_epoch(options.input_file);
  return start_time_epoch(start);
}

}  // namespace grindid::acquisition
