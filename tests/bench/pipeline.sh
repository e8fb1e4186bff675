#!/usr/bin/env bash
# grindid's pipeline against the bare transport, in one go, on one domain and machine (issue 10,
# "measure first"). Prints one table: the median of the runs and their min-max.
set -uo pipefail

usage() {
  cat <<'EOF'
Usage: tests/bench/pipeline.sh BUILD_DIR [options]

Per run, on one DDS domain, with the project's QoS (configs/qos.xml) and deployment defaults:
  bare transport   grindid-dds-transport-bench, writer -> reader, the sample count of the
                   simulation at full speed (acknowledgement windows as the acquisition at
                   --speed 0): one sample per write (a ContactBatch_ of one); the same in
                   the asynchronous publish mode; batches of 16/64/256 samples per write (a plain bench-only
                   type); data-sharing with loaned samples, 1 and 64 per write
  shapes           grindid-acquisition --source sim --speed 0 -> ukf; -> ukf + rls;
                   -> ukf + rls + grindid-logger (the demo)
  latency          each shape at --speed 1 (512 Hz) for --latency-s, plus a listener
                   (grindid-estimate-latency-bench) stamping samples and estimates on arrival
  store            grindid-store-bench --bare-sqlite: RecordWriter and a bare SQLite loop
  updates          grindid-bench: CPU ns per ukf and rls update (not with --quick)
Columns: samples/s (first write until every reader acknowledged; for a shape until the last
estimate was acknowledged and, with the logger, every row was stored), its ratio to the bare transport of the same run, CPU seconds per
million samples of every process of the shape (utime + stime, start-up included), latency
percentiles (after the first second) and whether anything was lost (every sample received
once; every sample answered by each estimator, "missing 0"; the demo: every sample stored
once and every in-contact sample answered by each estimator in the database).

Options:
  --runs N         runs (default 3)
  --domain D       DDS domain id (default 207)
  --sim FILE       simulation config (default configs/sim.yaml, 33 280 samples)
  --latency-s S    seconds of each real-time latency run (default 20; 0 skips them)
  --rows N         rows of the store comparison (default 300000; 0 skips it)
  --quick          the smoke test's subset: bare 64 per write, the demo shape
  --keep           keep the work folder (logs, databases) and print its path
  -h, --help       this text
EOF
}

build=""
runs=3 domain=207 latency_s=20 rows=300000 quick=0 keep=0
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
sim=$root/configs/sim.yaml
while [ $# -gt 0 ]; do
  case $1 in
    -h | --help) usage; exit 0 ;;
    --runs) runs=$2; shift ;;
    --domain) domain=$2; shift ;;
    --sim) sim=$2; shift ;;
    --latency-s) latency_s=$2; shift ;;
    --rows) rows=$2; shift ;;
    --quick) quick=1 ;;
    --keep) keep=1 ;;
    -*) echo "pipeline.sh: unknown option $1 (--help)" >&2; exit 2 ;;
    *) [ -z "$build" ] || { echo "pipeline.sh: one BUILD_DIR only" >&2; exit 2; }; build=$1 ;;
  esac
  shift
done
[ -n "$build" ] || { usage >&2; exit 2; }
[ -f "$sim" ] || { echo "pipeline.sh: no simulation config $sim" >&2; exit 2; }
sim=$(cd "$(dirname "$sim")" && pwd)/$(basename "$sim")
bin=$(cd "$build/bin" 2>/dev/null && pwd) || { echo "pipeline.sh: no $build/bin" >&2; exit 2; }
for exe in grindid-acquisition grindid-estimator grindid-logger grindid-offline grindid-bench \
  grindid-dds-transport-bench grindid-estimate-latency-bench grindid-store-bench; do
  [ -x "$bin/$exe" ] || { echo "pipeline.sh: $bin/$exe is missing (build it)" >&2; exit 2; }
done
command -v sqlite3 >/dev/null || { echo "pipeline.sh: needs the sqlite3 command" >&2; exit 2; }
qos=$root/configs/qos.xml
work=$(mktemp -d "${TMPDIR:-/tmp}/grindid-pipeline-bench.XXXXXX")
results=$work/results.tsv
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  if [ "$keep" = 1 ]; then echo "logs in $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT

# The sample count of the simulation: the offline tool writes the same stream.
"$bin/grindid-offline" --write-sim "$work/sim.csv" --sim-config "$sim" >/dev/null 2>&1 ||
  { echo "pipeline.sh: grindid-offline --write-sim failed for $sim" >&2; exit 2; }
samples=$(($(wc -l <"$work/sim.csv") - 1))
rm -f "$work/sim.csv"

# shellcheck source=SCRIPTDIR/wait_bounded.sh
. "$root/tests/bench/wait_bounded.sh"
record() { printf '%s\t%s\t%s\n' "$1" "$2" "$3" >>"$results"; }  # record RUN KEY VALUE
# The children's utime + stime of the subshell that ran a shape: `times`' second line.
cpu_of_times() { awk 'NR == 2 { split($1, u, /[ms]/); split($2, s, /[ms]/); print u[1] * 60 + u[2] + s[1] * 60 + s[2] }'; }
# Seconds of the day of a log line's [HH:MM:SS.mmm].
stamp_of() { sed -n 's/^\[\([0-9:.]*\)\].*/\1/p' | awk -F: '{ print $1 * 3600 + $2 * 60 + $3 }'; }

bare() {  # bare RUN LABEL MODE BATCH
  local run=$1 label=$2 mode=$3 batch=$4 out=$work/bare-$run-$2
  (
    "$bin/grindid-dds-transport-bench" --role reader --domain "$domain" --qos "$qos" \
      --mode "$mode" --batch "$batch" --count "$samples" --timeout 60 >"$out.reader" 2>&1 &
    "$bin/grindid-dds-transport-bench" --role writer --domain "$domain" --qos "$qos" \
      --mode "$mode" --batch "$batch" --count "$samples" --rate 0 --timeout 30 >"$out.writer" 2>&1
    wait
    times >"$out.times"
  )
  local rate lost
  rate=$(sed -n 's/.*all acknowledged after [0-9.]* s: \([0-9]*\) samples\/s.*/\1/p' "$out.writer")
  lost=$(sed -n 's/.*lost \([0-9]*\), duplicates \([0-9]*\).*/\1 \2/p' "$out.reader")
  record "$run" "$label.rate" "${rate:-0}"
  record "$run" "$label.cpu" "$(cpu_of_times <"$out.times")"
  if [ -n "$rate" ] && [ "$lost" = "0 0" ]; then record "$run" "$label.ok" 1; else
    record "$run" "$label.ok" 0
    echo "run $run $label: $(cat "$out.writer") / $(cat "$out.reader")" >>"$work/problems"
  fi
}

# As in configs/demo.yaml: batches of up to 256 estimates at speed 0 (one per sample in real
# time anyway), and each estimator waits for its estimate readers (the logger, the latency
# listener) so none of its answers precede them.
start_estimators() {  # start_estimators DIR READERS ALGORITHM...  (pids into est_pids)
  local dir=$1 readers=$2
  shift 2
  est_pids=()
  for id in "$@"; do
    "$bin/grindid-estimator" --config "$root/configs/estimator.yaml" --id "$id" --algorithm "$id" \
      --exit-when-finished --checkpoint-dir "" --estimate-batch 256 --wait-readers "$readers" \
      --wait-timeout 30 --domain "$domain" >"$dir/$id.log" 2>&1 &
    est_pids+=($!)
  done
}

# Every sample stored once, every in-contact sample answered by each estimator (the database).
# shellcheck source=SCRIPTDIR/db_complete.sh
. "$root/tests/bench/db_complete.sh"

shape() {  # shape RUN LABEL SPEED WITH_LOGGER ALGORITHM...
  local run=$1 label=$2 speed=$3 with_logger=$4
  shift 4
  local dir=$work/$label-$run-speed$speed readers=$# lat_pid="" listen=0
  mkdir -p "$dir"
  [ "$speed" = 0 ] || listen=1
  (
    cd "$dir" || exit 1
    start_estimators "$dir" "$((with_logger + listen))" "$@"
    if [ "$with_logger" = 1 ]; then
      "$bin/grindid-logger" --config "$root/configs/logger.yaml" --db "$dir/demo.db" \
        --domain "$domain" >"$dir/logger.log" 2>&1 &
      logger_pid=$!
      readers=$((readers + 1))
    fi
    if [ "$listen" = 1 ]; then
      "$bin/grindid-estimate-latency-bench" --domain "$domain" --qos "$qos" \
        --seconds "$(awk -v s="$latency_s" 'BEGIN { print s + 60 }')" >"$dir/latency.txt" 2>&1 &
      lat_pid=$!
      readers=$((readers + 1))
    fi
    "$bin/grindid-acquisition" --config "$sim" --source sim --speed "$speed" \
      --wait-readers "$readers" --wait-timeout 30 --domain "$domain" >"$dir/acquisition.log" 2>&1 &
    local acq=$!
    if [ "$speed" != 0 ]; then
      # A short real-time run: stop the source once it streamed latency_s (after discovery).
      sleep "$(awk -v s="$latency_s" 'BEGIN { print s + 1.5 }')"
      kill -TERM "$acq" 2>/dev/null
    fi
    wait_bounded "$acq" 600 "run $run $label: the acquisition"
    local acq_status=$?
    if [ "$acq_status" != 0 ]; then
      echo "run $run $label: the acquisition exited $acq_status" >>"$work/problems"
      for p in "${est_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
    fi
    for p in "${est_pids[@]}"; do wait_bounded "$p" 60 "run $run $label: an estimator"; done
    if [ "$with_logger" = 1 ]; then
      local published
      published=$(sed -n 's/.*finished: \([0-9]*\) samples in.*/\1/p' "$dir/acquisition.log")
      local polled_at
      for _ in $(seq 100); do  # up to 20 s for the last commit
        # The end, end to end: when the poll that first counted every row began (the rows were
        # in by then; the whole check, seconds long on 1 M samples, only confirms them).
        polled_at=$(date +%T.%3N)
        if [ "$(rows_counted "$dir/demo.db" "$#" "${published:-0}")" = 1 ]; then
          if [ "$(database_complete "$dir/demo.db" "$#" "${published:-0}")" = 1 ]; then
            echo "[$polled_at] every row stored" >"$dir/stored_at"
          fi
          break
        fi
        sleep 0.2
      done
      kill -TERM "$logger_pid"
      wait_bounded "$logger_pid" 30 "run $run $label: the logger"
    fi
    if [ -n "$lat_pid" ]; then  # the estimates are in once the estimators have exited
      kill -TERM "$lat_pid" 2>/dev/null
      wait "$lat_pid"
    fi
    times >"$dir/times"
  )
  local acq_log=$dir/acquisition.log published ok=1
  published=$(sed -n 's/.*finished: \([0-9]*\) samples in.*/\1/p' "$acq_log")
  grep -q "), all acknowledged in .*unpublished at the end 0," "$acq_log" || ok=0
  for id in "$@"; do
    grep -q "$id: stream complete .*: ${published:-x} samples answered .* 0 missing," \
      "$dir/$id.log" || ok=0
    # Fast DDS 2.9.1 sometimes aborts an estimator as it exits, after its stream was complete
    # (README, "Tests and benchmarks"): noted, not a loss (the lines above judge that).
    if grep -q "Assertion" "$dir/$id.log"; then
      echo "run $run $label at --speed $speed, $id: $(grep -m1 Assertion "$dir/$id.log")" >>"$work/notes"
    fi
  done
  if [ "$with_logger" = 1 ] && { [ ! -f "$dir/stored_at" ] ||
    [ "$(database_complete "$dir/demo.db" "$#" "${published:-0}")" != 1 ]; }; then
    ok=0  # not every row stored, or not within the 20 s the poll waits (no end to time)
  fi
  if [ "$speed" = 0 ]; then
    # From the acquisition's first write (its finish line minus its acknowledged time) to the
    # last line of an estimator's summary (printed once its estimates were acknowledged) or,
    # with the logger, to when the database held every row, whichever is later.
    local finish_line until_acked t0 t1 t
    finish_line=$(grep "finished: .* samples in" "$acq_log")
    until_acked=$(sed -n 's/.*acknowledged in \([0-9.]*\) s.*/\1/p' <<<"$finish_line")
    t1=$(stamp_of <<<"$finish_line")
    t0=$(awk -v t="$t1" -v d="${until_acked:-0}" 'BEGIN { print t - d }')
    # With the logger: until every row was stored (found by polling, within 0.2 s).
    for t in $(for id in "$@"; do grep "$id: stream complete" "$dir/$id.log"; done | stamp_of) \
      $([ -f "$dir/stored_at" ] && stamp_of <"$dir/stored_at"); do
      [ -z "$t" ] || t1=$(awk -v a="$t1" -v b="$t" -v t0="$t0" \
        'BEGIN { if (b < t0 - 43200) b += 86400; print (b > a ? b : a) }')
    done
    record "$run" "$label.rate" "$(awk -v n="${published:-0}" -v a="$t0" -v b="$t1" \
      'BEGIN { if (b < a) b += 86400; print (b > a ? n / (b - a) : 0) }')"
    record "$run" "$label.cpu" "$(cpu_of_times <"$dir/times")"
    record "$run" "$label.ok" "$ok"
  else
    local line
    for id in "$@"; do
      line=$(grep "^estimator $id:" "$dir/latency.txt")
      record "$run" "$label.$id.p50" "$(sed -n 's/.*p50 \([0-9]*\).*/\1/p' <<<"$line")"
      record "$run" "$label.$id.p99" "$(sed -n 's/.*p99 \([0-9]*\).*/\1/p' <<<"$line")"
      record "$run" "$label.$id.max" "$(sed -n 's/.*max \([0-9]*\).*/\1/p' <<<"$line")"
    done
    record "$run" "$label.latency_ok" "$ok"
  fi
  [ "$ok" = 1 ] || echo "run $run $label at --speed $speed: see $dir (nothing lost? no)" >>"$work/problems"
}

echo "pipeline benchmark: $samples samples ($sim), domain $domain, $runs run(s); load average" \
  "$(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
record 0 load.start "$(cut -d' ' -f1 /proc/loadavg)"
# The parts of a run: bare transport modes (label, mode, samples per write) and shapes (label,
# whether the logger records, the estimators).
if [ "$quick" = 1 ]; then
  bare_modes=("bare.batch64 batch 64")
  shapes=("demo 1 ukf rls")
else
  bare_modes=("bare.sample sample 1" "bare.async async 1" "bare.batch16 batch 16"
    "bare.batch64 batch 64" "bare.batch256 batch 256" "bare.shared1 shared 1"
    "bare.shared64 shared 64")
  shapes=("ukf 0 ukf" "ukf+rls 0 ukf rls" "demo 1 ukf rls")
fi
for run in $(seq "$runs"); do
  echo "run $run: bare transport ... (${SECONDS} s)"
  for mode in "${bare_modes[@]}"; do
    # shellcheck disable=SC2086  # the words of one mode
    bare "$run" $mode
  done
  speeds=0
  [ "$latency_s" = 0 ] || speeds="0 1"
  for speed in $speeds; do
    echo "run $run: shapes at --speed $speed ... (${SECONDS} s)"
    for s in "${shapes[@]}"; do
      read -r label with_logger estimators <<<"$s"
      # shellcheck disable=SC2086  # the estimators' ids
      shape "$run" "$label" "$speed" "$with_logger" $estimators
    done
  done
  if [ "$rows" != 0 ]; then
    echo "run $run: store ... (${SECONDS} s)"
    out=$("$bin/grindid-store-bench" --rows "$rows" --bare-sqlite 2>&1)
    record "$run" store.record_writer "$(sed -n 's/^RecordWriter (SQLite) *\([0-9]*\).*/\1/p' <<<"$out")"
    record "$run" store.bare "$(sed -n 's/^bare SQLite loop *\([0-9]*\).*/\1/p' <<<"$out")"
  fi
  if [ "$quick" = 0 ]; then
    echo "run $run: estimator updates ... (${SECONDS} s)"
    out=$("$bin/grindid-bench" --benchmark_filter='^bench_update/(ukf|rls)$' \
      --benchmark_format=csv 2>/dev/null)
    for id in ukf rls; do  # CPU ns per update (the CSV's fourth column)
      record "$run" "update.$id" "$(awk -F, -v n="\"bench_update/$id\"" '$1 == n { print $4 }' <<<"$out")"
    done
  fi
done
record 0 load.end "$(cut -d' ' -f1 /proc/loadavg)"

status=0
python3 - "$results" "$samples" <<'EOF' || status=1
import collections, statistics, sys
values = collections.defaultdict(dict)
for line in open(sys.argv[1]):
    run, key, value = line.rstrip("\n").split("\t")
    try:
        values[key][run] = float(value)
    except ValueError:
        values[key][run] = float("nan")
def stat(xs, fmt="{:,.0f}"):
    xs = [x for x in xs if x == x]
    if not xs:
        return "-"
    med = fmt.format(statistics.median(xs)).replace(",", " ")
    if len(xs) == 1:
        return med
    return "{} [{}-{}]".format(med, fmt.format(min(xs)).replace(",", " "), fmt.format(max(xs)).replace(",", " "))
def ok_runs(label):
    return [r for r, ok in values.get(label + ".ok", {}).items() if ok == 1]
def ratio(key, ref, runs=None):
    return [values[key][r] / values[ref][r] for r in values.get(key, {})
            if r in values.get(ref, {}) and values[ref][r] > 0 and (runs is None or r in runs)]
labels = [("bare.sample", "bare: 1 sample per write"), ("bare.async", "bare: async publish"),
          ("bare.batch16", "bare: 16 per write"), ("bare.batch64", "bare: 64 per write"),
          ("bare.batch256", "bare: 256 per write"), ("bare.shared1", "bare: data-sharing, loans, 1"),
          ("bare.shared64", "bare: data-sharing, loans, 64"), ("ukf", "acquisition -> ukf"),
          ("ukf+rls", "acquisition -> ukf + rls"), ("demo", "acquisition -> ukf + rls + logger")]
print("\n%d samples per run; median [min-max] of %d run(s)" % (int(sys.argv[2]), len(values.get("demo.ok", values.get("bare.sample.ok", {})))))
print("| what | samples/s | x bare 1/write | x bare 256/write | max/min | CPU s per M samples | runs that lost nothing |")
print("|---|---|---|---|---|---|---|")
for key, name in labels:
    if key + ".rate" not in values:
        continue
    # The figures of the runs that lost nothing (of every run, marked, when none did); a ratio
    # only where the reference of the same run lost nothing either.
    ok = values[key + ".ok"]
    runs = ok_runs(key) or list(ok)
    mark = "" if ok_runs(key) else " (each run lost samples)"
    rates = [values[key + ".rate"][r] for r in runs]
    spread = "%.2f" % (max(rates) / min(rates)) if min(rates) > 0 else "-"
    cpu = [values[key + ".cpu"][r] * 1e6 / int(sys.argv[2]) for r in runs]
    print("| %s | %s%s | %s | %s | %s | %s | %d of %d |" % (name, stat(rates), mark,
          stat(ratio(key + ".rate", "bare.sample.rate", set(runs) & set(ok_runs("bare.sample"))), "{:.2f}"),
          stat(ratio(key + ".rate", "bare.batch256.rate", set(runs) & set(ok_runs("bare.batch256"))), "{:.3f}"),
          spread, stat(cpu), sum(ok.values()), len(ok)))
lat = [k[:-4] for k in values if k.endswith(".p50")]
if lat:
    print("\nsample -> estimate latency at 512 Hz (arrival to arrival at a listener, after the first second), us")
    print("| shape: estimator | p50 | p99 | max | nothing lost |")
    print("|---|---|---|---|---|")
    for k in sorted(lat, key=lambda k: [l for l, _ in labels].index(k.split(".")[0])):
        shape = k.split(".")[0]
        ok = values.get(shape + ".latency_ok", {})
        print("| %s: %s | %s | %s | %s | %d of %d |" % (dict(labels)[shape].split(" -> ")[1], k.split(".", 1)[1],
              stat(values[k + ".p50"].values()), stat(values[k + ".p99"].values()), stat(values[k + ".max"].values()),
              sum(ok.values()), len(ok)))
if "store.bare" in values:
    print("\n| store, rows/s | median [min-max] |")
    print("|---|---|")
    print("| RecordWriter (SQLite, the logger's) | %s |" % stat(values["store.record_writer"].values()))
    print("| bare SQLite loop, same schema and rows | %s |" % stat(values["store.bare"].values()))
    print("| ratio | %s |" % stat(ratio("store.record_writer", "store.bare"), "{:.2f}"))
if "update.ukf" in values:
    print("\n| estimator update, CPU ns (grindid-bench) | median [min-max] |")
    print("|---|---|")
    for id in ("ukf", "rls"):
        print("| %s | %s |" % (id, stat(values["update." + id].values(), "{:.1f}")))
print("\nload average (1 min) at the start %.2f, at the end %.2f" % (values["load.start"]["0"], values["load.end"]["0"]))
EOF
# shellcheck source=SCRIPTDIR/notes_and_problems.sh
. "$root/tests/bench/notes_and_problems.sh"
print_notes_and_problems || status=1
exit $status
