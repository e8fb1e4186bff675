// Synthetic grinding contact data with known truth, for the estimator tests: a static
// penetration x0 plus the wheel tone (53.75 Hz) and a robot mode (22 Hz), giving an x-dot rms
// of ~4 cm/s; force from the Hunt-Crossley model plus sensor noise (0.02 N on F, 1 um on x,
// 0.5 mm/s on x-dot), 512 Hz. Deterministic per seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "grindid/estimation/estimator.hpp"
#include "grindid/estimation/hunt_crossley.hpp"

namespace grindid::estimation::testing {
inline constexpr double kPi = 3.14159265358979323846;
}

namespace grindid::estimation::testing {

struct Truth {
  double stiffness = 1.64e4;
  double damping = 222.2;
  double exponent = 1.0;
};

struct SignalSpec {
  double sample_rate_hz = 512.0;
  double mean_force_n = 20.0;  // sets x0 = (F / h)^(1/n)
  double wheel_amplitude_m = 1.0e-4;
  double wheel_hz = 53.75;
  double mode_amplitude_m = 3.0e-4;
  double mode_hz = 22.0;
  double force_noise_sd = 0.02;
  double penetration_noise_sd = 1.0e-6;
  double velocity_noise_sd = 5.0e-4;
};

class ContactSignal {
 public:
  explicit ContactSignal(std::uint64_t seed, SignalSpec spec = {}) : spec_(spec), rng_(seed) {}

  // Appends `seconds` of contact with the given truth; x0 from the spec's mean force.
  void contact(std::vector<ContactMeasurement>& out, const Truth& truth, double seconds) {
    const double x0 = std::pow(spec_.mean_force_n / truth.stiffness, 1.0 / truth.exponent);
    contact_at(out, truth, seconds, x0);
  }

  // Appends contact at a given static penetration.
  void contact_at(std::vector<ContactMeasurement>& out, const Truth& truth, double seconds,
                  double x0) {
    append(out, truth, seconds, x0, 0.0);
  }

  // Appends an engagement: x ramps from 0 to x0 = (F / h)^(1/n) along a raised cosine (x and
  // x-dot continuous), the vibration growing with it, as when the wheel is fed into the part.
  void engage(std::vector<ContactMeasurement>& out, const Truth& truth, double seconds) {
    const double x0 = std::pow(spec_.mean_force_n / truth.stiffness, 1.0 / truth.exponent);
    append(out, truth, seconds, x0, seconds);
  }

  // Appends a disengagement: the reverse of engage(), x from x0 back to 0.
  void disengage(std::vector<ContactMeasurement>& out, const Truth& truth, double seconds) {
    const double x0 = std::pow(spec_.mean_force_n / truth.stiffness, 1.0 / truth.exponent);
    append(out, truth, seconds, x0, -seconds);
  }

  // Appends free air: the tool 1 mm off the surface, the force sensor shows only noise.
  void gap(std::vector<ContactMeasurement>& out, double seconds) {
    const auto samples = static_cast<long>(seconds * spec_.sample_rate_hz);
    for (long k = 0; k < samples; ++k) {
      out.push_back({time_, -1.0e-3, 0.0, spec_.force_noise_sd * normal_(rng_)});
      time_ += 1.0 / spec_.sample_rate_hz;
    }
  }

 private:
  // ramp_s > 0: raised-cosine ramp up of x0 and of the vibration over the appended interval;
  // ramp_s < 0: ramp down over |ramp_s|.
  void append(std::vector<ContactMeasurement>& out, const Truth& truth, double seconds, double x0,
              double ramp_s) {
    const double w1 = 2.0 * kPi * spec_.wheel_hz;
    const double w2 = 2.0 * kPi * spec_.mode_hz;
    const auto samples = static_cast<long>(seconds * spec_.sample_rate_hz);
    for (long k = 0; k < samples; ++k) {
      const double t = time_;
      double ramp = 1.0;
      double ramp_rate = 0.0;
      if (ramp_s != 0.0) {
        const double length = std::abs(ramp_s);
        const double phase = kPi * static_cast<double>(k) / (length * spec_.sample_rate_hz);
        ramp = 0.5 * (1.0 - std::cos(phase));
        ramp_rate = 0.5 * kPi / length * std::sin(phase);
        if (ramp_s < 0.0) {
          ramp = 1.0 - ramp;
          ramp_rate = -ramp_rate;
        }
      }
      const double vib = spec_.wheel_amplitude_m * std::sin(w1 * t) +
                         spec_.mode_amplitude_m * std::sin(w2 * t + 0.7);
      const double vib_rate = spec_.wheel_amplitude_m * w1 * std::cos(w1 * t) +
                              spec_.mode_amplitude_m * w2 * std::cos(w2 * t + 0.7);
      const double x = ramp * (x0 + vib);
      const double v = ramp_rate * (x0 + vib) + ramp * vib_rate;
      const double f = hunt_crossley_force(truth.stiffness, truth.damping, truth.exponent, x, v);
      out.push_back({t, x + spec_.penetration_noise_sd * normal_(rng_),
                     v + spec_.velocity_noise_sd * normal_(rng_),
                     f + spec_.force_noise_sd * normal_(rng_)});
      time_ += 1.0 / spec_.sample_rate_hz;
    }
  }

  SignalSpec spec_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double time_ = 0.0;
};

// Mean of the estimates over the last `fraction` of [begin, end).
inline Estimate settled_mean(const std::vector<Estimate>& estimates, std::size_t begin,
                             std::size_t end, double fraction = 0.2) {
  const std::size_t from = end - static_cast<std::size_t>(fraction * double(end - begin));
  Estimate mean;
  mean.exponent = 0.0;
  for (std::size_t i = from; i < end; ++i) {
    mean.stiffness += estimates[i].stiffness;
    mean.damping += estimates[i].damping;
    mean.exponent += estimates[i].exponent;
  }
  const double count = static_cast<double>(end - from);
  mean.stiffness /= count;
  mean.damping /= count;
  mean.exponent /= count;
  return mean;
}

inline double relative_error(double estimate, double truth) {
  return std::abs(estimate / truth - 1.0);
}

// A config for the algorithm with defaults; fixed-n algorithms get the true exponent.
inline EstimatorConfig config_for(const std::string& algorithm, double true_exponent) {
  EstimatorConfig config;
  config.id = algorithm + "-test";
  config.algorithm = algorithm;
  if (!estimates_exponent(algorithm)) config.exponent = true_exponent;
  return config;
}

}  // namespace grindid::estimation::testing
