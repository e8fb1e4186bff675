#!/usr/bin/env bash
# Sample -> contact model latency at 512 Hz (real time), by hand (about 70 s, not in ctest): the
# five-level simulation through ukf and rls into grindid-advisor, and a listener that stamps the
# samples and the models on arrival (grindid-feed-latency-bench). Prints p50, p99 and max.
# Usage: tests/bench/feed_latency.sh BUILD_DIR [DOMAIN]     (default domain 196)
set -euo pipefail
build=${1:?usage: feed_latency.sh BUILD_DIR [DOMAIN]}
domain=${2:-196}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bin=$(cd "$build/bin" && pwd)
qos=$(cd "$build/etc/grindid" && pwd)/qos.xml
work=$(mktemp -d "${TMPDIR:-/tmp}/grindid-feed-latency.XXXXXX")
cd "$work"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
"$bin/grindid-advisor" --domain "$domain" >advisor.log 2>&1 &
pids+=($!)
for id in ukf rls; do
  "$bin/grindid-estimator" --config "$root/configs/estimator.yaml" --id "$id" --algorithm "$id" \
    --exit-when-finished --checkpoint-dir "" --domain "$domain" >"$id.log" 2>&1 &
  pids+=($!)
done
"$bin/grindid-feed-latency-bench" --domain "$domain" --qos "$qos" --seconds 72 >latency.txt 2>&1 &
bench=$!
sleep 2
"$bin/grindid-acquisition" --config "$root/configs/sim.yaml" --source sim --speed 1 \
  --wait-readers 4 --wait-timeout 30 --domain "$domain" >acquisition.log 2>&1
wait "$bench" || true
cat latency.txt
echo "logs in $work"
