#!/usr/bin/env bash
# Installs what grindid needs, builds it and runs the whole test suite.
# Usage: deploy/test.sh [--sanitize [--unit]] [extra ctest (--unit: gtest) arguments]
#   --sanitize  build everything with AddressSanitizer and UndefinedBehaviorSanitizer (gcc) in its
#               own build folder (build-sanitize/, or SANITIZE_BUILD_DIR) and run the suite under
#               them: any sanitizer report fails the test that triggered it.
#   --unit      with --sanitize: build and run only the suites without DDS (the unit suites and
#               grindid-offline's: GRINDID_UNIT_TEST_TARGETS in deploy/common.sh), each test
#               program directly.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

sanitize=false
unit_only=false
if [[ ${1:-} == --help || ${1:-} == -h ]]; then
  sed -n '2,9s/^# \{0,1\}//p' "${BASH_SOURCE[0]}"
  exit 0
fi
if [[ ${1:-} == --sanitize ]]; then
  sanitize=true
  shift
  if [[ ${1:-} == --unit ]]; then
    unit_only=true
    shift
  fi
fi

start=$(date +%s)
install_packages
status=0
if ! $sanitize; then
  build_project -DGRINDID_BUILD_TESTS=ON -DGRINDID_BUILD_BENCHMARKS=ON
  clean_shared_memory
  log "running the test suite"
  (cd "$BUILD_DIR" && ctest --output-on-failure --timeout 300 -j "$JOBS" "$@") || status=$?
  clean_shared_memory
elif $unit_only; then
  BUILD_DIR=${SANITIZE_BUILD_DIR:-$GRINDID_ROOT/build-sanitize}
  use_sanitizers
  configure_project -DGRINDID_BUILD_TESTS=ON -DGRINDID_BUILD_BENCHMARKS=OFF \
    "${SANITIZER_CMAKE_OPTIONS[@]}"
  log "building the unit suites with $JOBS jobs"
  cmake --build "$BUILD_DIR" -j "$JOBS" --target "${GRINDID_UNIT_TEST_TARGETS[@]}"
  log "running the unit suites under ASan + UBSan"
  for target in "${GRINDID_UNIT_TEST_TARGETS[@]}"; do
    log "$target"
    (cd "$BUILD_DIR" && "bin/$target" --gtest_brief=1 "$@") || status=1
  done
else
  BUILD_DIR=${SANITIZE_BUILD_DIR:-$GRINDID_ROOT/build-sanitize}
  use_sanitizers
  # Benchmarks measure the optimised build; under the sanitizers they would only cost build time.
  build_project -DGRINDID_BUILD_TESTS=ON -DGRINDID_BUILD_BENCHMARKS=OFF \
    "${SANITIZER_CMAKE_OPTIONS[@]}"
  clean_shared_memory
  log "running the test suite under ASan + UBSan"
  (cd "$BUILD_DIR" && ctest --output-on-failure --timeout 300 -j "$JOBS" "$@") || status=$?
  clean_shared_memory
fi
log "suite finished in $(( $(date +%s) - start )) s (exit $status)"
exit $status
