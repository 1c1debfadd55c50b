#!/usr/bin/env bash
# Checks that every tracked C++ file is formatted as .clang-format says (clang-format
# --dry-run --Werror): prints each difference and the files, exits 1 when one differs.
# `clang-format -i FILE` formats a file.
#   scripts/check-format.sh
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh clang-format
mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.hpp')
if [ ${#files[@]} -eq 0 ]; then
  echo "check-format: no tracked C++ file (run it in a git work tree of the project)" >&2
  exit 2
fi
unformatted=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" 2> /dev/null || unformatted+=("$f")
done
if [ ${#unformatted[@]} -gt 0 ]; then
  clang-format --dry-run --Werror "${unformatted[@]}" || true
  printf 'not formatted: %s\n' "${unformatted[@]}"
  echo "check-format: ${#unformatted[@]} of ${#files[@]} files not formatted ($(clang-format --version))"
  exit 1
fi
echo "check-format: all ${#files[@]} files formatted ($(clang-format --version))"
