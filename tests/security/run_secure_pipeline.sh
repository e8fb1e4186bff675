#!/bin/bash
# DDS-Security end to end on one domain (see tests/security/CMakeLists.txt for the domain):
#   acquisition, ukf and rls estimators, the advisor and the logger, each --security DIR with its
#   role's identity: every sample stored once, both estimators answer every in-contact sample,
#   the advisor publishes contact models; meanwhile
#   - a Cyclone DDS subscriber without credentials receives 0 samples,
#   - a Cyclone DDS publisher without credentials injects 0 samples,
#   - a logger with a certificate from another CA records 0 samples of the secure stream, and an
#     acquisition with such a certificate injects 0,
#   - an acquisition running on the estimator's certificate cannot create its sample writer,
#   - a logger whose permissions file was tampered with stops at start with a clear error.
# usage: run_secure_pipeline.sh BIN_DIR SETUP_SH CYCLONE_SUBSCRIBER CYCLONE_PUBLISHER SIM_CONFIG DOMAIN
set -u
bin=$1 setup=$2 cyclone_sub=$3 cyclone_pub=$4 sim=$5 domain=$6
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
failures=0
check() {  # check DESCRIPTION CONDITION (a shell condition, evaluated)
  if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi
}
sql() { sqlite3 "$1" "$2"; }
show_logs() { for f in "$work"/*.log; do echo "----- $(basename "$f")"; tail -n 25 "$f"; done; }
# wait_for PID SECONDS NAME: its exit code, or 137 after a SIGKILL when it has not exited within
# SECONDS, so a process stuck at shutdown shows as a failed check instead of hanging the test.
wait_for() {
  local pid=$1 seconds=$2 name=$3
  for _ in $(seq 1 $((seconds * 10))); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$pid" 2>/dev/null; then
    echo "note: $name did not exit within $seconds s; killed"
    kill -KILL "$pid" 2>/dev/null
  fi
  wait "$pid"
}

"$setup" "$work/sec" >"$work/setup.log" 2>&1 || { cat "$work/setup.log"; exit 1; }
GRINDID_CA_NAME="another plant's CA" "$setup" "$work/other" >>"$work/setup.log" 2>&1 || exit 1

common=(--domain "$domain" --log-level info)
# Strangers first, so they are there for the whole run.
"$cyclone_sub" "$domain" 10 >"$work/cyclone_subscriber.log" 2>&1 &
pids+=($!) && sub_pid=$!
"$bin/grindid-logger" "${common[@]}" --security "$work/other" --db "$work/foreign.db" \
  >"$work/foreign_logger.log" 2>&1 &
pids+=($!) && foreign_logger_pid=$!

"$bin/grindid-logger" "${common[@]}" --security "$work/sec" --db "$work/secure.db" \
  >"$work/logger.log" 2>&1 &
pids+=($!) && logger_pid=$!
"$bin/grindid-advisor" "${common[@]}" --security "$work/sec" >"$work/advisor.log" 2>&1 &
pids+=($!) && advisor_pid=$!
start_estimator() {  # start_estimator ALGORITHM: sets ALGORITHM_pid
  "$bin/grindid-estimator" "${common[@]}" --security "$work/sec" --id "$1-secure" \
    --algorithm "$1" --exit-when-finished --checkpoint-dir "$work/checkpoints" \
    >>"$work/estimator_$1.log" 2>&1 &
  pids+=($!) && eval "$1_pid=$!"
}
for algorithm in ukf rls; do start_estimator "$algorithm"; done

# Injection attempts while the secure readers are up.
"$cyclone_pub" "$domain" intruder 200 0 5 >"$work/cyclone_publisher.log" 2>&1 &
pids+=($!)
"$bin/grindid-acquisition" "${common[@]}" --security "$work/other" --config "$sim" \
  --source-id foreign-ca --speed 0 >"$work/foreign_acquisition.log" 2>&1 &
pids+=($!) && foreign_acq_pid=$!
timeout -k 5 20 "$bin/grindid-acquisition" "${common[@]}" --security "$work/sec/estimator" \
  --config "$sim" --source-id wrong-role --speed 0 >"$work/wrong_role_acquisition.log" 2>&1
wrong_role_rc=$?

# The secure stream starts once the logger records both estimators' status: their handshake
# is done. Waiting for the samples' readers alone is not enough: an estimator deletes its
# estimate writer once the readers matched at the end acknowledged everything, so a logger
# whose estimate reader finished its DDS-Security handshake after that gets none of them.
# Heard: three status messages recorded (about 2 s of the 1 Hz status after the first), the
# latest within 3 s, so the pair still talks rather than having talked once.
unheard() {  # the estimators the logger has not heard lately
  local algorithm
  for algorithm in ukf rls; do
    [ "$(sql "$work/secure.db" "SELECT count(*) >= 3 AND max(julianday(received_utc))
      > julianday('now') - 3.0 / 86400 FROM status WHERE estimator_id = '$algorithm-secure'" \
      2>/dev/null)" = 1 ] || echo "$algorithm"
  done
}
wait_until_heard() {  # wait_until_heard SECONDS: true once the logger heard both
  for _ in $(seq 1 $(($1 * 10))); do
    [ -z "$(unheard)" ] && return 0
    sleep 0.1
  done
  return 1
}
# Fast DDS 2.9.1 never authenticates a pair of participants again once one of them dropped
# the other on its lease (1.5 s of silence, e.g. a process starved on a loaded machine) while
# the other did not: the dropped side's new handshake is refused as not belonging to the one
# that side still holds as done. Paused 2.5 s with SIGSTOP, an estimator was never heard by the
# logger again (30 s), while without --security it was within 1 s. A process started anew is a
# new participant with a handshake of its own, so an estimator not heard within 25 s is started
# once more (a real failure to authenticate stays one: the second wait fails the check below).
# A drop after this check (just before or during the stream) is not caught so.
restarted=""
if ! wait_until_heard 25; then
  for algorithm in $(unheard); do
    echo "note: the logger has not heard $algorithm-secure within 25 s; starting it again"
    eval "kill -KILL \$${algorithm}_pid; wait \$${algorithm}_pid 2>/dev/null"
    start_estimator "$algorithm"
    restarted="$restarted $algorithm"
  done
  wait_until_heard 35
fi
heard_rc=$?
# Four readers of the samples: both estimators, the advisor and the logger.
timeout -k 5 120 "$bin/grindid-acquisition" "${common[@]}" --security "$work/sec" --config "$sim" \
  --source-id secure --speed 0 --wait-readers 4 --wait-timeout 90 >"$work/acquisition.log" 2>&1
acquisition_rc=$?
wait_for $ukf_pid 30 "the ukf estimator"; ukf_rc=$?
wait_for $rls_pid 10 "the rls estimator"; rls_rc=$?
wait_for $foreign_acq_pid 10 "the other CA's acquisition"
sleep 0.5
# The advisor before the logger, as grindid-launch stops them.
kill -INT $advisor_pid
wait_for $advisor_pid 10 "the advisor"; advisor_rc=$?
kill -INT $logger_pid $foreign_logger_pid
wait_for $logger_pid 10 "the logger"; logger_rc=$?
wait_for $foreign_logger_pid 10 "the other CA's logger"
wait_for $sub_pid 15 "the Cyclone subscriber"

published=$(sed -n 's/.*source secure finished: \([0-9]*\) samples published.*/\1/p' \
  "$work/logger.log" | head -1)
db=$work/secure.db
check "the logger heard both estimators before the stream (restarted:${restarted:- none})" \
  '[ "$heard_rc" -eq 0 ]'
check "acquisition ran (exit $acquisition_rc)" '[ "$acquisition_rc" -eq 0 ]'
check "both estimators finished (exit $ukf_rc, $rls_rc)" '[ "$ukf_rc" -eq 0 ] && [ "$rls_rc" -eq 0 ]'
check "logger closed the run (exit $logger_rc)" '[ "$logger_rc" -eq 0 ]'
check "the logger saw the FINISHED status (${published:-none} samples)" '[ -n "$published" ]'
published=${published:-0}
check "every sample stored exactly once ($published)" '[ "$(sql "$db" \
  "SELECT count(*) = $published AND count(DISTINCT seq) = $published AND min(seq) = 0
   AND max(seq) = $published - 1 FROM samples WHERE source_id = '"'secure'"'")" = 1 ]'
in_contact=$(sql "$db" "SELECT count(*) FROM samples WHERE source_id = 'secure' AND in_contact")
check "the stream has in-contact samples ($in_contact)" '[ "$in_contact" -gt 0 ]'
for estimator in ukf-secure rls-secure; do
  unanswered=$(sql "$db" "SELECT count(*) FROM samples s WHERE s.source_id = 'secure' AND
    s.in_contact AND NOT $(answered_by "'$estimator'")")
  check "$estimator answered every in-contact sample ($unanswered unanswered)" '[ "$unanswered" = 0 ]'
done
models=$(sed -n 's/.*advisor stopping: \([0-9]*\) contact models.*/\1/p' "$work/advisor.log")
check "the advisor on its own identity published contact models (${models:-none}, exit $advisor_rc)" \
  '[ "${models:-0}" -gt 0 ] && [ "$advisor_rc" -eq 0 ]'
check "... under its role" 'grep -q "identity $work/sec/advisor" "$work/advisor.log"'
foreign_rows=$(sql "$db" "SELECT count(*) FROM samples WHERE source_id <> 'secure'")
check "nothing injected without credentials or from another CA ($foreign_rows rows)" \
  '[ "$foreign_rows" = 0 ]'
check "the Cyclone publisher without credentials did publish (a real attempt)" \
  'grep -q "200 samples from '"'intruder'"', 0 failed writes" "$work/cyclone_publisher.log"'
# It hears the unsecured publisher's status, so it is on the domain and working.
check "the Cyclone subscriber without credentials is on the domain" \
  'grep -q "FINISHED from '"'intruder'"'" "$work/cyclone_subscriber.log"'
check "... and received 0 grindid samples" 'grep -q "received 0 of" "$work/cyclone_subscriber.log"'
# The other CA's logger may well record the other CA's own acquisition (they trust each other):
# what it must not get is the secure stream.
other_ca_rows=$(sql "$work/foreign.db" "SELECT count(*) FROM samples WHERE source_id = 'secure'")
check "a logger with another CA's certificate recorded 0 secure samples ($other_ca_rows)" \
  '[ "$other_ca_rows" = 0 ]'
check "the estimator's certificate cannot publish samples (exit $wrong_role_rc)" \
  '[ "$wrong_role_rc" -ne 0 ]'
check "... and says why" \
  'grep -q "create_datawriter failed.*contact_samples" "$work/wrong_role_acquisition.log"'

# A permissions file changed after signing: the service must refuse to start.
cp -r "$work/sec/logger" "$work/tampered"
sed -i 's#<topic>rt/grindid/estimates</topic>#<topic>rt/grindid/*</topic>#' \
  "$work/tampered/permissions.p7s"
check "the tampered copy differs from the signed file" \
  '! cmp -s "$work/tampered/permissions.p7s" "$work/sec/logger/permissions.p7s"'
# The untouched copy starts (so the refusal below is the tampering's doing).
timeout -k 5 2 "$bin/grindid-logger" "${common[@]}" --security "$work/sec/logger" \
  --db "$work/untouched.db" >"$work/untouched_logger.log" 2>&1
untouched_rc=$?
check "the untouched logger identity starts (exit $untouched_rc, 124: ran until the timeout)" \
  '[ "$untouched_rc" -eq 124 ]'

timeout -k 5 20 "$bin/grindid-logger" "${common[@]}" --security "$work/tampered" \
  --db "$work/tampered.db" >"$work/tampered_logger.log" 2>&1
tampered_rc=$?
check "a tampered permissions file stops the logger at start (exit $tampered_rc)" \
  '[ "$tampered_rc" -ne 0 ] && [ "$tampered_rc" -ne 124 ]'
check "... with a clear error" \
  'grep -q "DDS-Security refused the identity of role .logger." "$work/tampered_logger.log"'


if [ $failures -ne 0 ]; then
  show_logs
  echo "$failures check(s) failed"
  exit 1
fi
echo "all security checks passed"
