#!/usr/bin/env bash
# Two builds of compare_llvmpipe, run alternately (facet only), and the median over the runs of
# each scene and mode's median frame time: did a change move speed? The machine is shared and
# noisy, so runs alternate (A B A B …) and medians are compared, not single frames.
#
#   bash bench/ab_compare.sh OLD_COMPARE_LLVMPIPE NEW_COMPARE_LLVMPIPE [RUNS] [-- BENCH ARGS]
#
# Prints scene, mode, old and new median (ms) and new/old.
set -euo pipefail
old=$1 new=$2
runs=${3:-3}
shift $(($# < 3 ? $# : 3))
[ "${1:-}" = "--" ] && shift
work=$(mktemp -d)
for ((i = 0; i < runs; i++)); do
  "$old" --facet-only "$@" >"$work/old.$i"
  "$new" --facet-only "$@" >"$work/new.$i"
done
# Rows are "scene mode facet_med …" after the header lines that start with '#' or 'scene'.
awk '
  FNR == 1 { side = (FILENAME ~ /\/old\./) ? "old" : "new" }
  /^#/ || /^scene/ || NF < 3 { next }
  { key = $1 " " $2; if (!(key in order)) { order[key] = ++n; keys[n] = key }
    times[side, key] = times[side, key] " " $3 }
  function median(list,   a, m, i, j, t) {
    m = split(list, a, " ")
    for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
    return m % 2 ? a[(m + 1) / 2] : (a[m / 2] + a[m / 2 + 1]) / 2
  }
  END {
    printf "%-14s %-8s %9s %9s %7s\n", "scene", "mode", "old_ms", "new_ms", "new/old"
    for (i = 1; i <= n; i++) {
      o = median(times["old", keys[i]]); w = median(times["new", keys[i]])
      split(keys[i], k, " ")
      printf "%-14s %-8s %9.2f %9.2f %7.3f\n", k[1], k[2], o, w, w / o
    }
  }' "$work"/old.* "$work"/new.*
rm -rf "$work"
