# grindid-acquisition --source replay of the simulator's CSV, mapped as in offline_pair.yaml.
service:
  source: replay
  speed: 0
  wait_timeout_s: 20
input:
  columns:
    time:        {name: t,       scale: 1.0}
    penetration: {name: x_m,     scale: 1.0}
    velocity:    {name: xdot,    scale: 1.0}
    force:       {name: F_N,     scale: 1.0}
    power:       {name: P_W}
    in_contact:  {name: contact}
  on_malformed: fail
