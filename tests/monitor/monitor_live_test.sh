#!/usr/bin/env bash
# The live view redraws at about 5 Hz and stops by itself after --duration.
# usage: monitor_live_test.sh PUBLISHER MONITOR DOMAIN
set -u
publisher=$1 monitor=$2 domain=$3
"$publisher" --domain "$domain" --duration 6 --rate 100 &
pub=$!
trap 'kill $pub 2>/dev/null; wait $pub 2>/dev/null' EXIT
out=$(timeout 10 "$monitor" --domain "$domain" --duration 2 --plain 2>&1)
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: monitor exited with $rc"; echo "$out"; exit 1; }
frames=$(echo "$out" | grep -c "^grindid-monitor  domain $domain")
echo "$frames frames"
[ "$frames" -ge 6 ] && [ "$frames" -le 14 ] || { echo "FAIL: $frames frames in 2 s"; exit 1; }
echo "$out" | tail -n 12 | grep -q "ukf-t" || { echo "FAIL: last frame lacks ukf-t"; echo "$out" | tail -20; exit 1; }
echo "$out" | grep -q $'\x1b' && { echo "FAIL: --plain printed escape codes"; exit 1; }
echo "PASS"
