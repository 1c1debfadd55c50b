#!/usr/bin/env bash
# The safe stop of a robot that no longer knows where it is (docs/ARCHITECTURE.md
# "Realtime"): realtime at rtf 10 with --pose-timeout 0.5; cov-sim is frozen (SIGSTOP) for
# 2 s, so no agent gets a pose. Each of the 6 agents says once that its pose is too old and
# commands zero speed and power, again every 0.5 s (at least 2 zero commands, at most one per
# 0.5 s of the freeze and the scheduling around it), commands again when cov-sim is back, and
# the mission completes with summary.json.
#   pose_timeout.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt30-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 5 --set mission.duration=100 \
  --mode realtime --rtf 10 --pose-timeout 0.5 --lcm-url "$COV_URL" --mission t30 \
  --out "$WORK/launch" --no-plots --progress --timeout 60 2> "$WORK/launch.log" > /dev/null &
pid=$!
wait_for_line "$WORK/launch.log" "cov-launch: t = " 15 || true
sim=$(ns_pid "cov-sim ")
[ -n "$sim" ] || { echo "cov-sim not found"; exit 1; }
kill -STOP "$sim"
sleep 2
kill -CONT "$sim"
wait_exit "$pid" 60 || { echo "cov-launch still running"; exit 1; }
[ "$rc" -eq 0 ] || { echo "cov-launch exit code $rc"; tail -20 "$WORK/launch.log"; exit 1; }
[ -s "$WORK/launch/summary.json" ] || { echo "no summary.json"; exit 1; }
grep -E "commanding|zero commands" "$WORK/launch.log"
for i in 0 1 2 3 4 5; do
  [ "$(grep -c "cov-agent-$i: own pose .* commanding zero speed and power" "$WORK/launch.log")" -ge 1 ] ||
    { echo "agent $i never commanded zero"; exit 1; }
  grep -q "cov-agent-$i: a pose again" "$WORK/launch.log" || { echo "agent $i never again"; exit 1; }
  n=$(sed -nE "s/^cov-agent-$i: zero commands of a stale pose \(--pose-timeout\) ([0-9]+)$/\1/p" \
    "$WORK/launch.log")
  # 2 s frozen, 0.5 s until the first, then one every 0.5 s: 3 or 4; up to 8 on a loaded machine.
  [ -n "$n" ] && [ "$n" -ge 2 ] && [ "$n" -le 8 ] || { echo "agent $i: $n zero commands"; exit 1; }
done
echo "PASS"
