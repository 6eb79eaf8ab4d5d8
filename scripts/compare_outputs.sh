#!/usr/bin/env bash
# Renders a fixed set of scenes with two builds of facet and compares the files byte for byte
# (PNGs, when their bytes differ, by their decoded pixels): the check that a change meant to
# move code (not to change images) moved nothing. The scenes
# are not the test suite's: other models, views, modes and flags, PNG and SVG.
#
#   bash scripts/compare_outputs.sh OLD_FACET NEW_FACET [WORK_DIR]
#
# Prints one line per scene (same / same pixels / DIFFERENT / both refused alike) and exits 1 if
# any differ.
# By hand, not in CI: the old build is whatever you compare against (e.g. the commit before).
set -uo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 OLD_FACET NEW_FACET [WORK_DIR]" >&2
  exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
work=${3:-$(mktemp -d)}
mkdir -p "$work/old" "$work/new"
here=$(cd "$(dirname "$0")/.." && pwd)
models=/usr/share/assimp/models
bunny=$here/data/bunny.ply

# name | model | flags (the output's extension is taken from the name)
scenes=(
  "bunny_flat_brass.png|$bunny|--mode flat --material brass --azimuth 200 --elevation -20 --size 333x251"
  "bunny_flat_centroid.png|$bunny|--mode flat --flat-at centroid --light 0,1,4,1 --attenuation 1,0.2,0.05"
  "bunny_gouraud_spot.png|$bunny|--light 0,0.3,3,1 --spot 0,0,-1,20,8 --material chrome --size 640x360"
  "bunny_phong_local.png|$bunny|--mode phong --local-viewer --specular phong --material pearl --azimuth 75"
  "bunny_phong_two_sided.png|$bunny|--mode phong --two-sided --cull --eye 0,4,0.5 --target 0,4.5,-3"
  "bunny_gouraud_ortho.png|$bunny|--ortho --azimuth -40 --elevation 35 --background 1,1,1,0"
  "bunny_near_cut.png|$bunny|--mode gouraud --eye 0,5,12 --target 0,4.5,0 --near 11"
  "bunny_far_cut.png|$bunny|--mode phong --far 27 --azimuth 10"
  "bunny_wire.png|$bunny|--mode wireframe --line-width 0.6 --line-color 0.1,0.2,0.9"
  "bunny_hidden_dashed.png|$bunny|--mode hidden-line --hidden dashed --azimuth 130 --elevation 10"
  "bunny_outline_faint.png|$bunny|--mode outline --hidden faint --line-width 2.5 --size 500x700"
  "bunny_phong_edges.png|$bunny|--mode phong --edges feature --crease-angle 50 --material jade"
  "bunny_gouraud_all_edges.png|$bunny|--edges all --hidden dashed --ortho --azimuth 90"
  "bunny_outline.svg|$bunny|--mode outline --hidden dashed --azimuth 250 --elevation 40"
  "bunny_hidden.svg|$bunny|--mode hidden-line --size 1200x900"
  "spider_gouraud.png|$models/OBJ/spider.obj|--azimuth 35 --elevation 25 --light 3,4,5,0 --light 0,-5,0,1 --light-diffuse 0.3,0.3,0.9"
  "spider_outline_isect.png|$models/OBJ/spider.obj|--mode outline --intersections --azimuth 60"
  "spider_hidden.svg|$models/OBJ/spider.obj|--mode hidden-line --intersections --hidden faint"
  "wuson_stl_flat.png|$models/STL/Wuson.stl|--mode flat --material ruby --ambient 0.4,0.1,0.1"
  "wuson_ply_phong.png|$models/PLY/Wuson.ply|--mode phong --smooth-angle 40 --material gold"
  "wuson_off_hidden.png|$models/OFF/Wuson.off|--mode hidden-line --azimuth 180"
  "engine_phong.png|$models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb|--mode phong --azimuth 30 --elevation 20 --size 960x540"
  "engine_outline.svg|$models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb|--mode outline --azimuth 120"
  "engine_hidden_cull.png|$models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb|--mode hidden-line --cull --elevation 60"
  "fbx_mirror_gouraud.png|$models/FBX/cubes_with_mirroring_and_pivot.fbx|--azimuth 20 --elevation 30 --two-sided"
  "3ds_flat.png|$models/3DS/fels.3ds|--mode flat --elevation 45"
  "stars_threads.png|$bunny|--threads 1 --mode phong --size 257x129 --fov 60"
  "bunny_shadow_flat.png|$bunny|--floor --shadows --mode flat --light 1,3,2,0 --size 640x480"
  "bunny_shadow_gouraud.png|$bunny|--floor --shadows map --light -2,4,1,0 --light 3,2,2,1 --azimuth 40"
  "bunny_shadow_phong_soft.png|$bunny|--floor --shadows --mode phong --shadow-softness 2.5 --light 6,14,8,1 --material gold"
  "bunny_shadow_spot.png|$bunny|--floor --shadows --mode phong --light 0,14,8,1 --spot 0,-1,-0.6,35,4 --two-sided"
  "bunny_shadow_exact.png|$bunny|--floor --shadows exact --mode phong --light 1,3,2,0 --light -6,12,6,1"
  "spider_shadow_gouraud.png|$models/OBJ/spider.obj|--floor --shadows --shadow-size 1500 --elevation 30 --light 2,5,1,0"
  "engine_shadow_phong.png|$models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb|--floor --shadows --mode phong --azimuth 30 --elevation 25 --size 960x540"
  "glass_lines_dashed.png|$here/data/cube_in_glass.obj|--mode phong --edges feature --hidden dashed --line-width 1.5 --elevation 20"
  "glass_all_edges_gl_alpha.png|$here/data/cube_in_glass.obj|--mode gouraud --edges all --alpha-mode gl --background 0,0,0,0 --azimuth 60"
  "house_windows_flat.png|$models/OBJ/regr01.obj|--mode flat --up 0,0,1 --azimuth 200 --elevation 15 --edges feature"
)

# PNGs compare by their pixels (encoders may filter and compress them differently).
g++ -O2 -o "$work/png_same_pixels" "$here/scripts/png_same_pixels.cpp" $(pkg-config --cflags --libs spng) || exit 2

differ=0
for scene in "${scenes[@]}"; do
  IFS='|' read -r name model flags <<<"$scene"
  # shellcheck disable=SC2086
  "$old" render "$model" -o "$work/old/$name" $flags -q 2>"$work/old/$name.err"
  old_rc=$?
  # shellcheck disable=SC2086
  "$new" render "$model" -o "$work/new/$name" $flags -q 2>"$work/new/$name.err"
  new_rc=$?
  if [ $old_rc -ne 0 ] || [ $new_rc -ne 0 ]; then
    if [ $old_rc -eq $new_rc ] && cmp -s "$work/old/$name.err" "$work/new/$name.err"; then
      echo "refused alike  $name (exit $old_rc)"
    else
      echo "DIFFERENT      $name (exit $old_rc vs $new_rc)"
      differ=1
    fi
  elif cmp -s "$work/old/$name" "$work/new/$name"; then
    echo "same           $name"
  elif [[ $name == *.png ]]; then
    if how=$("$work/png_same_pixels" "$work/old/$name" "$work/new/$name"); then
      echo "same pixels    $name"
    else
      echo "DIFFERENT      $name: $how"
      differ=1
    fi
  else
    echo "DIFFERENT      $name"
    differ=1
  fi
done
echo "outputs in $work"
exit $differ
