# grindid-estimator: one estimator instance on rt/grindid/contact_samples.
# Command-line options override (--domain, --qos, --id, --algorithm, --source-id,
# --exit-when-finished, --skip-no-contact, --wait-readers, --wait-timeout).
dds:
  domain: 0
  qos_file: qos.xml                   # relative to this file; else FASTRTPS_DEFAULT_PROFILES_FILE
  participant_profile: grindid_participant

# Keys are the EstimatorConfig field names (see configs/offline.yaml for every tuning key).
estimator:
  id: ukf-1
  algorithm: ukf                      # ukf, ukf-n, rls, rls-log
  force_noise_sd: 0.02

service:
  source_id: ""                       # follow only this source; empty: the first one seen
  exit_when_finished: false           # exit after the source's FINISHED, every sample answered
  source_lost_grace_s: 30.0           # with exit_when_finished: give up (exit code 3) on a source
                                      # that sent nothing this long without FINISHED
  skip_no_contact: false              # answer in_contact=false samples without an update
  status_period_s: 1.0                # EstimatorStatusV3_ period
  progress_period_s: 5.0              # progress log period
  ack_timeout_s: 10.0                 # wait for acknowledgements before the final status
  stop_ack_timeout_s: 0.5             # ... at most this long after SIGTERM (exit within 2 s)
  wait_readers: 0                     # estimate readers (e.g. the logger) to wait for first
  wait_timeout_s: 10.0                # ... and how long (then exit 1)
  checkpoint_dir: checkpoints         # filter-state checkpoints <dir>/<id>.checkpoint, relative
                                      # to the working directory; "" turns them off
  checkpoint_period_s: 1.0            # ... rewritten this often while samples are answered
  # The estimates writer keeps estimates_history estimates for readers that join late or come
  # back (the logger restarted), in estimates_history / estimate_batch batches. A batch of a
  # real-time stream holds one estimate, so 16 keeps 30720 batches: 60 s at 512 Hz. At speed 0
  # (replay, the demo) the batches are full, and each write costs about as much as a batch of
  # one: 256 (--estimate-batch) writes 16 times fewer, keeping 1920 batches (3.75 s of a
  # real-time stream). Either way the history stays within about 50 MB.
  estimate_batch: 16                  # at most this many estimates per EstimateBatch_ (1-256)
  estimates_history: 491520           # estimates kept for late readers
