#!/bin/bash
# What DDS-Security costs on the sample topic: one-way latency at the plant's 512 Hz and the
# throughput of an unpaced reliable stream, without and with --security, over shared memory and
# over UDP (loopback; GRINDID_SHARED_MEMORY=false, as between hosts).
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
  "$bench" --role reader --domain "$domain" --qos "$qos" --count "$count" --timeout 60 "$@" \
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
  run "$transport plain   unpaced" 20000 0
  run "$transport secure  unpaced" 20000 0 --security "$work/sec"
done
