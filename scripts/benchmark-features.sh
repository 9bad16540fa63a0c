#!/usr/bin/env bash
# The mode ratios: feature-aware / plain blue noise, plane pairs / triangle normals
# detection, the metrics' volume step / a SOLT of the result cloud (docs/benchmarks.md,
# "Mode ratios"). Needs a configured build (default: the build of the installed mode) and
# ../shared/data (or $SOLT_SHARED_DATA).
#   scripts/benchmark-features.sh [--cpu] [--target N] [FILE.ply]
# Defaults: the 437k dragon, target 200,000, 1 and 2 threads, medians of 3, wall-clock
# seconds (--cpu: the process's CPU seconds).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/benchmark-common.sh
args=()
file=""
while [ $# -gt 0 ]; do
  case "$1" in
    --cpu) args+=(--cpu) ;;
    --target) args+=(--target "$2"); shift ;;
    *) file=$1 ;;
  esac
  shift
done
data=${SOLT_SHARED_DATA:-$PWD/../shared/data}
[ -n "$file" ] || file=$data/meshes/dragon_437k.ply
[[ " ${args[*]-} " == *" --target "* ]] || args+=(--target 200000)
build=$(solt_benchmark_build)
cmake --build "$build" --target BenchmarkFeatures > /dev/null
bench=$(find "$build" -name BenchmarkFeatures -type f -perm -u+x | head -1)
echo "== feature modes and the volume step ($build), $(nproc) cores"
VTK_SMP_BACKEND_IN_USE=${VTK_SMP_BACKEND_IN_USE:-STDThread} \
  "$bench" --threads 1,2 --repeat 3 "${args[@]}" "$file"
