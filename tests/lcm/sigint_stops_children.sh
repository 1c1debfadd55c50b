#!/usr/bin/env bash
# SIGINT to cov-launch in the middle of a (long, realtime) mission stops every child
# within 2 s; cov-launch reports each child's exit code and exits 130.
#   sigint_stops_children.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt5-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --mode realtime --rtf 1 --lcm-url "$COV_URL" \
  --mission t5 --out "$WORK/launch" --no-plots --progress 2> "$WORK/launch.log" > /dev/null &
pid=$!
wait_for_line "$WORK/launch.log" "cov-launch: t = " 15 ||
  { echo "the mission never started"; tail "$WORK/launch.log"; exit 1; }
children=$(ip netns pids "$COV_NS" | grep -vx "$pid" | wc -l)
echo "children running: $children"
[ "$children" -eq 8 ] || { echo "expected 8 children"; exit 1; }
t0=$(date +%s.%N)
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
t1=$(date +%s.%N)
left=$(ip netns pids "$COV_NS" | wc -l)
grep "exit codes" "$WORK/launch.log"
awk -v a="$t0" -v b="$t1" 'BEGIN { printf "cov-launch and its children ended %.3f s after SIGINT\n", b - a; exit !(b - a < 2.0) }'
[ "$left" -eq 0 ] || { echo "$left processes left"; exit 1; }
[ "$rc" -eq 130 ] || { echo "cov-launch exit code $rc, expected 130"; exit 1; }
for c in cov-sim cov-coordinator cov-agent-0 cov-agent-5; do
  grep -q "$c=exit 0" "$WORK/launch.log" || { echo "no clean exit code for $c"; exit 1; }
done
echo "PASS"
