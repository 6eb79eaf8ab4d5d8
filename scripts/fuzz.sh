#!/usr/bin/env bash
# Builds facet's libFuzzer harnesses (fuzz/, clang, ASan + UBSan) and runs each on its seed
# corpus for MINUTES minutes (default 1), one after another. A finding stops the script with
# libFuzzer's report and the input that caused it (crash-*, leak-*, timeout-*, oom-* in the
# work folder); new inputs that reach new code go to the work folder's corpora, not the repo's.
#
#   bash scripts/fuzz.sh [MINUTES] [HARNESS…]      (harnesses: ply off stl obj_mtl gltf texture)
#
# With FUZZ_RUNS=N instead of a time, each runs N inputs from seed 1: the same inputs on every
# machine, which is what CI uses (a time-bounded run would try a different number of inputs on
# a busier machine).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
minutes=${1:-1}
shift $(($# > 0 ? 1 : 0))
if ! [[ "$minutes" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 [MINUTES ≥ 1] [HARNESS…]" >&2
  exit 2
fi
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(ply off stl obj_mtl gltf texture)
build=${FUZZ_BUILD:-$here/build-fuzz}
work=${FUZZ_WORK:-$build/work}

CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFACET_FUZZ=ON -DFACET_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target $(printf 'fuzz_%s ' "${harnesses[@]}") >/dev/null

# Assimp's own leaks on its error paths are not facet's (.ci/lsan.supp names them).
export LSAN_OPTIONS="suppressions=$here/.ci/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for name in "${harnesses[@]}"; do
  mkdir -p "$work/$name"
  limit=(-max_total_time=$((minutes * 60)))
  [ -n "${FUZZ_RUNS:-}" ] && limit=(-runs="$FUZZ_RUNS" -seed=1)
  echo "fuzz_$name: ${limit[*]}"
  (cd "$work" && "$build/fuzz/fuzz_$name" "${limit[@]}" -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -timeout=10 -print_final_stats=1 "$work/$name" "$here/fuzz/corpus/$name" 2>"$work/$name.log") || {
    tail -n 60 "$work/$name.log"
    echo "fuzz_$name found something: $work/$name.log, the input in $work" >&2
    exit 1
  }
  grep -E '^(stat::number_of_executed_units|stat::new_units_added|#[0-9]+ *DONE)' "$work/$name.log" || true
done
