# The grindid demo: the simulated cell (five power levels, Table 2 truth) identified online by a
# UKF and an RLS estimator, the advisor publishing the contact model and its advisories (the
# powers above 2000 W), everything recorded by the logger, and at the end the settled estimates
# per power level next to the simulator's truth, read back from the database.
#
#   grindid-launch configs/demo.yaml                      # as fast as the estimators keep up
#   grindid-launch configs/demo.yaml --set speed=1        # real time (about 65 s)
#   grindid-launch configs/demo.yaml --set db=/tmp/x.db --domain 9
#
# Relative executables are found next to grindid-launch; ${CONFIG_DIR} is this folder.
domain: 7                   # every child gets --domain 7 (grindid-launch --domain overrides)
stop_timeout_s: 10          # SIGTERM -> SIGKILL grace on Ctrl-C
finish_timeout_s: 120       # estimators must finish this soon after the acquisition ended
vars:
  db: grindid-demo.db       # relative to the working directory; replaced on every run
  speed: "0"                # 0: as fast as the readers allow; 1: real time
processes:
  - name: logger
    executable: grindid-logger
    args: [--config, "${CONFIG_DIR}/logger.yaml", --db, "${db}", --overwrite]
    role: recorder          # SIGTERMed last: drains its readers, commits, closes the run
  - name: ukf
    executable: grindid-estimator
    # Waits for its two estimate readers (logger, advisor): a stream at --speed 0 can be
    # answered before their readers are matched, and an estimator that has exited sends nothing.
    # Batches of up to 256 estimates: at speed 0 16 times fewer writes than the default 16; in
    # real time (speed=1) a batch holds one estimate either way, and the history kept for a
    # restarted logger is then 1920 batches, 3.75 s (configs/estimator.yaml).
    args: [--config, "${CONFIG_DIR}/estimator.yaml", --id, ukf, --algorithm, ukf,
           --exit-when-finished, --wait-readers, "2", --wait-timeout, "30",
           --estimate-batch, "256"]
    role: worker            # exits by itself once every sample is answered
    # When it fails (non-zero exit or a signal): no (the default: report it, the cell runs on
    # without this worker and grindid-launch exits 1) or on-failure (start it again).
    restart: no
    # restart: on-failure
    # restart_backoff_s: 1    # wait before the first restart; doubled each time (at most 60 s)
    # restart_limit: 3        # restarts before it counts as failed for good
  - name: rls
    executable: grindid-estimator
    args: [--config, "${CONFIG_DIR}/estimator.yaml", --id, rls, --algorithm, rls,
           --exit-when-finished, --wait-readers, "2", --wait-timeout, "30",
           --estimate-batch, "256"]
    role: worker
  - name: advisor
    executable: grindid-advisor
    args: [--config, "${CONFIG_DIR}/advisor.yaml"]
    role: service           # runs until SIGTERMed once the estimators finished, before the
                            # logger, so the logger records its last advisories
  - name: acquisition
    executable: grindid-acquisition
    # Waits for the four sample readers (logger, ukf, rls, advisor) so no sample is published
    # unheard.
    args: [--config, "${CONFIG_DIR}/acquisition.yaml", --source, sim, --speed, "${speed}",
           --wait-readers, "4", --wait-timeout, "30"]
    role: source            # its end ends the run
after:
  - name: summary
    executable: grindid-summary
    args: [--db, "${db}"]
    pass_domain: false      # reads the database only, no DDS
