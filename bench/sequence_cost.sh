#!/usr/bin/env bash
# What many images cost: a turntable against one frame's steady render time, and a batch of
# small jobs against as many `facet render` processes (issue 17's figures). Medians of RUNS.
#
#   bash bench/sequence_cost.sh [FACET] [RUNS]
#
# Prints: steady render ms (800x600 bunny), the turntable's ms a frame (its frames' render and
# writing, and the whole command's wall time over 36), their ratios; the batch's and the
# processes' seconds for 200 jobs, and the speedup; and ten views of the bunny subdivided to
# 940k triangles (FACET's build's bench/loop_subdivide) as ten jobs of a batch and as a
# turntable of 10, whose frames are the same images.
set -euo pipefail
facet=$(realpath "${1:-build/facet}")
runs=${2:-3}
here=$(cd "$(dirname "$0")/.." && pwd)
bunny=$here/data/bunny.ply
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2}'; }
now() { date +%s.%N; }
# A field of the --stats line in FILE, read after the command has ended: a reader in a pipe
# would start (Python's start-up, ~20 ms of a core) while the command runs, and slow it.
field() { python3 -c "import json,sys; print(json.loads(open(sys.argv[1]).readlines()[-1])['$2'])" "$1"; }

subdivide=$(dirname "$facet")/bench/loop_subdivide
"$subdivide" "$bunny" "$work/big.ply" 4 >/dev/null
python3 -c "
import json
for k in range(10):
    print(json.dumps({'model': '$work/big.ply', 'output': '$work/big/%d.png' % k, 'azimuth': 36 * k}))
" >"$work/big.jsonl"

steady=() turn=() whole=() batch=() procs=() bigBatch=() bigTurn=()
for ((r = 0; r < runs; r++)); do
  "$facet" render "$bunny" -o "$work/one.png" --size 800x600 --repeat 50 --stats 2>"$work/stats"
  steady+=("$(field "$work/stats" render_ms_median)")
  rm -rf "$work/turn"
  start=$(now)
  "$facet" render "$bunny" --turntable 36 -o "$work/turn/frame_%03d.png" --size 800x600 --stats 2>"$work/stats"
  end=$(now)
  ms=$(field "$work/stats" sequence_ms)
  turn+=("$(python3 -c "print($ms / 36)")")
  whole+=("$(python3 -c "print(($end - $start) * 1000 / 36)")")

  # 200 small jobs: the bunny at 200x150 from 200 azimuths, as one batch and as 200 processes.
  python3 -c "
import json
for k in range(200):
    print(json.dumps({'model': '$bunny', 'output': '$work/b/%03d.png' % k, 'size': '200x150', 'azimuth': 1.8 * k}))
" >"$work/jobs.jsonl"
  rm -rf "$work/b" && mkdir -p "$work/b"
  start=$(now)
  "$facet" batch "$work/jobs.jsonl" --quiet
  end=$(now)
  batch+=("$(python3 -c "print($end - $start)")")
  start=$(now)
  for ((k = 0; k < 200; k++)); do
    "$facet" render "$bunny" -o "$work/b/p$k.png" --size 200x150 --azimuth "$((k * 18 / 10)).$((k * 18 % 10))" --quiet
  done
  end=$(now)
  procs+=("$(python3 -c "print($end - $start)")")

  rm -rf "$work/big"
  start=$(now)
  "$facet" batch "$work/big.jsonl" --quiet
  end=$(now)
  bigBatch+=("$(python3 -c "print($end - $start)")")
  rm -rf "$work/big"
  start=$(now)
  "$facet" render "$work/big.ply" --turntable 10 -o "$work/big/%d.png" --quiet
  end=$(now)
  bigTurn+=("$(python3 -c "print($end - $start)")")
done
s=$(printf '%s\n' "${steady[@]}" | median)
t=$(printf '%s\n' "${turn[@]}" | median)
w=$(printf '%s\n' "${whole[@]}" | median)
b=$(printf '%s\n' "${batch[@]}" | median)
p=$(printf '%s\n' "${procs[@]}" | median)
bb=$(printf '%s\n' "${bigBatch[@]}" | median)
bt=$(printf '%s\n' "${bigTurn[@]}" | median)
python3 - <<PY
s, t, w, b, p, bb, bt = $s, $t, $w, $b, $p, $bb, $bt
print(f"steady render, 800x600 bunny:      {s:7.2f} ms")
print(f"turntable of 36, a frame (frames): {t:7.2f} ms  {t / s:5.2f}x steady")
print(f"turntable of 36, a frame (command):{w:7.2f} ms  {w / s:5.2f}x steady")
print(f"200 jobs: batch {b:6.2f} s, 200 processes {p:6.2f} s: {p / b:5.2f}x faster")
print(f"10 views of 940k triangles: batch {bb:5.2f} s, turntable {bt:5.2f} s")
PY
