// Sensor defects beyond white noise (sensor_defects.hpp, applied on top of ContactSignal), for
// every algorithm at n = 1 and n = 1.5: coloured force noise, a one-sample skew of the force
// against the motion, a 12-bit force converter, a force channel clipped at its rail. For each,
// the settled estimate (mean of the last 20 % of a 10 s contact after a 0.5 s engagement) must
// meet the accuracy bar -- h and n within 0.5 %, b within 6 % and within 3 of its own reported
// sd -- or the defect must be flagged on at least 90 % of the settled window (kNisHigh,
// kCorrelated: the innovation monitors; kSaturated: the force rail). One seed per test; every
// outcome is printed so that it can be quoted. A white-noise control must meet the bar and
// never be flagged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "algorithm_params.hpp"
#include "contact_signal.hpp"
#include "grindid/analysis/batch_fit.hpp"
#include "sensor_defects.hpp"

namespace grindid::estimation::testing {
namespace {

using analysis::batch_fit;
using analysis::BatchFit;

constexpr std::uint64_t kSeed = 41;
constexpr double kRateHz = 512.0;

using Defect = std::function<void(std::vector<ContactMeasurement>&)>;
using Tuning = std::function<void(EstimatorConfig&)>;

struct Outcome {
  Truth truth;
  double x0 = 0.0;
  Estimate settled;  // mean of the last 20 % of the contact
  Estimate last;     // its sds are the estimator's own
  BatchFit batch;    // of every in-contact sample the estimator was given
  std::uint64_t contact_samples = 0;
  EstimatorCounters counters;
  double mean_nis = 0.0;  // over the fused samples of the whole run
  // Fraction of the settled window carrying each flag.
  double nis_high = 0.0, correlated = 0.0, saturated = 0.0;
  std::vector<ContactMeasurement> data;  // as the estimator saw it
  std::vector<Estimate> estimates;
  std::size_t begin = 0, end = 0;  // the contact (after the engagement)
};

Outcome run_with(const std::string& algorithm, double n, const SignalSpec& spec,
                 const Defect& defect, const Tuning& tune = {}) {
  Outcome out;
  out.truth = {1.64e4, 222.2, n};
  out.x0 = std::pow(spec.mean_force_n / out.truth.stiffness, 1.0 / n);
  ContactSignal signal(kSeed, spec);
  signal.gap(out.data, 0.5);
  signal.engage(out.data, out.truth, 0.5);
  out.begin = out.data.size();
  signal.contact(out.data, out.truth, 10.0);
  out.end = out.data.size();
  if (defect) defect(out.data);
  EstimatorConfig config = config_for(algorithm, n);
  if (tune) tune(config);
  auto estimator = make_estimator(config);
  std::vector<ContactMeasurement> contact;
  double nis = 0.0;
  for (std::size_t k = 0; k < out.data.size(); ++k) {
    const Estimate e = estimator->update(out.data[k]);
    out.estimates.push_back(e);
    if (k < out.begin || k >= out.end) continue;
    contact.push_back(out.data[k]);
    if (e.flags & kUpdated) nis += e.nis;
  }
  out.contact_samples = contact.size();
  out.counters = estimator->counters();
  out.mean_nis = nis / std::max<double>(1.0, double(out.counters.updates));
  out.settled = settled_mean(out.estimates, out.begin, out.end);
  out.last = out.estimates[out.end - 1];
  out.batch = batch_fit(contact, estimates_exponent(algorithm), n);
  const std::size_t from = out.end - (out.end - out.begin) / 5;
  for (std::size_t k = from; k < out.end; ++k) {
    out.nis_high += (out.estimates[k].flags & kNisHigh) ? 1 : 0;
    out.correlated += (out.estimates[k].flags & kCorrelated) ? 1 : 0;
    out.saturated += (out.estimates[k].flags & kSaturated) ? 1 : 0;
  }
  const double window = double(out.end - from);
  out.nis_high /= window;
  out.correlated /= window;
  out.saturated /= window;
  return out;
}

double percent(double estimate, double truth) {
  return 100.0 * (estimate / truth - 1.0);
}

double damping_error_in_own_sd(const Outcome& o) {
  return (o.settled.damping - o.truth.damping) / o.last.damping_sd;
}

void print(const char* defect, const std::string& algorithm, double n, const Outcome& o) {
  std::printf(
      "%-9s %-7s n=%.1f  h %+7.3f %%  b %+9.2f %% (%+8.2f own sd; own sd %5.2f %%)  n %+6.3f %%  "
      "mean NIS %5.2f  rejected %4llu  flagged: nis_high %.2f correlated %.2f\n",
      defect, algorithm.c_str(), n, percent(o.settled.stiffness, o.truth.stiffness),
      percent(o.settled.damping, o.truth.damping), damping_error_in_own_sd(o),
      100.0 * o.last.damping_sd / o.truth.damping, percent(o.settled.exponent, o.truth.exponent),
      o.mean_nis, static_cast<unsigned long long>(o.counters.rejected), o.nis_high, o.correlated);
}

// "" when the settled estimate meets the bar, else what misses it.
std::string bar_misses(const Outcome& o, const std::string& algorithm) {
  std::string misses;
  auto miss = [&](const char* what, double value) {
    misses += std::string(misses.empty() ? "" : ", ") + what + " " + std::to_string(value);
  };
  if (std::abs(percent(o.settled.stiffness, o.truth.stiffness)) > 0.5) {
    miss("h error %", percent(o.settled.stiffness, o.truth.stiffness));
  }
  if (estimates_exponent(algorithm) &&
      std::abs(percent(o.settled.exponent, o.truth.exponent)) > 0.5) {
    miss("n error %", percent(o.settled.exponent, o.truth.exponent));
  }
  if (std::abs(percent(o.settled.damping, o.truth.damping)) > 6.0) {
    miss("b error %", percent(o.settled.damping, o.truth.damping));
  }
  if (std::abs(damping_error_in_own_sd(o)) > 3.0) {
    miss("b error / own sd", damping_error_in_own_sd(o));
  }
  return misses;
}

// "" when the estimator's own sd covers its error (|error| < 3 reported sd for h, b and n).
std::string own_sd_misses(const Outcome& o, const std::string& algorithm) {
  std::string misses;
  auto check = [&](const char* what, double error, double sd) {
    if (std::abs(error) < 3.0 * sd) return;
    misses += std::string(misses.empty() ? "" : ", ") + what + " error / own sd " +
              std::to_string(error / sd);
  };
  check("h", o.settled.stiffness - o.truth.stiffness, o.last.stiffness_sd);
  check("b", o.settled.damping - o.truth.damping, o.last.damping_sd);
  if (estimates_exponent(algorithm)) {
    check("n", o.settled.exponent - o.truth.exponent, o.last.exponent_sd);
  }
  return misses;
}

// The defect's monitor flags at least 90 % of the settled window.
bool flagged(double fraction) {
  return fraction >= 0.9;
}

class ModelMismatch : public ::testing::TestWithParam<AlgorithmAndExponent> {};

TEST_P(ModelMismatch, WhiteNoiseControlMeetsTheBarAndIsNeverFlagged) {
  const auto& [algorithm, n] = GetParam();
  const Outcome o = run_with(algorithm, n, SignalSpec{}, {});
  print("white", algorithm, n, o);
  EXPECT_EQ(bar_misses(o, algorithm), "");
  EXPECT_EQ(o.counters.nis_alarms, 0u);
  EXPECT_EQ(o.counters.correlation_alarms, 0u);
  EXPECT_EQ(o.counters.saturated, 0u);
}

// (a) AR(1) force noise, phi = 0.9, with the 0.02 N marginal sd of the white noise. Its power
// at the low frequencies that carry h and n is (1 + phi) / (1 - phi) = 19 times that of white
// noise of the same sd, at the 22 Hz mode 2.5 times, at the 53.75 Hz wheel tone half: the
// white-noise sds are too small for h and n. The NIS barely moves (its marginal is right);
// the innovations' lag-1 correlation does.
TEST_P(ModelMismatch, ColouredForceNoiseMeetsTheBarOrIsFlaggedCorrelated) {
  const auto& [algorithm, n] = GetParam();
  SignalSpec spec;
  spec.force_noise_sd = 0.0;  // the AR(1) noise is the only force noise
  const Outcome o = run_with(algorithm, n, spec, [](std::vector<ContactMeasurement>& data) {
    add_ar1_force_noise(data, 0.9, 0.02, kSeed + 1000);
  });
  print("ar1", algorithm, n, o);
  const std::string misses = bar_misses(o, algorithm);
  EXPECT_TRUE(misses.empty() || flagged(o.correlated))
      << misses << "; flagged correlated on " << o.correlated << " of the window";
  EXPECT_EQ(o.counters.nis_alarms, 0u) << "the marginal noise is right";
}

// (b) The force one sample late (tau = 1/512 s). To first order F(t - tau) = F - tau dF/dt,
// and dF/dt = n h x^(n-1) x-dot + ..., which is a damping term: b reads b - n h tau / x0
// (for n = 1, h tau / x0). With h = 1.64e4 that is -2.6e4 N*s/m^2 at x0 = 1.2 mm (n = 1),
// about 120 b, and -4.2e3 at x0 = 11 mm (n = 1.5), 19 b. The tones' phase lag (0.27 and 0.66
// rad) makes the exact factor sin(w tau) / (w tau), 0.93-0.99, and leaves a residual the
// innovation monitor sees.
TEST_P(ModelMismatch, OneSampleForceSkewBiasesDampingByNHTauOverX0AndIsFlagged) {
  const auto& [algorithm, n] = GetParam();
  const Outcome o = run_with(algorithm, n, SignalSpec{},
                             [](std::vector<ContactMeasurement>& data) { delay_force(data, 1); });
  print("skew", algorithm, n, o);
  const double tau = 1.0 / kRateHz;
  const double predicted_bias = -n * o.truth.stiffness * tau / o.x0;
  const double batch_ratio = (o.batch.damping - o.truth.damping) / predicted_bias;
  const double own_ratio = (o.settled.damping - o.truth.damping) / predicted_bias;
  std::printf("skew      %-7s n=%.1f  b bias predicted %.0f, batch fit %.2f of it, %s %.2f of it\n",
              algorithm.c_str(), n, predicted_bias, batch_ratio, algorithm.c_str(), own_ratio);
  // The data say what the formula says (the batch fit of every contact sample).
  if (!estimates_exponent(algorithm)) {
    EXPECT_GT(batch_ratio, 0.85);
    EXPECT_LT(batch_ratio, 1.05);
  }
  // An estimator that fused nearly every sample follows the data.
  if (!estimates_exponent(algorithm) && o.counters.updates > 0.95 * double(o.contact_samples)) {
    EXPECT_GT(own_ratio, 0.85);
    EXPECT_LT(own_ratio, 1.05);
  }
  // Far beyond the bar, and the reported sd does not cover it: the estimate must say so.
  EXPECT_NE(bar_misses(o, algorithm), "");
  EXPECT_TRUE(flagged(o.nis_high)) << "flagged nis_high on " << o.nis_high << " of the window";
}

// (c) A 12-bit converter. Over +-500 N the step is 0.244 N, a rounding noise of q / sqrt(12) =
// 0.070 N, far above force_noise_sd (0.025 N): b is off by 20-60 % and flagged nis_high. With
// force_noise_sd set to the combined noise, sqrt(0.025^2 + q^2 / 12) (the README's guidance),
// nothing is flagged and the reported sds are honest again (they cover the errors), but they
// are those of 3.5 times the noise: sd(b) 10-19 % from 10 s, so the 6 % bar for b needs more
// data. Over +-100 N (0.049 N step, 0.014 N) the default is right.
TEST_P(ModelMismatch, CoarselyQuantisedForceIsFlaggedAndHonestWithTheNoiseSdForItsStep) {
  const auto& [algorithm, n] = GetParam();
  const auto twelve_bit_500 = [](std::vector<ContactMeasurement>& data) {
    quantise_force(data, 500.0, 12);
  };
  const Outcome defaults = run_with(algorithm, n, SignalSpec{}, twelve_bit_500);
  print("q12/500", algorithm, n, defaults);
  const std::string misses = bar_misses(defaults, algorithm);
  EXPECT_TRUE(misses.empty() || flagged(defaults.nis_high))
      << misses << "; flagged nis_high on " << defaults.nis_high << " of the window";

  const double step = quantisation_step(500.0, 12);
  const double noise_sd = std::sqrt(0.025 * 0.025 + step * step / 12.0);
  const Outcome tuned = run_with(algorithm, n, SignalSpec{}, twelve_bit_500,
                                 [=](EstimatorConfig& c) { c.force_noise_sd = noise_sd; });
  print("q12/500*", algorithm, n, tuned);
  std::printf(
      "q12/500*  %-7s n=%.1f  force_noise_sd %.4f N: h error %.2f own sd, n error %.2f own sd\n",
      algorithm.c_str(), n, noise_sd,
      (tuned.settled.stiffness - tuned.truth.stiffness) / tuned.last.stiffness_sd,
      estimates_exponent(algorithm)
          ? (tuned.settled.exponent - tuned.truth.exponent) / tuned.last.exponent_sd
          : 0.0);
  EXPECT_EQ(own_sd_misses(tuned, algorithm), "") << "force_noise_sd " << noise_sd;
  EXPECT_EQ(tuned.counters.nis_alarms, 0u);
}

TEST_P(ModelMismatch, FinelyQuantisedForceMeetsTheBarUnflagged) {
  const auto& [algorithm, n] = GetParam();
  const Outcome o = run_with(algorithm, n, SignalSpec{}, [](std::vector<ContactMeasurement>& data) {
    quantise_force(data, 100.0, 12);
  });
  print("q12/100", algorithm, n, o);
  EXPECT_EQ(bar_misses(o, algorithm), "");
  EXPECT_EQ(o.counters.nis_alarms, 0u);
}

// (d) The force clipped at a rail that the vibration peaks reach: the rail at the 95th
// percentile of the contact's forces. Read as forces, the clipped peaks are gated and flagged
// nis_high at n = 1 (clipped by up to 0.85 N), but at n = 1.5 (by up to ~0.1 N) ukf-n and
// rls-log bend n to fit them, h 3-4 % low, and no monitor sees it. With force_saturation_n at
// the rail no clipped sample is fused (each is flagged saturated and counted) and every
// estimate meets the bar.
double rail_at_percentile(const std::vector<ContactMeasurement>& data, std::size_t begin,
                          std::size_t end, double fraction) {
  std::vector<double> forces;
  for (std::size_t k = begin; k < end; ++k) forces.push_back(data[k].force_n);
  std::sort(forces.begin(), forces.end());
  return forces[static_cast<std::size_t>(fraction * double(forces.size() - 1))];
}

TEST_P(ModelMismatch, ClippedForceIsFlaggedAndNeverFusedWithTheRailConfigured) {
  const auto& [algorithm, n] = GetParam();
  const Outcome clean = run_with(algorithm, n, SignalSpec{}, {});
  const double rail = rail_at_percentile(clean.data, clean.begin, clean.end, 0.95);
  const auto clip = [=](std::vector<ContactMeasurement>& data) { clip_force(data, rail); };

  const Outcome unguarded = run_with(algorithm, n, SignalSpec{}, clip);
  print("clipped", algorithm, n, unguarded);
  EXPECT_EQ(unguarded.counters.saturated, 0u);  // off by default

  const Outcome guarded = run_with(algorithm, n, SignalSpec{}, clip,
                                   [=](EstimatorConfig& c) { c.force_saturation_n = rail; });
  print("clipped*", algorithm, n, guarded);
  std::printf("clipped*  %-7s n=%.1f  rail %.3f N, %llu saturated samples\n", algorithm.c_str(), n,
              rail, static_cast<unsigned long long>(guarded.counters.saturated));
  EXPECT_EQ(bar_misses(guarded, algorithm), "") << "rail " << rail << " N";
  std::uint64_t at_rail = 0;
  for (std::size_t k = 0; k < guarded.data.size(); ++k) {
    const bool clipped = guarded.data[k].force_n >= rail;
    at_rail += clipped ? 1 : 0;
    EXPECT_EQ((guarded.estimates[k].flags & kSaturated) != 0, clipped) << "sample " << k;
    if (clipped) {
      EXPECT_EQ(guarded.estimates[k].flags & kUpdated, 0u) << "sample " << k;
    }
  }
  EXPECT_GT(at_rail, 0.04 * double(guarded.contact_samples));
  EXPECT_EQ(guarded.counters.saturated, at_rail);
  EXPECT_GE(guarded.counters.rejected, at_rail);
  EXPECT_EQ(guarded.counters.nis_alarms, 0u);
}

INSTANTIATE_TEST_SUITE_P(AllAlgorithms, ModelMismatch, every_algorithm_at_both_exponents(),
                         algorithm_and_exponent_name);

// A saturated sample leaves the state as it was, whatever the algorithm.
TEST(ForceSaturation, ASampleAtTheRailLeavesTheStateUntouched) {
  for (const auto& algorithm : known_algorithms()) {
    EstimatorConfig config = config_for(algorithm, 1.0);
    config.force_saturation_n = 100.0;  // far above the signal's forces
    auto estimator = make_estimator(config);
    std::vector<ContactMeasurement> data;
    ContactSignal(kSeed).contact(data, Truth{}, 1.0);
    for (const auto& m : data) estimator->update(m);
    const Estimate before = estimator->current();
    ContactMeasurement at_rail = data.back();
    at_rail.force_n = 100.0;
    const Estimate e = estimator->update(at_rail);
    EXPECT_EQ(e.flags, static_cast<std::uint32_t>(kSaturated))
        << algorithm << ": " << describe_flags(e.flags);
    EXPECT_EQ(e.stiffness, before.stiffness) << algorithm;
    EXPECT_EQ(e.damping, before.damping) << algorithm;
    EXPECT_EQ(e.exponent, before.exponent) << algorithm;
    EXPECT_EQ(estimator->counters().saturated, 1u) << algorithm;
    EXPECT_EQ(estimator->counters().rejected, 1u) << algorithm;
  }
}

}  // namespace
}  // namespace grindid::estimation::testing
