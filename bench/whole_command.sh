#!/usr/bin/env bash
# The whole command a thumbnailer or a CI job runs, mesh file -> 1920x1080 PNG, timed against
# f3d (Debian's package, rendering through a running X server: Xvfb) on the same files: the
# bundled 3.7k-triangle bunny and issue 14's 1M-triangle UV sphere (bench/uv_sphere). The two
# commands alternate, ROUNDS times (default 5); prints each one's wall times, the medians and
# the ratio. Needs f3d and Xvfb (`apt-get install f3d xvfb`); uses $DISPLAY if set, else starts
# Xvfb on :99 for the run. Run from the repository after building into build/.
#
#   bash bench/whole_command.sh [BUILD_DIR] [ROUNDS]
set -euo pipefail
build=${1:-build}
rounds=${2:-5}
command -v f3d >/dev/null || { echo "whole_command: f3d is not installed" >&2; exit 1; }
work=$(mktemp -d)
xvfb=
cleanup() {
  rm -rf "$work"
  if [ -n "$xvfb" ]; then kill "$xvfb" 2>/dev/null || true; fi
}
trap cleanup EXIT
if [ -z "${DISPLAY:-}" ]; then
  command -v Xvfb >/dev/null || { echo "whole_command: no DISPLAY and no Xvfb" >&2; exit 1; }
  Xvfb :99 -screen 0 1920x1080x24 >/dev/null 2>&1 &
  xvfb=$!
  export DISPLAY=:99
  sleep 2
fi
"$build/bench/uv_sphere" "$work/uv_sphere_1M.ply"

seconds() {  # runs the command, prints its wall time in seconds
  local start end
  start=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  end=$(date +%s.%N)
  awk "BEGIN { printf \"%.3f\", $end - $start }"
}
median() { printf '%s\n' "$@" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

printf '%-16s %-8s %-8s %s\n' model facet_s f3d_s "speed-up (all runs: facet | f3d)"
for model in data/bunny.ply "$work/uv_sphere_1M.ply"; do
  facet_times=() f3d_times=()
  for _ in $(seq "$rounds"); do
    facet_times+=("$(seconds "$build/facet" render "$model" -o "$work/facet.png" --size 1920x1080)")
    f3d_times+=("$(seconds f3d "$model" --output "$work/f3d.png" --resolution 1920,1080)")
  done
  [ -s "$work/facet.png" ] && [ -s "$work/f3d.png" ] || { echo "whole_command: no image" >&2; exit 1; }
  f=$(median "${facet_times[@]}") g=$(median "${f3d_times[@]}")
  printf '%-16s %-8s %-8s %.1fx (%s| %s)\n' "$(basename "$model")" "$f" "$g" \
    "$(awk "BEGIN { print $g / $f }")" "$(printf '%s ' "${facet_times[@]}")" \
    "$(printf '%s ' "${f3d_times[@]}")"
done
