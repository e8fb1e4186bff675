#!/usr/bin/env bash
# grindid-monitor --once against the test publisher on its own domain: every estimator and the
# source are listed with their values and rate, and the one that left is shown as gone; the
# advisories published before the monitor joined are listed, counted, the alarm stands out and
# the invalid one is counted as skipped.
# usage: monitor_once_test.sh PUBLISHER MONITOR DOMAIN
set -u
publisher=$1 monitor=$2 domain=$3
fail() { echo "FAIL: $*"; echo "----- monitor output -----"; echo "$out"; exit 1; }

"$publisher" --domain "$domain" --duration 10 --rate 200 --vanish rls-gone:rls --vanish-after 0.4 &
pub=$!
trap 'kill $pub 2>/dev/null; wait $pub 2>/dev/null' EXIT

start=$(date +%s%N)
out=$("$monitor" --once --domain "$domain" --wait 4 2>&1)
rc=$?
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
[ $rc -eq 0 ] || fail "monitor exited with $rc"
echo "$out"
echo "(monitor took ${elapsed_ms} ms)"

row() { echo "$out" | awk -v id="$1" '$1 == id'; }
for id in ukf-t rls-t rls-gone; do [ -n "$(row $id)" ] || fail "estimator $id not listed"; done
echo "$(row ukf-t)" | grep -q " ukf " || fail "ukf-t's algorithm missing"
echo "$(row ukf-t)" | grep -q "164[0-9][0-9] +- 12" || fail "ukf-t's latest h +- sd missing"
echo "$(row rls-gone)" | grep -q " gone " || fail "rls-gone not shown as gone"
echo "$(row ukf-t)" | grep -q " gone " && fail "ukf-t shown as gone"
rate=$(row ukf-t | awk '{print $(NF-4)}')
awk -v r="$rate" 'BEGIN { exit !(r > 100 && r < 300) }' || fail "ukf-t rate $rate not near 200/s"
rejected=$(row rls-t | awk '{print $(NF-3)}')
[ "$rejected" = "3" ] || fail "rls-t rejected count '$rejected' is not the status' 3"
reopened=$(row rls-t | awk '{print $(NF-1)}')
[ "$reopened" = "2" ] || fail "rls-t reopened count '$reopened' is not the status' 2"
echo "$out" | awk '$1 == "sim-t@abcdef"' | grep -q "512.0" ||
  fail "source sim-t (stream sim-t@abcdef) with its rate missing"
echo "$(row ukf-t)" | grep -q " sim-t@abcdef " || fail "ukf-t's stream sim-t@abcdef missing"
echo "$out" | grep -q "rls-gone disappeared" || fail "no disappearance event"
echo "$out" | grep -q "ADVISORIES (2 active: 1 alarm, 1 warning, 0 info; .* 1 invalid skipped)" ||
  fail "advisory counts missing"
[ -n "$(echo "$out" | awk '$1 == "sim-t@abcdef" && $2 == "ALARM" && $3 == "estimator_silent" &&
  $4 == "rls-t"')" ] || fail "the estimator_silent alarm is not listed"
[ -n "$(echo "$out" | awk '$1 == "sim-t@abcdef" && $2 == "warning" &&
  $3 == "power_above_limit"')" ] || fail "the power_above_limit warning is not listed"
echo "$out" | grep -q "ALARM estimator_silent on source sim-t (rls-t)" || fail "no alarm event"
echo "PASS"
