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
"$BIN/cov_lcm_reference" "$SCEN" "${SET[@]}" > "$WORK/reference.csv"
compare_columns "$WORK/reference.csv" "$WORK/launch/metrics.csv" 1e-9 t rms_error mean_error mean_power objectives
"$BIN/cov-run" "$SCEN" "${SET[@]}" --out "$WORK/cov-run" --no-plots --quiet > /dev/null
compare_columns "$WORK/cov-run/timeseries.csv" "$WORK/launch/timeseries.csv" 1e-6 t rms_error mean_error mean_power lambda_median lambda_max
maps=("$WORK"/launch/map-cov-agent-*.txt "$WORK/launch/map-cov-coordinator.txt")
[ "${#maps[@]}" -eq 7 ] || { echo "expected 7 maps, got ${#maps[@]}"; exit 1; }
compare_maps 1e-9 "$WORK/launch/map-cov-sim.txt" "${maps[@]}"
# Every process (cov-sim, cov-coordinator, 6 agents, cov-launch) printed its counters, none a drop.
[ "$(grep -c 'counters:' "$WORK/launch.log")" -eq 9 ] || { echo "expected 9 counter lines"; exit 1; }
if grep -E "counters: received [0-9]+ dropped [1-9]" "$WORK/launch.log"; then
  echo "a process counted a drop"
  exit 1
fi
echo "PASS"
