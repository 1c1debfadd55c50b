#!/usr/bin/env bash
# Two missions on the same URL at once (lockstep, ids "alpha" and "beta", other
# seeds). Each ignores the other's messages and counts them as rejected (mission), and each
# still equals its in-process series to 1e-9.
#   other_mission.sh BIN_DIR SCENARIO WORK_DIR
BIN="$1" SCEN="$2" WORK="$3"
source "$(dirname "$0")/netns.sh" "covt4-$$"
rm -rf "$WORK" && mkdir -p "$WORK"
run() {  # run MISSION SEED
  timeout 100 ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --seed "$2" --set mission.duration=30 \
    --mode lockstep --lcm-url "$COV_URL" --mission "$1" --out "$WORK/$1" --no-plots --timeout 90 \
    2> "$WORK/$1.log" > "$WORK/$1.out"
}
run alpha 11 & a=$!
run beta 12 & b=$!
ok=0
wait $a || { echo "alpha failed"; tail -20 "$WORK/alpha.log"; ok=1; }
wait $b || { echo "beta failed"; tail -20 "$WORK/beta.log"; ok=1; }
[ $ok -eq 0 ] || exit 1
for m in alpha:11 beta:12; do
  name=${m%%:*} seed=${m#*:}
  "$BIN/cov_lcm_reference" "$SCEN" --seed "$seed" --set mission.duration=30 > "$WORK/$name-reference.csv"
  compare_columns "$WORK/$name-reference.csv" "$WORK/$name/metrics.csv" 1e-9 t rms_error mean_power objectives
  grep "cov-sim: counters" "$WORK/$name.log"
  rejected=$(grep "cov-sim: counters" "$WORK/$name.log" | sed -E 's/.* mission ([0-9]+)[ )].*/\1/')
  [ "$rejected" -gt 0 ] || { echo "$name: cov-sim counted no message of the other mission"; exit 1; }
  agents=$(grep -E "cov-agent-[0-9]+: counters.* mission [1-9]" "$WORK/$name.log" | wc -l)
  [ "$agents" -eq 6 ] || { echo "$name: only $agents agents counted the other mission"; exit 1; }
done
echo "PASS"
