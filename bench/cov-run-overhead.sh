#!/usr/bin/env bash
# cov-run's own overhead against the library's run, measured in one call (README "Speed"):
# the library's whole Sim 1 run (cov-bench BM_PaperSim1Run, 5 iterations), then cov-run as a
# whole process under /usr/bin/time: one Sim 1 run with every data file (trajectory, motion,
# maps; --no-plots), a --seeds 100 study on one job, which does 100 such runs, and the same
# study on every core (its wall time against 100 library runs shared by the cores).
#   bench/cov-run-overhead.sh [BUILD_DIR]      (default build; scratch output in a temp folder)
#   COV_RUN=/path/to/an/older/cov-run bench/cov-run-overhead.sh    (that one, the same library run)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
run=${COV_RUN:-$build/bin/cov-run} bench=$build/bin/cov-bench
for p in "$run" "$bench"; do [ -x "$p" ] || { echo "no $p: build first" >&2; exit 1; }; done
command -v /usr/bin/time >/dev/null || { echo "needs /usr/bin/time (Debian: apt-get install time)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
lib_ms=$("$bench" --benchmark_filter='^BM_PaperSim1Run' --benchmark_format=csv 2>/dev/null |
  awk -F, '/BM_PaperSim1Run/ { print $4 }')  # cpu_time [ms]
echo "library run (BM_PaperSim1Run): $lib_ms ms CPU"

# "<wall> <user+sys>" of a command, its output discarded.
measure() {
  /usr/bin/time -f '%e %U %S' -o "$tmp/time" "$@" >/dev/null 2>&1
  awk '{ printf "%.3f %.3f\n", $1, $2 + $3 }' "$tmp/time"
}
read -r wall cpu < <(measure "$run" scenarios/paper-sim1.ini --no-plots --quiet --out "$tmp/single")
echo "cov-run single run, every data file, --no-plots: $wall s wall, $cpu s CPU" \
  "(target <= 0.25 s; $(du -sh "$tmp/single" | cut -f1) written)"
read -r wall cpu < <(measure "$run" scenarios/paper-sim1.ini --seeds 100 --jobs 1 --no-plots \
  --quiet --out "$tmp/study")
awk -v w="$wall" -v c="$cpu" -v l="$lib_ms" 'BEGIN {
  printf "cov-run --seeds 100 --jobs 1: %s s wall, %s s CPU = %.3f x 100 library runs (target <= 1.2)\n",
         w, c, c / (100 * l / 1000) }'
cores=$(nproc)
read -r wall cpu < <(measure "$run" scenarios/paper-sim1.ini --seeds 100 --jobs "$cores" \
  --no-plots --quiet --out "$tmp/study-all")
awk -v w="$wall" -v c="$cpu" -v l="$lib_ms" -v n="$cores" 'BEGIN {
  printf "cov-run --seeds 100 --jobs %d: %s s wall, %s s CPU; wall = %.3f x 100 library runs / %d cores (target <= 1.2)\n",
         n, w, c, w / (100 * l / 1000 / n), n }'
