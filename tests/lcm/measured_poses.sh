#!/usr/bin/env bash
# cov-sim --poses measured (docs/ROBOTS.md "The measured poses"): a team of 3 unicycles on a
# 40 × 40 Sim 1 (seed 4), realtime at rtf 10, whose poses come from 3 cov-base-adapter
# --simulate-base (each robot's base moved by its own wheels, its pose published twice a
# step) instead of cov-sim's integration.
# 1. 60 time units: the mission completes; each robot's pose in the last tick (cov-sim's
#    "last pose" line) is, to the last digit, a pose its adapter published (the pose_t of the
#    seq cov-sim names), taken at the last tick, and no pose was refused or stale; the robots
#    went as far as in the simulated run of the same seed (cov-run, in-process) within 25 %,
#    and the steady ê is at most the simulated one + 3 (the simulated runs' spread over 8 seeds
#    is 1.96: docs/ROBOTS.md).
# 2. 60 time units, robot 1's adapter frozen (SIGSTOP) for 2 s: cov-sim makes robot 1 absent
#    once, its pose at least --measured-timeout (0.3 s) old and less than 1.5 s, and takes it
#    again after; agent 1 commands zero (its own pose older than --pose-timeout 0.6 s, the
#    tick of its pose left behind), the others never; the mission completes.
#   measured_poses.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covmp-$$"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK"
SETS=(--set robot.count=3 --set robot.kinematics=unicycle --set domain.x_max=40
      --set domain.y_max=40 --set mission.duration=60)

# mission NAME: starts the 3 adapters, then the team (cov-launch in the background: $launch)
mission() {
  local name="$1" out="$WORK/$1" i
  mkdir -p "$out"
  adapters=()
  for i in 0 1 2; do
    ip netns exec "$COV_NS" "$BIN/cov-base-adapter" "$SCEN" "${SETS[@]}" --id "$i" --seed 4 --simulate-base \
      --wheel-base 0.4 --wheel-radius 0.1 --rtf 10 --timeout 0.2 --lcm-url "$COV_URL" \
      --mission "$name" > "$out/robot-$i.txt" 2> "$out/robot-$i.log" &
    adapters+=($!)
  done
  ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" "${SETS[@]}" --seed 4 --mode realtime --rtf 10 \
    --poses measured --measured-timeout 0.3 --pose-timeout 0.6 --lcm-url "$COV_URL" \
    --mission "$name" --out "$out/launch" --no-plots --progress --timeout 50 \
    2> "$out/launch.log" > /dev/null &
  launch=$!
}

# finish NAME: the team completed; the adapters stopped
finish() {
  local out="$WORK/$1" a
  wait_exit "$launch" 60 || fail "$1: cov-launch still running"
  [ "$rc" -eq 0 ] || { tail -20 "$out/launch.log"; fail "$1: cov-launch exit code $rc"; }
  [ -s "$out/launch/summary.json" ] || fail "$1: no summary.json"
  for a in "${adapters[@]}"; do kill -TERM "$a"; done
  for a in "${adapters[@]}"; do
    wait_exit "$a" 5 || fail "$1: an adapter did not stop"
    [ "$rc" -eq 0 ] || fail "$1: an adapter exited $rc"
  done
  grep 'cov-sim: measured poses' "$out/launch.log" || fail "$1: no measured poses line"
}

field() { sed -nE "s/.*\"$2\": ([-0-9.e]+).*/\1/p" "$1" | head -1; }

# 1. The ticks carry the adapters' poses.
mission follow
finish follow
out="$WORK/follow"
grep -qE 'cov-sim: measured poses: taken [1-9][0-9]*, off the domain 0, lost 0, stale 0$' \
  "$out/launch.log" || fail "follow: poses refused, lost or stale"
for i in 0 1 2; do
  line=$(grep "cov-sim: robot $i: last pose" "$out/launch.log") || fail "no last pose of robot $i"
  echo "$line"
  read -r x y theta tick seq <<< "$(echo "$line" |
    sed -nE 's/.*last pose (\S+) (\S+) (\S+) of tick ([0-9]+), pose_t seq ([0-9]+) of cov-robot-[0-9]+$/\1 \2 \3 \4 \5/p')"
  [ "$tick" = 600 ] || fail "robot $i: its last pose is of tick $tick, not 600"
  grep -qx "pose $seq $x $y $theta [0-9-]*" "$out/robot-$i.txt" ||
    fail "robot $i: cov-sim's last pose is not the pose_t $seq its adapter published"
  first=$(grep -m1 '^pose ' "$out/robot-$i.txt")
  [ "$(echo "$first" | cut -d' ' -f3-5)" != "$x $y $theta" ] || fail "robot $i never moved"
done
"$BIN/cov-run" "$SCEN" "${SETS[@]}" --seed 4 --no-plots --quiet --out "$WORK/simulated" \
  > /dev/null
sim_e=$(field "$WORK/simulated/summary.json" steady_error)
sim_path=$(field "$WORK/simulated/summary.json" path_length)
e=$(field "$out/launch/summary.json" steady_error)
path=$(field "$out/launch/summary.json" path_length)
echo "steady error: measured $e, simulated $sim_e; path: measured $path, simulated $sim_path"
awk -v e="$e" -v s="$sim_e" 'BEGIN { exit !(e > 0 && e <= s + 3) }' ||
  fail "steady error $e above the simulated $sim_e + 3"
awk -v p="$path" -v s="$sim_path" 'BEGIN { exit !(p >= 0.75 * s && p <= 1.25 * s) }' ||
  fail "path $path not within 25 % of the simulated $sim_path"

# 2. A silent localisation: robot 1 absent, agent 1 commanding zero.
mission silent
out="$WORK/silent"
wait_for_line "$out/launch.log" "cov-launch: t = [1-9]" 30 || fail "silent: the mission never ran"
kill -STOP "${adapters[1]}"
sleep 2
kill -CONT "${adapters[1]}"
finish silent
grep -E 'robot 1: (its pose|a pose again)|cov-agent-.: (own pose|a pose again)' "$out/launch.log" || true
[ "$(grep -c 'cov-sim: robot 1: its pose is' "$out/launch.log")" -eq 1 ] ||
  fail "robot 1 not absent exactly once"
age=$(sed -nE 's/.*robot 1: its pose is ([0-9.]+) s old.*absent from tick ([0-9]+)$/\1/p' \
  "$out/launch.log")
awk -v a="$age" 'BEGIN { exit !(a >= 0.3 && a < 1.5) }' || fail "robot 1 absent at an age of $age s"
from=$(sed -nE 's/.*robot 1: its pose is .* absent from tick ([0-9]+)$/\1/p' "$out/launch.log")
again=$(sed -nE 's/.*cov-sim: robot 1: a pose again at tick ([0-9]+)$/\1/p' "$out/launch.log")
[ -n "$again" ] && [ "$again" -gt "$from" ] || fail "robot 1 not back after tick $from"
if grep -qE 'cov-sim: robot [02]: its pose is' "$out/launch.log"; then
  fail "robot 0 or 2 absent"
fi
grep -qE 'stale 1$' "$out/launch.log" || fail "not one stale robot"
grep -q 'cov-agent-1: own pose .* commanding zero speed and power' "$out/launch.log" ||
  fail "agent 1 never commanded zero"
grep -q 'cov-agent-1: a pose again' "$out/launch.log" || fail "agent 1 never commanded again"
zeros() {
  sed -nE "s/^cov-agent-$1: zero commands of a stale pose \(--pose-timeout\) ([0-9]+)$/\1/p" \
    "$out/launch.log"
}
[ "$(zeros 1)" -ge 1 ] || fail "agent 1: $(zeros 1) zero commands"
[ "$(zeros 0)" = 0 ] && [ "$(zeros 2)" = 0 ] || fail "agents 0, 2: $(zeros 0), $(zeros 2) zeros"
echo PASS
