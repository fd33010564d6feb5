#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, builds examples/embed against it (CMake
# package, then lockstep.pc), runs both on Example 2 and checks the team cost (8).
# usage: embed_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/lockstep-embed.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
scenario=$src/maps/library/example-2.yaml

cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/lockstep include/lockstep/core/model/problem.hpp include/lockstep/maps/scenario_loader.hpp; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done

cmake -S "$src/examples/embed" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release ${CMAKE_GENERATOR:+-G "$CMAKE_GENERATOR"} >/dev/null
cmake --build "$work/build" >/dev/null
out=$("$work/build/embed" "$scenario")
echo "find_package(lockstep): $out"
[ "$out" = "example-2: satisfied, team cost 8" ] || { echo "expected team cost 8"; exit 1; }

pc=$(find "$prefix" -name lockstep.pc)
export PKG_CONFIG_PATH=$(dirname "$pc")${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}
# shellcheck disable=SC2046  # pkg-config prints several words on purpose
${CXX:-c++} -std=c++20 -O1 "$src/examples/embed/embed.cpp" -o "$work/embed-pc" \
  $(pkg-config --cflags --libs lockstep)
out=$("$work/embed-pc" "$scenario")
echo "pkg-config lockstep: $out"
[ "$out" = "example-2: satisfied, team cost 8" ] || { echo "expected team cost 8"; exit 1; }
