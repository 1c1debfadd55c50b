#!/usr/bin/env bash
# The truth report from a log that lost some of cov-sim's metrics: a copy without every 100th
# COV_METRICS event (the samples of ticks 99, 199, ..., 999: 10 of 1001). cov-analyze exits 0
# and writes summary.json with metrics_missing 10 and analysis.json truth_interpolated 10;
# metrics.csv has all 1001 rows, each row but the 10 equal to the mission's byte for byte, and
# each of the 10 the mean of its neighbours (a straight line over one missing tick).
source "$(dirname "$0")/common.sh" "$@"
OUT="$WORK/lost-metrics"
rm -rf "$OUT" && mkdir -p "$OUT"
"$BIN/cov_log_edit" copy "$LOG" "$OUT/lossy.lcm" --drop COV_METRICS --drop-every 100
"$BIN/cov-analyze" "$OUT/lossy.lcm" --scenario "$MISSION/scenario.ini" --out "$OUT/a" --no-plots \
  --no-frames --quiet > /dev/null 2> "$OUT/err" || { cat "$OUT/err"; exit 1; }
grep warning "$OUT/err" || true
grep -Eq '"metrics_missing": 10,?$' "$OUT/a/summary.json" || { grep metrics_missing "$OUT/a/summary.json"; exit 1; }
[ "$(json_value "$OUT/a/analysis.json" truth_interpolated)" -eq 10 ]
[ "$(wc -l < "$OUT/a/metrics.csv")" -eq 1002 ] || { echo "rows: $(wc -l < "$OUT/a/metrics.csv")"; exit 1; }
# Rows of ticks k (line k + 2): the 10 lost are k = 99, 199, ..., 999.
diff <(awk 'NR < 3 || (NR - 2) % 100 != 99' "$MISSION/metrics.csv") \
  <(awk 'NR < 3 || (NR - 2) % 100 != 99' "$OUT/a/metrics.csv") > /dev/null || { echo "the kept rows differ"; exit 1; }
awk -F, 'NR > 1 { for (i = 1; i <= 6; ++i) v[NR - 2, i] = $i }
  END { for (k = 99; k <= 999; k += 100) for (i = 1; i <= 5; ++i) {
          m = (v[k - 1, i] + v[k + 1, i]) / 2; d = v[k, i] - m; if (d < 0) d = -d
          if (d > 1e-9 * (1 + (m < 0 ? -m : m))) { printf "tick %d column %d: %s, not %.17g\n", k, i, v[k, i], m; bad = 1 } }
        print "10 interpolated rows checked"; exit bad }' "$OUT/a/metrics.csv"
echo PASS
