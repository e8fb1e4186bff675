# grindid-acquisition: one source publishing contact samples on rt/grindid/contact_samples.
# Every key is optional; command-line options override (--domain, --qos, --source, --input,
# --source-id, --seed, --speed, --wait-readers, --wait-timeout).
dds:
  domain: 0
  qos_file: qos.xml                   # relative to this file; else FASTRTPS_DEFAULT_PROFILES_FILE
  participant_profile: grindid_participant

service:
  source: sim                         # sim or replay
  input_file: ""                      # replay: CSV file (relative to this file), or --input
  source_id: ""                       # empty: sim-<seed> / replay-<file stem>
  speed: 1.0                          # 1 real time, 2 twice as fast, 0 as fast as readers allow
  wait_readers: 0                     # matched sample readers to wait for before publishing
  wait_timeout_s: 10.0                # ... and how long (then exit 1)
  ack_timeout_s: 10.0                 # wait for acknowledgements before FINISHED
  status_period_s: 1.0                # SourceStatus_ period
  progress_period_s: 2.0              # progress log period

# The simulated cell (keys: sim::SimulationConfig fields); defaults are the five Table 2 levels.
simulation:
  exponent: 1.0
  contact_s: 10.0
  seed: 1

# Replay column mapping, as in grindid-offline (this one reads the simulator's own CSV).
input:
  columns:
    time:        {name: t,       scale: 1.0}
    penetration: {name: x_m,     scale: 1.0}
    velocity:    {name: xdot,    scale: 1.0}
    force:       {name: F_N,     scale: 1.0}
    power:       {name: P_W}
    in_contact:  {name: contact}
  on_malformed: skip
