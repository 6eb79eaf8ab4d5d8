#!/usr/bin/env bash
# Builds Debian's own TBB (the source package of the libtbb-dev facet builds against) with
# ThreadSanitizer, into DIR (default build-tsan/tbb), for the TSan build of the tests:
#
#   bash scripts/tsan-tbb.sh [DIR]
#   cmake -S . -B build-tsan -DFACET_TSAN=ON -DTBB_DIR=DIR/lib/cmake/TBB
#
# TSan sees only instrumented code: against the TBB Debian ships it takes every handoff between
# TBB's workers (a task's writes, read by the thread that waits for it) for a race. Run as root
# the first time: it lets apt fetch Debian's source packages (a deb-src entry) and installs
# dpkg-dev to unpack them. About a minute on 2 cores.
set -euo pipefail
prefix=$(realpath -m "${1:-build-tsan/tbb}")
if [ -f "$prefix/lib/cmake/TBB/TBBConfig.cmake" ]; then
  exit 0
fi
if ! apt-get source --print-uris onetbb >/dev/null 2>&1; then
  cat >/etc/apt/sources.list.d/facet-deb-src.sources <<'SOURCES'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb-src
URIs: http://deb.debian.org/debian-security
Suites: bookworm-security
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
  apt-get update -qq
fi
command -v dpkg-source >/dev/null || apt-get install -y -qq dpkg-dev

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source -qq onetbb >/dev/null)
source_dir=$(find "$work" -maxdepth 1 -type d -name 'onetbb-*' | head -n 1)
log="$work/build.log"
{
  cmake -S "$source_dir" -B "$work/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_SANITIZE=thread \
    -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBBMALLOC_BUILD=OFF -DTBB_STRICT=OFF \
    -DCMAKE_INSTALL_PREFIX="$prefix" &&
    cmake --build "$work/build" -j"$(nproc)" &&
    cmake --install "$work/build"
} >"$log" 2>&1 || {
  cat "$log"
  exit 1
}
echo "TBB with ThreadSanitizer in $prefix"
