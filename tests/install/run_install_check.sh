#!/bin/bash
# `cmake --install` into a scratch prefix, then:
#   - every executable, the machine's configs with qos.xml and grindid.env, the units are there;
#   - the installed logger finds <prefix>/etc/grindid/qos.xml by itself (no --qos, no source tree);
#   - `systemd-analyze verify` accepts every unit, the estimator as instance grindid-estimator@ukf
#     (skipped with a message where systemd is absent). Any warning it prints fails the test.
#   - every file of the source tree's configs/ is among them.
# usage: run_install_check.sh BUILD_DIR DOMAIN SOURCE_DIR
set -u
build=$1 domain=$2 source=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
check() {  # check DESCRIPTION CONDITION; false when it failed
  if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); return 1; fi
}
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1
install_rc=$?
check "cmake --install succeeded" '[ $install_rc -eq 0 ]' || cat "$work/install.log"

for exe in acquisition estimator advisor logger monitor launch offline summary report; do
  check "bin/grindid-$exe installed" '[ -x "$prefix/bin/grindid-$exe" ]'
done
for file in acquisition.yaml estimator.yaml advisor.yaml logger.yaml qos.xml grindid.env; do
  check "etc/grindid/$file installed" '[ -f "$prefix/etc/grindid/$file" ]'
done
check "share/grindid/qos.xml installed" '[ -f "$prefix/share/grindid/qos.xml" ]'
for config in "$source"/configs/*; do
  name=$(basename "$config")
  check "configs/$name installed to etc/grindid" '[ -f "$prefix/etc/grindid/$name" ]'
done
units=$prefix/lib/systemd/system
for unit in grindid.target grindid-acquisition.service grindid-estimator@.service \
  grindid-advisor.service grindid-logger.service grindid-discovery@.service; do
  check "unit $unit installed" '[ -f "$units/$unit" ]'
done
check "the units name the installed executables" \
  'grep -q "ExecStart=$prefix/bin/grindid-logger " "$units/grindid-logger.service"'
check "the units read the installed environment file" \
  'grep -q "EnvironmentFile=$prefix/etc/grindid/grindid.env" "$units/grindid-logger.service"'

# The installed logger on its own: the profiles come from the search order, not the sources.
(cd "$work" && timeout -s INT 3 "$prefix/bin/grindid-logger" --domain "$domain" \
  --log-level debug --db "$work/probe.db" >"$work/logger.log" 2>&1)
check "the installed logger loaded $prefix/etc/grindid/qos.xml" \
  'grep -q "QoS profiles loaded from $prefix/etc/grindid/qos.xml" "$work/logger.log"' ||
  tail -n 20 "$work/logger.log"

if ! command -v systemd-analyze >/dev/null; then
  echo "SKIPPED: systemd-analyze not found (no systemd here); the units were not verified"
else
  verify_dir=$work/verify
  mkdir -p "$verify_dir"
  cp "$units"/grindid* "$verify_dir/"
  cp "$verify_dir/grindid-estimator@.service" "$verify_dir/grindid-estimator@ukf.service"
  cp "$verify_dir/grindid-discovery@.service" "$verify_dir/grindid-discovery@0.service"
  for unit in grindid.target grindid-acquisition.service grindid-estimator@ukf.service \
    grindid-advisor.service grindid-logger.service grindid-discovery@0.service; do
    # Type=exec units are verified against the installed prefix; the user "grindid" need not
    # exist for verification.
    output=$(cd "$verify_dir" && systemd-analyze verify --man=no "./$unit" 2>&1)
    rc=$?
    check "systemd-analyze verify $unit (exit $rc${output:+: $output})" '[ $rc -eq 0 ] && [ -z "$output" ]'
  done
fi
exit $((failures != 0))
