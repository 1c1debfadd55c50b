#!/usr/bin/env bash
# examples.base_adapter_safe_stop: the safe stop from the tick publisher to the wheels
# (docs/ROBOTS.md "Safe stop: the timeouts"). A realtime team at rtf 10 with --pose-timeout
# 0.5 under cov-launch in a network namespace, cov-base-adapter following agent 0 with a
# timeout of 10 s, longer than the test, so that only the agent can stop the wheels; cov-sim
# is frozen (SIGSTOP) for 2 s. The agent's zero commands (of its last tick, again every 0.5 s)
# reach the wheels: at least 2 lines `wheels 0 0 run K` after moving ones, and moving lines
# again once cov-sim is back.
#   base_adapter_safe_stop.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/../lcm/netns.sh" "covbs-$$"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK"
ip netns exec "$COV_NS" "$BIN/cov-base-adapter" "$SCEN" --id 0 --wheel-base 0.4 \
  --wheel-radius 0.1 --rtf 10 --timeout 10 --rate 20 --lcm-url "$COV_URL" --mission bs \
  > "$WORK/wheels.txt" 2> "$WORK/adapter.log" &
adapter=$!
ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 5 --set mission.duration=40 \
  --mode realtime --rtf 10 --pose-timeout 0.5 --lcm-url "$COV_URL" --mission bs \
  --out "$WORK/launch" --no-plots --progress --timeout 60 2> "$WORK/launch.log" > /dev/null &
launch=$!
wait_for_line "$WORK/launch.log" "cov-launch: t = " 15 || true
sim=$(ns_pid "cov-sim ")
[ -n "$sim" ] || fail "cov-sim not found"
kill -STOP "$sim"
sleep 2
kill -CONT "$sim"
wait_exit "$launch" 60 || fail "cov-launch still running"
[ "$rc" -eq 0 ] || { tail -20 "$WORK/launch.log"; fail "cov-launch exit code $rc"; }
grep -E "cov-agent-0: (own pose|a pose again|zero commands)" "$WORK/launch.log"
kill -TERM "$adapter"
wait_exit "$adapter" 5 || fail "the adapter did not stop on SIGTERM"
[ "$rc" -eq 0 ] || fail "the adapter exited $rc"
awk '
  $4 == "run" && ($2 != 0 || $3 != 0) { if (zeros >= 2) again = 1; else moved = 1 }
  $4 == "run" && $2 == 0 && $3 == 0 && moved && !again { ++zeros; tick = $5 }
  END {
    printf "zero commands followed: %d (tick %d); moving before: %d, after: %d\n", zeros, tick, moved, again
    exit !(zeros >= 2 && again)
  }' "$WORK/wheels.txt" || fail "the agent's zero commands did not stop the wheels, or they never ran again"
echo PASS
