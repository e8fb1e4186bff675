#!/usr/bin/env bash
# Installs what grindid needs, builds it and runs the demo: simulated SCOMPI grinding at five
# power levels, UKF and RLS estimators side by side over Fast DDS, everything logged to SQLite,
# then a Table-2 comparison and an HTML report.
# Usage: deploy/demo.sh [--domain N]     (output in ./demo-output unless DEMO_OUT is set)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

start=$(date +%s)
install_packages
build_project -DGRINDID_BUILD_TESTS=OFF -DGRINDID_BUILD_BENCHMARKS=OFF
clean_shared_memory

out=${DEMO_OUT:-$PWD/demo-output}
mkdir -p "$out"
rm -f "$out/demo.db" "$out/demo.db-wal" "$out/demo.db-shm"
log "running the demo (database: $out/demo.db)"
"$BUILD_DIR/bin/grindid-launch" "$GRINDID_ROOT/configs/demo.yaml" --set "db=$out/demo.db" "$@"
clean_shared_memory

log "writing the report"
"$BUILD_DIR/bin/grindid-report" --db "$out/demo.db" --out "$out/report"
log "report: $out/report/index.html (one page per run: $out/report/run-*/report.html)"
log "demo finished in $(( $(date +%s) - start )) s"
