#!/usr/bin/env bash
# A late agent (realtime). Agent 5 starts 1.5 s after the others; it rebuilds its map
# from the coordinator's keyframes within one keyframe period (5 time units, plus the 20 ms
# guard of a keyframe that may miss a delta sent just before the agent listened: 0.4 time
# units at rtf 20, plus one step) of its first tick, then covers (decides, deposits); its final map equals the coordinator's.
#   late_agent.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt3-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
timeout 60 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 5 --set mission.duration=80 \
  --mode realtime --rtf 20 --keyframe-every 5 --late-agent 5 --late-delay 1.5 \
  --lcm-url "$COV_URL" --mission t3 --out "$WORK/launch" --dump-maps --no-plots --timeout 50 \
  2> "$WORK/launch.log" > "$WORK/launch.out" || { tail -30 "$WORK/launch.log"; exit 1; }
grep -E "cov-agent-5|exit codes" "$WORK/launch.log"
sync=$(grep -oE "cov-agent-5: synced from keyframe .* \(first tick seen at t = [0-9.e+-]+, [0-9.e+-]+ time units later\)" "$WORK/launch.log") \
  || { echo "agent 5 never synced"; exit 1; }
lag=$(echo "$sync" | sed -E 's/.*, ([0-9.e+-]+) time units later.*/\1/')
awk -v lag="$lag" 'BEGIN { printf "synced %.3g time units after its first tick\n", lag; exit !(lag <= 5.5) }'
line=$(grep -E "cov-agent-5: done" "$WORK/launch.log")
echo "$line" | grep -q "late start yes" || { echo "agent 5 did not start late"; exit 1; }
decisions=$(echo "$line" | sed -E 's/.*, ([0-9]+) decisions.*/\1/')
deposited=$(echo "$line" | sed -E 's/.*deposited ([0-9.e+-]+),.*/\1/')
awk -v n="$decisions" -v d="$deposited" 'BEGIN { printf "agent 5: %d decisions, deposited %g\n", n, d; exit !(n > 100 && d > 0) }'
compare_maps 1e-6 "$WORK/launch/map-cov-coordinator.txt" "$WORK/launch/map-cov-agent-5.txt" "$WORK/launch/map-cov-agent-0.txt"
echo "PASS"
