# Sourced by tests/bench/pipeline.sh and scale.sh, which set $work (their work folder).
# wait_bounded PID SECONDS WHAT: waits for PID; after SECONDS sends SIGTERM (and records it in
# $work/problems) so a stuck process cannot hang the run. Returns PID's exit status.
wait_bounded() {
  local waited=0
  while kill -0 "$1" 2>/dev/null && [ "$waited" -lt "$(($2 * 10))" ]; do
    sleep 0.1
    waited=$((waited + 1))
  done
  if kill -0 "$1" 2>/dev/null; then
    echo "$3 still running after $2 s: stopped" >>"$work/problems"
    kill -TERM "$1" 2>/dev/null
  fi
  wait "$1"
}
