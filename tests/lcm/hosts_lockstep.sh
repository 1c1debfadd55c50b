#!/usr/bin/env bash
# Lockstep across hosts: cov-sim, cov-coordinator and each of the 6 agents of the paper's
# Sim 1 team on a host of its own (hosts.sh), 100 time units, seed 3, real multicast between
# them (ttl=1), and cov-analyze --live on a ninth host as the observer. The mission equals the
# in-process run (equals_inprocess: the series to 1e-9, every map to cov-sim's), and none of
# the 8 nodes counted a drop or a refusal.
#   hosts_lockstep.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/hosts.sh" "covh1-$$" sim coord a0 a1 a2 a3 a4 a5 obs
rm -rf "$WORK" && mkdir -p "$WORK"
SET=(--seed 3 --set mission.duration=100)
start_team "$BIN" "$WORK" 6 "$SCEN" "${SET[@]}" --mode lockstep --lcm-url "$COV_URL" --mission h1
wait_team "$WORK"
equals_inprocess "$BIN" "$SCEN" "$WORK" "$WORK/out" 6 "${SET[@]}"
nodes=("$WORK"/sim.log "$WORK"/coord.log "$WORK"/a?.log)
[ "$(cat "${nodes[@]}" | grep -c 'counters:')" -eq 8 ] || { echo "expected 8 counter lines"; exit 1; }
if cat "${nodes[@]}" | grep -E "counters: received [0-9]+ dropped [1-9]|counters:.* rejected [1-9]"; then
  echo "a node counted a drop or a refusal"
  exit 1
fi
echo "PASS"
