#!/usr/bin/env bash
# Checks that every reference to the repository's docs lands:
#   - `docs/NAME.md` names a file that exists;
#   - `docs/NAME.md §N` and `docs/NAME.md "Section"` (also with a comma or a closing backtick
#     between them, and `"A" and "B"`, `"A", "B"`) name a heading of that file: one that
#     starts with §N, or whose text is exactly the quoted name;
#   - `eq. (N)`, `eqs. (N)–(M)`, `eq. N` name equations that docs/MODEL.md has a heading for
#     (a heading that starts with "Eq. (N)");
#   - a relative Markdown link in a .md file points to a file that exists;
#   - a path in backticks in a .md file that starts with one of the repository's top-level
#     folders and names a file (an extension) or a folder (a trailing /) exists
#     (`libcov/src/core/CoverageMap.cpp`, `tests/lcm/`; patterns with * or < are left alone).
# Scans the files git knows (tracked, or untracked and not ignored), or every file but build*/
# outside a git work tree (an exported tarball): sources, headers, scripts, CMake files, INI,
# LCM types, Markdown. Prints every dangling reference as FILE:LINE: ... and
# exits 1; exits 0 when everything lands.
#   scripts/check-doc-refs.sh [REPO_DIR]     (default: the repository holding this script)
set -euo pipefail
export LC_ALL=C

root="${1:-$(dirname "$0")/..}"
cd "$root"
patterns=('*.cpp' '*.h' '*.hpp' '*.sh' '*.cmake' '*CMakeLists.txt' '*.ini' '*.lcm' '*.in' '*.md'
  '*.dot')
in_git=false
git rev-parse --is-inside-work-tree > /dev/null 2>&1 && in_git=true
list_files() {
  if $in_git; then
    git ls-files -z --cached --others --exclude-standard -- "${patterns[@]}"
  else
    local names=() p
    for p in "${patterns[@]}"; do names+=(-o -name "$p"); done
    find . \( -name '.git' -o -name 'build*' \) -prune -o -type f \( "${names[@]:1}" \) -print0 |
      sed -z 's|^\./||'
  fi
}
top_folders() {
  if $in_git; then
    git ls-files | awk -F/ 'NF > 1 { print $1 }' | sort -u
  else
    find . -mindepth 1 -maxdepth 1 -type d ! -name '.git' ! -name 'build*' | sed 's|^\./||'
  fi
}

files=()
while IFS= read -r -d '' f; do
  # This script names the forms it checks, not documents.
  [ -f "$f" ] && [ "$f" != scripts/check-doc-refs.sh ] && files+=("$f")
done < <(list_files)
if [ ${#files[@]} -eq 0 ]; then
  echo "check-doc-refs: no files to scan" >&2
  exit 2
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The headings of every docs/*.md, as "docs/NAME.md<TAB>heading text" (outside code fences).
for doc in docs/*.md; do
  [ -f "$doc" ] || continue
  awk -v doc="$doc" '
    /^[ ]*(```|~~~)/ { fence = !fence; next }
    fence { next }
    /^#+[ \t]/ {
      t = $0
      sub(/^#+[ \t]+/, "", t); sub(/[ \t]+#+[ \t]*$/, "", t); sub(/[ \t]+$/, "", t)
      print doc "\t" t
    }' "$doc"
done > "$work/headings"

# References to docs: FILE:LINE:docs/NAME.md[`][,] [§N | "Section"].
grep -noE 'docs/[A-Za-z0-9_.-]+\.md`?,? ?(§[0-9]+|"[^"]*"((,| and| or) "[^"]*")*)?' "${files[@]}" \
  > "$work/refs" || true
# Equations: FILE:LINE:eq. (N) / eqs. (N)–(M) / eq. (N), (M) / eq. N.
grep -noE 'eqs?\. ?\(?[0-9]+\)?(( ?(–|-|,) ?| and | to )\(?[0-9]+\)?)*' "${files[@]}" \
  > "$work/eqs" || true

bad=0
awk -F '\t' -v headings="$work/headings" '
  BEGIN {
    while ((getline line < headings) > 0) {
      split(line, h, "\t")
      heads[h[1]] = heads[h[1]] "\n" h[2] "\n"
      if (h[1] == "docs/MODEL.md" && match(h[2], /^Eqs?\. \([0-9]+\)/)) {
        n = substr(h[2], RSTART, RLENGTH); gsub(/[^0-9]/, "", n); eq[n + 0] = 1
      }
    }
  }
  FILENAME ~ /refs$/ {
    # file:line:match (paths in this repository hold no colon)
    i = index($0, ":"); file = substr($0, 1, i - 1); rest = substr($0, i + 1)
    i = index(rest, ":"); lno = substr(rest, 1, i - 1); ref = substr(rest, i + 1)
    match(ref, /^docs\/[A-Za-z0-9_.-]+\.md/); doc = substr(ref, 1, RLENGTH)
    what = substr(ref, RLENGTH + 1); sub(/^`?,? ?/, "", what)
    if (!(doc in exists)) exists[doc] = (system("test -f \"" doc "\"") == 0)
    if (!exists[doc]) { printf "%s:%s: %s: no such file\n", file, lno, doc; bad++; next }
    if (what == "") next
    if (substr(what, 1, 2) == "\302\247") {  # §N
      n = substr(what, 3)
      list = heads[doc]; found = 0
      while ((p = index(list, "\n\302\247" n)) > 0) {
        c = substr(list, p + 3 + length(n), 1)
        if (c !~ /[0-9]/) { found = 1; break }
        list = substr(list, p + 1)
      }
      if (!found) { printf "%s:%s: %s %s: no such heading in %s\n", file, lno, doc, what, doc; bad++ }
    } else {
      # "A", "B" and "C": every quoted name
      rest = what
      while (match(rest, /"[^"]*"/)) {
        s = substr(rest, RSTART + 1, RLENGTH - 2); rest = substr(rest, RSTART + RLENGTH)
        if (index(heads[doc], "\n" s "\n") == 0) {
          printf "%s:%s: %s \"%s\": no such heading in %s\n", file, lno, doc, s, doc; bad++
        }
      }
    }
    next
  }
  FILENAME ~ /eqs$/ {
    i = index($0, ":"); file = substr($0, 1, i - 1); rest = substr($0, i + 1)
    i = index(rest, ":"); lno = substr(rest, 1, i - 1); ref = substr(rest, i + 1)
    # The numbers, and whether each follows a range dash (then every one in between counts).
    s = ref; sub(/^eqs?\. ?/, "", s); prev = -1; dash = 0
    while (match(s, /[0-9]+/)) {
      n = substr(s, RSTART, RLENGTH) + 0
      lo = (dash && prev >= 0) ? prev + 1 : n
      for (k = lo; k <= n; ++k)
        if (!(k in eq)) { printf "%s:%s: %s: docs/MODEL.md has no heading for eq. (%d)\n", file, lno, ref, k; bad++ }
      s = substr(s, RSTART + RLENGTH); prev = n
      dash = (s ~ /^\)? ?(\342\200\223|-)/)
    }
    next
  }
  END { exit bad > 0 }
' "$work/refs" "$work/eqs" || bad=1

# Relative Markdown links and images: ](target) in .md files.
for f in "${files[@]}"; do
  case "$f" in *.md) ;; *) continue ;; esac
  dir=$(dirname "$f")
  while IFS=: read -r lno target; do
    target="${target#](}"
    target="${target%%#*}"
    target="${target%% *}"
    case "$target" in "" | http://* | https://* | mailto:*) continue ;; esac
    if [ ! -e "$dir/$target" ]; then
      echo "$f:$lno: link to $target: no such file"
      bad=1
    fi
  done < <(grep -noE '\]\([^)[:space:]]+' "$f" || true)
done

# Paths in backticks in .md files, when they start with a top-level folder of the repository.
top=" $(top_folders | tr '\n' ' ') "
for f in "${files[@]}"; do
  case "$f" in *.md) ;; *) continue ;; esac
  while IFS=: read -r lno path; do
    path="${path#\`}"
    path="${path%\`}"
    case "$path" in *'*'* | *'<'* | *'{'* | *..* | /*) continue ;; esac
    # A path names a folder (a trailing /) or a file (an extension), not a module (net/Messages).
    case "${path##*/}" in "" | ?*.?*) ;; *) continue ;; esac
    case "$top" in *" ${path%%/*} "*) ;; *) continue ;; esac
    if [ ! -e "$path" ]; then
      echo "$f:$lno: path $path: no such file or folder"
      bad=1
    fi
  done < <(grep -noE '`[^` ]+/[^` ]*`' "$f" || true)
done

if [ "$bad" -ne 0 ]; then
  echo "check-doc-refs: dangling references above" >&2
  exit 1
fi
echo "check-doc-refs: $(wc -l < "$work/refs") doc references, $(wc -l < "$work/eqs") equation references, all land"
