#!/usr/bin/env bash
# The large presets, one cov-run call each (README "Large teams and areas"): one seed under
# /usr/bin/time, with Fig. 1 of the map at the end only (drawn by blocks: a snapshot has at
# most 500 × 500 lines); prints the steps per second of the mission's own loop (the run's
# wall_seconds in summary.json: libcov's Mission with cov-run's recorder and samples), of the
# whole process, and its peak memory (maximum resident set).
#   scripts/run-large.sh [PRESET.ini...]   (default scenarios/large-200.ini scenarios/large-1000.ini)
#   COV_OUT=DIR scripts/run-large.sh ...   (keep the outputs: the picture in DIR/<preset>/maps)
#   COV_SET=mission.duration=20 ...        (one more --set for every preset)
set -euo pipefail
cd "$(dirname "$0")/.."
run=${COV_RUN:-build/bin/cov-run}
[ -x "$run" ] || { echo "no $run: build first" >&2; exit 1; }
command -v /usr/bin/time >/dev/null || { echo "needs /usr/bin/time (Debian: apt-get install time)" >&2; exit 1; }
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(scenarios/large-200.ini scenarios/large-1000.ini)
out=${COV_OUT:-$(mktemp -d)}
mkdir -p "$out"
[ -n "${COV_OUT:-}" ] || trap 'rm -rf "$out"' EXIT
sets=()
[ -z "${COV_SET:-}" ] || sets=(--set "$COV_SET")

echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
for ini in "${presets[@]}"; do
  name=$(basename "$ini" .ini)
  dir="$out/$name"
  # [mission] duration (as COV_SET may set it) and dt: the steps, and the last snapshot.
  duration=$(awk -F'[ =#]+' '/^duration/ { print $2; exit }' "$ini")
  dt=$(awk -F'[ =#]+' '/^dt/ { print $2; exit }' "$ini")
  case "${COV_SET:-}" in mission.duration=*) duration=${COV_SET#mission.duration=} ;; esac
  /usr/bin/time -f '%e %U %S %M' -o "$out/$name.time" \
    "$run" "$ini" "${sets[@]}" --seed 1 --quiet --snapshots "$duration" --out "$dir" >/dev/null
  read -r wall user sys rss < "$out/$name.time"
  python3 - "$dir/summary.json" "$wall" "$user" "$sys" "$rss" "$name" "$duration" "$dt" <<'PY'
import json, sys
summary, wall, user, sys_, rss, name, duration, dt = sys.argv[1:]
setting = json.load(open(summary))["settings"][0]
steps = round(float(duration) / float(dt))
loop = float(setting["wall_seconds"])
print(f"{name}: {steps} steps; the mission's loop {loop:.1f} s = {steps / loop:.1f} steps/s; "
      f"the process {float(wall):.1f} s wall, {float(user) + float(sys_):.1f} s CPU = "
      f"{steps / float(wall):.1f} steps/s; peak RSS {int(rss) / 1048576:.2f} GB; "
      f"steady ê {setting['steady_error']:.2f}")
PY
done
