#!/usr/bin/env bash
# Lockstep, the paper's Sim 1 team, 100 time units, over udpm in a private namespace.
# The ê(t) series of cov-launch equals the in-process Mission's (the series cov-run reports)
# to 1e-9, cov-run's own files agree to their printed precision, and every process's final
# map equals cov-sim's true map; summary.json's min_separation and avoidance_active_fraction
# (cov-sim's truth, the commands' flags) are cov-run's, digit for digit; no process counted a
# drop. More --set change the scenario (unicycles); COV_AGENTS gives another team's size (the
# safety case: a crowd of 20 with [safety]).
#   [COV_AGENTS=N] lockstep_equals_inprocess.sh BIN_DIR SCENARIO WORK_DIR [--set ...]
BIN="$1" SCEN="$2" WORK="$3" AGENTS="${COV_AGENTS:-6}"
source "$(dirname "$0")/netns.sh" "covt1-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
SET=(--seed 3 --set mission.duration=100 "${@:4}")
timeout 100 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" "${SET[@]}" --mode lockstep \
  --lcm-url "$COV_URL" --mission t1 --out "$WORK/launch" --dump-maps --no-plots --timeout 90 \
  2> "$WORK/launch.log" > "$WORK/launch.out" || { tail -30 "$WORK/launch.log"; exit 1; }
grep -E "cov-sim: done|exit codes" "$WORK/launch.log"
equals_inprocess "$BIN" "$SCEN" "$WORK" "$WORK/launch" "$AGENTS" "${SET[@]}"
for key in min_separation avoidance_active_fraction; do
  a=$(sed -n "s/^ *\"$key\": \([^,]*\),*$/\1/p" "$WORK/launch/summary.json")
  b=$(sed -n "s/^ *\"$key\": \([^,]*\),*$/\1/p" "$WORK/cov-run/summary.json")
  echo "$key: cov-launch $a, cov-run $b"
  [ -n "$a" ] && [ "$a" = "$b" ] || { echo "$key differs"; exit 1; }
done
# Every process (cov-sim, cov-coordinator, the agents, cov-launch) printed its counters, none a drop.
[ "$(grep -c 'counters:' "$WORK/launch.log")" -eq $((AGENTS + 3)) ] || { echo "expected $((AGENTS + 3)) counter lines"; exit 1; }
if grep -E "counters: received [0-9]+ dropped [1-9]" "$WORK/launch.log"; then
  echo "a process counted a drop"
  exit 1
fi
echo "PASS"
