#!/usr/bin/env bash
# The truth report over a lossy bus: realtime, rtf 25, 30 time units, 10 % of the packets
# dropped on receive in the namespace (nftables). cov-launch asks cov-sim again for the metrics
# samples it lacks, interpolates the ones that never come, and exits 0 with summary.json, whose
# metrics_missing counts them; metrics.csv has every tick 0..300, on the 0.1 grid.
#   lossy_truth_report.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt9-$$"
command -v nft > /dev/null || { echo "SKIP: no nft (nftables) for the loss"; exit 77; }
rm -rf "$WORK" && mkdir -p "$WORK"
in_ns nft add table inet loss
in_ns nft add chain inet loss input '{ type filter hook input priority 0; }'
in_ns nft add rule inet loss input udp dport 7667 numgen random mod 100 '<' 10 drop
rc=0
timeout 60 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 4 --set mission.duration=30 \
  --mode realtime --rtf 25 --lcm-url "$COV_URL" --mission t9 --out "$WORK/launch" --no-plots \
  --timeout 50 2> "$WORK/launch.log" > "$WORK/launch.out" || rc=$?
grep -E "cov-launch: metrics|cov-sim: done|exit codes" "$WORK/launch.log" || true
[ "$rc" -eq 0 ] || { tail -30 "$WORK/launch.log"; echo "cov-launch exited $rc"; exit 1; }
S="$WORK/launch/summary.json"
[ -s "$S" ] || { echo "no summary.json"; exit 1; }
missing=$(sed -n 's/^ *"metrics_missing": \([0-9]*\).*/\1/p' "$S")
[ -n "$missing" ] || { echo "no metrics_missing in summary.json"; exit 1; }
# cov-launch's own count: "N of 301 samples never arrived (I interpolated, T missing at the
# end), R late or sent again, Q repair requests"; with 10 % loss some samples are lost on the
# way (about 30 of 301) and asked for again.
line=$(grep "cov-launch: metrics:" "$WORK/launch.log") || { echo "no metrics line: nothing lost?"; exit 1; }
read -r lost interp tail_ again requests < <(echo "$line" |
  sed -E 's/.*: ([0-9]+) of 301 samples never arrived \(([0-9]+) interpolated, ([0-9]+) missing at the end\), ([0-9]+) late or sent again, ([0-9]+) repair requests/\1 \2 \3 \4 \5/')
echo "lost $lost, interpolated $interp, tail $tail_, recovered $again, requests $requests, summary metrics_missing $missing"
[ "$missing" -eq $((interp + tail_)) ] || { echo "metrics_missing is not interpolated + tail"; exit 1; }
[ "$missing" -eq "$lost" ] || { echo "metrics_missing differs from the samples never received"; exit 1; }
[ "$again" -gt 0 ] && [ "$requests" -gt 0 ] || { echo "no sample was sent again"; exit 1; }
# Every row from t = 0 on the 0.1 grid, up to the last sample that came.
awk -F, 'NR > 1 { k = NR - 2; d = $1 - 0.1 * k; if (d < 0) d = -d; if (d > 1e-9) { print "row " NR ": t = " $1; bad = 1 } }
  END { rows = NR - 1; print rows " rows"; exit bad || rows != 301 - tail }' tail="$tail_" "$WORK/launch/metrics.csv"
echo PASS
