#!/usr/bin/env bash
# The team over measured poses (docs/ROBOTS.md "The measured poses") against the simulated
# team, in a network namespace of its own (tests/lcm/netns.sh; root): for each seed, cov-launch
# --poses measured with one cov-base-adapter --simulate-base per robot, exact, with a slip and
# with a pose noise, and the in-process cov-run of the same seed; one line per run
# (setting, seed, steady ê, path), then the means. Table: docs/reproduction.md "Measured poses".
#   scripts/measured-poses.sh [BIN_DIR] [SEEDS] [OUT_DIR] [--set ...]
# Defaults: build/bin, 4, runs/measured-poses; the scenario: Sim 1 with 3 unicycles on 40 × 40,
# 60 time units, realtime at rtf 10 (about 10 s a run).
BIN="${1:-build/bin}" SEEDS="${2:-4}" OUT="${3:-runs/measured-poses}"
shift $(($# < 3 ? $# : 3))
HERE="$(cd "$(dirname "$0")" && pwd)"
SCEN="$HERE/../scenarios/paper-sim1.ini"
source "$HERE/../tests/lcm/netns.sh" "covmps-$$"
SETS=(--set robot.count=3 --set robot.kinematics=unicycle --set domain.x_max=40
      --set domain.y_max=40 --set mission.duration=60 "$@")
mkdir -p "$OUT"
field() { sed -nE "s/.*\"$2\": ([-0-9.e]+).*/\1/p" "$1" | head -1; }

# run NAME SEED ADAPTER_OPTIONS...: one mission over measured poses; prints its line
run() {
  local name="$1" seed="$2" out="$OUT/$1-$2" i a
  shift 2
  rm -rf "$out" && mkdir -p "$out"
  local adapters=()
  for i in 0 1 2; do
    ip netns exec "$COV_NS" "$BIN/cov-base-adapter" "$SCEN" "${SETS[@]}" --id "$i" \
      --seed "$seed" --simulate-base --wheel-base 0.4 --wheel-radius 0.1 --rtf 10 \
      --timeout 0.2 --lcm-url "$COV_URL" --mission "$name-$seed" "$@" \
      > /dev/null 2> "$out/robot-$i.log" &
    adapters+=($!)
  done
  ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" "${SETS[@]}" --seed "$seed" --mode realtime \
    --rtf 10 --poses measured --lcm-url "$COV_URL" --mission "$name-$seed" --out "$out/launch" \
    --no-plots --timeout 60 2> "$out/launch.log" > /dev/null || echo "$name $seed: cov-launch failed"
  for a in "${adapters[@]}"; do kill -TERM "$a"; done
  wait || true
  echo "$name $seed $(field "$out/launch/summary.json" steady_error)" \
    "$(field "$out/launch/summary.json" path_length)"
}

{
  for seed in $(seq 1 "$SEEDS"); do
    "$BIN/cov-run" "$SCEN" "${SETS[@]}" --seed "$seed" --no-plots --quiet \
      --out "$OUT/simulated-$seed" > /dev/null
    echo "simulated $seed $(field "$OUT/simulated-$seed/summary.json" steady_error)" \
      "$(field "$OUT/simulated-$seed/summary.json" path_length)"
    run exact "$seed"
    run slip "$seed" --slip 0.1
    run noise "$seed" --pose-noise 0.1
  done
} | tee "$OUT/runs.txt"
awk '{ e[$1] += $3; p[$1] += $4; n[$1]++ }
     END { for (s in n) printf "%s: steady error %.2f, path %.1f (%d seeds)\n", s, e[s] / n[s],
           p[s] / n[s], n[s] }' "$OUT/runs.txt" | sort
