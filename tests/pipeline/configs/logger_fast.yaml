# The logger of the blackbox tests: small batches and a short progress period, so a SIGTERM
# mid-run meets uncommitted rows and the log has progress lines.
logger:
  batch_rows: 500
  batch_interval_ms: 100
  progress_interval_s: 0.5
