#include "grindid/estimation/estimator_base.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "grindid/estimation/hunt_crossley.hpp"

namespace grindid::estimation {
namespace {

bool all_finite(const ContactMeasurement& m) {
  return std::isfinite(m.time_s) && std::isfinite(m.penetration_m) &&
         std::isfinite(m.velocity_mps) && std::isfinite(m.force_n);
}

// Repairs are reported at counts 1, 10, 100, ...: visible without flooding the log when a
// degenerate input keeps triggering them.
bool worth_reporting(std::uint64_t count) {
  while (count >= 10 && count % 10 == 0) count /= 10;
  return count == 1;
}

}  // namespace

template <class Self, class Archive>
void EstimatorBase::visit_state(Self& self, Archive& a) {
  a("counters.updates", self.counters_.updates);
  a("counters.skipped", self.counters_.skipped);
  a("counters.rejected", self.counters_.rejected);
  a("counters.repaired", self.counters_.repaired);
  a("counters.reopened", self.counters_.reopened);
  a("counters.saturated", self.counters_.saturated);
  a("counters.nis_alarms", self.counters_.nis_alarms);
  a("counters.correlation_alarms", self.counters_.correlation_alarms);
  a("samples_out_of_contact", self.samples_out_of_contact_);
  a("seen_contact", self.seen_contact_);
  a.part("change_detector", self.detector_);
  a.part("damping_detector", self.damping_detector_);
  a.part("nis_monitor", self.nis_monitor_);
  a.part("whiteness_monitor", self.whiteness_);
}

EstimatorState EstimatorBase::save_state() const {
  EstimatorState state;
  state.algorithm = config_.algorithm;
  state.config_fingerprint = config_fingerprint(config_);
  StateSaver out(state.entries);
  visit_state(*this, out);
  save_filter(out);
  return state;
}

void EstimatorBase::check_origin(const EstimatorState& state) const {
  if (state.algorithm != config_.algorithm) {
    throw StateMismatch("estimator state is of algorithm '" + state.algorithm + "', not '" +
                        config_.algorithm + "'");
  }
  if (state.layout_version != EstimatorState::kLayoutVersion) {
    throw StateMismatch("estimator state has layout version " +
                        std::to_string(state.layout_version) + ", this build reads " +
                        std::to_string(EstimatorState::kLayoutVersion));
  }
  if (state.config_fingerprint != config_fingerprint(config_)) {
    throw StateMismatch("estimator state was saved with another configuration of " +
                        config_.algorithm + " (config fingerprint differs)");
  }
}

void EstimatorBase::restore_state(const EstimatorState& state) {
  check_origin(state);
  {  // Everything is checked before anything changes, so a bad state leaves this unchanged.
    StateLoader check(state.entries);
    visit_state(std::as_const(*this), check);
    check_filter(check);
    check.finish();
  }
  StateLoader in(state.entries);
  visit_state(*this, in);
  restore_filter(in);
  in.finish();
}

EstimatorBase::EstimatorBase(EstimatorConfig config, WarningSink warn)
    : config_(std::move(config)),
      warn_(std::move(warn)),
      robust_{config_.nis_gate, config_.huber_threshold},
      detector_(config_.change_detection_samples),
      damping_detector_(config_.change_detection_samples > 0),
      nis_monitor_(config_.nis_alarm_mean, config_.innovation_monitor_samples),
      whiteness_(config_.correlation_alarm, config_.innovation_monitor_samples) {}

void EstimatorBase::warn(const std::string& message) const {
  if (warn_) warn_(message);
}

double EstimatorBase::predicted_force(const ContactMeasurement& m) const {
  const Estimate e = current();
  const double f =
      hunt_crossley_force(e.stiffness, e.damping, e.exponent, m.penetration_m, m.velocity_mps);
  return config_.estimate_force_offset ? f + e.force_offset_n : f;
}

Estimate EstimatorBase::update(const ContactMeasurement& m) {
  if (!all_finite(m)) return rejected_non_finite();
  if (config_.force_saturation_n > 0.0 && std::abs(m.force_n) >= config_.force_saturation_n) {
    return saturated(m);
  }
  if (!(m.penetration_m > config_.min_penetration_m && m.force_n > config_.min_force_n &&
        m.penetration_m > 0.0 && m.force_n > 0.0)) {
    return skipped(m);
  }
  return fused(m);
}

Estimate EstimatorBase::rejected_non_finite() {
  ++counters_.rejected;
  Estimate e = current();
  e.flags = kRejectedNonFinite;
  return e;
}

// A clipped force says only "at least the rail": never fused. Contact bookkeeping is left as it
// is, the tool is (most likely) still in contact.
Estimate EstimatorBase::saturated(const ContactMeasurement& m) {
  ++counters_.rejected;
  ++counters_.saturated;
  whiteness_.restart();  // the next innovation does not follow the last one
  Estimate e = current();
  e.predicted_force_n = predicted_force(m);
  e.flags = kSaturated;
  return e;
}

Estimate EstimatorBase::skipped(const ContactMeasurement& m) {
  ++counters_.skipped;
  detector_.reset();  // a new contact starts afresh
  damping_detector_.restart();
  whiteness_.restart();
  ++samples_out_of_contact_;
  Estimate e = current();
  e.predicted_force_n = predicted_force(m);
  e.flags = kSkippedNoContact;
  return e;
}

Estimate EstimatorBase::fused(const ContactMeasurement& m) {
  const auto min_gap = static_cast<std::uint64_t>(std::max(config_.change_detection_samples, 1));
  const bool onset =
      config_.contact_reopen_rel > 0.0 && seen_contact_ && samples_out_of_contact_ >= min_gap;
  seen_contact_ = true;
  samples_out_of_contact_ = 0;
  if (onset) widen(config_.contact_reopen_rel, config_.contact_reopen_rel);
  Fused result;
  Estimate e = fuse(m, result);
  bool damping_shift = false;
  if (result.reopened) {
    damping_detector_.restart();  // b was widened with h
  } else if (result.fused) {
    if (damping_detector_.observe(e.innovation_n, result.damping_regressor) && e.damping != 0.0) {
      widen(0.0, std::abs(damping_detector_.shift() / e.damping));
      damping_shift = true;
    }
  }
  e.flags = 0;
  if (result.fused) {
    e.flags |= kUpdated;
    ++counters_.updates;
  }
  if (result.gated) {
    e.flags |= kRejectedGate;
    ++counters_.rejected;
  }
  if (result.downweighted) e.flags |= kDownweighted;
  if (result.fused || result.gated) {
    if (nis_monitor_.observe(e.nis)) ++counters_.nis_alarms;
    if (whiteness_.observe(result.normalised)) {
      ++counters_.correlation_alarms;
    }
  }
  if (nis_monitor_.on()) e.flags |= kNisHigh;
  if (whiteness_.on()) e.flags |= kCorrelated;
  if (result.reopened || onset || damping_shift) {
    e.flags |= kReopened;
    ++counters_.reopened;
  }
  if (result.repaired) {
    e.flags |= kCovarianceRepaired;
    ++counters_.repaired;
    if (worth_reporting(counters_.repaired)) {
      std::ostringstream message;
      message << config_.id << " (" << config_.algorithm
              << "): parameter covariance was not positive definite and was repaired (repair #"
              << counters_.repaired << ", t = " << m.time_s << " s)";
      warn(message.str());
    }
  }
  return e;
}

}  // namespace grindid::estimation
