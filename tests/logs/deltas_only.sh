#!/usr/bin/env bash
# A log without cov-sim (as on real robots: the agents' commands and deltas and the
# coordinator's objectives and keyframes only): cov-analyze rebuilds the map and ê from the
# deltas alone, and in lockstep they equal cov-sim's true ê at every step, to the last digit.
source "$(dirname "$0")/common.sh" "$@"
OUT="$WORK/deltas"
rm -rf "$OUT" && mkdir -p "$OUT"
"$BIN/cov_log_edit" copy "$LOG" "$OUT/team.lcm" --only COV_COMMAND,COV_DELTA,COV_OBJECTIVES,COV_MAP_TILE,COV_STATUS
"$BIN/cov-analyze" "$OUT/team.lcm" --scenario "$MISSION/scenario.ini" --out "$OUT/a" --every 500 \
  > /dev/null 2> "$OUT/err" || { cat "$OUT/err"; exit 1; }
cat "$OUT/err"
grep -q "no metrics of cov-sim" "$OUT/err"
[ "$(json_value "$OUT/a/analysis.json" team_samples)" = 1001 ]
# t and ê (%.17g) of every step equal cov-sim's, and so do e and ē.
cut -d, -f1-4 "$MISSION/metrics.csv" | cmp - <(cut -d, -f1-4 "$OUT/a/team/metrics.csv")
cut -d, -f1-4 "$MISSION/metrics.csv" | cmp - <(cut -d, -f1-4 "$OUT/a/metrics.csv")
png "$OUT/a/fig2.png" "$OUT"/a/maps/frame-000{0,1,2}.png
echo PASS
