#!/usr/bin/env bash
# A child that dies (SIGKILL) in the middle of a realtime mission, under each --on-exit:
#   continue (the default): cov-launch reports "cov-agent-2 died: killed by signal 9 (going on
#     without it ...)", the mission goes on to its end, cov-launch exits 0 with summary.json
#     and processes.csv says cov-agent-2 died once, was not restarted;
#   restart: the same, and cov-agent-2 is started again (restart 1): processes.csv has 1 death
#     and 1 restart, and the restarted agent ends the mission with the others (exit 0);
#   stop: cov-launch stops the others (cov-sim exits 0 on the SIGINT) and exits non-zero.
# Every time, no process is left in the namespace.
#   child_dies.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt7-$$"
rm -rf "$WORK" && mkdir -p "$WORK"

# kill_agent_2 POLICY [DURATION]: runs the mission, kills agent 2 once it runs; sets rc.
kill_agent_2() {
  local policy="$1" duration="${2:-120}" log="$WORK/$1.log"
  ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --mode realtime --rtf 20 --seed 2 \
    --set mission.duration="$duration" --lcm-url "$COV_URL" --mission "t7$policy" \
    --out "$WORK/$policy" --no-plots --progress --on-exit "$policy" --timeout 40 \
    2> "$log" > /dev/null &
  local pid=$! victim
  wait_for_line "$log" "cov-launch: t = " 15 || true
  victim=$(agent_pid 2)
  [ -n "$victim" ] || { echo "$policy: agent 2 not found"; tail "$log"; exit 1; }
  kill -KILL "$victim"
  wait_exit "$pid" 30 || { echo "$policy: cov-launch did not end"; exit 1; }
  grep -E "died|again|exit codes" "$log"
  grep -q "cov-agent-2 died: killed by signal 9" "$log" || { echo "$policy: death not reported"; exit 1; }
  [ "$(ip netns pids "$COV_NS" | wc -l)" -eq 0 ] || { echo "$policy: processes left"; exit 1; }
  grep -q "cov-sim=exit 0" "$log" || { echo "$policy: cov-sim did not end cleanly"; exit 1; }
}

kill_agent_2 continue
[ "$rc" -eq 0 ] || { echo "continue: cov-launch exited $rc"; exit 1; }
grep -q "going on without it" "$WORK/continue.log" || { echo "continue: not said"; exit 1; }
grep -q "cov-sim: done at tick 1200/1200" "$WORK/continue.log" || { echo "continue: the mission did not end"; exit 1; }
[ -s "$WORK/continue/summary.json" ] || { echo "continue: no summary.json"; exit 1; }
grep -qx "cov-agent-2,1,0,killed by signal 9 (Killed)" "$WORK/continue/processes.csv" ||
  { cat "$WORK/continue/processes.csv"; echo "continue: processes.csv"; exit 1; }

kill_agent_2 restart
[ "$rc" -eq 0 ] || { echo "restart: cov-launch exited $rc"; exit 1; }
grep -q "started cov-agent-2 again (restart 1 " "$WORK/restart.log" || { echo "restart: not restarted"; exit 1; }
grep -q "cov-sim: done at tick 1200/1200" "$WORK/restart.log" || { echo "restart: the mission did not end"; exit 1; }
grep -qx "cov-agent-2,1,1,exit 0" "$WORK/restart/processes.csv" ||
  { cat "$WORK/restart/processes.csv"; echo "restart: processes.csv"; exit 1; }
[ -s "$WORK/restart/summary.json" ] || { echo "restart: no summary.json"; exit 1; }

kill_agent_2 stop 2000
[ "$rc" -ne 0 ] || { echo "stop: cov-launch exited 0"; exit 1; }
grep -q "stopping the mission" "$WORK/stop.log" || { echo "stop: not said"; exit 1; }
if [ -e "$WORK/stop/summary.json" ]; then echo "stop: outputs written"; exit 1; fi
echo "PASS"
