#!/usr/bin/env bash
# The house's rules, read from the sources (run by ctest as `layers`):
#   1. src/ folders depend one way: memory → geometry → scene → shade and texture (neither
#      including the other) → raster → lines, shadow
#      and blend (none including another) → pipeline, with io and overlay at the edge; a
#      folder includes only itself and the folders before it (io and overlay include neither
#      each other nor anything that comes after them; nothing includes them).
#   2. include/, apps/, bench/, examples/, fuzz/ and python/ include only the public headers (<facet/…>), never a
#      src/ internal.
#   3. No command-line flag ("--size") is written in src/ or include/: the library names its
#      fields, the front ends their flags.
# Prints every breach and exits 1 if there is any.
set -uo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root" || exit 2

rank() {
  case "$1" in
    memory) echo 0 ;; geometry) echo 1 ;; scene) echo 2 ;; shade) echo 3 ;; raster) echo 4 ;;
    texture) echo 3 ;; lines | shadow | blend) echo 5 ;; pipeline) echo 6 ;; io | overlay) echo 7 ;; *) echo "" ;;
  esac
}

breaches=0
breach() {
  echo "layers: $1"
  breaches=$((breaches + 1))
}

files=0
while IFS= read -r file; do
  files=$((files + 1))
  folder=$(echo "$file" | cut -d/ -f2)
  own=$(rank "$folder")
  [ -n "$own" ] || breach "$file: folder src/$folder/ has no place in the order (scripts/check_layers.sh)"
  while IFS= read -r target; do
    [ "$target" = "$folder" ] && continue
    theirs=$(rank "$target")
    if [ -z "$theirs" ]; then
      breach "$file includes \"$target/…\", which is no folder of src/"
    elif [ -n "$own" ] && [ "$theirs" -ge "$own" ]; then
      breach "$file (src/$folder/) includes src/$target/, which comes after it"
    fi
  done < <(grep -oE '^\s*#\s*include\s+"[a-z_]+/' "$file" | sed -E 's/.*"([a-z_]+)\//\1/' | sort -u)
done < <(find src -name '*.cpp' -o -name '*.hpp' | sort)

for dir in include apps bench examples fuzz python; do
  [ -d "$dir" ] || continue
  while IFS= read -r hit; do
    breach "$hit: includes a src/ internal (only <facet/…> is public)"
  done < <(grep -rnE '^\s*#\s*include\s+"(memory|geometry|scene|shade|raster|lines|shadow|pipeline|io|overlay)/' \
             --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.cc' "$dir")
done

while IFS= read -r hit; do
  breach "$hit: a command-line flag in the library (name the field; the CLI names the flag)"
done < <(grep -rnE '"--[a-z]' --include='*.cpp' --include='*.hpp' src include)

if [ "$breaches" -gt 0 ]; then
  echo "layers: $breaches breaches in $files files"
  exit 1
fi
echo "layers: $files files of src/ follow the order; apps, bench, examples and fuzz use the public API"
