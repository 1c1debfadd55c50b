#!/usr/bin/env bash
# Soak: a realtime mission meant never to end, with the resident memory (RSS) of every process
# sampled, to show that none grows (docs/ARCHITECTURE.md "The truth report"). Not a CI test.
# Runs cov-launch in a network namespace of its own (root and iproute2), realtime at RTF, for
# MINUTES wall minutes, then stops it with SIGINT. Every PERIOD seconds it reads VmRSS of each
# process of the namespace (/proc/PID/status) into OUT/rss.csv (wall_s,process,pid,rss_kib).
# At the end, one line per process: the least-squares slope of its RSS over the samples after
# the first WARMUP seconds, in MiB per minute, and the verdict: "bounded" when every slope is
# below LIMIT MiB/min (0.1 by default: 6 MiB an hour).
#   scripts/soak.sh [BIN_DIR] [SCENARIO] [OUT] [MINUTES] [RTF]
#   env: PERIOD (5), WARMUP (60), LIMIT (0.1)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
BIN="${1:-$root/build/bin}" SCEN="${2:-$root/scenarios/paper-sim1.ini}" OUT="${3:-$root/runs/soak}"
MINUTES="${4:-60}" RTF="${5:-25}"
PERIOD="${PERIOD:-5}" WARMUP="${WARMUP:-60}" LIMIT="${LIMIT:-0.1}"
source "$root/tests/lcm/netns.sh" "covsoak-$$"
rm -rf "$OUT" && mkdir -p "$OUT"
seconds=$(awk -v m="$MINUTES" 'BEGIN { printf "%d", m * 60 }')
# The mission lasts twice the soak in mission time: it is stopped before it ends.
duration=$(awk -v s="$seconds" -v r="$RTF" 'BEGIN { printf "%d", 2 * s * r + 100 }')
echo "soak: $MINUTES min at rtf $RTF (mission of $duration time units, stopped at the end), RSS every $PERIOD s into $OUT/rss.csv"
ip netns exec "$COV_NS" "$BIN/cov-launch" "$SCEN" --mode realtime --rtf "$RTF" \
  --set mission.duration="$duration" --lcm-url "$COV_URL" --mission soak --out "$OUT/launch" \
  --no-plots 2> "$OUT/launch.log" > "$OUT/launch.out" &
launch=$!
# name PID: the process's name on the bus (cov-agent --id N is cov-agent-N).
name() {
  local cmd
  cmd=$(tr '\0' ' ' < "/proc/$1/cmdline" 2> /dev/null) || return 1
  case "$cmd" in
    *cov-agent*) echo "cov-agent-$(echo "$cmd" | sed -E 's/.*--id ([0-9]+).*/\1/')" ;;
    *) basename "${cmd%% *}" ;;
  esac
}
echo "wall_s,process,pid,rss_kib" > "$OUT/rss.csv"
start=$(date +%s)
while :; do
  now=$(( $(date +%s) - start ))
  [ "$now" -lt "$seconds" ] || break
  kill -0 "$launch" 2> /dev/null || { echo "soak: cov-launch ended early"; tail -20 "$OUT/launch.log"; exit 1; }
  for p in $(ip netns pids "$COV_NS"); do
    n=$(name "$p") || continue
    rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$p/status" 2> /dev/null) || continue
    [ -n "$rss" ] && echo "$now,$n,$p,$rss" >> "$OUT/rss.csv"
  done
  sleep "$PERIOD"
done
kill -INT "$launch"
wait "$launch" || true
grep -E "cov-sim: stopped|exit codes" "$OUT/launch.log" || true
# Slope per process (by name and pid: a process started again is another line).
awk -F, -v warm="$WARMUP" -v limit="$LIMIT" '
  NR > 1 && $1 >= warm { k = $2 " " $3; n[k]++; sx[k] += $1; sy[k] += $4; sxx[k] += $1 * $1; sxy[k] += $1 * $4;
    if (!(k in first)) first[k] = $4; last[k] = $4 }
  END {
    worst = 0; bad = 0
    for (k in n) {
      d = n[k] * sxx[k] - sx[k] * sx[k]
      slope = d > 0 ? (n[k] * sxy[k] - sx[k] * sy[k]) / d : 0      # KiB per second
      mib = slope * 60 / 1024
      printf "soak: %-18s rss %7.1f -> %7.1f MiB, slope %+.4f MiB/min (%d samples)\n", k, first[k] / 1024, last[k] / 1024, mib, n[k]
      if (mib > worst) worst = mib
      if (mib > limit) bad++
    }
    printf "soak: verdict: %s (largest slope %+.4f MiB/min, limit %g)\n", bad ? "GROWING" : "bounded", worst, limit
    exit bad > 0 }' "$OUT/rss.csv" | sort | tee "$OUT/verdict.txt"
