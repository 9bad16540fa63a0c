#!/usr/bin/env bash
# Configures, builds and runs Testing/RemoteModule (see its CMakeLists.txt).
#   remote-module.sh SOURCE_DIR WORK_DIR MODE
set -euo pipefail
src=$1 work=$2 mode=$3
rm -rf "$work"
cmake -S "$src/Testing/RemoteModule" -B "$work" -DSOLT_SOURCE_DIR="$src" -DSOLT_MODE="$mode" \
  -DCMAKE_BUILD_TYPE=Release > "$work.configure.log" 2>&1 || { cat "$work.configure.log"; exit 1; }
cmake --build "$work" > "$work.build.log" 2>&1 || { cat "$work.build.log"; exit 1; }
exe=$(find "$work" -name remote-module-check -type f -perm -u+x | head -1)
"$exe"
