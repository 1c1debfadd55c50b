#!/usr/bin/env bash
# cov-launch --log leaves a log that ends on a whole event, even when lcm-logger is killed
# (SIGKILL) in the middle of its buffered writes: cov-launch reports its death, goes on
# (--on-exit continue), and at the end cuts the partial last event off with a warning. The
# log then reads to its end without a truncation, and holds messages of the mission.
#   logger_killed.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3/logger-killed"
source "$(dirname "$0")/../lcm/netns.sh" "covlogk-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 5 --set mission.duration=120 \
  --mode realtime --rtf 20 --lcm-url "$COV_URL" --mission logk --out "$WORK/launch" \
  --log "$WORK/mission.lcm" --no-plots --progress --timeout 40 2> "$WORK/launch.log" > /dev/null &
pid=$!
wait_for_line "$WORK/launch.log" "cov-launch: t = " 15 || true
sleep 0.5
logger=$(ns_pid "lcm-logger -f ")
[ -n "$logger" ] || { echo "lcm-logger not found"; tail "$WORK/launch.log"; exit 1; }
kill -KILL "$logger"
wait_exit "$pid" 30 || { echo "cov-launch did not end"; exit 1; }
grep -E "died|partial|exit codes" "$WORK/launch.log"
[ "$rc" -eq 0 ] || { echo "cov-launch exited $rc"; exit 1; }
grep -q "lcm-logger died: killed by signal 9" "$WORK/launch.log" || { echo "death not reported"; exit 1; }
"$BIN/cov-analyze" "$WORK/mission.lcm" --scenario "$WORK/launch/scenario.ini" --out "$WORK/a" \
  --no-plots --no-frames --quiet > /dev/null 2> "$WORK/analyze.err" || { cat "$WORK/analyze.err"; exit 1; }
if grep -q "truncated" "$WORK/analyze.err"; then cat "$WORK/analyze.err"; echo "the log ends in a partial event"; exit 1; fi
events=$(sed -n 's/^  "events": \([0-9]*\),$/\1/p' "$WORK/a/analysis.json")
echo "$events whole events in the log"
[ "$events" -gt 100 ] || { echo "too few events"; exit 1; }
echo PASS
