# Sourced by the log tests:  source common.sh BIN_DIR SCENARIO WORK_DIR
set -euo pipefail
BIN="$1" SCEN="$2" WORK="$3"
LOG="$WORK/mission/mission.lcm"    # written by logs.record
MISSION="$WORK/mission"
if [ "$(basename "$0")" != record.sh ] && [ ! -s "$LOG" ]; then
  echo "SKIP: no recorded log (logs.record did not run or was skipped)"
  exit 77
fi

# same_summary A.json B.json: the figures of the two summary.json files are equal, digit for
# digit (both are written by report::writeSummaryJson); wall_seconds and scenario may differ.
same_summary() {
  local keys='"(power|runs|steady_error|steady_error_std|min_error|min_error_time|time_to_steady|integrated_error|mean_power|mean_power_steady|path_length|mean_objectives)"'
  diff <(grep -E "$keys" "$1") <(grep -E "$keys" "$2") && echo "summary equal: $1 $2"
}

# json_value FILE KEY: a top-level number or boolean of analysis.json.
json_value() { sed -n "s/^  \"$2\": \([^,]*\),\{0,1\}$/\1/p" "$1"; }

# png FILE...: each is a non-empty PNG.
png() {
  local f
  for f in "$@"; do
    [ -s "$f" ] && [ "$(head -c 4 "$f" | tail -c 3)" = PNG ] || { echo "not a PNG: $f"; return 1; }
  done
}
