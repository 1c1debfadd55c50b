#!/usr/bin/env bash
# Realtime over a lossy bus: the paper's Sim 1 team, rtf 10 (10 ms per step of 0.1), 30 time
# units, seed 4, with 10 % of the packets dropped on receive in the namespace (nftables). A
# replica learns of a lost delta from the agent's next one (prev_tick) or its status
# (last_delta) and asks for it (docs/ARCHITECTURE.md "Repair"): every replica (each agent's
# map, the coordinator's) ends equal to the coordinator's within 1e-9·Λ* (Λ* = 50) and within
# rms 1 of cov-sim's true map, as lossless runs do; none gave a delta up or rebuilt its map;
# deltas were asked for and repaired.
#   lossy_realtime.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt11-$$"
command -v nft > /dev/null || { echo "SKIP: no nft (nftables) for the loss"; exit 77; }
rm -rf "$WORK" && mkdir -p "$WORK"
in_ns nft add table inet loss
in_ns nft add chain inet loss input '{ type filter hook input priority 0; }'
in_ns nft add rule inet loss input udp dport 7667 numgen random mod 100 '<' 10 drop
timeout 60 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed 4 --set mission.duration=30 \
  --mode realtime --rtf 10 --lcm-url "$COV_URL" --mission t11 --out "$WORK/launch" --dump-maps \
  --no-plots --timeout 50 2> "$WORK/launch.log" > "$WORK/launch.out" || { tail -30 "$WORK/launch.log"; exit 1; }
grep -E "cov-sim: done|exit codes" "$WORK/launch.log"
L="$WORK/launch"
compare_maps 5e-8 "$L/map-cov-coordinator.txt" "$L"/map-cov-agent-?.txt
# The true field differs from the team's by the steps cov-sim took with an older command
# (realtime: it does not wait); that is timing, not loss: 0.15 to 0.7 here, loss or not, as
# the machine is loaded. Without repair it is about 10.
map_rms_within 1.0 "$L/map-cov-sim.txt" "$L"/map-cov-agent-?.txt "$L/map-cov-coordinator.txt"
if grep -E "missing [1-9]|resyncs [1-9]|rebuilding" "$WORK/launch.log"; then
  echo "a replica went on without a delta"
  exit 1
fi
[ "$(grep -c -E 'cov-(agent-[0-9]|coordinator): repair: requests' "$WORK/launch.log")" -eq 7 ] ||
  { echo "expected 7 repair lines"; exit 1; }
awk '/cov-(agent-[0-9]|coordinator): repair: requests/ { r += $4; p += $8 }
  END { print "delta requests " r ", repaired " p; exit !(r > 0 && p > 0) }' "$WORK/launch.log" ||
  { echo "nothing was repaired: was anything lost?"; exit 1; }
echo "PASS"
