# grindid-acquisition: one source publishing contact samples on rt/grindid/contact_samples.
# Every key is optional; command-line options override (--domain, --qos, --source, --input,
# --source-id, --seed, --speed, --wait-readers, --wait-timeout, --netft-address, --listen).
dds:
  domain: 0
  qos_file: qos.xml                   # relative to this file; else FASTRTPS_DEFAULT_PROFILES_FILE
  participant_profile: grindid_participant

service:
  source: sim                         # sim, replay, netft, stream, or live (live.inputs)
  input_file: ""                      # replay: CSV file (relative to this file), or --input
  source_id: ""                       # empty: sim-<seed> / replay-<file stem>
  speed: 1.0                          # 1 real time, 2 twice as fast, 0 as fast as readers allow
  wait_readers: 0                     # matched sample readers to wait for before publishing
  wait_timeout_s: 10.0                # ... and how long (then exit 1)
  ack_timeout_s: 10.0                 # wait for acknowledgements before FINISHED
  stop_ack_timeout_s: 0.5             # ... at most this long after SIGTERM (exit within 2 s)
  history_s: 60.0                     # samples kept for late / restarted readers, in s
  history_rate_hz: 0                  # ... at this rate (0: simulation.sample_rate_hz)
  queue_s: 30.0                       # queue sensor loop -> DDS writer, in s at the same rate;
                                      # full: real time drops and counts, --speed 0 waits
  ack_stall_timeout_s: 10.0           # --speed 0: longest wait for a reader's acknowledgements
  status_period_s: 1.0                # SourceStatusV3_ period (also while waiting before FINISHED)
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

# Live sources (--source netft / stream / live). --netft-address HOST[:PORT] sets (or adds, first)
# the netft input, --listen URL or --input - the stream input. With both, the netft input is the
# force input and sets the clock; the stream supplies motion (alignment rule: README "Live sources").
live:
  # inputs:
  #   - kind: netft
  #     address: 192.168.1.1            # HOST[:PORT], port default 49152
  #     counts_per_force: 1000000       # the sensor's calibration (its web page lists them)
  #     counts_per_torque: 1000000
  #     normal_axis: z                  # x, y, z, -x, -y, -z: the contact normal
  #     force_offset_n: 0               # a fixed tare subtracted; 0 publishes exactly what was sent
  #     clock: sensor                   # sensor: ft_sequence / ft_rate_hz; arrival: receive time
  #     ft_rate_hz: 7000                # the sensor's internal sample rate
  #     contact_min_force_n: 0.5        # in_contact = F > this
  #   - kind: stream                    # motion (and power) from a DAQ, columns per input:
  #     listen: tcp://0.0.0.0:5000      # or udp://HOST:PORT, or "-" for standard input
  max_staleness_s: 0.05               # motion older than this makes a sample stale
  on_stale: force_only                # stale: publish with motion NaN, or hold (not published)
  on_bad_input: skip                  # malformed / lost / duplicate / late / sensor error: or stop
  silence_timeout_s: 1.0              # an input without data this long counts a silence
  on_silence: wait                    # wait (netft: request the stream again), or stop
  on_disconnect: stop                 # a TCP peer that goes away ends the stream, or wait
