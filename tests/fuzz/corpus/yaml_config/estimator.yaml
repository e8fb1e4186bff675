estimator:
  id: ukf-1
  algorithm: ukf
  exponent: 1.5
  force_noise_sd: 0.05
