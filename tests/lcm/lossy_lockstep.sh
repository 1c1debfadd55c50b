#!/usr/bin/env bash
# Lockstep over a lossy bus: the paper's Sim 1 team, 30 time units, seed 3, with 10 % of the
# team's packets dropped on receive in the namespace (nftables; on one namespace's loopback a
# drop is the same for every receiver). The lost ticks, commands, objectives and deltas are asked for
# and sent again (docs/ARCHITECTURE.md "Repair"): the mission equals the in-process run
# (equals_inprocess: the series to 1e-9, every map to cov-sim's), no replica went on without a
# delta or rebuilt its map, and the repair did happen (requests and answers counted).
#   lossy_lockstep.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt10-$$"
command -v nft > /dev/null || { echo "SKIP: no nft (nftables) for the loss"; exit 77; }
rm -rf "$WORK" && mkdir -p "$WORK"
in_ns nft add table inet loss
in_ns nft add chain inet loss input '{ type filter hook input priority 0; }'
# Every channel but COV_METRICS (LCM's datagram: magic, sequence number, then the channel
# name; "METR" at bytes 12-15 of the UDP payload): a lockstep run ends milliseconds after its
# last samples, sooner than cov-launch asks again for one lost (lossy_truth_report tests that
# repair), and the series compared here must be cov-sim's own.
in_ns nft add rule inet loss input udp dport 7667 @th,160,32 '!=' 0x4d455452 \
  numgen random mod 100 '<' 10 drop
SET=(--seed 3 --set mission.duration=30)
timeout 100 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" "${SET[@]}" --mode lockstep \
  --lcm-url "$COV_URL" --mission t10 --out "$WORK/launch" --dump-maps --no-plots --timeout 90 \
  2> "$WORK/launch.log" > "$WORK/launch.out" || { tail -30 "$WORK/launch.log"; exit 1; }
grep -E "cov-sim: done|cov-sim: repair|cov-launch: metrics|exit codes" "$WORK/launch.log"
equals_inprocess "$BIN" "$SCEN" "$WORK" "$WORK/launch" 6 "${SET[@]}"
if grep -E "missing [1-9]|resyncs [1-9]|rebuilding|missed the deadline" "$WORK/launch.log"; then
  echo "a replica went on without a delta, or an agent was absent"
  exit 1
fi
# The 7 replicas and cov-sim print their repair counters; the loss was real and repaired.
[ "$(grep -c ': repair: requests' "$WORK/launch.log")" -eq 8 ] || { echo "expected 8 repair lines"; exit 1; }
awk '/: repair: requests/ { r += $4; a += $6; rs += $12 } END { print "requests " r ", answers " a ", tick resends " rs; exit !(r > 0 && a > 0 && rs > 0) }' \
  "$WORK/launch.log" || { echo "nothing was repaired: was anything lost?"; exit 1; }
echo "PASS"
