#!/usr/bin/env bash
# A partition in a realtime mission across hosts: Sim 1 team, rtf 5, 60 time units (12 wall
# seconds), seed 5. From 3 s to 6 s (t ≈ 15 to 30: within the 20 time units of deltas the
# holders keep for repair, docs/ARCHITECTURE.md "Repair") agent 2's host is cut off from the
# team (hosts.sh partition a2 sim: it keeps only its link to cov-sim, which stands for its own
# sensors and body), then healed. Meanwhile it keeps covering on its own map: cov-sim never
# counts it absent, and it counted the others' messages it lost. After healing, loss repair
# brings every replica back: at the end each agent's map equals the coordinator's within
# 1e-9·Λ* (5e-8), and cov-sim's true map within rms 3 (what separates a replica from the
# truth in realtime is timing, cov-sim stepping with an older command: 0.11 in a Release
# build, 1.97 seen under the sanitizers).
#   hosts_partition.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/hosts.sh" "covh4-$$" sim coord a0 a1 a2 a3 a4 a5 obs
rm -rf "$WORK" && mkdir -p "$WORK"
COV_TEAM_TIMEOUT=60 start_team "$BIN" "$WORK" 6 "$SCEN" --seed 5 --set mission.duration=60 \
  --mode realtime --rtf 5 --lcm-url "$COV_URL" --mission h4
wait_for_line "$WORK/sim.log" "cov-sim: " 15 || true
sleep "${COV_CUT_AT:-3}"
partition a2 sim
sleep "${COV_CUT_FOR:-3}"
heal a2
echo "agent 2 cut off for ${COV_CUT_FOR:-3} s, healed at $(date +%s.%N | cut -c1-14)"
wait_team "$WORK"
grep -E "cov-sim: done" "$WORK/sim.log" | grep -q "absent events 0," ||
  { echo "cov-sim counted an absent agent: the partitioned robot stopped"; exit 1; }
lost=$(sed -n 's/.*counters: received [0-9]* dropped \([0-9]*\).*/\1/p' "$WORK/a2.log")
echo "agent 2 counted ${lost:-0} lost messages"
[ "${lost:-0}" -gt 0 ] || { echo "agent 2 lost nothing: the partition did not act"; exit 1; }
compare_maps 5e-8 "$WORK/out/map-cov-coordinator.txt" "$WORK"/out/map-cov-agent-?.txt
map_rms_within 3.0 "$WORK/out/map-cov-sim.txt" "$WORK"/out/map-cov-agent-?.txt "$WORK/out/map-cov-coordinator.txt"
echo "PASS"
