#!/bin/bash
# A Cyclone DDS publisher feeds grindid: a ukf estimator answers every sample and the logger
# stores every sample and estimate once.
# usage: run_cyclone_source.sh BIN_DIR CYCLONE_PUBLISHER DOMAIN
set -u
bin=$1 publisher=$2 domain=$3
# shellcheck source=../support/answered.sh
. "$(dirname "${BASH_SOURCE[0]}")/../support/answered.sh"
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null; done
  wait 2>/dev/null
  fastdds shm clean >/dev/null 2>&1
  rm -rf "$work"
}
trap cleanup EXIT
count=1500

"$bin/grindid-logger" --domain "$domain" --db "$work/run.db" >"$work/logger.log" 2>&1 &
pids+=($!) && logger_pid=$!
"$bin/grindid-estimator" --domain "$domain" --id ukf-cyclone --algorithm ukf \
  --exit-when-finished --wait-readers 1 --checkpoint-dir "$work/checkpoints" \
  >"$work/estimator.log" 2>&1 &
pids+=($!) && estimator_pid=$!
# Two sample readers: the estimator and the logger.
"$publisher" "$domain" cyclone "$count" 2 20 >"$work/publisher.log" 2>&1
publisher_rc=$?
for _ in $(seq 1 200); do kill -0 $estimator_pid 2>/dev/null || break; sleep 0.1; done
wait $estimator_pid
estimator_rc=$?
sleep 0.5
kill -INT $logger_pid
wait $logger_pid
logger_rc=$?

q() { sqlite3 "$work/run.db" "$1"; }
samples=$(q "SELECT count(DISTINCT seq) || '/' || count(*) FROM samples WHERE source_id = 'cyclone'")
# Answered: the estimates and the samples of the skipped runs, each sample once.
answered=$(q "SELECT count(*) || '/' || $(answered_count ukf-cyclone cyclone) FROM samples s
  WHERE s.source_id = 'cyclone' AND $(answered_by "'ukf-cyclone'")")
stiffness=$(q "SELECT stiffness FROM estimates WHERE source_id = 'cyclone' ORDER BY seq DESC LIMIT 1")
echo "publisher exit $publisher_rc, estimator exit $estimator_rc, logger exit $logger_rc"
echo "samples distinct/rows $samples, answered samples/answers $answered, last h $stiffness"
ok=1
[ $publisher_rc -eq 0 ] && [ $estimator_rc -eq 0 ] && [ $logger_rc -eq 0 ] || ok=0
[ "$samples" = "$count/$count" ] && [ "$answered" = "$count/$count" ] || ok=0
# The publisher's contact has h = 1.64e4 N/m: the estimate must have found it (1 %).
awk -v h="$stiffness" 'BEGIN { exit !(h > 16236 && h < 16564) }' || ok=0
if [ $ok -ne 1 ]; then
  for f in "$work"/*.log; do echo "----- $(basename "$f")"; tail -n 20 "$f"; done
  exit 1
fi
