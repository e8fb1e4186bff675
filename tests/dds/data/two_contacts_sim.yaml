# Two passes (500 W, then 1500 W) of 0.5 s contact each: the second contact reopens every
# estimator's covariance, so the status has a reopened count to carry.
simulation:
  seed: 6
  approach_s: 0.3
  engagement_s: 0.2
  contact_s: 0.5
  disengagement_s: 0.2
  gap_s: 0.3
  levels:
    - {power_w: 500, stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
    - {power_w: 1500, stiffness: 1.79e4, damping: 257.8, target_force_n: 30}
service:
  speed: 0
  wait_timeout_s: 15
