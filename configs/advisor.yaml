# grindid-advisor: the force controller's contact model (rt/grindid/contact_model) and the
# process advisories (rt/grindid/advisories). Command-line options override (--domain, --qos,
# --feed-estimator, --power-limit, --exit-after). Every key below is at its default; the
# reasoning for each default is in common/advisor/include/grindid/advisor/advisor_rules.hpp.
dds:
  domain: 0
  qos_file: qos.xml                   # relative to this file; else FASTRTPS_DEFAULT_PROFILES_FILE
  participant_profile: grindid_participant

service:
  stop_ack_timeout_s: 5.0             # at the stop, wait this long at most for the readers to
                                      # acknowledge the advisories (the logger, stopped after
                                      # the advisor, may be seconds behind at --speed 0)

advisor:
  # When a model is valid for a controller: in contact, settled, certain enough.
  validity:
    settle_s: 0.25                    # sample time into a contact before a model is valid
    max_stiffness_rel_sd: 0.02        # sd(h) / h above this: invalid ("uncertain")
    max_damping_rel_sd: 1.0           # sd(b) / |b| above this: invalid
  # Which estimator feeds the controller.
  feed:
    estimator_id: ""                  # an estimator id; empty: the smallest innovation RMSE
    window_s: 1.0                     # ... over this window of sample time
    switch_margin: 0.1                # switch only to one better by this share
  # Grinding power above what the paper advises (surface damage such as burning above 2000 W).
  power:
    enabled: true
    limit_w: 2000.0                   # warn once per power level above this
  # h or b away from the value it settled at for the same power (wheel wear, a new workpiece).
  drift:
    enabled: true
    reference_after_s: 2.0            # the reference: first valid estimate this far into a contact
    stiffness_band: 0.10              # warn beyond +-10 % of the reference h ...
    damping_band: 0.30                # ... or +-30 % of the reference b
    sigmas: 3.0                       # ... and beyond this many combined sds
    hold_s: 0.05                      # ... for this long (sample time)
  # Two estimators of one stream disagreeing beyond their combined uncertainty.
  disagreement:
    enabled: true
    sigmas: 4.0                       # combined sds
    stiffness_floor: 0.02             # and at least 2 % apart (h) ...
    damping_floor: 0.25               # ... or 25 % apart (b)
    hold_s: 0.5                       # for this long
  # The model no longer fits the force: innovation RMSE rising within a contact.
  fit:
    enabled: true
    window_s: 1.0                     # RMSE over windows of this much sample time
    factor: 3.0                       # warn at this many times the contact's best window ...
    floor_n: 0.1                      # ... when also above this, N
  # A source that stopped without FINISHED, or an estimator that stopped answering (alarm).
  # A source without samples whose acquisition still sends its RUNNING status is alive (at
  # --speed 0 it waits for slow readers' acknowledgements before FINISHED), unless that status
  # counts more input silences (SourceStatusV3_.silences) than while its samples came: a live
  # sensor stalled. No sample for silence_s and no status for status_timeout_s: silent.
  silence:
    enabled: true
    silence_s: 1.0                    # wall time without a sample
    status_timeout_s: 2.5             # ... and without a RUNNING status (status every 1 s)
