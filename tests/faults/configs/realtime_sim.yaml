# The fault-injection runs: four power levels, 2 s of contact each, about 11 s at --speed 1 (5734
# samples at 512 Hz), long enough to kill a process mid-run and restart it 5 s later while the
# stream goes on.
service:
  # A killed reader stays matched until its lease expires (20 s by default), and the final wait
  # for its acknowledgements cannot succeed: the acquisition gives up after this and ends.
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
