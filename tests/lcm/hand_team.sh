# Sourced after netns.sh by the restart tests: a team started by hand in the namespace, each
# process in the background with its own log, so that a test can kill -9 one and start it
# again with the same command (docs/ARCHITECTURE.md "Restarts").
#   TEAM_ARGS=(...)   the flags every node gets (scenario first)
#   start_node NAME CMD...   starts CMD in the namespace, stderr to $WORK/NAME.log (appended:
#                            a restart's lines follow the first run's), its pid in PID_<NAME>
#   node_pid NAME            that pid
start_node() {
  local name="$1"
  shift
  ip netns exec "$COV_NS" "$@" 2>> "$WORK/$name.log" > /dev/null &
  printf -v "PID_${name//-/_}" '%s' "$!"
}
node_pid() {
  local v="PID_${1//-/_}"
  echo "${!v}"
}
start_coordinator() { start_node coordinator "$BIN/cov-coordinator" "${TEAM_ARGS[@]}" --dump-map "$WORK/map-coordinator.txt"; }
start_agent() { start_node "agent-$1" "$BIN/cov-agent" "${TEAM_ARGS[@]}" --id "$1" --dump-map "$WORK/map-agent-$1.txt"; }
start_sim() { start_node sim "$BIN/cov-sim" "${TEAM_ARGS[@]}" --dump-map "$WORK/map-sim.txt"; }
# start_team AGENTS: the coordinator, the agents, then cov-sim.
start_team() {
  start_coordinator
  local i
  for i in $(seq 0 $(($1 - 1))); do start_agent "$i"; done
  start_sim
}
# wait_node NAME SECONDS: waits for the process to exit by itself; 1 if it is still running.
wait_node() {
  local pid tries
  pid=$(node_pid "$1")
  tries=$(awk -v s="$2" 'BEGIN { printf "%d", s / 0.05 }')
  for _ in $(seq 1 "$tries"); do
    kill -0 "$pid" 2> /dev/null || return 0
    sleep 0.05
  done
  ! kill -0 "$pid" 2> /dev/null
}
# map_rms A.txt B.txt: the rms of the cell differences of two maps (writeMapFile format).
map_rms() {
  awk 'NR == FNR { if (FNR > 1) v[FNR] = $1; next }
       FNR > 1 { d = v[FNR] - $1; s += d * d; n++ }
       END { printf "%.6g\n", sqrt(s / n) }' "$1" "$2"
}
