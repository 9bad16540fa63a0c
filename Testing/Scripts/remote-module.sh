#!/usr/bin/env bash
# Builds and runs Testing/RemoteModule inside a source tree laid out like VTK's:
#   WORK/src/CMakeLists.txt, WORK/src/Remote/SOLT -> SOURCE_DIR, build in WORK/build.
#   remote-module.sh SOURCE_DIR WORK_DIR MODE
set -euo pipefail
src=$1 work=$2 mode=$3
rm -rf "$work"
mkdir -p "$work/src/Remote"
cp "$src/Testing/RemoteModule/CMakeLists.txt" "$src/Testing/RemoteModule/RemoteModuleCheck.cxx" "$work/src/"
ln -s "$src" "$work/src/Remote/SOLT"
cmake -S "$work/src" -B "$work/build" -DSOLT_MODE="$mode" -DCMAKE_BUILD_TYPE=Release \
  > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
exe=$(find "$work/build" -name remote-module-check -type f -perm -u+x | head -1)
"$exe"
