#!/usr/bin/env bash
# The whole command a user runs for a vector drawing of a big mesh: load, draw, write the SVG.
# Makes the Loop-subdivided bunny (940,544 triangles) once, then times `facet render … -o .svg`
# five times per mode at 1920×1080 and prints the median wall time, the SVG's size, and its
# counts. Run from the repository after building into build/.
#
#   bash bench/svg_timing.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/bench/loop_subdivide" data/bunny.ply "$work/bunny940k.ply" 4 >/dev/null
for mode in hidden-line outline; do
  times=()
  for run in 1 2 3 4 5; do
    start=$(date +%s.%N)
    "$build/facet" render "$work/bunny940k.ply" -o "$work/out.svg" --mode "$mode" --size 1920x1080
    end=$(date +%s.%N)
    times+=("$(awk "BEGIN { print $end - $start }")")
  done
  median=$(printf '%s\n' "${times[@]}" | sort -n | sed -n 3p)
  polylines=$(grep -c '<polyline' "$work/out.svg" || true)
  segments=$(grep -o 'points="[^"]*"' "$work/out.svg" | awk '{ s += NF - 1 } END { print s }')
  printf '%-12s median %.2f s of 5 (%s), %s bytes, %s polylines, %s segments\n' "$mode" \
    "$median" "$(printf '%s ' "${times[@]}")" "$(stat -c %s "$work/out.svg")" "$polylines" "$segments"
done
