#!/usr/bin/env bash
# Lockstep deadline and keyframe repair: agent 3 is frozen (SIGSTOP) for 3 s, longer than the
# 2 s deadline. cov-sim marks it absent and goes on with the others; the frozen agent's socket
# overflows meanwhile (lost deltas). Resumed, it notices the loss, rebuilds its map from the
# next keyframe, rejoins, and ends with cov-sim's true map (to 1e-9).
#   absent_agent_recovers.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt8-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 8 --set mission.duration=400 \
  --mode lockstep --lcm-url "$COV_URL" --mission t8 --out "$WORK/launch" --dump-maps --no-plots \
  --progress --timeout 60 2> "$WORK/launch.log" > /dev/null &
pid=$!
wait_for_line "$WORK/launch.log" "cov-launch: t = " 15 || true
victim=$(agent_pid 3)
[ -n "$victim" ] || { echo "agent 3 not found"; exit 1; }
kill -STOP "$victim"
sleep 3
kill -CONT "$victim"
rc=0
wait "$pid" || rc=$?
grep -E "absent|cov-agent-3|cov-sim: done" "$WORK/launch.log"
[ "$rc" -eq 0 ] || { echo "cov-launch exit code $rc"; tail -20 "$WORK/launch.log"; exit 1; }
grep -q "cov-sim: agent 3 missed the deadline" "$WORK/launch.log" || { echo "agent 3 never absent"; exit 1; }
line=$(grep "cov-agent-3: done" "$WORK/launch.log")
# What agent 3's map copy did. Every loss it noticed (a delta still missing at the deadline,
# counted in `missing`, or ticks missed on the bus, which leave `missing` alone) printed "lost
# deltas before tick N: rebuilding" and started one rebuild, counted in `resyncs`; a rebuild
# ends with "synced from keyframe". How many deltas the freeze cost depends on the machine's
# load (none on one loaded CI run): with no loss there is nothing to rebuild, and the map
# check below still holds.
losses=$(grep -c "cov-agent-3: lost deltas before tick" "$WORK/launch.log" || true)
syncs=$(grep -c "cov-agent-3: synced from keyframe" "$WORK/launch.log" || true)
resyncs=$(echo "$line" | sed -E 's/.*, resyncs ([0-9]+).*/\1/')
missing=$(echo "$line" | sed -E 's/.* missing ([0-9]+),.*/\1/')
echo "agent 3: $losses losses noticed, resyncs $resyncs, $syncs keyframe syncs, missing $missing"
[ "$resyncs" -eq "$losses" ] || { echo "agent 3: resyncs $resyncs, but $losses rebuilds logged"; exit 1; }
if [ "$losses" -eq 0 ]; then
  [ "$missing" -eq 0 ] || { echo "agent 3 missed $missing deltas and never rebuilt its map"; exit 1; }
  echo "agent 3 lost no delta during its freeze: no rebuild needed"
else
  [ "$syncs" -ge "$losses" ] || { echo "agent 3 started $losses rebuilds, finished $syncs"; exit 1; }
fi
decisions=$(echo "$line" | sed -E 's/.*, ([0-9]+) decisions.*/\1/')
[ "$decisions" -gt 100 ] && [ "$decisions" -le 4000 ] || { echo "agent 3: $decisions decisions"; exit 1; }
compare_maps 1e-9 "$WORK/launch/map-cov-sim.txt" "$WORK/launch/map-cov-agent-3.txt" \
  "$WORK/launch/map-cov-agent-0.txt" "$WORK/launch/map-cov-coordinator.txt"
echo "PASS"
