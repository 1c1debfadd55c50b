# Sourced by the multi-process tests: a private network namespace with multicast on its own
# loopback (docs/PLATFORM.md "LCM"), always deleted on exit. Nothing is sent outside it.
#   source netns.sh NAME      then   in_ns CMD ARGS...
set -euo pipefail
COV_NS="$1"
if [ "$(id -u)" -ne 0 ] || ! command -v ip > /dev/null; then
  echo "SKIP: network namespaces need root and iproute2 (ip)"
  exit 77  # CTest SKIP_RETURN_CODE
fi
COV_URL="udpm://239.255.76.67:7667?ttl=0"
cov_ns_cleanup() {
  local pids
  pids=$(ip netns pids "$COV_NS" 2>/dev/null || true)
  if [ -n "$pids" ]; then kill -KILL $pids 2>/dev/null || true; fi
  ip netns del "$COV_NS" 2>/dev/null || true
}
trap cov_ns_cleanup EXIT
ip netns del "$COV_NS" 2>/dev/null || true
ip netns add "$COV_NS"
ip netns exec "$COV_NS" ip link set lo up
ip netns exec "$COV_NS" ip link set lo multicast on
ip netns exec "$COV_NS" ip route add 224.0.0.0/4 dev lo
in_ns() { ip netns exec "$COV_NS" "$@"; }
source "$(dirname "${BASH_SOURCE[0]}")/checks.sh"

# ns_pid PATTERN: the pid of the namespace's processes whose command line (its words joined
# by spaces) matches PATTERN, or nothing.
ns_pid() {
  local p
  for p in $(ip netns pids "$COV_NS"); do
    if tr '\0' ' ' < "/proc/$p/cmdline" 2> /dev/null | grep -q "$1"; then
      echo "$p"
    fi
  done
}

# agent_pid ID: the pid of the namespace's `cov-agent --id ID`, or nothing.
agent_pid() { ns_pid "cov-agent .* --id $1 "; }

# wait_exit PID SECONDS: waits for the background job PID to end and sets rc to its exit
# code; 1 when it still runs after SECONDS.
wait_exit() {
  rc=0
  timeout "$2" tail --pid="$1" -f /dev/null || return 1
  wait "$1" || rc=$?
}
