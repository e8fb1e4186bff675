# The reader-hostage run: the fault-injection stream (about 11 s at --speed 1, 5734 samples) with
# a samples history of only 2 s, so a reader that never acknowledges would fill a blocking
# history within 2 s of the start instead of after the default 60 s.
service:
  history_s: 2.0
  # The foreign reader never acknowledges: the final wait for it gives up after this.
  ack_timeout_s: 2.0
simulation:
  exponent: 1.0
  approach_s: 0.2
  engagement_s: 0.2
  contact_s: 2.0
  disengagement_s: 0.2
  gap_s: 0.2
  seed: 11
  levels:
    - {power_w: 500,  stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
    - {power_w: 1000, stiffness: 1.72e4, damping: 260.0, target_force_n: 30}
    - {power_w: 2000, stiffness: 1.83e4, damping: 310.2, target_force_n: 40}
    - {power_w: 3000, stiffness: 1.95e4, damping: 350.0, target_force_n: 50}
