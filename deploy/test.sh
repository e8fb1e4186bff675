#!/usr/bin/env bash
# Installs what grindid needs, builds it and runs the whole test suite.
# Usage: deploy/test.sh [extra ctest arguments]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

start=$(date +%s)
install_packages
build_project -DGRINDID_BUILD_TESTS=ON -DGRINDID_BUILD_BENCHMARKS=ON
clean_shared_memory
log "running the test suite"
status=0
(cd "$BUILD_DIR" && ctest --output-on-failure --timeout 300 -j "$JOBS" "$@") || status=$?
clean_shared_memory
log "suite finished in $(( $(date +%s) - start )) s (exit $status)"
exit $status
