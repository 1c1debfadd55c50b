#!/usr/bin/env bash
# A child that dies: agent 2 is killed (SIGKILL) in the middle of a mission. cov-launch
# reports it by name, stops the others, leaves no process behind and exits non-zero.
#   child_dies.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt7-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --mode realtime --rtf 1 --lcm-url "$COV_URL" \
  --mission t7 --out "$WORK/launch" --no-plots --progress 2> "$WORK/launch.log" > /dev/null &
pid=$!
wait_for_line "$WORK/launch.log" "cov-launch: t = " 15 || true
victim=$(agent_pid 2)
[ -n "$victim" ] || { echo "agent 2 not found"; tail "$WORK/launch.log"; exit 1; }
kill -KILL "$victim"
rc=0
timeout 10 tail --pid="$pid" -f /dev/null || { echo "cov-launch did not end"; exit 1; }
wait "$pid" || rc=$?
grep -E "died|exit codes" "$WORK/launch.log"
grep -q "cov-agent-2 died: killed by signal 9" "$WORK/launch.log" || { echo "death not reported"; exit 1; }
[ "$rc" -ne 0 ] || { echo "cov-launch exited 0"; exit 1; }
[ "$(ip netns pids "$COV_NS" | wc -l)" -eq 0 ] || { echo "processes left"; exit 1; }
grep -q "cov-sim=exit 0" "$WORK/launch.log" || { echo "cov-sim not stopped cleanly"; exit 1; }
echo "PASS (cov-launch exit code $rc)"
