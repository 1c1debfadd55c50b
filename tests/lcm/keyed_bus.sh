#!/usr/bin/env bash
# A keyed team under attack on a real bus: lockstep, the paper's Sim 1 team, 30 time units,
# every process with the same --key-file, and cov_lcm_forger (no key) on the same bus
# replaying every 20th message, sending it again without its seal and with a bit flipped,
# and an unsealed "cov-sim DONE" every 0.2 s. The mission equals the in-process run as
# without the attacker (ê series to 1e-9, every final map equal to cov-sim's), and every
# node counts unsigned, forged and replayed messages, none lost.
#   keyed_bus.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covkb-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$WORK/team.key"
SET=(--seed 3 --set mission.duration=30)
in_ns "$BIN/cov_lcm_forger" "$COV_URL" kb 20 60 > "$WORK/forger.out" &
forger=$!
sleep 0.2
timeout 100 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" "${SET[@]}" --mode lockstep --lcm-url "$COV_URL" \
  --mission kb --key-file "$WORK/team.key" --out "$WORK/launch" --dump-maps --no-plots \
  --timeout 90 2> "$WORK/launch.log" > "$WORK/launch.out" || { tail -30 "$WORK/launch.log"; exit 1; }
wait "$forger"
cat "$WORK/forger.out"
grep -E "cov-sim: done" "$WORK/launch.log"
equals_inprocess "$BIN" "$SCEN" "$WORK" "$WORK/launch" 6 "${SET[@]}"
# The 8 nodes: each refused unsealed, forged and replayed messages, and lost none.
nodes=$(grep -E "^cov-(sim|coordinator|agent-[0-9]+): counters:" "$WORK/launch.log")
echo "$nodes"
[ "$(echo "$nodes" | wc -l)" -eq 8 ] || { echo "expected 8 node counter lines"; exit 1; }
if echo "$nodes" | grep -E "dropped [1-9]| unsigned 0 | forged 0 | replayed 0\)"; then
  echo "a node lost a message or refused none of a kind"
  exit 1
fi
echo "PASS"
