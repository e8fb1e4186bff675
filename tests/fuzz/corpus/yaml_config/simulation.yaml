simulation:
  exponent: 1.5
  contact_s: 2
  seed: 7
  levels:
    - {power_w: 500, stiffness: 1.64e4, damping: 222.2, target_force_n: 20}
    - {power_w: 3000, stiffness: 2.19e4, damping: 373.2, target_force_n: 30}
input:
  columns:
    time: {name: t}
    penetration: {name: x_m}
    force: {name: F_N}
