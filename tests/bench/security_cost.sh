#!/bin/bash
# What DDS-Security costs on the sample topic: one-way latency at the plant's 512 Hz and at
# 8x that (4096 Hz, the rate reached is the throughput check), without and with --security, over
# shared memory and over UDP (loopback; GRINDID_SHARED_MEMORY=false, as between hosts).
# (An unpaced burst over UDP loopback overruns the socket buffers and measures the repair
# protocol rather than the transport, hence paced rates.)
# Last: the acquisition and logger services end to end, unpaced, plain and secure.
# usage: tests/bench/security_cost.sh BUILD_DIR [DOMAIN]     (a benchmark: run by hand)
set -u
build=$1 domain=${2:-165}
root=$(cd "$(dirname "$0")/../.." && pwd)
bench=$build/bin/grindid-dds-transport-bench
qos=$root/configs/qos.xml
work=$(mktemp -d)
trap 'rm -rf "$work"; fastdds shm clean >/dev/null 2>&1' EXIT
"$root/deploy/security/setup.sh" "$work/sec" >/dev/null || exit 1

run() {  # run LABEL COUNT RATE [--security DIR]
  local label=$1 count=$2 rate=$3
  shift 3
  "$bench" --role reader --domain "$domain" --qos "$qos" --count "$count" --timeout 20 "$@" \
    >"$work/reader.out" 2>&1 &
  local reader=$!
  "$bench" --role writer --domain "$domain" --qos "$qos" --count "$count" --rate "$rate" "$@" \
    >"$work/writer.out" 2>&1
  wait "$reader"
  printf '%-28s %s %s\n' "$label" "$(cat "$work/reader.out")" "$(cat "$work/writer.out")"
}

for shm in true false; do
  export GRINDID_SHARED_MEMORY=$shm
  transport=$([ $shm = true ] && echo shm || echo udp)
  run "$transport plain   512 Hz" 2560 512
  run "$transport secure  512 Hz" 2560 512 --security "$work/sec"
  run "$transport plain  4096 Hz" 8192 4096
  run "$transport secure 4096 Hz" 8192 4096 --security "$work/sec"
done

# End to end with the real services: the acquisition unpaced (--speed 0, as fast as the reliable
# logger acknowledges) into the logger, 8 s of contact (about 4500 samples).
unset GRINDID_SHARED_MEMORY
sim=$root/tests/multihost/long_sim.yaml
for mode in plain secure; do
  extra=()
  [ $mode = secure ] && extra=(--security "$work/sec")
  "$build/bin/grindid-logger" --domain "$domain" --db "$work/$mode.db" "${extra[@]}" \
    >"$work/logger.log" 2>&1 &
  logger=$!
  "$build/bin/grindid-acquisition" --domain "$domain" --config "$sim" --speed 0 --wait-readers 1 \
    --source-id "bench-$mode" "${extra[@]}" >"$work/acquisition.log" 2>&1
  sleep 0.5
  kill -INT "$logger"
  wait "$logger"
  printf '%-28s %s\n' "services $mode unpaced" "$(grep -o 'finished: .*' "$work/acquisition.log")"
done
