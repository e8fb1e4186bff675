input:
  columns:
    time: {name: t, scale: 1.0e-3}
    acceleration: {name: az_g, scale: 9.80665}
    displacement: {name: gauge_um, scale: 1.0e-6, delay_s: 0.0318}
    force_x: {name: Fx}
    force_y: {name: Fy}
    force_z: {name: Fz}
  normal: [0, 0, 1]
  force_offset: auto
  tare_memory_s: 4.0
  crossover_hz: 2.0
  output_rate_hz: 512
estimators:
  - {id: ukf-offset, algorithm: ukf, estimate_force_offset: true}
