# A short real-time stream (speed 10, ~0.4 s) whose last acknowledgements never come (a reader
# that never acknowledges): the acquisition waits ack_timeout_s before its FINISHED, sending its
# RUNNING status every status_period_s meanwhile.
simulation:
  seed: 6
  approach_s: 0.3
  engagement_s: 0.2
  contact_s: 3.0
  disengagement_s: 0.2
  gap_s: 0.2
  levels:
    - {power_w: 500, stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
service:
  speed: 10
  wait_timeout_s: 15
  ack_timeout_s: 2.0
  status_period_s: 0.2
