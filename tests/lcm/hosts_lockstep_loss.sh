#!/usr/bin/env bash
# Lockstep across hosts at 10 % loss: as hosts_lockstep (Sim 1 team, 100 time units, seed 3,
# the 8 nodes each on its own host), with every one of the 8 losing 10 % of the datagrams it
# receives, each on its own draw (hosts.sh loss). Loss repair (docs/ARCHITECTURE.md) makes the
# mission equal the in-process run all the same (equals_inprocess: the series to 1e-9, every
# map to cov-sim's); the nodes did count drops. The observer, the test's instrument, loses
# nothing. cov-sim's tick rate is printed beside the lossless one of hosts_lockstep.
#   hosts_lockstep_loss.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/hosts.sh" "covh3-$$" sim coord a0 a1 a2 a3 a4 a5 obs
rm -rf "$WORK" && mkdir -p "$WORK"
for h in sim coord a0 a1 a2 a3 a4 a5; do loss "$h" 10; done
SET=(--seed 3 --set mission.duration=100)
COV_TEAM_TIMEOUT=90 start_team "$BIN" "$WORK" 6 "$SCEN" "${SET[@]}" --mode lockstep \
  --lcm-url "$COV_URL" --mission h3
wait_team "$WORK"
equals_inprocess "$BIN" "$SCEN" "$WORK" "$WORK/out" 6 "${SET[@]}"
dropped=$(cat "$WORK"/sim.log "$WORK"/coord.log "$WORK"/a?.log |
  sed -n 's/.*counters: received [0-9]* dropped \([0-9]*\).*/\1/p' | awk '{ s += $1 } END { print s + 0 }')
echo "the 8 nodes counted $dropped dropped messages"
[ "$dropped" -gt 0 ] || { echo "no loss was seen: the loss rules did not act"; exit 1; }
echo "PASS"
