#!/bin/bash
# Cyclone DDS subscriber <- grindid-acquisition (Fast DDS) on one domain.
# usage: run_interop.sh ACQUISITION_EXE CYCLONE_SUBSCRIBER_EXE SIM_CONFIG DOMAIN FASTDDS_TOOL
set -u
acquisition=$1 subscriber=$2 config=$3 domain=$4 fastdds=$5

"$subscriber" "$domain" 30 &
subscriber_pid=$!
# --wait-readers 1: the acquisition only starts once the Cyclone reader matched (discovery works).
"$acquisition" --config "$config" --domain "$domain" --speed 0 --wait-readers 1 \
  --wait-timeout 20 --source-id interop
acquisition_rc=$?
if [ $acquisition_rc -ne 0 ]; then
  kill -KILL $subscriber_pid 2>/dev/null
  "$fastdds" shm clean >/dev/null 2>&1
fi
wait $subscriber_pid
subscriber_rc=$?
echo "acquisition exit $acquisition_rc, cyclone subscriber exit $subscriber_rc"
[ $acquisition_rc -eq 0 ] && [ $subscriber_rc -eq 0 ]
