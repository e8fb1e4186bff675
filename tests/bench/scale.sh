#!/usr/bin/env bash
# Many simulated cells at 512 Hz on one DDS domain, each with its ukf and rls, into one logger
# (throughput issue, item 5): one table of rate, CPU, latency and loss.
set -uo pipefail

usage() {
  cat <<'EOF'
Usage: tests/bench/scale.sh BUILD_DIR [options]

On one DDS domain, with the project's QoS (configs/qos.xml) and deployment defaults: one
grindid-logger (configs/logger.yaml, a database in the work folder), a listener stamping samples
and estimates on arrival (grindid-estimate-latency-bench), and per cell k a ukf and an rls
estimator (ids ukf-k, rls-k, following cell-k) and one grindid-acquisition (--source sim
--source-id cell-k --seed k --speed 1, configs/sim.yaml). The readers start first; every
acquisition waits until it matched every sample reader of the domain (no reader filters by
source, so that is 2 per cell + logger + listener); once every cell streams its first segment
(1 s in) the window of --seconds opens, after which the acquisitions are stopped with SIGTERM; the estimators exit once their cell FINISHED; the logger is stopped
once the database holds every row (or after 30 s).
Columns: samples/s of all cells (the sum of the acquisitions' own rates), CPU % of the machine per
process kind while every cell streamed (utime + stime from /proc/PID/stat at the first and last
streaming moment, over that window times the cores), how long after the sources stopped every
row was stored, sample -> estimate latency (the median over cells of each estimator's p50 and
p99, the worst max; after the first second) and loss: per cell every sample stored once and every
in-contact sample answered by both estimators in the database (tests/bench/db_complete.sh) and
each estimator's "stream complete ... 0 missing".

Options:
  --cells N        cells (default 20)
  --seconds S      seconds every cell streams (default 30)
  --domain D       DDS domain id (default 230)
  --keep           keep the work folder (logs, database) and print its path
  -h, --help       this text
EOF
}

build=""
cells=20 seconds=30 domain=230 keep=0
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
while [ $# -gt 0 ]; do
  case $1 in
    -h | --help) usage; exit 0 ;;
    --cells | --seconds | --domain)
      [ $# -ge 2 ] || { echo "scale.sh: $1 needs a value" >&2; exit 2; }
      case $1 in --cells) cells=$2 ;; --seconds) seconds=$2 ;; --domain) domain=$2 ;; esac
      shift ;;
    --keep) keep=1 ;;
    -*) echo "scale.sh: unknown option $1 (--help)" >&2; exit 2 ;;
    *) [ -z "$build" ] || { echo "scale.sh: one BUILD_DIR only" >&2; exit 2; }; build=$1 ;;
  esac
  shift
done
[ -n "$build" ] || { usage >&2; exit 2; }
if ! [[ $cells =~ ^[1-9][0-9]*$ ]]; then echo "scale.sh: --cells must be >= 1" >&2; exit 2; fi
if ! [[ $seconds =~ ^[1-9][0-9]*$ ]]; then
  echo "scale.sh: --seconds must be a whole number >= 1" >&2; exit 2
fi
if ! [[ $domain =~ ^[0-9]+$ ]] || [ "$domain" -gt 232 ]; then
  echo "scale.sh: --domain must be 0..232" >&2; exit 2
fi
bin=$(cd "$build/bin" 2>/dev/null && pwd) || { echo "scale.sh: no $build/bin" >&2; exit 2; }
for exe in grindid-acquisition grindid-estimator grindid-logger grindid-estimate-latency-bench; do
  [ -x "$bin/$exe" ] || { echo "scale.sh: $bin/$exe is missing (build it)" >&2; exit 2; }
done
for tool in sqlite3 python3; do
  command -v "$tool" >/dev/null || { echo "scale.sh: needs the $tool command" >&2; exit 2; }
done
qos=$root/configs/qos.xml
work=$(mktemp -d "${TMPDIR:-/tmp}/grindid-scale-bench.XXXXXX")
db=$work/scale.db
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  if [ "$keep" = 1 ]; then echo "logs in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
# shellcheck source=SCRIPTDIR/wait_bounded.sh
. "$root/tests/bench/wait_bounded.sh"
# shellcheck source=SCRIPTDIR/db_complete.sh
. "$root/tests/bench/db_complete.sh"

# utime + stime in clock ticks of PIDs (an exited one counts 0: read them before they stop); one
# awk for all, the fields after the command name (utime, stime: the 12th and 13th).
cpu_ticks() {
  local p files=()
  for p in "$@"; do [ -r "/proc/$p/stat" ] && files+=("/proc/$p/stat"); done
  if [ ${#files[@]} = 0 ]; then echo 0; return; fi
  cat "${files[@]}" 2>/dev/null | awk '{ sub(/.*\) /, ""); n += $12 + $13 } END { print n + 0 }'
}
now() { date +%s.%N; }

readers=$((2 * cells + 2))
echo "scale benchmark: $cells cell(s) at 512 Hz for $seconds s, domain $domain; load average" \
  "$(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
load_start=$(cut -d' ' -f1 /proc/loadavg)
cd "$work" || exit 2
"$bin/grindid-logger" --config "$root/configs/logger.yaml" --db "$db" --domain "$domain" \
  >"$work/logger.log" 2>&1 &
logger_pid=$!
pids+=("$logger_pid")
"$bin/grindid-estimate-latency-bench" --domain "$domain" --qos "$qos" \
  --seconds "$((seconds + 600))" >"$work/latency.txt" 2>&1 &
listener_pid=$!
pids+=("$listener_pid")
est_pids=() est_ids=()
for k in $(seq "$cells"); do
  for algorithm in ukf rls; do
    # --wait-readers 2: the logger and the listener read the estimates.
    "$bin/grindid-estimator" --config "$root/configs/estimator.yaml" --id "$algorithm-$k" \
      --algorithm "$algorithm" --source-id "cell-$k" --exit-when-finished --checkpoint-dir "" \
      --estimate-batch 256 --wait-readers 2 --wait-timeout 120 --domain "$domain" \
      >"$work/$algorithm-$k.log" 2>&1 &
    est_pids+=($!) est_ids+=("$algorithm-$k")
    pids+=($!)
  done
done
acq_pids=()
for k in $(seq "$cells"); do
  "$bin/grindid-acquisition" --config "$root/configs/sim.yaml" --source sim --source-id "cell-$k" \
    --seed "$k" --speed 1 --wait-readers "$readers" --wait-timeout 120 --domain "$domain" \
    >"$work/acquisition-$k.log" 2>&1 &
  acq_pids+=($!)
  pids+=($!)
done

# The window opens once every cell streams its first segment (1 s into the simulation, after
# discovery and the approach).
streaming=0
for _ in $(seq 1500); do  # up to 150 s for discovery
  streaming=0
  for k in $(seq "$cells"); do
    grep -q "segment .* begins at seq" "$work/acquisition-$k.log" && streaming=$((streaming + 1))
  done
  [ "$streaming" = "$cells" ] && break
  alive=0
  for p in "${acq_pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=$((alive + 1)); done
  [ "$alive" = "$cells" ] || break  # an acquisition gave up (its log says why)
  sleep 0.1
done
[ "$streaming" = "$cells" ] ||
  echo "only $streaming of $cells cells started streaming (see acquisition-*.log)" >>"$work/problems"
acq_a=$(cpu_ticks "${acq_pids[@]}") est_a=$(cpu_ticks "${est_pids[@]}") log_a=$(cpu_ticks "$logger_pid")
t_a=$(now)
sleep "$seconds"
t_b=$(now)
acq_b=$(cpu_ticks "${acq_pids[@]}") est_b=$(cpu_ticks "${est_pids[@]}") log_b=$(cpu_ticks "$logger_pid")
for p in "${acq_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
for k in $(seq "$cells"); do
  wait_bounded "${acq_pids[$((k - 1))]}" 60 "the acquisition of cell-$k" ||
    echo "the acquisition of cell-$k exited $?" >>"$work/problems"
done
# One deadline for all estimators (60 s after the sources stopped), then the rest are stopped.
for _ in $(seq 600); do
  alive=0
  for p in "${est_pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=$((alive + 1)); done
  [ "$alive" = 0 ] && break
  sleep 0.1
done
for i in "${!est_pids[@]}"; do
  wait_bounded "${est_pids[$i]}" 0 "estimator ${est_ids[$i]}" ||
    echo "estimator ${est_ids[$i]} exited $?" >>"$work/problems"
done
published() { sed -n 's/.*finished: \([0-9]*\) samples in.*/\1/p' "$work/acquisition-$1.log"; }
complete_cells() {
  local k n=0
  for k in $(seq "$cells"); do
    [ "$(database_complete "$db" 2 "$(published "$k")" "cell-$k")" = 1 ] && n=$((n + 1))
  done
  echo "$n"
}
stored_s="not within 30 s more"
for _ in $(seq 60); do  # up to 30 s for the last commits
  if [ "$(complete_cells)" = "$cells" ]; then
    stored_s=$(awk -v a="$t_b" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }')
    break
  fi
  sleep 0.5
done
kill -TERM "$logger_pid"
wait_bounded "$logger_pid" 30 "the logger" || echo "the logger exited $?" >>"$work/problems"
kill -TERM "$listener_pid" 2>/dev/null
wait "$listener_pid" || echo "the latency listener exited $? (latency.txt)" >>"$work/problems"
load_end=$(cut -d' ' -f1 /proc/loadavg)

# Per cell: published, from the finish line; stored, answered, from the database; the
# estimators' own summaries.
complete=$(complete_cells)
for k in $(seq "$cells"); do
  log=$work/acquisition-$k.log
  n=$(published "$k")
  rate=$(sed -n 's/.*finished: .* s (\([0-9]*\) samples\/s), .*/\1/p' "$log")
  grep -q "), all acknowledged in .*unpublished at the end 0," "$log" ||
    echo "cell-$k: the acquisition did not end with every sample acknowledged (acquisition-$k.log)" >>"$work/problems"
  for algorithm in ukf rls; do
    grep -q "$algorithm-$k: stream complete .*: ${n:-x} samples answered .* 0 missing," \
      "$work/$algorithm-$k.log" || echo "$algorithm-$k: no complete stream ($algorithm-$k.log)" >>"$work/problems"
    if grep -q "Assertion" "$work/$algorithm-$k.log"; then
      # Fast DDS 2.9.1 sometimes aborts an estimator as it exits (README, "Tests and benchmarks").
      echo "$algorithm-$k: $(grep -m1 Assertion "$work/$algorithm-$k.log")" >>"$work/notes"
    fi
  done
  printf '%s\t%s\t%s\n' "cell-$k" "${n:-0}" "${rate:-0}"
done >"$work/cells.tsv"
sqlite3 -separator $'\t' "$db" "SELECT source_id, count(*), sum(in_contact) FROM samples
  GROUP BY source_id" >"$work/stored.tsv" 2>/dev/null
sqlite3 -separator $'\t' "$db" "SELECT s.source_id, e.estimator_id, count(*) FROM estimates e
  JOIN samples s USING(source_id, epoch, seq) WHERE s.in_contact GROUP BY 1, 2" \
  >"$work/answered.tsv" 2>/dev/null

status=0
python3 - "$work" "$cells" "$seconds" "$(getconf CLK_TCK)" "$(nproc)" "$t_a" "$t_b" \
  "$((acq_b - acq_a))" "$((est_b - est_a))" "$((log_b - log_a))" "$stored_s" "$complete" \
  "$load_start" "$load_end" <<'EOF' || status=1
import collections, os, re, statistics, sys
(work, cells, seconds, tck, cores, t_a, t_b, acq, est, log, stored_s, complete,
 load_start, load_end) = sys.argv[1:]
cells, tck, cores, window = int(cells), float(tck), int(cores), float(t_b) - float(t_a)
def rows(name):
    path = os.path.join(work, name)
    return [l.rstrip("\n").split("\t") for l in open(path)] if os.path.exists(path) else []
published = {c: int(n) for c, n, _ in rows("cells.tsv")}
rate = sum(float(r) for _, _, r in rows("cells.tsv"))
stored = {c: (int(n), int(i or 0)) for c, n, i in rows("stored.tsv")}
answered = {(c, e): int(n) for c, e, n in rows("answered.tsv")}
def pct(ticks):
    return "%.0f" % (100.0 * int(ticks) / tck / window / cores) if window > 0 else "-"
lat = collections.defaultdict(list)
line = re.compile(r"^estimator (\w+)-\d+: .* p50 (\d+) p99 (\d+) max (\d+)")
for l in open(os.path.join(work, "latency.txt")):
    m = line.match(l)
    if m:
        lat[m.group(1)].append([int(x) for x in m.groups()[1:]])
def latency(algorithm):
    v = lat.get(algorithm)
    if not v:
        return "-"
    return "%.0f / %.0f / %d" % (statistics.median(x[0] for x in v),
                                 statistics.median(x[1] for x in v), max(x[2] for x in v))
pub = sum(published.values())
got = sum(stored.get(c, (0, 0))[0] for c in published)
in_contact = sum(stored.get(c, (0, 0))[1] for c in published)
answers = sum(answered.get((c, "%s-%s" % (a, c[5:])), 0) for c in published for a in ("ukf", "rls"))
print("\n| cells | samples/s, all cells | CPU %% of %d cores: acquisitions / estimators / logger "
      "| every row stored, s after the window | latency us ukf p50 / p99 / max | rls | "
      "samples published / stored | answers to the stored in-contact samples, expected / stored | "
      "cells lossless |" % cores)
print("|---|---|---|---|---|---|---|---|---|")
print("| %d | %.0f | %s / %s / %s | %s | %s | %s | %d / %d | %d / %d | %s of %d |" % (
    cells, rate, pct(acq), pct(est), pct(log), stored_s, latency("ukf"), latency("rls"), pub, got,
    2 * in_contact, answers, complete, cells))
print("\nCPU over the %.1f s while every cell streamed; load average (1 min) at the start %s, at "
      "the end %s" % (window, load_start, load_end))
lost = [c for c in published if stored.get(c, (0, 0))[0] != published[c]]
if lost:
    print("cells with samples not stored: " + ", ".join(
        "%s %d of %d" % (c, stored.get(c, (0, 0))[0], published[c]) for c in lost))
sys.exit(0 if int(complete) == cells else 1)
EOF
# shellcheck source=SCRIPTDIR/notes_and_problems.sh
. "$root/tests/bench/notes_and_problems.sh"
print_notes_and_problems || status=1
exit $status
