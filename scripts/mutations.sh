#!/usr/bin/env bash
# Breaks the code on purpose, one way at a time, and runs the whole test suite on each broken
# copy: every breakage must turn some test red ("killed"). A breakage that passes ("SURVIVED")
# names a blind spot of the tests. By hand, not in CI (a build and a test run per breakage).
#
#   bash scripts/mutations.sh [NAME …]        # all, or the named ones
#
# 24 breakages. Works in a scratch copy of the tracked files (FACET_MUTATION_DIR, default
# /tmp/facet-mutations) with a Release build of its own, kept between runs so that each
# breakage rebuilds only what it touches. A breakage whose text is no longer in its file is
# reported "NOT APPLIED": the code moved, so the list below must follow it.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
scratch=${FACET_MUTATION_DIR:-/tmp/facet-mutations}

# name | file | text | replacement — the text must occur in the file (the first occurrence is
# replaced). At least one per stage: raster, shade, lines, io, geometry.
mutations=(
  "occlusion-visible|src/raster/surface_ids.cpp|return reaches & (nearer > 0.0) &|return false & (nearer > 0.0) &"
  "normals-flipped|src/raster/vertex_stage.cpp|haveNormals ? normalizedOrZero(normalMatrix * mesh.normals[source])|haveNormals ? -normalizedOrZero(normalMatrix * mesh.normals[source])"
  "near-plane-skipped|src/raster/clip.hpp|return beyond(v.z + v.w, 0) |return beyond(1.0f, 0) |"
  "specular-dropped|src/shade/lighting.hpp|term += std::pow(std::max(highlight, 0.0f), m.shininess) * m.specular * light.specular;|(void)highlight;"
  "dash-longer|src/lines/line_raster.cpp|4.0f * unit, 3.0f * unit|5.0f * unit, 3.0f * unit"
  "faint-darker|src/lines/line_raster.cpp|color.a /= 3.0f;|color.a /= 2.0f;"
  "fill-rule-flipped|src/raster/setup.cpp|if (!topLeft) t.c[k] -= 1;|if (topLeft) t.c[k] -= 1;"
  "depth-test-dropped|src/raster/tile_raster.cpp|if (!(z < depth[i])) continue;|if (false) continue;"
  "affine-interpolation|src/raster/interpolation.hpp|glm::vec3 p(l0 * t.invW[0], l1 * t.invW[1], l2 * t.invW[2]);|glm::vec3 p(l0, l1, l2);"
  "phong-not-renormalized|src/shade/fragment.hpp|n = len > 0.0f ? n / len : n;|n = n;"
  "attenuation-ignored|src/shade/lighting.hpp|attenuation = 1.0f / (light.k0 + d * (light.k1 + d * light.k2));|attenuation = 1.0f;"
  "spot-cone-ignored|src/shade/lighting.hpp|if (cosAngle < light.spotCosCutoff) continue;|if (false) continue;"
  "no-silhouettes|src/lines/line_items.cpp|const bool silhouette = (any & TriangleViews::kTowardViewer) &&|const bool silhouette = false &&"
  "line-width-ignored|src/lines/draw_lines.cpp|drawRuns(runs_, true, style.width,|drawRuns(runs_, true, 1.0f,"
  "ply-byte-order|src/io/ply_reader.cpp|(encoding_ == Encoding::bigEndian) == (std::endian::native == std::endian::little)|(encoding_ == Encoding::bigEndian) != (std::endian::native == std::endian::little)"
  "svg-shifted|src/io/svg_writer.cpp|append(out, lines.points[i].y);|append(out, lines.points[i].y + 3.0f);"
  "mesh-normals-flipped|src/geometry/normals.cpp|for (glm::vec3& n : mesh.normals) n = normalizedOrZero(n);|for (glm::vec3& n : mesh.normals) n = -normalizedOrZero(n);"
  "normals-unweighted|src/geometry/normals.cpp|return glm::cross(b - a, c - a);|return glm::normalize(glm::cross(b - a, c - a));"
  # issue 11's fixes, each undone
  "closed-winding-trusted|src/geometry/edges.cpp|edges.insideOut[p] = volume[p] < 0.0;|edges.insideOut[p] = false;"
  "mirroring-node-kept|src/io/import_assimp.cpp|const bool mirrors = m.Determinant() < 0.0f;|const bool mirrors = false;"
  "file-specular-kept|src/io/import_assimp.cpp|if (!(m.shininess > 0.0f)) m.specular|if (false) m.specular"
  "off-index-unchecked|src/io/off_reader.cpp|std::uint64_t(index) >= vertexCount)|false)"
  "inside-out-kept|src/geometry/orientation.cpp|insideOut[p] = sums[p].sign(half) < 0;|insideOut[p] = false;"
  "symlink-replaced|src/io/atomic_file.cpp|const fs::path target = fileWrittenFor(path);|const fs::path target(path);"
)

# The scratch copy: the tracked files as they are in the work tree (mtimes kept, so an
# unchanged file is not rebuilt).
mkdir -p "$scratch"
(cd "$here" && git ls-files -z --cached --others --exclude-standard | tar --null -cf - -T -) |
  tar -xf - -C "$scratch"
if [ ! -f "$scratch/build/CMakeCache.txt" ]; then
  cmake -S "$scratch" -B "$scratch/build" -DCMAKE_BUILD_TYPE=Release >/dev/null || exit 2
fi
echo "building the unbroken copy in $scratch/build …"
cmake --build "$scratch/build" -j"$(nproc)" >"$scratch/build.log" 2>&1 || {
  echo "the unbroken copy does not build: $scratch/build.log"
  exit 2
}

killed=0 survived=0 other=0
for entry in "${mutations[@]}"; do
  IFS='|' read -r name file text replacement <<<"$entry"
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  target="$scratch/$file"
  cp -p "$target" "$target.unbroken"
  TEXT=$text REPLACEMENT=$replacement perl -0pi -e \
    's/\Q$ENV{TEXT}\E/$ENV{REPLACEMENT}/' "$target"
  if cmp -s "$target" "$target.unbroken"; then
    echo "NOT APPLIED  $name ($file no longer has that text)"
    other=$((other + 1))
    mv "$target.unbroken" "$target"
    continue
  fi
  if ! cmake --build "$scratch/build" -j"$(nproc)" >"$scratch/$name.build.log" 2>&1; then
    echo "NO BUILD     $name (see $scratch/$name.build.log)"
    other=$((other + 1))
  elif ctest --test-dir "$scratch/build" -j"$(nproc)" -E '^layers$' >"$scratch/$name.test.log" 2>&1; then
    echo "SURVIVED     $name (every test passed)"
    survived=$((survived + 1))
  else
    red=$(grep -E '^\s+[0-9]+ - ' "$scratch/$name.test.log" | grep -v Skipped | sed -E 's/^\s+[0-9]+ - //; s/  # GetParam.*//; s/ \(.*//' | head -4 | paste -sd, -)
    echo "killed       $name by $red"
    killed=$((killed + 1))
  fi
  mv "$target.unbroken" "$target"
  touch "$target"  # rebuilt unbroken by the next build
done
cmake --build "$scratch/build" -j"$(nproc)" >/dev/null 2>&1
echo "$killed killed, $survived survived, $other not run"
[ "$survived" -eq 0 ] && [ "$other" -eq 0 ]
