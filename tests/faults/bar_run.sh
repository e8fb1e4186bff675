#!/usr/bin/env bash
# Issue bar, by hand (about 90 s; not in ctest): the demo's five levels in real time (65 s), the
# logger SIGKILLed mid-run and restarted 5 s later on the same database, and separately the ukf
# estimator SIGKILLed and restarted with the same id. Checks at the end: every sample stored
# exactly once, every in-contact sample answered by both estimators, the acquisition ended by
# itself, and each process exited within 2 s of SIGTERM (the logger, the only one still running
# at the end, is stopped and timed).
# Usage: tests/faults/bar_run.sh BUILD_DIR [DOMAIN]     (default domain 174)
set -euo pipefail
build=${1:?usage: bar_run.sh BUILD_DIR [DOMAIN]}
domain=${2:-174}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
# shellcheck source=../support/answered.sh
. "$root/tests/support/answered.sh"
bin=$(cd "$build/bin" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/grindid-bar.XXXXXX")
db=$work/bar.db
cd "$work"
echo "working in $work"

pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

start_logger() {
  "$bin/grindid-logger" --config "$root/configs/logger.yaml" --db "$db" --domain "$domain" \
    >>"$work/logger.log" 2>&1 &
  logger=$!
  pids+=("$logger")
}
start_estimator() {  # id
  "$bin/grindid-estimator" --config "$root/configs/estimator.yaml" --id "$1" --algorithm "$1" \
    --exit-when-finished --checkpoint-dir "$work/checkpoints" --domain "$domain" \
    >>"$work/$1.log" 2>&1 &
  eval "$1=$!"
  pids+=("$!")
}
# Seconds (with ms) a process takes to exit after SIGTERM.
stop_time() {
  local pid=$1 start
  start=$(date +%s%N)
  kill -TERM "$pid"
  while kill -0 "$pid" 2>/dev/null; do sleep 0.02; done
  awk -v ns="$(( $(date +%s%N) - start ))" 'BEGIN { printf "%.2f", ns / 1e9 }'
}

start_logger
start_estimator ukf
start_estimator rls
"$bin/grindid-acquisition" --config "$root/configs/acquisition.yaml" --source sim --speed 1 \
  --wait-readers 3 --wait-timeout 30 --domain "$domain" >"$work/acquisition.log" 2>&1 &
acquisition=$!
pids+=("$acquisition")

sleep 20
echo "t=20 s: SIGKILL to the logger, restart in 5 s"
kill -9 "$logger"
sleep 5
start_logger
sleep 10
echo "t=35 s: SIGKILL to ukf, restart in 3 s"
kill -9 "$ukf"
sleep 3
start_estimator ukf

acquisition_status=0
wait "$acquisition" || acquisition_status=$?
echo "acquisition ended by itself with exit code $acquisition_status"
wait "$ukf" || true
wait "$rls" || true
echo "logger stop after SIGTERM: $(stop_time "$logger") s"

sqlite3 "$db" <<EOF
.headers on
SELECT (SELECT COUNT(*) FROM samples) AS rows, (SELECT COUNT(DISTINCT seq) FROM samples) AS distinct_seqs,
       (SELECT MAX(seq) + 1 FROM samples) AS published;
SELECT 'ukf' AS estimator_id, (SELECT COUNT(*) FROM samples s WHERE s.in_contact AND $(answered_by "'ukf'")) AS in_contact_answered,
       (SELECT COUNT(*) FROM samples WHERE in_contact) AS in_contact_samples
UNION ALL
SELECT 'rls', (SELECT COUNT(*) FROM samples s WHERE s.in_contact AND $(answered_by "'rls'")),
       (SELECT COUNT(*) FROM samples WHERE in_contact);
SELECT run_id, end_state FROM runs;
EOF
grep -h "resumed from checkpoint" "$work"/ukf.log || echo "ukf did not resume"
