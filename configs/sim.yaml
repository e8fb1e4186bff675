# The simulated grinding cell (grindid-offline --write-sim FILE --sim-config configs/sim.yaml).
# Every key is optional; the values below are the defaults. Keys are sim::SimulationConfig
# field names; see common/sim/include/grindid/sim/grinding_simulator.hpp for the physics.
simulation:
  # One pass per power level; truth = the paper's Table 2, UKF column. h in N/m^n,
  # b in N*s/m^(n+1). target_force_n sets the static penetration x0 = (F/h)^(1/n).
  levels:
    - {power_w: 500,  stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
    - {power_w: 1500, stiffness: 1.79e4, damping: 257.8, target_force_n: 30}
    - {power_w: 2000, stiffness: 1.83e4, damping: 310.2, target_force_n: 40}
    - {power_w: 2500, stiffness: 1.97e4, damping: 346.8, target_force_n: 50}
    - {power_w: 3000, stiffness: 2.19e4, damping: 373.2, target_force_n: 60}
  exponent: 1.0                 # Hunt-Crossley n of every level (second scenario: 1.5)
  sample_rate_hz: 512           # as the paper's acquisition

  # Timeline of each pass, seconds: approach -> engagement (ramp in) -> contact ->
  # disengagement (ramp out) -> gap (retract).
  approach_s: 1.0
  engagement_s: 0.5
  contact_s: 10.0
  disengagement_s: 0.5
  gap_s: 1.0
  clearance_m: 0.002            # tool distance from the surface between passes
  lead_in_s: 0.0                # free air before the first approach (a rig recording: a few s)

  # Slow variation of the static penetration along the pass (surface form, path tracking):
  # x0 * (1 + depth_variation * sin(2 pi depth_variation_hz t)). It spreads log x, which is
  # what lets ukf-n / rls-log tell n from h.
  depth_variation: 0.1
  depth_variation_hz: 0.3

  # Contact vibration in x. Wheel tone at the spindle speed, robot structural mode with a slow
  # amplitude beat; together ~5.5 cm/s rms x-dot, which makes b identifiable to a few % per pass.
  wheel_rpm: 3225               # 53.75 Hz
  wheel_amplitude_m: 1.0e-4
  robot_mode_hz: 22.0
  robot_mode_amplitude_m: 5.0e-4
  robot_mode_modulation: 0.2    # relative depth of the beat
  robot_mode_modulation_hz: 0.35

  # White Gaussian sensor noise (standard deviations).
  force_noise_sd_n: 0.02
  penetration_noise_sd_m: 1.0e-6
  velocity_noise_sd_mps: 5.0e-4

  # Flexible-manipulator mode (--flexible): the tool tip as the robot's mode (free frequency
  # robot_mode_hz) in series with the contact; x, x-dot and F come from that dynamics.
  flexible_manipulator: false
  tool_mass_kg: 10.0            # modal mass of the tool tip
  robot_damping_ratio: 0.05     # of the free mode

  # Raw sensor channels (--raw; the contact normal is the sensors' z axis).
  gauge_bandwidth_hz: 5.0       # depth gauge: first-order lag of the penetration ...
  gauge_noise_sd_m: 1.0e-6      # ... plus this noise
  acceleration_noise_sd_g: 2.0e-4  # accelerometer noise per axis
  transverse_amplitude_m: 2.0e-5   # spindle imbalance: circle across the normal, wheel frequency
  tangential_force_ratio: 0.4   # grinding force along the feed, per N of normal force
  # Dynamometer offset per axis: w_i (force_offset_n + force_drift_n_per_s t) + force_wander_n
  # sin(2 pi t / force_wander_period_s + 2 pi i / 3), w = 0.5, -0.8, 1 (force_noise_sd_n noise).
  force_offset_n: 3.0
  force_drift_n_per_s: 0.02
  force_wander_n: 0.2
  force_wander_period_s: 300.0

  seed: 1                       # same seed, same file
