#!/usr/bin/env bash
# examples.base_adapter_team: cov-base-adapter beside a real team on a bus of its own (a
# network namespace, tests/lcm/netns.sh): Sim 1 in realtime at rtf 25 under cov-launch for 20
# time units, the adapter following agent 0 with L = 0.4, r = 0.1 and a timeout of 0.2 s,
# once with the paper's single integrators and once with unicycles (offset 0.5, ω_max = 2).
# It takes the agent's commands (their ticks never decreasing) and turns each into wheels
# within the base's limits: with v = r·(ω_r + ω_l)/2 and ω = r·(ω_r − ω_l)/L per wall second,
# |v| ≤ k·rtf = 75 (k = 3 units/time) and |ω| ≤ ω_max·rtf = 50, so |ω_r + ω_l| ≤ 1500 and
# |ω_r − ω_l| ≤ 200 rad/s; a single integrator's wheels are equal (ω = 0), a unicycle's turn.
# Once the team has ended, silence: the wheels held at zero with the last tick, before the
# stop's own line; nothing refused.
#   base_adapter_team.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/../lcm/netns.sh" "covba-$$"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK"

# team NAME MIN_TURNING MAX_TURNING [--set ...]: the mission with the adapter beside it
team() {
  local name="$1" min_turning="$2" max_turning="$3" out="$WORK/$1"
  shift 3
  mkdir -p "$out"
  ip netns exec "$COV_NS" "$BIN/cov-base-adapter" "$SCEN" "$@" --id 0 --wheel-base 0.4 \
    --wheel-radius 0.1 --rtf 25 --timeout 0.2 --rate 20 --lcm-url "$COV_URL" --mission "$name" \
    > "$out/wheels.txt" 2> "$out/adapter.log" &
  local adapter=$!
  timeout 60 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" "$@" --seed 4 \
    --set mission.duration=20 --mode realtime --rtf 25 --lcm-url "$COV_URL" --mission "$name" \
    --out "$out/launch" --no-plots --timeout 50 2> "$out/launch.log" > /dev/null ||
    { tail -20 "$out/launch.log"; fail "$name: cov-launch"; }
  sleep 0.5  # past the adapter's timeout: silence
  kill -TERM "$adapter"
  wait_exit "$adapter" 5 || fail "$name: the adapter did not stop on SIGTERM"
  [ "$rc" -eq 0 ] || fail "$name: the adapter exited $rc"
  grep counters "$out/adapter.log"
  awk -v name="$name" -v min_turning="$min_turning" -v max_turning="$max_turning" '
    function abs(x) { return x < 0 ? -x : x }
    $1 != "wheels" || NF != 5 { bad = "not a wheels line: " $0; exit }
    $4 == "run" {
      ++run
      if ($5 < last) { bad = "tick " $5 " after " last; exit }
      last = $5
      if (abs($2 + $3) > 1500 * (1 + 1e-6)) { bad = "faster than k: " $0; exit }
      if (abs($2 - $3) > 200 * (1 + 1e-6)) { bad = "turning faster than omega_max: " $0; exit }
      if ($2 != $3) ++turning
      if ($2 != 0 || $3 != 0) ++moving
    }
    $4 == "hold" && ($2 != 0 || $3 != 0) { bad = "held but not zero: " $0; exit }
    { final = $0 }
    END {
      if (bad != "") { print "FAIL: " name ": " bad; exit 1 }
      printf "%s: %d lines following commands (%d moving, %d turning), last tick %d; last line: %s\n",
        name, run, moving, turning, last, final
      if (run < 100 || moving < 50) { print "FAIL: too few commands followed"; exit 1 }
      if (turning < min_turning || turning > max_turning) { print "FAIL: turning lines"; exit 1 }
      if (final != "wheels 0 0 hold " last) { print "FAIL: not held at zero at the end"; exit 1 }
    }' "$out/wheels.txt"
  # the line before the stop's own: held by the timeout, not by the stop
  tail -2 "$out/wheels.txt" | head -1 | grep -q ' hold ' || fail "$name: not held before the stop"
  grep -qE 'counters: received [1-9][0-9]* .*rejected 0' "$out/adapter.log" ||
    fail "$name: the adapter refused commands or got none"
}
team single 0 0
team unicycle 50 100000 --set robot.kinematics=unicycle
echo PASS
