#!/usr/bin/env bash
# Builds the libFuzzer targets of grindid's parsers (clang, ASan + UBSan, tests/fuzz) and runs
# each for a while on a copy of its seed corpus.
# Usage: deploy/fuzz.sh [--seconds N] [target...]
#   --seconds N   how long each target runs (default 60)
#   target        contact_csv, stream_line, netft_rdt, yaml_config, checkpoint_file (default: all)
# Environment: FUZZ_BUILD_DIR (default build-fuzz/), FUZZ_FINDINGS_DIR (default a new
#   grindid-fuzz-findings-XXXXXX under $TMPDIR), JOBS (build jobs).
# Prints the executions per target. A crash, sanitizer report, hang (10 s per input), memory
# blow-up (2 GB) or unexpected exception is a finding: its input and log are kept in the findings
# folder, and the script exits 1. Reproduce one with: build-fuzz/bin/fuzz_<target> <input file>.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

ALL_TARGETS=(contact_csv stream_line netft_rdt yaml_config checkpoint_file)
seconds=60
targets=()
while (($#)); do
  case $1 in
    --seconds)
      [[ ${2:-} =~ ^[0-9]+$ && $2 -gt 0 ]] || { echo "--seconds needs a positive integer" >&2; exit 2; }
      seconds=$2
      shift 2
      ;;
    -h | --help)
      sed -n '2,12s/^# \{0,1\}//p' "${BASH_SOURCE[0]}"
      exit 0
      ;;
    -*)
      echo "unknown option $1 (see --help)" >&2
      exit 2
      ;;
    *)
      [[ " ${ALL_TARGETS[*]} " == *" $1 "* ]] ||
        { echo "unknown target $1 (targets: ${ALL_TARGETS[*]})" >&2; exit 2; }
      targets+=("$1")
      shift
      ;;
  esac
done
((${#targets[@]})) || targets=("${ALL_TARGETS[@]}")

start=$(date +%s)
install_packages "${GRINDID_FUZZ_PACKAGES[@]}"

build_dir=${FUZZ_BUILD_DIR:-$GRINDID_ROOT/build-fuzz}
log "configuring the fuzzers (clang-14, libFuzzer, ASan + UBSan) in $build_dir"
# -O1: the usual trade of fuzzing speed against readable stack traces; NDEBUG stays undefined so
# the asserts of Eigen and of the code run too.
CC=clang-14 CXX=clang++-14 cmake -S "$GRINDID_ROOT" -B "$build_dir" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1" -DGRINDID_BUILD_FUZZERS=ON \
  -DGRINDID_BUILD_TESTS=OFF -DGRINDID_BUILD_BENCHMARKS=OFF >/dev/null
log "building the fuzzers with $JOBS jobs"
cmake --build "$build_dir" -j "$JOBS" --target grindid_fuzzers
built=$(date +%s)

work=$(mktemp -d "${TMPDIR:-/tmp}/grindid-fuzz-work-XXXXXX")
trap 'rm -rf "$work"' EXIT
findings_dir=${FUZZ_FINDINGS_DIR:-$(mktemp -d "${TMPDIR:-/tmp}/grindid-fuzz-findings-XXXXXX")}
mkdir -p "$findings_dir"

# Undefined behaviour aborts already (-fno-sanitize-recover); these make ASan do the same and
# give symbolised stacks.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

status=0
summary=()
for target in "${targets[@]}"; do
  corpus="$work/$target"
  mkdir -p "$corpus"
  cp "$GRINDID_ROOT/tests/fuzz/corpus/$target/"* "$corpus/"
  # The example configurations are valid inputs too (kept in one place: configs/).
  [[ $target == yaml_config ]] && cp "$GRINDID_ROOT/configs/"*.yaml "$corpus/"
  seeds=$(find "$corpus" -type f | wc -l)
  log "fuzzing $target for $seconds s ($seeds seed inputs)"
  run_log="$work/$target.log"
  rc=0
  (cd "$work" && "$build_dir/bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings_dir/$target-" \
    "$corpus") >"$run_log" 2>&1 || rc=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$run_log" | tail -1)
  corpus_size=$(find "$corpus" -type f | wc -l)
  artifacts=$(find "$findings_dir" -maxdepth 1 -type f -name "$target-*" | wc -l)
  if ((rc != 0 || artifacts != 0)); then
    status=1
    cp "$run_log" "$findings_dir/$target.log"
    log "$target: FINDING (exit $rc); input and log in $findings_dir:"
    grep -E 'ERROR:|runtime error|unexpected|deadly signal|Test unit written|^SUMMARY' "$run_log" |
      head -20 >&2 || true
    summary+=("$target: ${executions:-?} executions, FINDING (see $findings_dir/$target.log)")
  else
    summary+=("$target: ${executions:-?} executions, corpus $seeds -> $corpus_size, no findings")
  fi
done

log "fuzzing summary (build $((built - start)) s, total $(($(date +%s) - start)) s):"
printf '  %s\n' "${summary[@]}"
if ((status == 0)); then
  rmdir "$findings_dir" 2>/dev/null || true
else
  log "findings kept in $findings_dir"
fi
exit $status
