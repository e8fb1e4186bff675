# grindid-launch on the short simulation: the demo's layout in a few seconds. The tests give
# --domain, --set db=FILE and --set checkpoints=FOLDER.
stop_timeout_s: 10
finish_timeout_s: 60
vars:
  db: grindid-short.db
  checkpoints: grindid-short-checkpoints
  speed: "0"
processes:
  - name: logger
    executable: grindid-logger
    args: [--config, "${CONFIG_DIR}/logger_fast.yaml", --db, "${db}", --overwrite]
    role: recorder
  - name: ukf
    executable: grindid-estimator
    args: [--config, "${CONFIG_DIR}/estimator_ukf.yaml", --exit-when-finished,
           --wait-readers, "2", --checkpoint-dir, "${checkpoints}"]
    role: worker
  - name: rls
    executable: grindid-estimator
    args: [--config, "${CONFIG_DIR}/estimator_rls.yaml", --exit-when-finished,
           --wait-readers, "2", --checkpoint-dir, "${checkpoints}"]
    role: worker
  - name: advisor
    executable: grindid-advisor
    role: service
  - name: acquisition
    executable: grindid-acquisition
    args: [--config, "${CONFIG_DIR}/short_sim.yaml", --speed, "${speed}", --wait-readers, "4",
           --wait-timeout, "30"]
    role: source
after:
  - name: summary
    executable: grindid-summary
    args: [--db, "${db}"]
    pass_domain: false
