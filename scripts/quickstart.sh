#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds, and runs the paper's Simulation 1 in-process:
# prints the summary table and writes summary.json, CSVs and pictures under runs/.
#   scripts/quickstart.sh [cov-run options...]      e.g. --seed 3, --out DIR
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)" --target cov-run
build/bin/cov-run scenarios/paper-sim1.ini "$@"
