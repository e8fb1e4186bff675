# grindid-acquisition --source replay of a grindid export of the samples table (its SI columns
# by their names; the epoch column names the stream, see io/epoch_column.hpp).
service:
  source: replay
  speed: 0
  wait_timeout_s: 20
input:
  columns:
    time:        {name: stamp_s,          scale: 1.0}
    penetration: {name: penetration_m,    scale: 1.0}
    velocity:    {name: velocity_mps,     scale: 1.0}
    force:       {name: force_n,          scale: 1.0}
    power:       {name: power_setpoint_w}
    in_contact:  {name: in_contact}
  on_malformed: fail
