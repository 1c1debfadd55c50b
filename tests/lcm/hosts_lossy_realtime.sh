#!/usr/bin/env bash
# Realtime across hosts with per-host loss (hosts.sh): the Sim 1 team on 8 hosts and the
# observer on a ninth, rtf 10, 30 time units, seed 4; each of the 8 loses 10 % of the team's
# datagrams it receives, on its own draw. A replica learns of a lost delta from the next one
# or the sender's status and asks for it (docs/ARCHITECTURE.md "Repair"): every agent's final
# map equals the coordinator's within 1e-9·Λ* (Λ* = 50), every replica is within rms 1 of
# cov-sim's true map (timing, as lossy_realtime), none gave a delta up or rebuilt its map, and
# deltas were asked for and repaired.
#   hosts_lossy_realtime.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/hosts.sh" "covh6-$$" sim coord a0 a1 a2 a3 a4 a5 obs
rm -rf "$WORK" && mkdir -p "$WORK"
for h in sim coord a0 a1 a2 a3 a4 a5; do loss "$h" 10; done
COV_TEAM_TIMEOUT=60 start_team "$BIN" "$WORK" 6 "$SCEN" --seed 4 --set mission.duration=30 \
  --mode realtime --rtf 10 --lcm-url "$COV_URL" --mission h6
wait_team "$WORK"
O="$WORK/out"
compare_maps 5e-8 "$O/map-cov-coordinator.txt" "$O"/map-cov-agent-?.txt
map_rms_within 1.0 "$O/map-cov-sim.txt" "$O"/map-cov-agent-?.txt "$O/map-cov-coordinator.txt"
nodes=("$WORK"/coord.log "$WORK"/a?.log)
if cat "${nodes[@]}" | grep -E "missing [1-9]|resyncs [1-9]|rebuilding"; then
  echo "a replica went on without a delta"
  exit 1
fi
cat "${nodes[@]}" | awk '/: repair: requests/ { n++; r += $4; p += $8 }
  END { print n " replicas: delta requests " r ", repaired " p; exit !(n == 7 && r > 0 && p > 0) }' ||
  { echo "expected 7 repair lines, with requests and repairs"; exit 1; }
echo "PASS"
