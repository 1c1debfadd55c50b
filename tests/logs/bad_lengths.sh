#!/usr/bin/env bash
# Files that are not LCM logs, and a log whose length fields lie. cov-analyze reads the
# format itself and checks every header against the file's size (LogReader):
# - a 0-byte file, 5000 random bytes and a text file (the scenario): exit 1, one line on
#   stderr saying "is not an LCM log";
# - the mission's log with the data length of its 5th COV_STATUS event set to 2^31 - 1
#   (liblcm's reader would allocate that much and read past the end): exit 0, a warning
#   that it skipped one damaged place, every other event read (the log's events less one,
#   none lost on our channels but the status one), and the summary still the mission's.
source "$(dirname "$0")/common.sh" "$@"
OUT="$WORK/bad-lengths"
rm -rf "$OUT" && mkdir -p "$OUT"
: > "$OUT/empty.lcm"
head -c 5000 /dev/urandom > "$OUT/random.lcm"
cp "$MISSION/scenario.ini" "$OUT/text.lcm"
for f in empty random text; do
  if "$BIN/cov-analyze" "$OUT/$f.lcm" --scenario "$MISSION/scenario.ini" --out "$OUT/$f" \
    --no-plots --no-frames --quiet > /dev/null 2> "$OUT/$f.err"; then
    echo "$f: cov-analyze exited 0"; cat "$OUT/$f.err"; exit 1
  fi
  cat "$OUT/$f.err"
  [ "$(wc -l < "$OUT/$f.err")" -eq 1 ] && grep -q "^cov-analyze: error: .*$f.lcm' is not an LCM log" "$OUT/$f.err" ||
    { echo "$f: not the one line"; exit 1; }
done

cp "$LOG" "$OUT/forged.lcm"
"$BIN/cov_log_edit" length "$OUT/forged.lcm" COV_STATUS 5 2147483647
"$BIN/cov-analyze" "$OUT/forged.lcm" --scenario "$MISSION/scenario.ini" --out "$OUT/forged" \
  --no-plots --no-frames --quiet > /dev/null 2> "$OUT/forged.err" || { cat "$OUT/forged.err"; exit 1; }
grep -E "warning" "$OUT/forged.err" || true
grep -q "warning: 1 damaged places in the log" "$OUT/forged.err" || { echo "no damage reported"; exit 1; }
A="$OUT/forged/analysis.json"
all=$(json_value "$WORK/record-check/analysis.json" events)
[ "$(json_value "$A" events)" -eq $((all - 1)) ] || { echo "events: $(json_value "$A" events) of $all"; exit 1; }
[ "$(json_value "$A" damaged_events)" -eq 1 ] && [ "$(json_value "$A" truncated)" = false ]
same_summary "$MISSION/summary.json" "$OUT/forged/summary.json"
echo PASS
