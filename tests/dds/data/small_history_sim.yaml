# --speed 0 with a samples history of only 64 samples (0.125 s at 512 Hz) under a stream of
# ~2500: the writer's KEEP_LAST history would overwrite samples the readers have not
# acknowledged yet if the acquisition did not wait for their acknowledgements every 32 samples.
simulation:
  seed: 5
  approach_s: 0.3
  engagement_s: 0.2
  contact_s: 4.0
  disengagement_s: 0.2
  gap_s: 0.2
  levels:
    - {power_w: 500, stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
service:
  speed: 0
  wait_timeout_s: 15
  history_s: 0.125
