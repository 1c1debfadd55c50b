#!/usr/bin/env bash
# cov-analyze on the recorded log gives the mission's own summary.json (the true metrics of
# cov-sim) figure for figure; the team's view rebuilt from the deltas alone gives the same
# ê at every step (lockstep: the maps are bit-equal) and so the same summary; the channel
# table shows no loss; the pictures are written (fig2, team/fig2, map frames).
source "$(dirname "$0")/common.sh" "$@"
OUT="$WORK/analyze"
rm -rf "$OUT"
"$BIN/cov-analyze" "$LOG" --out "$OUT" --every 250 > "$WORK/analyze.out" 2> "$WORK/analyze.err" \
  || { cat "$WORK/analyze.err"; exit 1; }
cat "$WORK/analyze.err"
same_summary "$MISSION/summary.json" "$OUT/summary.json"
same_summary "$MISSION/summary.json" "$OUT/team/summary.json"
[ "$(json_value "$OUT/analysis.json" team_vs_truth_max_rms_difference)" = 0.0 ]
[ "$(json_value "$OUT/analysis.json" team_vs_truth_compared)" = 1001 ]
[ "$(json_value "$OUT/analysis.json" truncated)" = false ]
# Every sample of cov-sim's metrics, at full precision, as cov-launch wrote them.
cmp "$MISSION/metrics.csv" "$OUT/metrics.csv"
# channels.csv: our seven channels, nothing lost or refused.
awk -F, 'NR > 1 && $2 != "foreign" { n++; if ($7 + $9 + $10 + $11 + $12 + $13 + $14 != 0) bad++ }
         END { exit !(n == 7 && bad == 0) }' "$OUT/channels.csv"
grep -q '^COV_DELTA,coverage_delta_t,6000,' "$OUT/channels.csv"
png "$OUT/fig2.png" "$OUT/team/fig2.png" "$OUT"/maps/frame-000{0,1,2,3,4}.png
[ ! -e "$OUT/maps/frame-0005.png" ]
echo PASS
