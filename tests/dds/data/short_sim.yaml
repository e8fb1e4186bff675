# One 500 W pass with 1 s of contact: a complete stream of under 1000 samples for the pipeline
# tests (approach and gap keep samples outside contact in the stream too).
simulation:
  seed: 5
  approach_s: 0.3
  engagement_s: 0.2
  contact_s: 1.0
  disengagement_s: 0.2
  gap_s: 0.2
  levels:
    - {power_w: 500, stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
service:
  speed: 0
  wait_timeout_s: 15
