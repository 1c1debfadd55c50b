#!/usr/bin/env bash
# examples.base_adapter_cli: cov-base-adapter as a user runs it. A bad command line is one
# line and exit 2; on memq:// (no team: no command ever comes) it prints `wheels 0 0 hold -1`
# at its --rate and once more when stopped, exits 0 on SIGTERM and prints its counters.
#   base_adapter_cli.sh ADAPTER SCENARIO WORK_DIR
set -euo pipefail
ADAPTER="$1" SCEN="$2" WORK="$3"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK"
expect_usage() { # ARGS...: exit 2 and an error line naming the problem
  local rc=0
  "$ADAPTER" "$@" > "$WORK/out" 2> "$WORK/err" || rc=$?
  [ "$rc" -eq 2 ] || fail "$*: exit $rc, not 2"
  head -1 "$WORK/err"
}
expect_usage "$SCEN" --wheel-base 0.4 --wheel-radius 0.1
grep -qx 'cov-base-adapter: error: --id is required' "$WORK/err" || fail "no --id: $(cat "$WORK/err")"
expect_usage "$SCEN" --id 0 --wheel-base -1 --wheel-radius 0.1
grep -q 'error: --wheel-base "-1": expected a number >= 0' "$WORK/err" || fail "$(cat "$WORK/err")"
expect_usage "$SCEN" --id 6 --wheel-base 0.4 --wheel-radius 0.1 --lcm-url memq://
grep -qx 'cov-base-adapter: error: --id 6: the team has 6 agents' "$WORK/err" || fail "$(cat "$WORK/err")"

"$ADAPTER" "$SCEN" --id 2 --wheel-base 0.4 --wheel-radius 0.1 --rate 50 --lcm-url memq:// \
  > "$WORK/out" 2> "$WORK/err" &
pid=$!
# 5 lines come 0.1 s after the start at --rate 50; a loaded machine may take longer to start
# the program, so wait for them (10 s at most), then stop it.
for _ in $(seq 100); do
  [ "$(wc -l < "$WORK/out")" -lt 5 ] || break
  sleep 0.1
done
before=$(wc -l < "$WORK/out")
[ "$before" -ge 5 ] || fail "only $before lines in 10 s at --rate 50"
kill -TERM "$pid"
rc=0
wait "$pid" || rc=$?
[ "$rc" -eq 0 ] || fail "exit $rc on SIGTERM"
echo "$(wc -l < "$WORK/out") lines at --rate 50 ($before when it was stopped)"
if grep -vx 'wheels 0 0 hold -1' "$WORK/out"; then fail "a line other than the held wheels"; fi
grep -q '^cov-base-adapter: counters: received 0' "$WORK/err" || fail "no counters: $(cat "$WORK/err")"
echo PASS
