#!/usr/bin/env bash
# The fixture of the log tests: a headless lockstep mission (Sim 1 team, 100 time units,
# seed 3) recorded by a real lcm-logger (cov-launch --log) inside a private network namespace.
# lcm-logger 1.3.1 can lose messages when the CPU is busy (its subscription queue is LCM's
# default, 30 messages, and lockstep sends bursts). cov-launch gives it the nodes' receive
# buffer and runs it at nice −10 (root here), which took the loss from every one of 6
# attempts to about 1 attempt in 7 on a loaded machine; the recording is still checked with
# cov-analyze's channel table and made again (up to 6 times) until nothing was lost, since
# the tests that use it compare the log with the mission's own outputs.
source "$(dirname "$0")/common.sh" "$@"
source "$(dirname "$0")/../lcm/netns.sh" "covlog-$$"
for attempt in 1 2 3 4 5 6; do
  rm -rf "$MISSION" && mkdir -p "$MISSION"
  timeout 60 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 3 --set mission.duration=100 \
    --mode lockstep --lcm-url "$COV_URL" --mission logs --out "$MISSION" --log "$LOG" --no-plots \
    --timeout 50 2> "$WORK/record.log" > /dev/null || { tail -20 "$WORK/record.log"; exit 1; }
  [ -s "$LOG" ] && [ -s "$MISSION/summary.json" ]
  "$BIN/cov-analyze" "$LOG" --out "$WORK/record-check" --no-plots --no-frames > /dev/null 2>&1
  lost=$(awk -F, 'NR > 1 && $2 != "foreign" { n += $7 } END { print n + 0 }' "$WORK/record-check/channels.csv")
  echo "attempt $attempt: $(stat -c %s "$LOG") bytes, $lost messages lost by lcm-logger"
  [ "$lost" -eq 0 ] && { echo PASS; exit 0; }
done
echo "lcm-logger lost messages in every attempt"
exit 1
