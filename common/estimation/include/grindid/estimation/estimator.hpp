// The one interface every contact-parameter estimator implements.
// Pure estimation: no middleware, no I/O, no logging framework beyond a warning callback.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grindid/estimation/estimator_state.hpp"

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
  kReopened = 1u << 5,            // change detected: covariance reopened by the shift, fused
  kDownweighted = 1u << 6,        // fused with a Huber weight (innovation beyond huber_threshold)
  kSaturated = 1u << 7,           // |F| at or beyond force_saturation_n: not fused, state untouched
  kNisHigh = 1u << 8,             // running mean NIS above nis_alarm_mean: the sd are too small
  kCorrelated = 1u << 9,          // innovations not white (lag-1 r > correlation_alarm): ditto
  // Set by the service, never by an estimator: the first estimate after the estimator resumed
  // from a checkpoint (restore_state) instead of starting from the initial values.
  kResumed = 1u << 10,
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
  double exponent_sd = 0.0;        // 0 when n is fixed
  double predicted_force_n = 0.0;  // model force from the prior state at this sample
  double innovation_n = 0.0;       // F_measured - predicted (0 when skipped)
  double nis = 0.0;                // innovation^2 / innovation variance (0 when skipped)
  // Estimated dynamometer offset f0 (F_measured = model + f0), N, and its sd; both 0 unless
  // estimate_force_offset is on. predicted_force_n includes f0.
  double force_offset_n = 0.0;
  double force_offset_sd = 0.0;
  std::uint32_t flags = 0;
};

struct EstimatorCounters {
  std::uint64_t updates = 0;
  std::uint64_t skipped = 0;   // no contact
  std::uint64_t rejected = 0;  // gate, non-finite or saturated
  std::uint64_t repaired = 0;  // covariance repairs
  std::uint64_t reopened = 0;  // detected changes (covariance reopened)
  // Appended, so that positional initialisation of the fields above keeps its meaning.
  std::uint64_t saturated = 0;           // of rejected: force at or beyond force_saturation_n
  std::uint64_t nis_alarms = 0;          // times the NIS monitor raised its alarm (kNisHigh begins)
  std::uint64_t correlation_alarms = 0;  // times the whiteness monitor did (kCorrelated begins)
};

// Tuning shared by all algorithms; each uses the part that applies to it.
// Defaults are the documented defaults of configs/offline.yaml. They are tuned for the simulated
// grinding cell (x ~ 1-13 mm, F 20-60 N, force noise 0.02 N, x-dot rms ~4 cm/s, 512 Hz,
// h ~ 1.6e4-2.2e4 N/m^n, b ~ 220-375 N*s/m^(n+1)), where the damping force b x^n x-dot is only
// ~0.01-0.04 N: b needs seconds of data, h only a fraction of a second. Hence every algorithm
// keeps a short memory for h and a memory of ~3 s for b (see the per-field reasoning).
struct EstimatorConfig {
  std::string id;         // unique instance name, e.g. "ukf-1"
  std::string algorithm;  // "ukf", "ukf-n", "rls", "rls-log"

  // Model exponent: fixed n for ukf/rls, the initial n for ukf-n/rls-log.
  // ukf-n/rls-log clamp their estimate to [exponent_min, exponent_max].
  double exponent = 1.0;
  double exponent_min = 1.0;
  double exponent_max = 2.0;

  // Initial state and its standard deviation. The initial h and b also set the internal scaling
  // (the filters work on h/h0 or ln(h/h0), and b/b0; b0 = initial_damping_sd when the initial
  // b is 0), so give the right order of magnitude. The wide initial sds let the first contact
  // converge from the data alone. b's is 20 b0: with 1e3, the prior b = 100 still held ~5 % of
  // the information of a 10 s first contact at n = 1.5 (b ~ 7e3) and pulled ukf-n's settled b
  // 11 % low there (the others ~5 %); much wider (1e4) let ukf-n's h and n wander on a contact
  // that starts at full depth (no engagement ramp to tell them apart).
  double initial_stiffness = 1.0e4;     // N/m^n, > 0
  double initial_damping = 1.0e2;       // N*s/m^(n+1), >= 0
  double initial_stiffness_sd = 1.0e4;  // > 0
  double initial_damping_sd = 2.0e3;    // > 0
  double initial_exponent_sd = 0.3;     // > 0 for ukf-n/rls-log

  // Random-walk process noise of the UKFs, RELATIVE standard deviation per sample: h and b
  // walk by stiffness_process_rel * h and damping_process_rel * b per sample, so the same
  // tuning behaves the same whatever the units and magnitudes of h and b. An absolute walk
  // tuned for the n = 1 magnitudes (h ~ 2e4, b ~ 300) is ~30x too slow at n = 1.5 (h ~ 6e5,
  // b ~ 1e4): b then remembered the previous, lower power levels for tens of seconds and
  // ukf-n's settled b was low at every level by several reported sd.
  // A random walk of relative sd q observed through a regressor phi with noise r has a memory
  // of about sqrt(r) / (q |theta phi|) samples, where theta phi is the parameter's share of
  // the force. The defaults are long memories, so that a settled estimate holds about as much
  // information as a batch fit of the whole contact (information_limit_test.cpp): h's share is
  // the whole force (~20 N), so 1e-7 is a memory of ~10^4 samples (20 s); b's share is
  // ~0.02-0.06 N rms, so 1e-4 is a memory of ~8-25 s (3e-4, ~3-10 s, forgot enough that the
  // UKFs' settled b fell short of the batch fit's 2-sd coverage). Changes do not wait for the
  // walks: a new contact widens h and b (contact_reopen_rel), a shift of the force level
  // reopens both by its size (change_detector.hpp), and a step of b alone reopens b
  // (damping_shift_detector.hpp).
  // The walks only follow slow drift.
  // n is a material constant and already dimensionless: practically no walk.
  double stiffness_process_rel = 1.0e-7;  // per sample
  double damping_process_rel = 1.0e-4;    // per sample
  double exponent_process_sd = 1.0e-7;    // per sample
  // Force measurement noise standard deviation, N (UKF R, RLS NIS scaling). The simulated
  // dynamometer has 0.02 N; the 1 um penetration noise adds h*1e-6 ~ 0.02 N at n = 1, so the
  // default sits between the two cases.
  double force_noise_sd = 0.025;

  // Merwe scaled sigma points. L + lambda = alpha^2 (L + kappa) must be > 0; a warning is
  // issued below 1e-7 (see sigma_points.hpp).
  double alpha = 1.0e-3;
  double beta = 2.0;
  double kappa = 0.0;

  // RLS. forgetting_factor: rls forgets h and b with it (textbook exponential forgetting);
  // rls-log forgets b/h with it. 1 - 1e-4 is a memory of 1e4 samples (~20 s at 512 Hz), the
  // same reasoning as the UKF walks: changes are picked up by the detectors below, not by
  // forgetting.
  double forgetting_factor = 0.9999;
  // rls-log only: forgetting of ln h, and of n: memories of 1e5 samples (~200 s). n is a
  // material constant learnt mostly from the engagement / disengagement ramps; see
  // log_rls_estimator.cpp.
  double stiffness_forgetting_factor = 0.99999;
  double exponent_forgetting_factor = 0.99999;
  // Wind-up guard: forgetting is limited so that the trace of the internal parameter
  // covariance never grows above this by forgetting alone (rls_filter.hpp). The internal
  // parameters are O(1): rls [h/h0, b/b0] (relative variances), rls-log [ln h + n l0, n,
  // (b/h)/(b0/h0)]. 10 allows a relative sd of ~3 before forgetting stops.
  double max_covariance_trace = 10.0;

  // Gating.
  double min_penetration_m = 1.0e-6;  // update only while x > x_min
  double min_force_n = 0.5;           // ... and F > F_min
  double nis_gate = 25.0;             // reject when NIS exceeds this; <= 0 disables
  // The force channel's rail, N (as the estimator sees F: after scale and tare). A sample with
  // |F| >= force_saturation_n is clipped, not measured: it is flagged kSaturated, counted and
  // never fused. A clipped peak read as a force biases h low and distorts b (the clipped part
  // of the vibration looks like missing stiffness). Set it a little inside the true rail.
  // 0 = off (no force is treated as clipped).
  double force_saturation_n = 0.0;
  // Innovation monitors: they only flag, what is fused does not change. Both average over
  // ~innovation_monitor_samples in-contact samples (512 = 1 s at 512 Hz; 0 disables both).
  // NIS monitor (nis_monitor.hpp): while the running mean NIS exceeds nis_alarm_mean, estimates
  // carry kNisHigh: the innovations are larger than force_noise_sd and the parameter sd
  // explain, so the reported sd are too small (force noise above force_noise_sd, e.g. a coarse
  // converter step, or a model mismatch such as a force/motion skew or a clipped channel). 2 is
  // far above the 0.6-1.1 of a right model (the mean of 512 chi-square(1) values has sd ~0.06).
  // Whiteness monitor (whiteness_monitor.hpp): while the lag-1 correlation of the normalised
  // innovations exceeds correlation_alarm, estimates carry kCorrelated: the force noise is
  // coloured and the sd, which assume white noise, are too small. White innovations give
  // |r| < ~0.1. <= 0 disables either.
  double nis_alarm_mean = 2.0;
  double correlation_alarm = 0.5;
  int innovation_monitor_samples = 512;
  // Innovations beyond huber_threshold sd are fused with a bounded weight (robust_update.hpp);
  // <= 0 disables the weighting.
  double huber_threshold = 3.0;
  // Change detector (change_detector.hpp): innovations off to one side for at least this many
  // samples are a real change (new power level, new contact), anything shorter an outlier
  // burst. 64 samples = 0.125 s at 512 Hz: a burst of up to ~60 samples never reopens the
  // filter, a real change is picked up well within 0.5 s. 0 disables (plain gate).
  int change_detection_samples = 64;
  // At a new contact (first in-contact sample after samples out of contact) the relative sd of
  // h and b grows by this much: the part, the spot or the power may have changed while the
  // tool was off, and b (which changes by 15-20 % between the simulated power levels while h
  // may change by only 2 %) cannot wait for the detector. 0 disables.
  double contact_reopen_rel = 0.3;

  // Residual dynamometer offset (ukf, ukf-n, rls): F_measured = h x^n + b x^n x-dot + f0 with f0
  // an extra state (initially 0). Without it a constant +0.5 N offset biased h by 1.2-5 % on the
  // five simulated levels (force_offset_test.cpp); with it h was within 0.25 %. f0 is told apart
  // from h by the variation of x^n (vibration, depth variation, ramps). It follows a random walk
  // of force_offset_process_sd N per sample: 1e-4 is a memory of ~sqrt(r)/q = 250 samples, and a
  // drift of 0.5 N per minute was followed with a lag below 0.02 N. rls forgets f0 with
  // forgetting_factor as well. rls-log fits ln F, where an additive offset is no parameter: it
  // rejects the option. Off (default), the estimators compute exactly what they did without it.
  bool estimate_force_offset = false;
  double initial_force_offset_sd = 1.0;     // N, > 0 (initial f0 is 0)
  double force_offset_process_sd = 1.0e-4;  // N per sample, >= 0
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

  // The complete state (parameters, covariance, detectors, monitors, counters, contact
  // bookkeeping, noise-scale estimates), to continue with later in a new estimator of the same
  // algorithm and config (checkpoint and resume).
  virtual EstimatorState save_state() const = 0;
  // Continues from a saved state: afterwards every update() returns bit for bit what the saved
  // estimator's would have. Throws StateMismatch naming the reason when the state is of another
  // algorithm, another config (fingerprint) or another layout; the estimator is then unchanged.
  virtual void restore_state(const EstimatorState& state) = 0;
};

// Names accepted by make_estimator, in documentation order.
const std::vector<std::string>& known_algorithms();

// True when the algorithm estimates n (it is a state), false when n is fixed or the name is
// unknown. The one place that says so is the registry in factory.cpp.
bool estimates_exponent(const std::string& algorithm);

// Builds the estimator named by config.algorithm. Throws std::invalid_argument naming the
// offending field for an unknown algorithm or an invalid tuning value.
std::unique_ptr<Estimator> make_estimator(const EstimatorConfig& config,
                                          const WarningSink& warn = {});

}  // namespace grindid::estimation
