#!/usr/bin/env bash
# A log with one message corrupted in place (its fingerprint byte flipped) and a foreign
# channel mixed in: cov-analyze counts one decode failure on that channel, counts and skips
# the foreign events, and goes on: the summary is still the mission's.
source "$(dirname "$0")/common.sh" "$@"
OUT="$WORK/corrupt"
rm -rf "$OUT" && mkdir -p "$OUT"
"$BIN/cov_log_edit" copy "$LOG" "$OUT/bad.lcm" --foreign-every 1000
"$BIN/cov_log_edit" corrupt "$OUT/bad.lcm" COV_STATUS 5
"$BIN/cov-analyze" "$OUT/bad.lcm" --scenario "$MISSION/scenario.ini" --out "$OUT/a" --no-plots \
  --no-frames > "$OUT/out" 2> "$OUT/err" || { cat "$OUT/err"; exit 1; }
cat "$OUT/out"
# One decode failure on COV_STATUS. The corrupted message's sequence number cannot be read,
# so its sender's stream shows a gap of 1 as well, unless it was that sender's first message
# (which of the recorded status messages is the 5th varies between recordings).
grep -qE '^COV_STATUS,status_t,[0-9]*,[^,]*,[0-9]*,[0-9]*,[01],0,1,0,0,0,0,0$' "$OUT/a/channels.csv"
awk -F, 'NR > 1 && $1 != "COV_STATUS" && $2 != "foreign" && $9 != 0 { exit 1 }' "$OUT/a/channels.csv"
foreign=$(awk -F, '$1 == "OTHER_ROBOT" { print $3 }' "$OUT/a/channels.csv")
[ "$foreign" -ge 10 ] && grep -q "^OTHER_ROBOT,foreign," "$OUT/a/channels.csv"
same_summary "$MISSION/summary.json" "$OUT/a/summary.json"
echo PASS
