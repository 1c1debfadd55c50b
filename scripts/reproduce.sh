#!/usr/bin/env bash
# Reproduces the paper's four simulations (docs/reproduction.md): Sims 1 and 2 as single runs
# with every picture and as 100-start batches, Sims 3 and 4 with 100 starts per power setting.
#   scripts/reproduce.sh [OUT_DIR]        (default runs/reproduction)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/reproduction}
run=build/bin/cov-run
[ -x "$run" ] || { echo "build first: scripts/test.sh or scripts/quickstart.sh" >&2; exit 1; }

for s in 1 2; do
  "$run" scenarios/paper-sim$s.ini --seed 1 --out "$out/sim$s"
  "$run" scenarios/paper-sim$s.ini --seeds 100 --out "$out/sim$s-100"
done
for s in 3 4; do
  "$run" scenarios/paper-sim$s.ini --seeds 100 --out "$out/sim$s"
done
