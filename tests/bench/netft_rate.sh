#!/usr/bin/env bash
# The highest Net F/T rate grindid-acquisition takes without loss on loopback: for each rate, the
# stand-in sensor (grindid_fake_netft_sensor) streams SECONDS s into
# `grindid-acquisition --source netft` with grindid-logger recording, and the run counts as
# lossless when the acquisition saw no gap, duplicate or reordering and the database holds every
# record. A benchmark, run by hand (not a test): its result depends on the machine and its load.
#
#   tests/bench/netft_rate.sh [-b BUILD_DIR] [-s SECONDS] [-d DOMAIN] [-k] [RATE_HZ ...]
#   (-k keeps the scratch folder with every process's log)
#   e.g. tests/bench/netft_rate.sh -b build -s 5 1000 7000 14000 28000
set -euo pipefail

build=build
seconds=5
domain=109
keep=0
while getopts "b:s:d:k" option; do
  case $option in
    b) build=$OPTARG ;;
    s) seconds=$OPTARG ;;
    d) domain=$OPTARG ;;
    k) keep=1 ;;
    *) sed -n '2,10p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
rates=("$@")
[ ${#rates[@]} -gt 0 ] || rates=(1000 2000 4000 7000 10000 14000 20000 28000 40000)
bin=$build/bin
for exe in grindid_fake_netft_sensor grindid-acquisition grindid-logger; do
  [ -x "$bin/$exe" ] || { echo "missing $bin/$exe (build it first)" >&2; exit 2; }
done
command -v sqlite3 > /dev/null || { echo "needs the sqlite3 command" >&2; exit 2; }

scratch=$(mktemp -d "${TMPDIR:-/tmp}/grindid-netft-rate-XXXXXX")
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  wait 2> /dev/null || true
  if [ $keep = 1 ]; then echo "logs kept in $scratch" >&2; else rm -rf "$scratch"; fi
}
trap cleanup EXIT

stored() { sqlite3 "$1" "SELECT count(*) FROM samples" 2> /dev/null || echo 0; }
# Waits until the stored count has not changed for 1.5 s (or 60 s passed).
settle() {
  local last=-1 same=0 now
  for _ in $(seq 600); do
    now=$(stored "$1")
    if [ "$now" = "$last" ]; then same=$((same + 1)); else same=0; last=$now; fi
    [ $same -ge 15 ] && break
    sleep 0.1
  done
}
# The number after "KEY " in the acquisition's end-of-input line.
count_of() { grep -o "$2 [0-9]*" "$1" | tail -1 | grep -o '[0-9]*$' || echo "?"; }
summary_value() { sed -n "s/^$2=//p" "$1"; }

printf "%8s %9s %9s %9s %6s %6s %6s %9s  %s\n" rate_hz sent received stored lost dup reord cpu_s verdict
best=0
for rate in "${rates[@]}"; do
  run=$scratch/$rate
  mkdir -p "$run"
  count=$(python3 -c "print(int($rate * $seconds))")
  step=$(python3 -c "print(max(1, round(7000 / $rate)))")
  "$bin/grindid-logger" --db "$run/rate.db" --domain "$domain" > "$run/logger.log" 2>&1 &
  logger=$!
  "$bin/grindid_fake_netft_sensor" --port-file "$run/port" --summary "$run/summary" \
    --rate "$rate" --count "$count" --ft-step "$step" --wait 60 --linger 30 > "$run/sensor.log" 2>&1 &
  sensor=$!
  pids=($logger $sensor)
  for _ in $(seq 100); do [ -f "$run/port" ] && break; sleep 0.05; done
  "$bin/grindid-acquisition" --source netft --netft-address "127.0.0.1:$(cat "$run/port")" \
    --wait-readers 1 --wait-timeout 30 --domain "$domain" > "$run/acquisition.log" 2>&1 &
  acquisition=$!
  pids+=($acquisition)
  for _ in $(seq 1200); do [ -f "$run/summary" ] && break; sleep 0.05; done
  settle "$run/rate.db"
  cpu=$(ps -o times= -p "$acquisition" | tr -d ' ' || true)
  kill -TERM "$acquisition" 2> /dev/null || echo "rate $rate: the acquisition had already exited:" \
    "$(tail -3 "$run/acquisition.log")" >&2
  wait "$acquisition" || true
  wait "$sensor" || true
  kill -TERM "$logger"; wait "$logger" || true
  pids=()

  log=$run/acquisition.log
  sent=$(summary_value "$run/summary" records)
  received=$(grep -o "netft [^ ]*: [0-9]* received" "$log" | tail -1 | grep -o '[0-9]* received' | grep -o '[0-9]*' || echo "?")
  lost=$(count_of "$log" lost)
  dup=$(count_of "$log" duplicated)
  reord=$(count_of "$log" reordered)
  rows=$(stored "$run/rate.db")
  verdict=lossless
  if [ "$lost" != 0 ] || [ "$dup" != 0 ] || [ "$reord" != 0 ] || [ "$rows" != "$sent" ]; then
    verdict=LOSS
  elif [ "$rate" -gt "$best" ]; then
    best=$rate
  fi
  printf "%8s %9s %9s %9s %6s %6s %6s %8ss  %s\n" "$rate" "$sent" "$received" "$rows" "$lost" \
    "$dup" "$reord" "$cpu" "$verdict"
done
echo "highest lossless rate: $best Hz ($seconds s per rate, load average $(cut -d' ' -f1-3 /proc/loadavg))"
