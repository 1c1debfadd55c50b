#!/usr/bin/env bash
# Realtime at a high real-time factor (rtf 25: 4 ms per step of 0.1). The mission
# completes, ê falls, and no process counts a lost (or rejected) message.
#   realtime_completes.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt2-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
timeout 60 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 4 --set mission.duration=60 \
  --mode realtime --rtf 25 --lcm-url "$COV_URL" --mission t2 --out "$WORK/launch" --no-plots \
  --timeout 50 2> "$WORK/launch.log" > "$WORK/launch.out" || { tail -30 "$WORK/launch.log"; exit 1; }
grep -E "cov-sim: done|counters|exit codes" "$WORK/launch.log"
[ -s "$WORK/launch/summary.json" ] || { echo "no summary.json"; exit 1; }
awk -F, 'NR == 2 { first = $2 } NR > 2 { last = $2; n = NR - 1 }
  END { printf "rms error %.4g -> %.4g over %d samples\n", first, last, n;
        exit !(n == 601 && last < 0.9 * first) }' "$WORK/launch/metrics.csv"
[ "$(grep -c 'counters:' "$WORK/launch.log")" -ge 9 ] || { echo "missing counter lines"; exit 1; }
if grep -E "counters: received [0-9]+ dropped [1-9]|counters:.* rejected [1-9]" "$WORK/launch.log"; then
  echo "messages were lost or rejected"; exit 1
fi
echo "PASS"
