#!/usr/bin/env bash
# kill -9 of an agent, started again with the same command (realtime, rtf 20, keyframes every
# 20 time units). The restarted agent asks the coordinator for a keyframe at once (repair_t
# KEYFRAME, agent -1) and syncs within 1 time unit of its first tick (the 20 ms guard, 0.4
# time units, and a step or two; waiting for the next periodic keyframe would take up to 20),
# decides again, and ends with the coordinator's map (to 1e-6: the keyframe's values start a
# new scale). Then lockstep (300 time units): cov-sim finds agent 2 absent once at most (the
# deadline; none when it is back before the deadline), the restarted agent syncs and answers every tick from within two keyframe
# periods (200 ticks) of its first (measured: from its first or the next), and its map ends
# equal to cov-sim's to 1e-9.
#   agent_restart.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covr1-$$"
source "$(dirname "$0")/hand_team.sh"
rm -rf "$WORK" && mkdir -p "$WORK"
TEAM_ARGS=("$SCEN" --seed 5 --set mission.duration=80 --mode realtime --rtf 20
  --keyframe-every 20 --lcm-url "$COV_URL" --mission r1)
start_team 6
await_start
sleep 1.0
kill -KILL "$(node_pid agent-2)"
sleep 0.5
start_agent 2
await_team 30
cat "$WORK/agent-2.log"
grep -q "cov-agent-2: first tick [1-9][0-9]* .*asking for a keyframe" "$WORK/agent-2.log" \
  || { echo "the restarted agent 2 did not start late"; exit 1; }
sync=$(grep -oE "cov-agent-2: synced from keyframe .* of cov-coordinator .*, [0-9.e+-]+ time units later\)" "$WORK/agent-2.log") \
  || { echo "agent 2 never synced"; exit 1; }
lag=$(echo "$sync" | sed -E 's/.*, ([0-9.e+-]+) time units later.*/\1/')
awk -v lag="$lag" 'BEGIN { printf "synced %.3g time units after its first tick (bound 1)\n", lag; exit !(lag <= 1) }'
line=$(grep -E "cov-agent-2: done" "$WORK/agent-2.log")
decisions=$(echo "$line" | sed -E 's/.*, ([0-9]+) decisions.*/\1/')
awk -v n="$decisions" 'BEGIN { printf "restarted agent 2: %d decisions\n", n; exit !(n > 100) }'
compare_maps 1e-6 "$WORK/map-coordinator.txt" "$WORK/map-agent-2.txt" "$WORK/map-agent-0.txt"
map_difference rms 1e308 "$WORK/map-sim.txt" "$WORK/map-agent-2.txt"  # agent 2 from the truth

WORK="$WORK/lockstep" && mkdir -p "$WORK"
TEAM_ARGS=("$SCEN" --seed 3 --set mission.duration=300 --mode lockstep --lcm-url "$COV_URL"
  --mission r1l)
start_team 6
await_start
sleep 0.5
kill -KILL "$(node_pid agent-2)"
sleep 0.5
start_agent 2
await_team 60
cat "$WORK/agent-2.log"
grep -qE "cov-sim: done at tick 3000/3000, .* absent events [01]," "$WORK/sim.log" \
  || { grep "cov-sim: done" "$WORK/sim.log"; echo "lockstep: more than one absent event"; exit 1; }
first=$(sed -nE 's/cov-agent-2: first tick ([0-9]+) .*/\1/p' "$WORK/agent-2.log")
decisions=$(sed -nE 's/cov-agent-2: done at tick 3000, ([0-9]+) decisions.*/\1/p' "$WORK/agent-2.log")
echo "lockstep: first tick $first, $decisions decisions of the $((3000 - first)) from it"
[ -n "$first" ] && [ "$decisions" -le $((3000 - first)) ] && [ "$decisions" -ge $((2800 - first)) ] \
  || { echo "lockstep: not back within two keyframe periods (200 ticks) of its first tick"; exit 1; }
compare_maps 1e-9 "$WORK/map-sim.txt" "$WORK/map-agent-2.txt" "$WORK/map-coordinator.txt"
echo "PASS"
