# Sourced after netns.sh by the restart tests: a team started by hand in the namespace, each
# process in the background with its own log, so that a test can kill -9 one and start it
# again with the same command (docs/ARCHITECTURE.md "Restarts").
#   TEAM_ARGS=(...)   the flags every node gets (scenario first)
#   start_node NAME CMD...   starts CMD in the namespace, stderr to $WORK/NAME.log (appended:
#                            a restart's lines follow the first run's), its pid in PID_<NAME>
#   node_pid NAME            that pid
#   await_start              waits for cov-sim to start the mission (20 s)
#   await_team SECONDS       waits SECONDS for cov-sim to end, then 10 s for every other node
#                            started by start_node
COV_NODES=()  # the names start_node has started
start_node() {
  local name="$1"
  shift
  ip netns exec "$COV_NS" "$@" 2>> "$WORK/$name.log" > /dev/null &
  printf -v "PID_${name//-/_}" '%s' "$!"
  [[ " ${COV_NODES[*]} " == *" $name "* ]] || COV_NODES+=("$name")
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
# wait_node NAME SECONDS: waits for the process to exit by itself (netns.sh wait_exit: its
# exit code in rc); 1 if it is still running.
wait_node() { wait_exit "$(node_pid "$1")" "$2"; }
await_start() {
  wait_for_line "$WORK/sim.log" "cov-sim: .* steps, " 20 || { cat "$WORK/sim.log"; exit 1; }
}
await_team() {
  wait_node sim "$1" || { echo "cov-sim did not end ($WORK)"; tail "$WORK"/*.log; exit 1; }
  local n
  for n in "${COV_NODES[@]}"; do
    if [ "$n" != sim ]; then
      wait_node "$n" 10 || { echo "$n did not end ($WORK)"; tail "$WORK/$n.log"; exit 1; }
    fi
  done
}
