input:
  columns:
    time: {name: t}
    penetration: {name: x_m}
    velocity: {name: xdot}
    force: {name: F_N}
    power: {name: P_W}
    in_contact: {name: contact}
  on_malformed: skip
estimators:
  - {id: ukf, algorithm: ukf, force_noise_sd: 0.02}
  - {id: ukf-n, algorithm: ukf-n, initial_exponent_sd: 0.2}
  - {algorithm: rls, forgetting_factor: 0.999}
  - {algorithm: rls-log}
output: {decimation: 4}
analysis: {settled_fraction: 0.2}
run: {progress_interval_s: 2, skip_no_contact: true}
