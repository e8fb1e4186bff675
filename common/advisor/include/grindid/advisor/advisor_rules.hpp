// The advisor's rules and their thresholds, with the reasoning for each default. Read from
// configs/advisor.yaml (services/advisor); every field there has the same name.
#pragma once

#include <string>

namespace grindid::advisor {

// When an estimate is a model a controller may use (model_validity.hpp): in contact, settled
// since the contact began, and certain enough.
struct ValidityRule {
  // The first samples of a contact move h by the reopening (contact_reopen_rel, 30 %); on the
  // simulated cell h is within 1 % after 0.04-0.35 s.
  double settle_s = 0.25;
  // h carries the force (b x^n x-dot is ~0.1 % of it): a model whose h is uncertain by more
  // than 2 % is no better than a nominal one for force control.
  double max_stiffness_rel_sd = 0.02;
  // b settles in seconds and matters little to the force; only a b that is not known at all
  // (sd above its value) makes the model invalid.
  double max_damping_rel_sd = 1.0;
};

// Which estimator feeds the controller (contact_model_feed.hpp).
struct FeedRule {
  // An estimator id, or empty: the one whose force prediction fits best, i.e. the smallest
  // innovation RMSE over the last window among the estimators of the stream.
  std::string estimator_id;
  double window_s = 1.0;
  // Switch only to an estimator better by this share: estimators that fit equally well do not
  // take turns.
  double switch_margin = 0.1;
};

// The grinding power is above what the paper advises (it saw the higher powers raise the
// contact force enough to risk surface damage such as burning, and advises staying below
// 2000 W). Once per power level of a stream.
struct PowerRule {
  bool enabled = true;
  double limit_w = 2000.0;
};

// h or b moved away from the value it settled at for the same power (wheel wear, a changed
// workpiece). The reference is the first valid estimate at least reference_after_s into a
// contact; a later valid estimate warns when it is beyond the band and beyond `sigmas` combined
// sds of the two, for hold_s. On the simulated cell settled h moves by < 0.1 % and b by a few
// % within a level, and a 10 % step of h is followed within 0.5 s.
struct DriftRule {
  bool enabled = true;
  double reference_after_s = 2.0;
  double stiffness_band = 0.10;
  double damping_band = 0.30;
  double sigmas = 3.0;
  double hold_s = 0.05;
};

// Two estimators of the same stream disagree beyond their combined uncertainty (sigmas combined
// sds) and beyond a relative floor (below it the difference does not matter to a user, and the
// sds of settled estimates are so small that model differences of 0.1 % would count), for
// hold_s. ukf, ukf-n, rls and rls-log agree on the simulated cell within 0.2 % (h) and 2 % (b).
struct DisagreementRule {
  bool enabled = true;
  double sigmas = 4.0;
  double stiffness_floor = 0.02;
  double damping_floor = 0.25;
  double hold_s = 0.5;
};

// The model no longer fits: an estimator's innovation RMSE over a window rises to `factor`
// times the best window of the same contact and above floor_n (the simulated cell's force
// noise is 0.02 N, its innovation RMSE 0.02-0.03 N).
struct FitRule {
  bool enabled = true;
  double window_s = 1.0;
  double factor = 3.0;
  double floor_n = 0.1;
};

// A source that stopped without FINISHED, or an estimator that stopped answering a source that
// still publishes, for silence_s of wall time (and, for an estimator, while the source's samples
// have gone silence_s of sample time past its last estimate).
// A source without samples for silence_s whose acquisition still publishes its RUNNING status
// (one heard within status_timeout_s) is alive, not silent: at --speed 0 it waits seconds for a
// slow reader's acknowledgements before its FINISHED. Unless that status counts more input
// silences (`silences`) than the status heard while its samples still came: a live sensor that
// stalled while the acquisition lives. So a stalled input is advised once the acquisition
// counted it (after its silence_timeout_s, 1 s, in the next status, within 1 s more), and a
// source whose process is gone once it sent neither for silence_s and status_timeout_s.
struct SilenceRule {
  bool enabled = true;
  double silence_s = 1.0;
  // More than twice the acquisition's 1 s status period (status_period_s), as the readers'
  // watchdog's lost_after (source_watchdog.hpp): one late status does not make a source silent.
  double status_timeout_s = 2.5;
};

struct AdvisorRules {
  ValidityRule validity;
  FeedRule feed;
  PowerRule power;
  DriftRule drift;
  DisagreementRule disagreement;
  FitRule fit;
  SilenceRule silence;
};

}  // namespace grindid::advisor
