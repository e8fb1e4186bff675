# grindid-offline on a raw rig recording: accelerometer, depth gauge and dynamometer instead of
# a penetration and its rate. The estimators, output, analysis and run sections are those of
# configs/offline.yaml (a test keeps them equal); only `input` differs.
#   grindid-offline --write-sim rig.csv --raw --flexible          # a simulated raw recording
#   grindid-offline --config configs/offline-rig.yaml --input rig.csv --output estimates.csv
# Unknown or missing keys are errors naming file, line and key.

input:
  # Each role: {name: CSV header, scale: factor that brings the column to SI}. The preprocessing
  # then builds (x, x-dot, F, in contact) for the estimators (common/preprocess).
  columns:
    time:         {name: t,        scale: 1.0}      # s, strictly increasing
    # Motion, by fusion: the depth gauge gives x below the crossover (static depth, slow form
    # variation), the accelerometer above it (the vibration that makes b visible), through an
    # exactly complementary filter pair; x-dot comes from the same pair.
    acceleration: {name: az_g,     scale: 9.80665}  # g -> m/s^2, along the normal (into the part)
    # um -> m: the penetration seen through the gauge's first-order lag (5 Hz bandwidth). Below
    # the crossover that lag acts as a delay of its time constant 1 / (2 pi 5 Hz) = 31.8 ms,
    # which delay_s compensates (the gauge is read that much later, aligned with the others).
    displacement: {name: gauge_um, scale: 1.0e-6, delay_s: 0.0318}
    # The dynamometer's normal axis, N. Its drifting offset is removed by force_offset below.
    force:        {name: Fz_N,     scale: 1.0}
    power:        {name: P_W}                       # W; labels the table rows
    # No in_contact column: the contact detector decides from the tared force and x.
    # Truth of a simulated recording (adds a truth column and errors to the table).
    true_stiffness: {name: h_true}
    true_damping:   {name: b_true}
    true_exponent:  {name: n_true}
    # A dynamometer / accelerometer whose axes are not aligned with the contact normal: map the
    # three axes and give the normal in the sensor frame instead of `force` / `acceleration`:
    #   force_x: {name: Fx_N}
    #   force_y: {name: Fy_N}
    #   force_z: {name: Fz_N}
    #   acceleration_x: {name: ax_g, scale: 9.80665}
    #   acceleration_y: {name: ay_g, scale: 9.80665}
    #   acceleration_z: {name: az_g, scale: 9.80665}
  # normal: [0, 0, 1]            # with the _x/_y/_z roles: unit vector into the workpiece
  # A charge amplifier drifts: `auto` fits offset + drift on the samples out of contact and
  # extrapolates it through each contact (none: no tare; a number: subtract that many N).
  force_offset: auto
  # Sensors faster than the estimators' rate: decimate with an anti-alias low-pass, e.g. a
  # 2048 Hz recording to 512 Hz (0 = keep the input rate).
  output_rate_hz: 0
  on_malformed: skip
  # Contact rule (no in_contact column): on above contact_min_force_n of tared force with
  # x > contact_min_penetration_m, off below contact_release_force_n. The hysteresis matters on
  # a raw recording: as the tool lifts off, the tared force crosses the threshold with the
  # dynamometer's noise and the last ringing of the robot's mode on it, and without it about
  # one lift in ten splits off a few-sample "contact" of its own.
  contact_min_penetration_m: 1.0e-6
  contact_min_force_n: 0.5
  contact_release_force_n: 0.3
  contact_min_duration_s: 0.02   # as in offline.yaml

# One entry per estimator instance. Keys are the EstimatorConfig field names; any key left out
# takes its default (common/estimation/include/grindid/estimation/estimator.hpp explains each).
# The values written here are those defaults, except where a comment says otherwise.
estimators:
  # The paper's filter: UKF on [h, b] with n fixed.
  - id: ukf
    algorithm: ukf
    exponent: 1.0                  # fixed n (set it to the material's n)
    initial_stiffness: 1.0e4       # N/m^n; right order of magnitude matters more than value
    initial_damping: 100.0         # N*s/m^(n+1)
    initial_stiffness_sd: 1.0e4
    initial_damping_sd: 2.0e3      # wide: the prior must not pull the first contact's b
    stiffness_process_rel: 1.0e-7  # relative random walk per sample: a memory of ~20 s for h
    damping_process_rel: 1.0e-4    # ... ~8-25 s for b (seen only through x-dot); changes are
                                   # followed through the detectors below, not the walks
    force_noise_sd: 0.025          # N: sensor noise plus the penetration noise seen through h
    alpha: 1.0e-3                  # Merwe sigma-point spread
    beta: 2.0                      # 2 is optimal for Gaussian priors
    kappa: 0.0
    min_penetration_m: 1.0e-6      # update only while x > x_min ...
    min_force_n: 0.5               # ... and F > F_min
    nis_gate: 25.0                 # reject a sample whose NIS exceeds this (<= 0: no gate)
    huber_threshold: 3.0           # innovations beyond 3 sd are fused with a bounded weight
    change_detection_samples: 64   # one-sided innovations this long are a real change, not a burst;
                                   # 0 also turns off the detector of a step of b alone
    contact_reopen_rel: 0.3        # a new contact widens the relative sd of h and b by this
    # Residual dynamometer offset f0 as an extra state (ukf, ukf-n, rls; not rls-log):
    # estimate_force_offset: false   # true: F = h x^n + b x^n x-dot + f0 (0.5 N is ~3 % of h)
    # initial_force_offset_sd: 1.0   # N (f0 starts at 0)
    # force_offset_process_sd: 1.0e-4  # N per sample random walk: follows a slow drift
    # The force channel's rail, N (F after scale and tare); a sample at or beyond it is
    # flagged saturated, counted and never fused. Set it a little inside the true rail:
    # force_saturation_n: 0.0        # 0 = off
    # Innovation monitors (flag only, nothing fused changes), over ~1 s of contact:
    # nis_alarm_mean: 2.0            # mean NIS above this: flag nis_high (sd too small)
    # correlation_alarm: 0.5         # lag-1 innovation correlation above this: flag correlated
    # innovation_monitor_samples: 512  # window of both; 0 disables them

  # UKF on [h, b, n]: n estimated too, clamped to [exponent_min, exponent_max].
  - id: ukf-n
    algorithm: ukf-n
    exponent: 1.0                  # initial n
    exponent_min: 1.0
    exponent_max: 2.0
    initial_exponent_sd: 0.3
    exponent_process_sd: 1.0e-7    # n is a material constant: practically no walk
    # Relative walks: the same tuning at n = 1 (h ~ 2e4) and n = 1.5 (h ~ 6e5). An absolute
    # walk tuned for n = 1 left b lagging the rising levels at n = 1.5 (low at every level).
    stiffness_process_rel: 1.0e-7
    damping_process_rel: 1.0e-4
    force_noise_sd: 0.025

  # Recursive least squares on F = h x^n + b x^n x-dot, n fixed, exponential forgetting.
  - id: rls
    algorithm: rls
    exponent: 1.0
    forgetting_factor: 0.9999      # memory ~20 s at 512 Hz
    max_covariance_trace: 10.0     # wind-up guard on the scaled covariance
    force_noise_sd: 0.025          # only scales the reported NIS

  # RLS on ln F = ln h + n ln x + ln(1 + (b/h) x-dot): estimates n as well.
  - id: rls-log
    algorithm: rls-log
    exponent: 1.0                  # initial n
    exponent_min: 1.0
    exponent_max: 2.0
    forgetting_factor: 0.9999      # for b/h
    stiffness_forgetting_factor: 0.99999  # for ln h (a new level reopens it)
    exponent_forgetting_factor: 0.99999  # for n
    max_covariance_trace: 10.0
    force_noise_sd: 0.025

output:
  decimation: 1                    # write every k-th sample's estimates (--decimation overrides)

analysis:
  # Settled estimate = mean of the last 5 % of each segment's samples, ending at the estimator's
  # last clean update when the segment ends in alarms, rejections or skips (the lift-off; at
  # most 1 s is cut). Why: common/analysis/include/grindid/analysis/settled.hpp.
  settled_fraction: 0.05

run:
  progress_interval_s: 2.0         # progress line period on long files
  skip_no_contact: false           # true: rows with in_contact 0 are answered without an update
