# About 4 s of real-time stream, long enough for a second estimator to join while it runs.
simulation:
  seed: 6
  approach_s: 0.3
  engagement_s: 0.2
  contact_s: 3.0
  disengagement_s: 0.2
  gap_s: 0.2
  levels:
    - {power_w: 1500, stiffness: 1.79e4, damping: 257.8, target_force_n: 30}
service:
  speed: 1
  wait_timeout_s: 15
