# grindid-report: how the estimators are compared. Every key is optional; these are the defaults.

# Settled window: the last 5 % of each contact segment (power level), ending at the estimator's
# last clean update when the segment ends in alarms, rejections or skips (the lift-off; at most
# 1 s is cut). The settled value is the mean of the estimate there (the rule of grindid_analysis'
# settled_by_segment; settled.hpp says why).
settled_fraction: 0.05

# Settling time: from engagement until the estimate stays within +-2 % of its settled value.
settling_band: 0.02

# Two-sided level of every interval. Intervals divide by an effective sample size
# n_eff = n / tau (integrated autocorrelation time, Geyer's initial monotone sequence), because
# consecutive estimates are far from independent.
confidence: 0.95

# Jitter ("vibration and instability"): RMS of the estimate minus its centred moving mean over
# this window, in the settled window, relative to the settled value.
jitter_window_s: 0.5

# Contact runs shorter than this are detection blips, not power levels.
min_segment_s: 0.5

plots:
  enabled: true
  gnuplot: gnuplot        # program name or path (Debian package gnuplot-nox)
  terminal: pngcairo      # falls back to png when this gnuplot lacks cairo
  width: 1100             # pixels
  height: 520
  max_points: 6000        # per series; longer series are thinned by a fixed stride
  nis_window_s: 0.5       # NIS is drawn as a moving mean over this window
