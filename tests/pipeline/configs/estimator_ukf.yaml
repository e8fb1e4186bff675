# The ukf of the blackbox tests; the same entry as in offline_pair.yaml (compared bit for bit).
estimator:
  id: ukf
  algorithm: ukf
  force_noise_sd: 0.02
service:
  progress_period_s: 2.0
