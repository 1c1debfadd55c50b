# Sourced by the multi-process tests (netns.sh and hosts.sh source it): waits and the
# comparisons of a mission's outputs.

# wait_for_line FILE PATTERN SECONDS: waits until FILE has a line matching PATTERN; 1 if it
# has none after SECONDS (checked every 0.05 s).
wait_for_line() {
  local file="$1" pattern="$2" tries
  tries=$(awk -v s="$3" 'BEGIN { printf "%d", s / 0.05 }')
  for _ in $(seq 1 "$tries"); do
    grep -q "$pattern" "$file" 2> /dev/null && return 0
    sleep 0.05
  done
  grep -q "$pattern" "$file" 2> /dev/null
}

# compare_columns A.csv B.csv TOL COL...: every row, the named columns equal within TOL.
compare_columns() {
  local a="$1" b="$2" tol="$3"
  shift 3
  awk -F, -v tol="$tol" -v cols="$*" '
    NR == FNR { if (FNR == 1) { for (i = 1; i <= NF; ++i) ha[$i] = i } else A[FNR] = $0; na = FNR; next }
    FNR == 1 { for (i = 1; i <= NF; ++i) hb[$i] = i; next }
    { nb = FNR; split(A[FNR], x, ","); n = split(cols, c, " ");
      for (k = 1; k <= n; ++k) { d = x[ha[c[k]]] - $hb[c[k]]; if (d < 0) d = -d;
        if (d > worst) worst = d;
        if (d > tol) { printf "row %d %s: %s vs %s\n", FNR, c[k], x[ha[c[k]]], $hb[c[k]]; bad++ } } }
    END { if (na != nb) { printf "rows: %d vs %d\n", na, nb; bad++ }
          printf "compared %d rows, largest difference %.3g\n", nb - 1, worst; exit bad > 0 }' "$a" "$b"
}

# compare_maps TOL REF.txt OTHER.txt...: cell by cell (writeMapFile format), within TOL.
compare_maps() { map_difference largest "$@"; }
# map_rms_within TOL REF.txt OTHER.txt...: the root mean square of the cell differences of
# each map against REF is at most TOL.
map_rms_within() { map_difference rms "$@"; }
# map_difference largest|rms TOL REF.txt OTHER.txt...: each map's largest (or rms) cell
# difference from REF, printed; 1 when one is above TOL or a grid differs.
map_difference() {
  local what="$1" tol="$2" ref="$3"
  shift 3
  local f
  for f in "$@"; do
    awk -v what="$what" -v tol="$tol" -v name="$(basename "$f")" '
      NR == FNR { v[FNR] = $1; if (FNR == 1) head = $1 " " $2; n = FNR; next }
      FNR == 1 { if ($1 " " $2 != head) { print name ": grid " $1 " " $2 " vs " head; exit 1 } next }
      { d = v[FNR] - $1; if (d < 0) d = -d; if (d > worst) worst = d; s += d * d; m++ }
      END { r = what == "rms" ? (m > 0 ? sqrt(s / m) : 0) : worst;
            printf "%s: %s cell difference %.3g\n", name, what, r;
            exit !(m > 0 && r <= tol && FNR == n) }' "$ref" "$f"
  done
}

# equals_inprocess BIN SCENARIO WORK OUT AGENTS SET...: a lockstep mission's outputs in OUT
# (metrics.csv and timeseries.csv as cov-launch and cov-analyze write them, and every
# process's final map, map-<process>.txt) equal the in-process Mission's for the same SET
# (--seed, --set): metrics.csv equals cov_lcm_reference (what cov-run reports) to 1e-9 in t,
# ê, ē, mean K and objective count, cov-run's own timeseries.csv equals OUT's to its printed
# precision (1e-6), and each of the AGENTS agents' maps and the coordinator's equals cov-sim's
# true map to 1e-9 (in practice 0: bit for bit). Work files go to WORK.
equals_inprocess() {
  local bin="$1" scen="$2" work="$3" out="$4" agents="$5"
  shift 5
  "$bin/cov_lcm_reference" "$scen" "$@" > "$work/reference.csv"
  compare_columns "$work/reference.csv" "$out/metrics.csv" 1e-9 t rms_error mean_error mean_power objectives
  "$bin/cov-run" "$scen" "$@" --out "$work/cov-run" --no-plots --quiet > /dev/null
  compare_columns "$work/cov-run/timeseries.csv" "$out/timeseries.csv" 1e-6 t rms_error mean_error mean_power lambda_median lambda_max
  local maps=("$out"/map-cov-agent-*.txt "$out/map-cov-coordinator.txt")
  if [ "${#maps[@]}" -ne $((agents + 1)) ]; then
    echo "expected $((agents + 1)) maps, got ${#maps[@]}"
    return 1
  fi
  compare_maps 1e-9 "$out/map-cov-sim.txt" "${maps[@]}"
}

