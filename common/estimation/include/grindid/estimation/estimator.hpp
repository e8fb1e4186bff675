// The one interface every contact-parameter estimator implements.
// Pure estimation: no middleware, no I/O, no logging framework beyond a warning callback.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace grindid::estimation {

// One synchronised sensor reading, in SI units.
struct ContactMeasurement {
  double time_s = 0.0;
  double penetration_m = 0.0;  // x; x <= 0 means no contact
  double velocity_mps = 0.0;   // x-dot
  double force_n = 0.0;        // measured normal contact force
};

// Bit flags describing what an update did. Several may be set at once
// (e.g. kUpdated | kCovarianceRepaired).
enum EstimateFlag : std::uint32_t {
  kUpdated = 1u << 0,             // the measurement was fused into the state
  kSkippedNoContact = 1u << 1,    // x <= x_min or F <= F_min: state untouched
  kRejectedGate = 1u << 2,        // NIS above the gate: state untouched (time update kept)
  kRejectedNonFinite = 1u << 3,   // NaN/Inf in the input: state untouched
  kCovarianceRepaired = 1u << 4,  // Cholesky failed or P lost symmetry/PD and was repaired
};

// Names of the flags, for logs and CSV headers ("updated|covariance_repaired").
std::string describe_flags(std::uint32_t flags);

// What one update returns. h in N/m^n, b in N*s/m^(n+1), n dimensionless.
struct Estimate {
  double stiffness = 0.0;
  double damping = 0.0;
  double exponent = 1.0;
  double stiffness_sd = 0.0;
  double damping_sd = 0.0;
  double exponent_sd = 0.0;  // 0 when n is fixed
  double predicted_force_n = 0.0;  // model force from the prior state at this sample
  double innovation_n = 0.0;       // F_measured - predicted (0 when skipped)
  double nis = 0.0;                // innovation^2 / innovation variance (0 when skipped)
  std::uint32_t flags = 0;
};

struct EstimatorCounters {
  std::uint64_t updates = 0;
  std::uint64_t skipped = 0;   // no contact
  std::uint64_t rejected = 0;  // gate or non-finite
  std::uint64_t repaired = 0;  // covariance repairs
};

// Tuning shared by all algorithms; each uses the part that applies to it.
// Defaults are the documented defaults of configs/offline.yaml.
struct EstimatorConfig {
  std::string id;         // unique instance name, e.g. "ukf-1"
  std::string algorithm;  // "ukf", "ukf-n", "rls", "rls-log"

  // Model exponent: fixed n for ukf/rls, the initial n for ukf-n/rls-log.
  double exponent = 1.0;
  double exponent_min = 1.0;
  double exponent_max = 2.0;

  // Initial state and its standard deviation.
  double initial_stiffness = 1.0e4;
  double initial_damping = 1.0e2;
  double initial_stiffness_sd = 1.0e4;
  double initial_damping_sd = 1.0e3;
  double initial_exponent_sd = 0.3;

  // Random-walk process noise, standard deviation per sample (UKF).
  double stiffness_process_sd = 0.0;
  double damping_process_sd = 0.0;
  double exponent_process_sd = 0.0;
  // Force measurement noise standard deviation, N (UKF R, RLS NIS scaling).
  double force_noise_sd = 0.05;

  // Merwe scaled sigma points.
  double alpha = 1.0e-3;
  double beta = 2.0;
  double kappa = 0.0;

  // RLS.
  double forgetting_factor = 0.9998;
  double max_covariance_trace = 1.0e12;  // wind-up guard, in scaled units (see rls.hpp)

  // Gating.
  double min_penetration_m = 1.0e-6;  // update only while x > x_min
  double min_force_n = 0.5;           // ... and F > F_min
  double nis_gate = 25.0;             // reject when NIS exceeds this; <= 0 disables
};

// Receives human-readable warnings (e.g. badly conditioned sigma-point weights).
using WarningSink = std::function<void(std::string_view message)>;

class Estimator {
 public:
  virtual ~Estimator() = default;

  // Fuses one measurement and returns the estimate after it.
  virtual Estimate update(const ContactMeasurement& measurement) = 0;

  // The current estimate without fusing anything.
  virtual Estimate current() const = 0;

  virtual const EstimatorCounters& counters() const = 0;
  virtual const EstimatorConfig& config() const = 0;

  // One line naming the algorithm and its key tuning, for status messages.
  virtual std::string summary() const = 0;
};

// Names accepted by make_estimator, in documentation order.
const std::vector<std::string>& known_algorithms();

// Builds the estimator named by config.algorithm. Throws std::invalid_argument naming the
// offending field for an unknown algorithm or an invalid tuning value.
std::unique_ptr<Estimator> make_estimator(const EstimatorConfig& config,
                                          const WarningSink& warn = {});

}  // namespace grindid::estimation
