#!/bin/bash
# Three "machines" in network namespaces joined by veth links to a bridge (itself in a fourth
# namespace, so the host's own network is never touched): acquisition on A, the ukf and rls
# estimators on E, the logger (and the Discovery Server) on L. Shared memory is off in every
# run (the namespaces share /dev/shm; between real hosts there is none either).
# usage: run_multihost.sh SCENARIO BIN_DIR SHORT_SIM LONG_SIM DOMAIN
#   multicast  default discovery, short simulation as fast as the readers allow, each process
#              limited to its machine's address by the interface allow-list (GRINDID_INTERFACES)
#   peers      unicast initial peers (GRINDID_DISCOVERY=peers, GRINDID_PEERS), no multicast
#   server     Discovery Server on L with a backup server on A (ROS_DISCOVERY_SERVER); the
#              server on L is killed and restarted in the middle of the run; while it is down a
#              second logger joins, finds the stream through the backup alone and must get
#              every sample from its first to the last
#   linkcut    multicast, E's link is down for 3 s in the middle of the run (6 s of stream at
#              speed 2, ~3000 samples: inside the sample writer's KEEP_LAST history of the
#              last 60 s; see deploy/README.md)
# Every run: each sample stored exactly once and both estimators answer every in-contact sample.
# Exit 77 (ctest: skipped) when not root or ip netns is unavailable.
set -u
set +m
scenario=$1 bin=$2 short_sim=$3 long_sim=$4 domain=$5
# shellcheck source=../support/answered.sh
. "$(dirname "${BASH_SOURCE[0]}")/../support/answered.sh"

if [ "$(id -u)" -ne 0 ]; then
  echo "SKIPPED: multi-host tests need root for ip netns (run ctest as root)"
  exit 77
fi
if ! command -v ip >/dev/null || ! ip netns list >/dev/null 2>&1; then
  echo "SKIPPED: ip netns not available (iproute2, network namespaces)"
  exit 77
fi

tag=gd$$                      # unique per run: namespaces and links carry the pid
hub=${tag}hub
declare -A ns=([a]=${tag}a [e]=${tag}e [l]=${tag}l)
declare -A addr=([a]=10.231.0.1 [e]=10.231.0.2 [l]=10.231.0.3)
work=$(mktemp -d)
pids=()

cleanup() {
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null; done
  wait 2>/dev/null
  for n in "${ns[@]}" "$hub"; do ip netns del "$n" 2>/dev/null; done
  fastdds shm clean >/dev/null 2>&1
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

setup_network() {
  ip netns add "$hub" || return 1
  ip -n "$hub" link add br0 type bridge || return 1
  ip -n "$hub" link set br0 up
  ip -n "$hub" link set lo up
  for m in a e l; do
    local n=${ns[$m]}
    ip netns add "$n" || return 1
    ip link add "${tag}${m}0" netns "$n" type veth peer name "${tag}${m}1" netns "$hub" || return 1
    ip -n "$hub" link set "${tag}${m}1" master br0 up
    ip -n "$n" link set lo up
    ip -n "$n" addr add "${addr[$m]}/24" dev "${tag}${m}0"
    ip -n "$n" link set "${tag}${m}0" up
    # Multicast leaves by the link only where the profile uses it: peers and server runs have
    # no multicast route at all, so they prove they do without.
    if [ "$multicast" = 1 ]; then ip -n "$n" route add 224.0.0.0/4 dev "${tag}${m}0"; fi
  done
}

run_in() {  # run_in MACHINE NAME COMMAND...: background, output to NAME.log
  local m=$1 name=$2
  shift 2
  local machine_vars=()
  # The multicast run also restricts every process to its machine's address (the multi-NIC
  # allow-list): a wrongly applied allow-list would cut it off.
  [ "$scenario" = multicast ] && machine_vars=("GRINDID_INTERFACES=${addr[$m]}")
  ip netns exec "${ns[$m]}" env "${env_vars[@]}" "${machine_vars[@]}" "$@" >"$work/$name.log" 2>&1 &
  pids+=($!)
  eval "pid_${name//-/_}=$!"
}

wait_for() {  # wait_for PID SECONDS: true when it ended in time
  local i
  for i in $(seq 1 $(($2 * 10))); do kill -0 "$1" 2>/dev/null || return 0; sleep 0.1; done
  return 1
}

failures=0
check() {  # check DESCRIPTION CONDITION
  if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi
}

case $scenario in multicast | linkcut) multicast=1 ;; *) multicast=0 ;; esac
setup_network || { echo "network set-up failed"; exit 1; }

env_vars=(GRINDID_SHARED_MEMORY=false)
sim=$short_sim
speed=0
case $scenario in
  multicast) ;;
  peers) env_vars+=(GRINDID_DISCOVERY=peers "GRINDID_PEERS=${addr[a]};${addr[e]};${addr[l]}") ;;
  server | linkcut) sim=$long_sim speed=2 ;;
  *) echo "unknown scenario $scenario"; exit 2 ;;
esac
servers="${addr[l]}:11811;${addr[a]}:11812"  # id 0 on L, id 1 (backup) on A
if [ "$scenario" = server ]; then
  run_in l server0 fast-discovery-server -i 0 -l "${addr[l]}" -p 11811
  run_in a server1 fast-discovery-server -i 1 -l "${addr[a]}" -p 11812
  # Fast DDS's own ROS_DISCOVERY_SERVER switch for the logger and acquisition, grindid's
  # --discovery server (reading the same variable) for the estimators: both are clients.
  env_vars+=("ROS_DISCOVERY_SERVER=$servers")
  sleep 0.5
fi

common=(--domain "$domain")
run_in l logger "$bin/grindid-logger" "${common[@]}" --db "$work/run.db"
est_extra=()
[ "$scenario" = server ] && est_extra=(--discovery server)
for algorithm in ukf rls; do
  run_in e "estimator-$algorithm" "$bin/grindid-estimator" "${common[@]}" "${est_extra[@]}" \
    --id "$algorithm-mh" --algorithm "$algorithm" --exit-when-finished \
    --wait-readers 1 --wait-timeout 30 --checkpoint-dir "$work/checkpoints"
done
run_in a acquisition "$bin/grindid-acquisition" "${common[@]}" --config "$sim" --speed "$speed" \
  --source-id "mh-$scenario" --wait-readers 3 --wait-timeout 30
acquisition_pid=$pid_acquisition

case $scenario in
  server)
    # Mid-run: the acquisition is publishing once the logger logged the source running.
    for _ in $(seq 1 300); do grep -q "running" "$work/logger.log" && break; sleep 0.1; done
    # Early, so the logger joining below has seconds of stream left to discover it, even on a
    # loaded machine.
    sleep 0.3
    kill -KILL "$pid_server0"; wait "$pid_server0" 2>/dev/null
    echo "discovery server 0 killed"
    # A logger joining now can only find the stream through the backup server 1.
    run_in e late-logger "$bin/grindid-logger" "${common[@]}" --db "$work/late.db"
    sleep 1
    run_in l server0b fast-discovery-server -i 0 -l "${addr[l]}" -p 11811
    echo "discovery server 0 restarted"
    ;;
  linkcut)
    for _ in $(seq 1 300); do grep -q "running" "$work/logger.log" && break; sleep 0.1; done
    sleep 0.5
    ip -n "${ns[e]}" link set "${tag}e0" down
    echo "E's link down at $(date +%T.%N | cut -c1-12)"
    sleep 3
    ip -n "${ns[e]}" link set "${tag}e0" up
    ip -n "${ns[e]}" route replace 224.0.0.0/4 dev "${tag}e0"  # dropped with the link
    echo "E's link up at $(date +%T.%N | cut -c1-12)"
    kill -0 "$acquisition_pid" 2>/dev/null
    stream_outlived_cut=$?
    ;;
esac

wait_for "$acquisition_pid" 60
wait "$acquisition_pid"
acquisition_rc=$?
wait_for "$pid_estimator_ukf" 30 && wait "$pid_estimator_ukf"
ukf_rc=$?
wait_for "$pid_estimator_rls" 30 && wait "$pid_estimator_rls"
rls_rc=$?
sleep 0.5
kill -INT "$pid_logger"
wait_for "$pid_logger" 20 && wait "$pid_logger"
logger_rc=$?

source_id=mh-$scenario
published=$(sed -n "s/.*source $source_id finished: \([0-9]*\) samples published.*/\1/p" \
  "$work/logger.log" | head -1)
q() { sqlite3 "$work/run.db" "$1"; }
check "acquisition (exit $acquisition_rc), estimators (exit $ukf_rc, $rls_rc), logger (exit $logger_rc)" \
  '[ $acquisition_rc -eq 0 ] && [ $ukf_rc -eq 0 ] && [ $rls_rc -eq 0 ] && [ $logger_rc -eq 0 ]'
check "the logger saw the FINISHED status (${published:-none} samples)" '[ -n "$published" ]'
published=${published:-0}
stored=$(q "SELECT count(*) || ' rows, ' || count(DISTINCT seq) || ' seqs, ' || min(seq) || '..' ||
  max(seq) FROM samples WHERE source_id = '$source_id'")
check "every sample stored exactly once ($stored)" \
  '[ "$stored" = "$published rows, $published seqs, 0..$((published - 1))" ]'
in_contact=$(q "SELECT count(*) FROM samples WHERE source_id = '$source_id' AND in_contact")
for estimator in ukf-mh rls-mh; do
  unanswered=$(q "SELECT count(*) FROM samples s WHERE s.source_id = '$source_id' AND s.in_contact
    AND NOT $(answered_by "'$estimator'")")
  check "$estimator answered all $in_contact in-contact samples ($unanswered unanswered)" \
    '[ "$in_contact" -gt 0 ] && [ "$unanswered" = 0 ]'
done
if [ "$scenario" = multicast ]; then
  check "the services ran with the interface allow-list" \
    'grep -q "allow-list" "$work/logger.log" && grep -q "allow-list" "$work/acquisition.log"'
fi
if [ "$scenario" = linkcut ]; then
  check "the stream was still being published when E's link came back" '[ "$stream_outlived_cut" = 0 ]'
fi
if [ "$scenario" = server ]; then
  check "the restarted discovery server ran" 'kill -0 "$pid_server0b" 2>/dev/null'
  kill -INT "$pid_late_logger"
  wait_for "$pid_late_logger" 20 && wait "$pid_late_logger"
  late=$(sqlite3 "$work/late.db" "SELECT count(*) || ' rows, seqs ' || min(seq) || '..' || max(seq)
    FROM samples WHERE source_id = '$source_id'" 2>/dev/null)
  late_rows=${late%% *}
  late_first=$(sqlite3 "$work/late.db" "SELECT min(seq) FROM samples WHERE source_id = '$source_id'" 2>/dev/null)
  check "a logger started while server 0 was down got the rest of the stream through the backup ($late)" \
    '[ "${late_rows:-0}" -gt 0 ] && [ "$late" = "$late_rows rows, seqs $late_first..$((published - 1))" ] &&
     [ "$late_rows" -eq $((published - late_first)) ]'
fi
last=$(q "SELECT round(max(stamp_s), 2) FROM samples WHERE source_id = '$source_id'")
echo "scenario $scenario: $published samples ($last s of stream at speed $speed) on domain $domain"
if [ $failures -ne 0 ]; then
  for f in "$work"/*.log; do echo "----- $(basename "$f")"; tail -n 15 "$f"; done
  exit 1
fi
