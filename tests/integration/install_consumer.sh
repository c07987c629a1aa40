#!/usr/bin/env bash
# The installed package: `cmake --install` into a temporary prefix, then a consumer project that
# find_package(rhap)s it, includes every installed header (they need only the exported
# dependencies) and computes a field (tests/cmake_export).
set -uo pipefail
rhap=$1
src=$2
build=$(cd "$(dirname "$rhap")/.." && pwd)
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0
source "$(dirname "$0")/lib.bash"

cmake --install "$build" --prefix "$dir/prefix" >"$dir/install.log" 2>&1
check '[ $? -eq 0 ] && ls "$dir"/prefix/lib*/cmake/rhap/rhapConfig.cmake >/dev/null 2>&1' "cmake --install writes the package"
check '[ -f "$dir/prefix/share/rhap/scenarios/half_wall.yaml" ] && [ -f "$dir/prefix/share/rhap/scenes/ihm_hall.yaml" ]' \
  "the scenarios and their scenes are installed"
check '[ ! -e "$dir/prefix/include/rhap/io/yaml_util.h" ] && [ -f "$dir/prefix/include/rhap/pipeline/rgbd_front_end.h" ]' \
  "internal headers stay out of the package"
cmake -S "$src/tests/cmake_export" -B "$dir/consumer" -DCMAKE_PREFIX_PATH="$dir/prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$dir/configure.log" 2>&1 &&
  cmake --build "$dir/consumer" -j 2 >"$dir/build.log" 2>&1
rc=$?
check '[ $rc -eq 0 ]' "a consumer including every installed header builds against rhap::rhap"
[ $rc -eq 0 ] || tail -20 "$dir/build.log"
check '"$dir/consumer/rhap_consumer"' "the consumer runs"
exit $fail
