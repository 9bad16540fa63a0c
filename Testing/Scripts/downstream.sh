#!/usr/bin/env bash
# Downstream test: `cmake --install` SOLT into a prefix, move the prefix elsewhere (the
# tree must be relocatable), then configure, build and run Examples/Cxx against it with
# find_package(SOLT).
#   downstream.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
cmake --install "$build" --prefix "$work/first-prefix" > "$work/install.log"
mv "$work/first-prefix" "$work/prefix"
config=$(find "$work/prefix" -name SOLTConfig.cmake | head -1)
[ -n "$config" ] || { echo "no SOLTConfig.cmake installed"; exit 1; }
if grep -rq "$build\|first-prefix" "$work/prefix/$(dirname "${config#$work/prefix/}")"; then
  echo "installed CMake files refer to the build tree or the original prefix:"
  grep -rl "$build\|first-prefix" "$work/prefix"; exit 1
fi
cmake -S "$src/Examples/Cxx" -B "$work/example" -DSOLT_DIR="$(dirname "$config")" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/example" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
# The library must be found through the installed tree's RPATH, not the build tree.
"$work/example/solt-pipeline" "$src/Testing/Data/fandisk.ply" "$work" 3000 --no-picture
test -s "$work/fandisk-solt.vtp"
test -s "$work/fandisk-resampled.vtp"
if command -v ldd > /dev/null; then
  lib=$(ldd "$work/example/solt-pipeline" | grep SOLTFilters | awk '{print $3}')
  echo "solt-pipeline links $lib"
  case "$lib" in "$work/prefix"/*) ;; *) echo "expected the installed library"; exit 1 ;; esac
fi
echo "downstream find_package(SOLT) build OK"
