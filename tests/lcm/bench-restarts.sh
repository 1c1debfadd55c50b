#!/usr/bin/env bash
# The restart figures of docs/ARCHITECTURE.md "Restarts" (a measurement, not a test): Paper
# Sim 1, 300 time units, seed 3, 6 agents, each process started by hand in a private network
# namespace. Realtime at rtf 10: no kill (the reference), the coordinator killed at 14 s and
# started again at once, cov-sim killed at 14 s and started again 4 s later (everyone holds
# meanwhile). Lockstep: the coordinator killed after 1 s and started again at once. Prints
# per run the final true ê (cov-sim), the coordinator's and agent 0's map rms from the true
# map, and the restart lines.
#   tests/lcm/bench-restarts.sh [BIN_DIR] [SCENARIO]   (defaults: build/bin, paper-sim1.ini)
HERE="$(cd "$(dirname "$0")" && pwd)"
BIN="${1:-$HERE/../../build/bin}" SCEN="${2:-$HERE/../../scenarios/paper-sim1.ini}"
source "$HERE/netns.sh" "covrb-$$"
source "$HERE/hand_team.sh"
ROOT="$(mktemp -d)"
# run NAME MODE KILL AT DOWN: a mission; KILL (none, coordinator, sim) killed AT s after the
# start and started again DOWN s later.
run() {
  local name="$1" mode="$2" victim="$3" at="$4" down="$5" n
  WORK="$ROOT/$name"
  mkdir -p "$WORK"
  TEAM_ARGS=("$SCEN" --seed 3 --set mission.duration=300 --mode "$mode" --rtf 10
    --lcm-url "$COV_URL" --mission "rb-$name")
  start_team 6
  if [ "$victim" != none ]; then
    sleep "$at"
    kill -KILL "$(node_pid "$victim")"
    sleep "$down"
    "start_$victim"
  fi
  wait_node sim 120 || echo "$name: cov-sim did not end"
  for n in coordinator agent-0 agent-1 agent-2 agent-3 agent-4 agent-5; do wait_node "$n" 20 || true; done
  echo "== $name: true ê $(sed -nE 's/cov-sim: done at .* rms error ([0-9.e+-]+), .*/\1/p' "$WORK/sim.log")," \
    "from the truth: $(map_difference rms 1e308 "$WORK/map-sim.txt" "$WORK/map-coordinator.txt")," \
    "$(map_difference rms 1e308 "$WORK/map-sim.txt" "$WORK/map-agent-0.txt")"
  cat "$WORK"/*.log | grep -E "synced|resumed|started at tick|gone|again|silent|is back|done at" | sort | uniq -c | sort -rn | head -20
}
run realtime realtime none 0 0
run realtime-coordinator realtime coordinator 14 0
run realtime-sim realtime sim 14 4
run lockstep-coordinator lockstep coordinator 1 0
rm -rf "$ROOT"
