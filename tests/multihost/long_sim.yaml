# One 500 W pass with 8 s of contact (about 4500 samples): at twice real time the stream lasts
# about 4.5 s, long enough to kill a discovery server or cut a link in the middle of it.
simulation:
  seed: 11
  approach_s: 0.3
  engagement_s: 0.2
  contact_s: 8.0
  disengagement_s: 0.2
  gap_s: 0.2
  levels:
    - {power_w: 500, stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
service:
  speed: 2
  wait_timeout_s: 30
  ack_timeout_s: 30
