# Sourced by the multi-host tests: every process on a host of its own. One network namespace
# per host, each joined by a veth pair to a bridge in a hub namespace, with real multicast
# between them (ttl=1) and faults per host: loss, a rate limit, a partition
# (docs/PLATFORM.md "Network namespaces"). Every namespace is deleted on exit, also on
# failure. Nothing is sent outside them.
#   source hosts.sh TAG HOST...     then   on HOST CMD ARGS...
# TAG makes the namespace names unique (tests run in parallel): TAG-HOST, TAG-hub.
set -euo pipefail
COV_HOSTS_TAG="$1"
shift
COV_HOSTS=("$@")
COV_URL="udpm://239.255.76.67:7667?ttl=1"
source "$(dirname "${BASH_SOURCE[0]}")/checks.sh"

cov_hosts_skip() {
  echo "SKIP: $1"
  exit 77  # CTest SKIP_RETURN_CODE
}
if [ "$(id -u)" -ne 0 ]; then cov_hosts_skip "network namespaces need root"; fi
for tool in ip nft; do
  command -v "$tool" > /dev/null || cov_hosts_skip "no $tool (iproute2, nftables)"
done

host_ns() { echo "$COV_HOSTS_TAG-$1"; }
COV_HUB="$COV_HOSTS_TAG-hub"

# Kills what runs in every namespace, then deletes them.
cov_hosts_cleanup() {
  local ns pids
  for ns in "$COV_HUB" $(for h in "${COV_HOSTS[@]}"; do host_ns "$h"; done); do
    pids=$(ip netns pids "$ns" 2> /dev/null || true)
    if [ -n "$pids" ]; then kill -KILL $pids 2> /dev/null || true; fi
    ip netns del "$ns" 2> /dev/null || true
  done
}
trap cov_hosts_cleanup EXIT

# The hub: a bridge that floods multicast to every port (snooping off: no host sends IGMP
# reports the bridge would wait for). Host i is 10.77.0.(i+1) on its eth0, whose peer is
# port vhI of the bridge. A step that fails here means the platform cannot do it: SKIP.
cov_hosts_make() {
  cov_hosts_cleanup
  ip netns add "$COV_HUB" || cov_hosts_skip "cannot create a network namespace"
  ip -n "$COV_HUB" link add br0 type bridge 2> /dev/null || cov_hosts_skip "cannot create a bridge"
  ip netns exec "$COV_HUB" sh -c 'echo 0 > /sys/class/net/br0/bridge/multicast_snooping'
  ip -n "$COV_HUB" link set br0 up
  local i=0 h ns
  for h in "${COV_HOSTS[@]}"; do
    ns=$(host_ns "$h")
    ip netns add "$ns"
    ip -n "$ns" link set lo up
    ip -n "$ns" link add eth0 type veth peer name "vh$i" netns "$COV_HUB" 2> /dev/null ||
      cov_hosts_skip "cannot create a veth pair"
    ip -n "$COV_HUB" link set "vh$i" master br0
    ip -n "$COV_HUB" link set "vh$i" up
    ip -n "$ns" addr add "10.77.0.$((i + 1))/24" dev eth0
    ip -n "$ns" link set eth0 multicast on
    ip -n "$ns" link set eth0 up
    ip -n "$ns" route add 224.0.0.0/4 dev eth0
    # Each host's own filter table: loss on its input, a partition on input and output.
    ip netns exec "$ns" nft add table inet cov 2> /dev/null || cov_hosts_skip "nftables cannot make a table"
    ip netns exec "$ns" nft add chain inet cov in '{ type filter hook input priority 0; }'
    ip netns exec "$ns" nft add chain inet cov out '{ type filter hook output priority 0; }'
    i=$((i + 1))
  done
}
cov_hosts_make

# on HOST CMD...: runs CMD in HOST's namespace.
on() {
  local h="$1"
  shift
  ip netns exec "$(host_ns "$h")" "$@"
}

# host_pids HOST: the processes running on HOST.
host_pids() { ip netns pids "$(host_ns "$1")"; }

# loss HOST P: HOST loses P % of the team's datagrams it receives, each on its own draw
# (the others' losses are independent of it). loss HOST 0 removes it.
loss() {
  local ns
  ns=$(host_ns "$1")
  ip netns exec "$ns" nft flush chain inet cov in
  if [ "$2" -gt 0 ]; then
    ip netns exec "$ns" nft add rule inet cov in udp dport 7667 numgen random mod 100 '<' "$2" drop
  fi
}

# rate HOST RATE: HOST sends at most RATE (tc's units, e.g. 2mbit) through a token bucket;
# rate HOST off removes it. Datagrams wait in its queue, so this delays them only while HOST
# sends faster than RATE: netem, the only queueing discipline with a fixed delay, is not in
# this kernel (docs/PLATFORM.md "Network namespaces"), so there is no delay of its own here.
rate() {
  local ns
  ns=$(host_ns "$1")
  ip netns exec "$ns" tc qdisc del dev eth0 root 2> /dev/null || true
  if [ "$2" != off ]; then
    ip netns exec "$ns" tc qdisc add dev eth0 root tbf rate "$2" burst 16kbit latency 500ms
  fi
}

# partition HOST [KEEP...]: nothing reaches HOST and nothing leaves it, but from and to the
# hosts KEEP (a robot keeps its own sensors and body: in the harness, cov-sim on host sim
# stands for them); heal HOST undoes it. The drop is on HOST's port of the bridge, so HOST's
# own stack is untouched (its sends succeed, as a robot's do when it is out of radio range).
partition() {
  local h="$1" i k keep=""
  shift
  i=$(cov_host_index "$h")
  for k in "$@"; do keep="$keep${keep:+, }vh$(cov_host_index "$k")"; done
  ip netns exec "$COV_HUB" nft add table bridge cov 2> /dev/null || true
  ip netns exec "$COV_HUB" nft add chain bridge cov cut '{ type filter hook forward priority 0; }'
  if [ -n "$keep" ]; then
    ip netns exec "$COV_HUB" nft add rule bridge cov cut iifname "vh$i" oifname != "{ $keep }" drop comment "\"$h\""
    ip netns exec "$COV_HUB" nft add rule bridge cov cut oifname "vh$i" iifname != "{ $keep }" drop comment "\"$h\""
  else
    ip netns exec "$COV_HUB" nft add rule bridge cov cut iifname "vh$i" drop comment "\"$h\""
    ip netns exec "$COV_HUB" nft add rule bridge cov cut oifname "vh$i" drop comment "\"$h\""
  fi
}
heal() {
  local h
  for h in $(ip netns exec "$COV_HUB" nft -a list chain bridge cov cut 2> /dev/null |
    awk -v c="comment \"$1\"" 'index($0, c) { print $NF }'); do
    ip netns exec "$COV_HUB" nft delete rule bridge cov cut handle "$h"
  done
}
cov_host_index() {
  local i
  for i in "${!COV_HOSTS[@]}"; do
    if [ "${COV_HOSTS[$i]}" = "$1" ]; then
      echo "$i"
      return 0
    fi
  done
  echo "hosts.sh: no host $1" >&2
  return 1
}

# The team on hosts, as cov-launch would run it on one (cov-launch is not used: each process
# is started on its host with the same mission id). Hosts: sim, coord, a0 .. a(N-1), obs.
# start_team BIN WORK N SCENARIO NODE_FLAGS...: cov-analyze --live on obs (its outputs, as
# cov-launch's, in WORK/out; it is given the effective scenario, which cov-run writes, as it
# takes no --set), then cov-coordinator on coord, cov-agent --id I on aI and cov-sim on sim,
# each with SCENARIO NODE_FLAGS and --dump-map WORK/out/map-<process>.txt; the stderr of each
# in WORK/<host>.log. Every process is bounded by COV_TEAM_TIMEOUT seconds (120).
COV_TEAM_PIDS=()
COV_TEAM_HOSTS=()
start_team() {
  local bin="$1" work="$2" n="$3" scen="$4"
  shift 4
  local limit="${COV_TEAM_TIMEOUT:-120}" sets=() a i
  # The flags that change the scenario, for the observer's copy of it.
  a=("$@")
  for i in "${!a[@]}"; do
    case "${a[$i]}" in --seed | --set) sets+=("${a[$i]}" "${a[$((i + 1))]}") ;; esac
  done
  mkdir -p "$work/out"
  "$bin/cov-run" "$scen" "${sets[@]}" --out "$work/scenario" --no-plots --quiet > /dev/null 2>&1
  local url mission
  for i in "${!a[@]}"; do
    case "${a[$i]}" in --lcm-url) url="${a[$((i + 1))]}" ;; --mission) mission="${a[$((i + 1))]}" ;; esac
  done
  on obs timeout "$limit" "$bin/cov-analyze" --live --lcm-url "$url" --mission "$mission" \
    --scenario "$work/scenario/scenario.ini" --out "$work/out" --no-plots --no-frames --quiet \
    2> "$work/obs.log" &
  COV_TEAM_PIDS+=($!) COV_TEAM_HOSTS+=(obs)
  wait_for_line "$work/obs.log" "listening on" 10
  on coord timeout "$limit" "$bin/cov-coordinator" "$scen" "$@" \
    --dump-map "$work/out/map-cov-coordinator.txt" 2> "$work/coord.log" &
  COV_TEAM_PIDS+=($!) COV_TEAM_HOSTS+=(coord)
  for i in $(seq 0 $((n - 1))); do
    on "a$i" timeout "$limit" "$bin/cov-agent" "$scen" "$@" --id "$i" \
      --dump-map "$work/out/map-cov-agent-$i.txt" 2> "$work/a$i.log" &
    COV_TEAM_PIDS+=($!) COV_TEAM_HOSTS+=("a$i")
  done
  on sim timeout "$limit" "$bin/cov-sim" "$scen" "$@" --dump-map "$work/out/map-cov-sim.txt" \
    2> "$work/sim.log" &
  COV_TEAM_PIDS+=($!) COV_TEAM_HOSTS+=(sim)
}

# wait_team WORK: waits for every process of start_team; 1 when one failed (its log's end
# is printed).
wait_team() {
  local work="$1" i bad=0
  for i in "${!COV_TEAM_PIDS[@]}"; do
    if ! wait "${COV_TEAM_PIDS[$i]}"; then
      echo "${COV_TEAM_HOSTS[$i]} failed:"
      tail -5 "$work/${COV_TEAM_HOSTS[$i]}.log"
      bad=1
    fi
  done
  grep -h -E "cov-sim: done|counters:" "$work"/*.log || true
  return "$bad"
}
