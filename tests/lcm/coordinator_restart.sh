#!/usr/bin/env bash
# kill -9 of the coordinator, started again with the same command 4 s later (realtime, rtf 20,
# keyframes every 5 time units). Meanwhile the agents say it is gone (no heartbeat for 3 s)
# and choose their objectives on their own maps; the restarted coordinator asks an agent for
# its map (repair_t KEYFRAME naming it), syncs within two keyframe periods of its first tick,
# publishes objectives again (the agents say so) and ends with a map near the truth (not
# empty: rms 23.5 from the truth before) and equal to the agents' (to 1e-6). Then the same
# in lockstep, the coordinator started again at once: cov-sim gives up on the objectives the
# dead coordinator owed, then gives the agents their own deadline (none is marked absent:
# before, all six were, and cov-sim ran ahead of the whole team to the end, ê 42 against 9),
# and every map ends equal to cov-sim's to 1e-9.
#   coordinator_restart.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covr2-$$"
source "$(dirname "$0")/hand_team.sh"
rm -rf "$WORK" && mkdir -p "$WORK"
TEAM_ARGS=("$SCEN" --seed 5 --set mission.duration=180 --mode realtime --rtf 20
  --keyframe-every 5 --lcm-url "$COV_URL" --mission r2)
start_team 6
await_start
sleep 1.5
kill -KILL "$(node_pid coordinator)"
wait_for_line "$WORK/agent-0.log" "cov-coordinator gone" 6 || { echo "agent 0 did not see the coordinator gone"; exit 1; }
sleep 0.5
start_coordinator
await_team 30
cat "$WORK/coordinator.log" "$WORK/agent-0.log"
grep -q "cov-coordinator: started at tick [1-9][0-9]*: rebuilding the map" "$WORK/coordinator.log" \
  || { echo "the restarted coordinator did not start late"; exit 1; }
sync=$(grep -oE "cov-coordinator: synced from keyframe .* of cov-agent-[0-9]+ .*, [0-9.e+-]+ time units later\)" "$WORK/coordinator.log") \
  || { echo "the coordinator never synced from an agent"; exit 1; }
lag=$(echo "$sync" | sed -E 's/.*, ([0-9.e+-]+) time units later.*/\1/')
awk -v lag="$lag" 'BEGIN { printf "synced %.3g time units after its first tick (bound: 2 keyframe periods, 10)\n", lag; exit !(lag <= 10) }'
objectives=$(sed -nE 's/cov-coordinator: done .*, ([0-9]+) objectives,.*/\1/p' "$WORK/coordinator.log")
awk -v n="$objectives" 'BEGIN { printf "restarted coordinator: %d objective updates\n", n; exit !(n >= 10) }'
for i in 0 1 2 3 4 5; do
  grep -q "cov-agent-$i: cov-coordinator gone" "$WORK/agent-$i.log" || { echo "agent $i: no word of the coordinator gone"; exit 1; }
  grep -q "cov-agent-$i: objectives from cov-coordinator again" "$WORK/agent-$i.log" || { echo "agent $i: no word of the coordinator back"; exit 1; }
  used=$(sed -nE 's/.*, used ([0-9]+)$/\1/p' "$WORK/agent-$i.log")
  [ "${used:-0}" -ge 1 ] || { echo "agent $i never chose its own objective"; exit 1; }
done
compare_maps 1e-6 "$WORK/map-agent-0.txt" "$WORK/map-coordinator.txt" "$WORK/map-agent-5.txt"
map_rms_within 1 "$WORK/map-sim.txt" "$WORK/map-coordinator.txt" ||
  { echo "the coordinator's map is beyond rms 1 from the truth"; exit 1; }

WORK="$WORK/lockstep" && mkdir -p "$WORK"
TEAM_ARGS=("$SCEN" --seed 3 --set mission.duration=300 --mode lockstep --lcm-url "$COV_URL"
  --mission r2l)
start_team 6
await_start
sleep 0.5
kill -KILL "$(node_pid coordinator)"
start_coordinator
await_team 60
cat "$WORK/sim.log" "$WORK/coordinator.log"
grep -q "cov-sim: done at tick 3000/3000, .* absent events 0," "$WORK/sim.log" \
  || { echo "lockstep: agents were marked absent"; exit 1; }
grep -q "cov-coordinator: synced from keyframe .* of cov-agent-" "$WORK/coordinator.log" \
  || { echo "lockstep: the coordinator never synced from an agent"; exit 1; }
compare_maps 1e-9 "$WORK/map-sim.txt" "$WORK/map-coordinator.txt" "$WORK/map-agent-0.txt"
echo "PASS"
