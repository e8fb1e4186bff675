# grindid-offline: every estimator below runs over the same contact CSV, side by side.
#   grindid-offline --write-sim sim.csv                 # a simulated file to try it on
#   grindid-offline --config configs/offline.yaml --input sim.csv --output estimates.csv
# Unknown or missing keys are errors naming file, line and key.

# Which CSV columns hold which signal, and the factor that brings each to SI units
# (e.g. a penetration in mm: {name: x_mm, scale: 1.0e-3}). These match the simulator's CSV.
input:
  columns:
    time:        {name: t,    scale: 1.0}    # s, strictly increasing
    penetration: {name: x_m,  scale: 1.0}    # m, > 0 in contact
    velocity:    {name: xdot, scale: 1.0}    # m/s; optional: absent -> differentiated from x
    force:       {name: F_N,  scale: 1.0}    # N, normal contact force
    power:       {name: P_W}                 # W; optional, labels the table rows
    in_contact:  {name: contact}             # 0/1; optional: absent -> x > x_min and F > F_min
    # Truth, used when the file has these columns (simulated files): adds a truth column and
    # the errors to the table. A recording without them is read as usual.
    true_stiffness: {name: h_true}
    true_damping:   {name: b_true}
    true_exponent:  {name: n_true}
    # A cell's raw channels instead of penetration/velocity (README "Preprocessing"). Motion:
    # penetration [+ velocity] | displacement | acceleration + displacement (fusion) |
    # acceleration + nominal_depth_m. delay_s: the sensor's known delay, compensated (s, 0..1).
    # displacement: {name: depth_um, scale: 1.0e-6, delay_s: 0.02}  # gauge / robot position
    # acceleration: {name: a_g, scale: 9.80665}       # along the contact normal, m/s^2
    # acceleration_x: {name: ax}                      # ... or components, with `normal`
    # force_x: {name: Fx, delay_s: 0.001}             # force components, with `normal`
    # force_y: {name: Fy, delay_s: 0.001}
    # force_z: {name: Fz, delay_s: 0.001}
  # normal: [0, 0, 1]            # contact normal in the sensor frame, for the _x/_y/_z roles
  # nominal_depth_m: 1.0e-3      # static depth when there is an acceleration but no displacement
  # crossover_hz: 2.0            # fusion: gauge below, accelerometer above (transition 1-3 Hz);
  #                              # look-ahead ~5.5 s / crossover_hz
  # output_rate_hz: 512          # decimate a faster sensor (an integer divisor of its rate);
  #                              # 0 = the input rate
  # force_offset: none           # none | auto (tare out of contact, follows drift) | <newtons>
  # tare_memory_s: 4.0           # auto: memory of the offset line fit (s out of contact)
  # tare_guard_s: 0.2            # auto: samples this soon after a contact are not used
  # Malformed rows (wrong field count, not a number, NaN/Inf, time not increasing, contact not
  # 0/1): skip = log each with its line and count them; fail = stop at the first one.
  on_malformed: skip
  # Without a velocity column: zero-phase low-pass (Hz) after a 7-point central difference.
  velocity_filter_cutoff_hz: 100
  # Contact rule when there is no in_contact column (also used to find contact segments).
  contact_min_penetration_m: 1.0e-6
  contact_min_force_n: 0.5
  # Hysteresis: contact ends below this force (left out: contact_min_force_n). On a raw
  # recording the tared force crosses one threshold several times with the dynamometer's noise
  # as the tool lifts off; a single threshold would split off a few-sample "contact".
  contact_release_force_n: 0.3
  contact_min_duration_s: 0.02   # a change of contact must hold this long (10 samples at 512 Hz)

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
