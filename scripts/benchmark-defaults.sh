#!/usr/bin/env bash
# Quality by default and speed at scale, with the Open3D peers in the same run: writes the
# table of docs/performance.md (Testing/Benchmarks/defaults_benchmark.py says what each
# row measures). Needs a configured build (default: the build of the installed mode) and
# ../shared/data (or $SOLT_SHARED_DATA); takes about 7 minutes on 2 idle cores.
#   scripts/benchmark-defaults.sh [--docs docs/performance.md] [--repeat N] [--quick]
#                                 [--no-peers] [--cap SECONDS] [--json FILE]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/benchmark-common.sh
build=$(solt_benchmark_build)
cmake --build "$build" --target solt-resample BenchmarkSOLTSurface BenchmarkFeatures > /dev/null
tools=$(mktemp -d)
trap 'rm -rf "$tools"' EXIT
for t in solt-resample BenchmarkSOLTSurface BenchmarkFeatures; do
  ln -s "$(find "$build" -path "*/Testing/Temporary" -prune -o -name "$t" -type f -perm -u+x -print | head -1)" "$tools/$t"
done
[[ " $* " == *" --no-peers "* ]] || solt_ensure_open3d
echo "== defaults and scale ($build), $(nproc) cores"
VTK_SMP_BACKEND_IN_USE=${VTK_SMP_BACKEND_IN_USE:-STDThread} /usr/bin/python3 \
  Testing/Benchmarks/defaults_benchmark.py --tools "$tools" \
  --data "${SOLT_SHARED_DATA:-$PWD/../shared/data}" "$@"
