#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds with warnings as errors and runs every test.
#   scripts/test.sh            (build dir: build/)
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCOV_WARNINGS_AS_ERRORS=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
