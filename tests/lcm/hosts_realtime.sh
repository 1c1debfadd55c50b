#!/usr/bin/env bash
# Realtime across hosts (hosts.sh: cov-sim, cov-coordinator, 6 agents and the observer
# cov-analyze --live each on its own host), rtf 10 (10 ms per step of 0.1), 60 time units:
# the mission completes, the observer has all 601 samples and its summary.json, ê falls by
# more than 10 %, none of the 8 nodes counts a lost or refused message, and every replica
# (each agent's map, the coordinator's) is within rms 0.5 of cov-sim's true map (Λ* = 50).
#   hosts_realtime.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/hosts.sh" "covh2-$$" sim coord a0 a1 a2 a3 a4 a5 obs
rm -rf "$WORK" && mkdir -p "$WORK"
COV_TEAM_TIMEOUT=60 start_team "$BIN" "$WORK" 6 "$SCEN" --seed 4 --set mission.duration=60 \
  --mode realtime --rtf 10 --lcm-url "$COV_URL" --mission h2
wait_team "$WORK"
[ -s "$WORK/out/summary.json" ] || { echo "no summary.json"; exit 1; }
awk -F, 'NR == 2 { first = $2 } NR > 2 { last = $2; n = NR - 1 }
  END { printf "rms error %.4g -> %.4g over %d samples\n", first, last, n;
        exit !(n == 601 && last < 0.9 * first) }' "$WORK/out/metrics.csv"
nodes=("$WORK"/sim.log "$WORK"/coord.log "$WORK"/a?.log)
[ "$(cat "${nodes[@]}" | grep -c 'counters:')" -eq 8 ] || { echo "expected 8 counter lines"; exit 1; }
if cat "${nodes[@]}" | grep -E "counters: received [0-9]+ dropped [1-9]|counters:.* rejected [1-9]"; then
  echo "a node counted a drop or a refusal"
  exit 1
fi
map_rms_within 0.5 "$WORK/out/map-cov-sim.txt" "$WORK"/out/map-cov-agent-?.txt "$WORK/out/map-cov-coordinator.txt"
echo "PASS"
