# grindid-logger: records every grindid topic of a DDS domain into SQLite.
# Command-line options override: --db FILE, --domain N, --qos FILE.
dds:
  domain: 0                  # DDS domain id (0..232)
  qos_file: qos.xml          # Fast DDS profiles, relative to this file
logger:
  db: grindid.db             # SQLite file, relative to the working directory; appended to
  batch_rows: 2000           # commit a transaction after this many rows ...
  batch_interval_ms: 250     # ... or once its oldest row is this old
  max_backlog_rows: 500000   # disk full / I/O error: rows kept in memory and retried; beyond
                             # this many, newer rows are dropped and counted (logged, final line)
  retry_max_ms: 5000         # retries of a failed commit back off from 100 ms up to this
  final_commit_timeout_ms: 5000  # at stop with the disk still failing: retry this long, then
                                 # count what is left as dropped
  progress_interval_s: 2.0   # "stored N rows, rate, duplicates" log line
  drain_quiet_ms: 200        # at SIGINT/SIGTERM: take until every reader was quiet this long ...
  drain_timeout_ms: 1000     # ... but no longer (a source still streaming: stop anyway)
