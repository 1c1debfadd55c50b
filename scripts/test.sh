#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, checks the format and the docs' references, builds with
# warnings as errors and runs every test; then builds again under AddressSanitizer and UBSan
# and runs every test but the log and install tests there.
#   scripts/test.sh            (build dirs: build/, build-asan/)
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
scripts/check-format.sh   # every tracked C++ file as .clang-format says
scripts/check-doc-refs.sh # every docs/*.md § and "Section" a file cites is a heading there
jobs=$(nproc)
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCOV_WARNINGS_AS_ERRORS=ON "${launcher[@]}"
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

# The sanitizers' pass: -O2 with debug information for readable reports, no benchmarks; every
# test but the log tests (the same programs as the LCM tests, on a recording) and the install.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOV_WARNINGS_AS_ERRORS=ON \
  -DCOV_SANITIZE=address,undefined -DCOV_BUILD_BENCH=OFF "${launcher[@]}"
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE "logs|install"
