#!/usr/bin/env bash
# Installs the Debian packages facet builds, runs and tests with (Debian 12 "bookworm").
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libglm-dev libassimp-dev libcli11-dev nlohmann-json3-dev libtbb-dev
  # PNG: ISA-L's igzip at the fast levels (the default); at the others libdeflate for whole
  # images and zlib for those streamed in bands (libspng decodes)
  libisal-dev libdeflate-dev zlib1g-dev libspng-dev
  # texture images: PNG by libspng, JPEG by libjpeg-turbo
  libturbojpeg0-dev
  libfreetype-dev fonts-dejavu-core libhwy-dev
  # exact shadows: Intel Embree 3
  libembree-dev
  # the Python module (for Debian's /usr/bin/python3) and its tests; OpenEXR for depth/normals
  python3-dev pybind11-dev python3-numpy python3-pytest libopenexr-dev
  # turntables as animated GIFs and WebPs; jobs spread over a Dask cluster (and its tests'
  # LocalCluster)
  libgif-dev libwebp-dev python3-distributed
  # the tests read GIFs back with Pillow
  python3-pil
  # tests: GoogleTest, Mesa's llvmpipe through EGL (the OpenGL reference), GLU, test models,
  # an XML parser and librsvg's rsvg-convert to read back and rasterize the SVG drawings
  libgtest-dev libegl-dev libgl-dev libglu1-mesa-dev libegl-mesa0 libgl1-mesa-dri assimp-testmodels
  libpugixml-dev librsvg2-bin
  # the fuzz harnesses (scripts/fuzz.sh): clang with libFuzzer and its sanitizers
  clang libclang-rt-14-dev
)
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update
$sudo apt-get install -y --no-install-recommends "${packages[@]}"
