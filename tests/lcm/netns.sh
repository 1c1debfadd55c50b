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

# wait_for_line FILE PATTERN SECONDS: waits until FILE has a line matching PATTERN; 1 if it
# has none after SECONDS (checked every 0.05 s).
wait_for_line() {
  local file="$1" pattern="$2" tries
  tries=$(awk -v s="$3" 'BEGIN { printf "%d", s / 0.05 }')
  for _ in $(seq 1 "$tries"); do
    grep -q "$pattern" "$file" 2> /dev/null && return 0
    sleep 0.05
  done
  grep -q "$pattern" "$file" 2> /dev/null
}

# agent_pid ID: the pid of the namespace's `cov-agent --id ID`, or nothing.
agent_pid() {
  local p
  for p in $(ip netns pids "$COV_NS"); do
    if tr '\0' ' ' < "/proc/$p/cmdline" 2> /dev/null | grep -q "cov-agent .* --id $1 "; then
      echo "$p"
    fi
  done
}

# compare_columns A.csv B.csv TOL COL...: every row, the named columns equal within TOL.
compare_columns() {
  local a="$1" b="$2" tol="$3"
  shift 3
  awk -F, -v tol="$tol" -v cols="$*" '
    NR == FNR { if (FNR == 1) { for (i = 1; i <= NF; ++i) ha[$i] = i } else A[FNR] = $0; na = FNR; next }
    FNR == 1 { for (i = 1; i <= NF; ++i) hb[$i] = i; next }
    { nb = FNR; split(A[FNR], x, ","); n = split(cols, c, " ");
      for (k = 1; k <= n; ++k) { d = x[ha[c[k]]] - $hb[c[k]]; if (d < 0) d = -d;
        if (d > worst) worst = d;
        if (d > tol) { printf "row %d %s: %s vs %s\n", FNR, c[k], x[ha[c[k]]], $hb[c[k]]; bad++ } } }
    END { if (na != nb) { printf "rows: %d vs %d\n", na, nb; bad++ }
          printf "compared %d rows, largest difference %.3g\n", nb - 1, worst; exit bad > 0 }' "$a" "$b"
}

# compare_maps TOL REF.txt OTHER.txt...: cell by cell (writeMapFile format), within TOL.
compare_maps() {
  local tol="$1" ref="$2"
  shift 2
  local f
  for f in "$@"; do
    awk -v tol="$tol" -v name="$(basename "$f")" '
      NR == FNR { v[FNR] = $1; if (FNR == 1) head = $1 " " $2; n = FNR; next }
      FNR == 1 { if ($1 " " $2 != head) { print name ": grid " $1 " " $2 " vs " head; exit 1 } next }
      { d = v[FNR] - $1; if (d < 0) d = -d; if (d > worst) worst = d }
      END { printf "%s: largest cell difference %.3g\n", name, worst; exit !(worst <= tol && FNR == n) }' "$ref" "$f"
  done
}
