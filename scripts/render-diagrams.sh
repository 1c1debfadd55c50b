#!/usr/bin/env bash
# Renders the Graphviz sources docs/diagrams/*.dot to SVG beside them (the SVGs are committed,
# so that the docs show them without a build).
#   scripts/render-diagrams.sh           render every diagram
#   scripts/render-diagrams.sh --check   exit 1 when an SVG is missing or differs from its source
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v dot > /dev/null; then
  echo "render-diagrams: 'dot' not found: install Graphviz (scripts/install-deps.sh graphviz," \
    "or sudo apt-get install graphviz)" >&2
  exit 1
fi
check=false
case "${1:-}" in
  "") ;;
  --check) check=true ;;
  *) echo "usage: scripts/render-diagrams.sh [--check]" >&2; exit 2 ;;
esac

shopt -s nullglob
sources=(docs/diagrams/*.dot)
if [ ${#sources[@]} -eq 0 ]; then
  echo "render-diagrams: no docs/diagrams/*.dot" >&2
  exit 1
fi
stale=0
for src in "${sources[@]}"; do
  svg="${src%.dot}.svg"
  if $check; then
    if ! dot -Tsvg "$src" | cmp -s - "$svg"; then
      echo "render-diagrams: $svg is not the rendering of $src (run scripts/render-diagrams.sh)" >&2
      stale=1
    fi
  else
    dot -Tsvg "$src" -o "$svg"
    echo "$src -> $svg"
  fi
done
exit "$stale"
