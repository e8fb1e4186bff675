# grindid-offline with the two estimators of estimator_ukf.yaml / estimator_rls.yaml, reading
# the simulator's CSV as grindid-acquisition --source replay does.
input:
  columns:
    time:        {name: t,       scale: 1.0}
    penetration: {name: x_m,     scale: 1.0}
    velocity:    {name: xdot,    scale: 1.0}
    force:       {name: F_N,     scale: 1.0}
    power:       {name: P_W}
    in_contact:  {name: contact}
  on_malformed: fail
estimators:
  - id: ukf
    algorithm: ukf
    force_noise_sd: 0.02
  - id: rls
    algorithm: rls
    force_noise_sd: 0.02
