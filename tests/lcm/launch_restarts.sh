#!/usr/bin/env bash
# Every role killed (SIGKILL) and started again by cov-launch (--on-exit restart, --on-exit-sim
# restart), realtime, rtf 20, 240 time units, keyframes every 5: agent 2, then the
# coordinator, then cov-sim, a few seconds apart. Each is started again and rejoins: agent 2
# syncs from the coordinator's keyframe, the coordinator from an agent's, cov-sim resumes from
# the coordinator's keyframe at the team's tick; the mission ends with summary.json (cov-launch
# exit 0), and agent 2's and the coordinator's maps equal agent 0's to 1e-6.
#   launch_restarts.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covr4-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
# proc_pid PROGRAM: the pid of the namespace's PROGRAM (cov-sim, cov-coordinator), or nothing.
proc_pid() { ns_pid "/$1 "; }
log="$WORK/launch.log"
ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --mode realtime --rtf 20 --seed 6 \
  --set mission.duration=240 --keyframe-every 5 --lcm-url "$COV_URL" --mission r4 \
  --out "$WORK/out" --dump-maps --no-plots --progress --on-exit restart --on-exit-sim restart \
  --timeout 60 2> "$log" > /dev/null &
launch=$!
wait_for_line "$log" "cov-launch: t = " 15 || { tail "$log"; exit 1; }
sleep 0.5
kill -KILL "$(agent_pid 2)"
wait_for_line "$log" "cov-agent-2: synced from keyframe" 10 || { echo "agent 2 did not sync"; tail -20 "$log"; exit 1; }
sleep 0.5
kill -KILL "$(proc_pid cov-coordinator)"
wait_for_line "$log" "cov-coordinator: synced from keyframe .* of cov-agent-" 10 \
  || { echo "the coordinator did not rebuild from an agent"; tail -20 "$log"; exit 1; }
sleep 0.5
kill -KILL "$(proc_pid cov-sim)"
wait_for_line "$log" "cov-sim: resumed at tick" 15 || { echo "cov-sim did not resume"; tail -20 "$log"; exit 1; }
wait_exit "$launch" 60 || { echo "cov-launch did not end"; exit 1; }
grep -E "died|again|synced|resumed|exit codes|rms" "$log"
[ "$rc" -eq 0 ] || { echo "cov-launch exited $rc"; exit 1; }
for n in cov-agent-2 cov-coordinator cov-sim; do
  grep -q "started $n again (restart 1 " "$log" || { echo "$n not started again"; exit 1; }
done
grep -q "cov-sim: done at tick 2400/2400" "$log" || { echo "the mission did not end"; exit 1; }
[ -s "$WORK/out/summary.json" ] || { echo "no summary.json"; exit 1; }
compare_maps 1e-6 "$WORK/out/map-cov-agent-0.txt" "$WORK/out/map-cov-agent-2.txt" \
  "$WORK/out/map-cov-coordinator.txt"
echo "PASS"
