# A real-time stream long enough to kill an estimator in the middle and restart it (three power
# levels, 3 s of contact each: about 11.4 s and 5800 samples, within the samples writer's 8192
# deep durable history).
simulation:
  exponent: 1.0
  approach_s: 0.2
  engagement_s: 0.2
  contact_s: 3.0
  disengagement_s: 0.2
  gap_s: 0.2
  seed: 11
  levels:
    - {power_w: 500,  stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
    - {power_w: 1000, stiffness: 1.72e4, damping: 260.0, target_force_n: 30}
    - {power_w: 2000, stiffness: 1.83e4, damping: 310.2, target_force_n: 40}
