#!/usr/bin/env bash
# lcm-logplayer replays the recorded log, in a private network namespace, into a running
# cov-analyze --live and cov-view --headless: cov-analyze stops at the mission's end with
# the mission's summary, and cov-view writes PNG frames while the map moves.
source "$(dirname "$0")/common.sh" "$@"
source "$(dirname "$0")/../lcm/netns.sh" "covrp-$$"
OUT="$WORK/replay"
rm -rf "$OUT" && mkdir -p "$OUT"
ip netns exec "$COV_NS" timeout 30 "$BIN/cov-analyze" --live --lcm-url "$COV_URL" \
  --scenario "$MISSION/scenario.ini" --out "$OUT/live" --no-plots --no-frames \
  > /dev/null 2> "$OUT/live.err" &
live=$!
ip netns exec "$COV_NS" timeout 30 "$BIN/cov-view" --lcm-url "$COV_URL" --headless \
  --scenario "$MISSION/scenario.ini" --out "$OUT/view" --rate 10 2> "$OUT/view.err" &
view=$!
sleep 0.5
ip netns exec "$COV_NS" timeout 30 lcm-logplayer --lcm-url="$COV_URL" "$LOG"
wait "$live" || { cat "$OUT/live.err"; exit 1; }
wait "$view" || { cat "$OUT/view.err"; exit 1; }
cat "$OUT/live.err" "$OUT/view.err"
same_summary "$MISSION/summary.json" "$OUT/live/summary.json"
grep -q "(ended)" "$OUT/view.err"
n=$(ls "$OUT"/view/frame-*.png | wc -l)
[ "$n" -ge 3 ] && png "$OUT"/view/frame-*.png
echo PASS
