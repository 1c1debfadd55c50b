#!/usr/bin/env bash
# A log cut at a random byte (as a crash or a full disk leaves it): cov-analyze reports the
# truncation and analyses the whole events before the cut: the true metrics up to there, equal
# to the mission's, and the team's view, equal to them.
source "$(dirname "$0")/common.sh" "$@"
OUT="$WORK/cut"
rm -rf "$OUT" && mkdir -p "$OUT"
size=$(stat -c %s "$LOG")
cut=$(( (size / 4) + (RANDOM * 32768 + RANDOM) % (size / 2) ))   # somewhere in the middle half
head -c "$cut" "$LOG" > "$OUT/cut.lcm"
echo "cut at byte $cut of $size"
"$BIN/cov-analyze" "$OUT/cut.lcm" --scenario "$MISSION/scenario.ini" --out "$OUT/a" --no-plots \
  --no-frames > /dev/null 2> "$OUT/err" || { cat "$OUT/err"; exit 1; }
cat "$OUT/err"
grep -q "the log is truncated" "$OUT/err"
A="$OUT/a/analysis.json"
[ "$(json_value "$A" truncated)" = true ]
good=$(json_value "$A" good_bytes)
[ "$good" -le "$cut" ] && [ "$(json_value "$A" file_bytes)" -eq "$cut" ] && [ "$(json_value "$A" trailing_bytes)" -gt 0 ]
samples=$(json_value "$A" truth_samples)
[ "$samples" -gt 100 ] && [ "$samples" -lt 1001 ]
# The prefix's samples are the mission's own first samples, digit for digit.
head -n "$((samples + 1))" "$MISSION/metrics.csv" | cmp - "$OUT/a/metrics.csv"
[ "$(json_value "$A" team_vs_truth_max_rms_difference)" = 0.0 ]
echo PASS
