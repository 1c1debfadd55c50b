#!/usr/bin/env bash
# Speed of the team over LCM (a benchmark, not a test): lockstep ticks per second for the
# paper's 6 agents (8 processes) and for 20 agents (22 processes), and the pose-to-command
# latency in realtime mode, as cov-sim measures it (tick_t sent -> command_t received, per
# agent and tick); the lockstep runs again with a team key (every message sealed and
# checked, docs/ARCHITECTURE.md "Authentication"). Runs in a private network namespace, like
# the tests.
#   tests/lcm/bench-lcm.sh [BIN_DIR] [SCENARIO]     (defaults: build-lcm/bin, paper-sim1.ini)
HERE="$(cd "$(dirname "$0")" && pwd)"
BIN="${1:-$HERE/../../build-lcm/bin}" SCEN="${2:-$HERE/../../scenarios/paper-sim1.ini}"
source "$HERE/netns.sh" "covbench-$$"
W="$(mktemp -d)"
launch() {  # launch NAME ARGS...
  local name="$1"
  shift
  ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --lcm-url "$COV_URL" --mission "bench-$name" \
    --out "$W/$name" --no-plots --quiet "$@" 2> "$W/$name.log" > /dev/null
  grep -E "cov-sim: done" "$W/$name.log" | sed "s/^/$name: /"
}
head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$W/team.key"
launch lockstep-6 --mode lockstep --set mission.duration=300
launch lockstep-6-key --mode lockstep --set mission.duration=300 --key-file "$W/team.key"
launch lockstep-20 --mode lockstep --set mission.duration=100 --set robot.count=20
launch lockstep-20-key --mode lockstep --set mission.duration=100 --set robot.count=20 \
  --key-file "$W/team.key"
launch realtime-6-rtf1 --mode realtime --rtf 1 --set mission.duration=30
launch realtime-6-rtf10 --mode realtime --rtf 10 --set mission.duration=100
rm -rf "$W"
