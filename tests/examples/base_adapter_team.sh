#!/usr/bin/env bash
# examples.base_adapter_team: cov-base-adapter beside a real team on a bus of its own (a
# network namespace, tests/lcm/netns.sh): Sim 1 in realtime at rtf 25 under cov-launch for 20
# time units, the adapter following agent 0 with L = 0.4, r = 0.1 and a timeout of 0.2 s. It
# takes the agent's commands (their ticks increasing), each gives equal wheels (a single
# integrator: ω = 0) within the speed limit, |u| ≤ k = 3 units/time, so 0 ≤ ω_r = ω_l ≤
# k·rtf/r = 750 rad/s; once the team has ended, silence: the wheels held at zero with the last
# tick, and nothing refused.
#   base_adapter_team.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/../lcm/netns.sh" "covba-$$"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK"
ip netns exec "$COV_NS" "$BIN/cov-base-adapter" "$SCEN" --id 0 --wheel-base 0.4 --wheel-radius 0.1 --rtf 25 \
  --timeout 0.2 --rate 20 --lcm-url "$COV_URL" --mission ba > "$WORK/wheels.txt" \
  2> "$WORK/adapter.log" &
adapter=$!
timeout 60 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 4 \
  --set mission.duration=20 --mode realtime --rtf 25 --lcm-url "$COV_URL" --mission ba \
  --out "$WORK/launch" --no-plots --timeout 50 2> "$WORK/launch.log" > /dev/null ||
  { tail -20 "$WORK/launch.log"; fail "cov-launch"; }
sleep 0.5  # past the adapter's timeout: silence
kill -TERM "$adapter"
wait_exit "$adapter" 5 || fail "the adapter did not stop on SIGTERM"
[ "$rc" -eq 0 ] || fail "the adapter exited $rc"
cat "$WORK/adapter.log"
awk '
  $1 != "wheels" || NF != 5 { bad = "not a wheels line: " $0; exit }
  $4 == "run" {
    ++run
    if ($5 < last) { bad = "tick " $5 " after " last; exit }
    last = $5
    if ($2 != $3) { bad = "unequal wheels: " $0; exit }
    if ($2 < 0 || $2 > 750) { bad = "beyond k·rtf/r: " $0; exit }
    if ($2 > 0) ++moving
  }
  $4 == "hold" && ($2 != 0 || $3 != 0) { bad = "held but not zero: " $0; exit }
  { final = $0 }
  END {
    if (bad != "") { print "FAIL: " bad; exit 1 }
    printf "%d lines following commands (%d moving), last tick %d; last line: %s\n", run, moving, last, final
    if (run < 100 || moving < 50) { print "FAIL: too few commands followed"; exit 1 }
    if (final != "wheels 0 0 hold " last) { print "FAIL: not held at zero after the team ended"; exit 1 }
  }' "$WORK/wheels.txt"
# the last line before the stop's own: the wheels were held by the timeout, not by the stop
tail -2 "$WORK/wheels.txt" | head -1 | grep -q ' hold ' || fail "not held before the stop"
grep -qE 'counters: received [1-9][0-9]* .*rejected 0' "$WORK/adapter.log" ||
  fail "the adapter refused commands or got none"
echo PASS
