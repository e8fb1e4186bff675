# A short simulated stream for the blackbox tests: two power levels, 1.5 s of contact each
# (about 2400 samples). Only `simulation:`, so grindid-offline --sim-config reads it as well;
# the tests give the acquisition --speed and --wait-readers on the command line.
simulation:
  exponent: 1.0
  approach_s: 0.2
  engagement_s: 0.2
  contact_s: 1.5
  disengagement_s: 0.2
  gap_s: 0.2
  seed: 7
  levels:
    - {power_w: 500,  stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
    - {power_w: 2000, stiffness: 1.83e4, damping: 310.2, target_force_n: 40}
