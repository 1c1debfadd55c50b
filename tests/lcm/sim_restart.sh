#!/usr/bin/env bash
# kill -9 of cov-sim, started again with the same command 4 s later (lockstep, 300 time
# units). While it is gone every agent and the coordinator say once that they hold (no tick
# or heartbeat for 3 s), and so does a `cov-analyze --live` that follows the mission. The restarted cov-sim sees the team's RUNNING statuses past tick 0,
# asks the coordinator for a keyframe (repair_t KEYFRAME, agent -1) and resumes at the team's
# tick with Λ, the poses and path lengths from it; the team answers that tick again; everyone
# says cov-sim is back; the mission completes. Lockstep keeps its determinism across the
# resume but for the keyframe's rounding: the final ê equals the in-process run's to 1e-9
# (relative), and every map equals cov-sim's final true map to 1e-6.
#   sim_restart.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covr3-$$"
source "$(dirname "$0")/hand_team.sh"
rm -rf "$WORK" && mkdir -p "$WORK"
SET=(--seed 3 --set mission.duration=300)
TEAM_ARGS=("$SCEN" "${SET[@]}" --mode lockstep --lcm-url "$COV_URL" --mission r3)
"$BIN/cov_lcm_reference" "$SCEN" "${SET[@]}" > "$WORK/reference.csv"
sed -E 's/^duration = [0-9]+/duration = 300/' "$SCEN" > "$WORK/scenario.ini"  # cov-analyze has no --set
start_node analyze "$BIN/cov-analyze" --live --lcm-url "$COV_URL" --scenario "$WORK/scenario.ini" \
  --mission r3 --out "$WORK/live" --no-plots --no-frames --quiet
start_team 6
await_start
sleep 0.5  # about a third of the mission on an idle machine (1800 ticks/s), less when loaded
kill -KILL "$(node_pid sim)"
for n in coordinator agent-0 agent-5; do
  wait_for_line "$WORK/$n.log" "cov-sim silent for" 6 || { echo "$n did not say it holds"; tail "$WORK/$n.log"; exit 1; }
done
start_sim
await_team 60
cat "$WORK/sim.log" "$WORK/analyze.log"
resumed=$(sed -nE 's/cov-sim: resumed at tick ([0-9]+) .*, the team at tick ([0-9]+)$/\1 \2/p' "$WORK/sim.log")
read -r at team <<< "$resumed"
[ -n "$at" ] && [ "$at" -gt 0 ] && [ "$at" -eq "$team" ] \
  || { echo "cov-sim did not resume at the team's tick ($resumed)"; exit 1; }
grep -q "cov-sim: done at tick 3000/3000" "$WORK/sim.log" || { echo "the mission did not complete"; exit 1; }
for n in coordinator agent-0 agent-1 agent-2 agent-3 agent-4 agent-5; do
  [ "$(grep -c "cov-sim silent for .*: holding still" "$WORK/$n.log")" -eq 1 ] \
    || { echo "$n: not one holding line"; exit 1; }
  grep -q "cov-sim is back (tick $at)" "$WORK/$n.log" || { echo "$n: no word of cov-sim back at $at"; exit 1; }
done
grep -q "cov-analyze: no step for 3 s (tick [0-9]*): cov-sim silent, waiting" "$WORK/analyze.log" \
  || { echo "cov-analyze --live did not say the mission holds"; exit 1; }
grep -q "cov-analyze: the mission moves again" "$WORK/analyze.log" \
  || { echo "cov-analyze --live did not say the mission moves again"; exit 1; }
final=$(sed -nE 's/cov-sim: done at .* rms error ([0-9.e+-]+), .*/\1/p' "$WORK/sim.log")
ref=$(tail -1 "$WORK/reference.csv" | cut -d, -f2)
awk -v a="$final" -v b="$ref" 'BEGIN { d = (a - b) / b; if (d < 0) d = -d;
  printf "final ê %s, in-process %s: relative difference %.3g\n", a, b, d; exit !(d <= 1e-9) }'
compare_maps 1e-6 "$WORK/map-sim.txt" "$WORK/map-coordinator.txt" "$WORK"/map-agent-?.txt
echo "PASS"
