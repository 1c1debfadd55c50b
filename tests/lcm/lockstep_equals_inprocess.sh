#!/usr/bin/env bash
# Lockstep, the paper's Sim 1 team, 100 time units, over udpm in a private namespace.
# The ê(t) series of cov-launch equals the in-process Mission's (the series cov-run reports)
# to 1e-9, cov-run's own files agree to their printed precision, and every process's final
# map equals cov-sim's true map; no process counted a drop.
#   lockstep_equals_inprocess.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt1-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
SET=(--seed 3 --set mission.duration=100)
timeout 100 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" "${SET[@]}" --mode lockstep \
  --lcm-url "$COV_URL" --mission t1 --out "$WORK/launch" --dump-maps --no-plots --timeout 90 \
  2> "$WORK/launch.log" > "$WORK/launch.out" || { tail -30 "$WORK/launch.log"; exit 1; }
grep -E "cov-sim: done|exit codes" "$WORK/launch.log"
equals_inprocess "$BIN" "$SCEN" "$WORK" "$WORK/launch" 6 "${SET[@]}"
# Every process (cov-sim, cov-coordinator, 6 agents, cov-launch) printed its counters, none a drop.
[ "$(grep -c 'counters:' "$WORK/launch.log")" -eq 9 ] || { echo "expected 9 counter lines"; exit 1; }
if grep -E "counters: received [0-9]+ dropped [1-9]" "$WORK/launch.log"; then
  echo "a process counted a drop"
  exit 1
fi
echo "PASS"
