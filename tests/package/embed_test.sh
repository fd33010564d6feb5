#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, builds examples/embed against it (CMake
# package, then lockstep.pc), runs both on Example 2 and checks the team cost (8); runs the
# installed scenario library through lockstep_add_scenario_tests and the installed lockstep;
# makes the Debian package (cpack -G DEB) and checks what it holds.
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
  -DEMBED_SCENARIOS="$prefix/share/lockstep/maps/library" -DCMAKE_BUILD_TYPE=Release ${CMAKE_GENERATOR:+-G "$CMAKE_GENERATOR"} >/dev/null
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

# One CTest test per installed library scenario with an expect: block, run by bin/lockstep.
(cd "$work/build" && ctest --output-on-failure) >"$work/ctest.log" 2>&1 ||
  { cat "$work/ctest.log"; exit 1; }
grep -q "scenario/example-2.yaml .* Passed" "$work/ctest.log" || { cat "$work/ctest.log"; exit 1; }
expected=$(grep -l '^expect:' "$src"/maps/library/*.yaml | wc -l)
grep -q "100% tests passed, 0 tests failed out of $expected\$" "$work/ctest.log" ||
  { cat "$work/ctest.log"; exit 1; }
echo "lockstep_add_scenario_tests: $expected library scenarios passed"

# The Debian package: the command, the libraries, the headers, the CMake and pkg-config files,
# and the -dev packages it depends on.
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/deb" >/dev/null
deb=$(ls "$work"/deb/lockstep_*.deb)
[[ $(dpkg-deb -f "$deb" Depends) == *libyaml-cpp-dev* ]] || { echo "no Depends in $deb"; exit 1; }
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/lockstep ./usr/include/lockstep/core/model/problem.hpp \
         ./usr/lib/cmake/lockstep/lockstepConfig.cmake ./usr/lib/pkgconfig/lockstep.pc; do
  grep -q " $f\$" <<<"$contents" || { echo "$deb lacks $f"; exit 1; }
done
echo "cpack -G DEB: $(basename "$deb")"
