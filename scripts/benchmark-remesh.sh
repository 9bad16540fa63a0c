#!/usr/bin/env bash
# SOLT Remesh against its Open3D 0.16 peers on the same points in the same run: each mesh
# resampled to --points blue-noise points (10 relaxation iterations) by BenchmarkRemesh,
# remeshed by vtkSOLTRemesher, by Open3D ball pivoting (radii 1.5 and 3 mean spacings)
# and by Open3D Poisson (depths 8 and 9, 1% density trim), all from the points' Normals;
# every mesh measured by the same program (genus, boundary loops, components,
# non-manifold edges / vertices, unused points, two-sided Hausdorff in output spacings,
# minimum angles, time, speed ratio). Writes report.json and report.md (default into
# out/benchmark-remesh).
#   scripts/benchmark-remesh.sh [--build DIR] [driver options]
# Driver options (Testing/Benchmarks/Remesh/remesh_benchmark.py documents them all):
#   --datasets eight,fertility,fandisk,bunny,dragon_100k (the default)  --points 20000
#   --depths 8,9  --out DIR  --report-only  --docs docs/remesh.md (rewrites the page's
#   generated section from the report)
# The build: --build DIR, else the build of the installed mode (scripts/benchmark-common.sh).
# The data: $SOLT_SHARED_DATA, else the build's SOLT_SHARED_DATA_DIR, else ../shared/data.
set -euo pipefail
export SOLT_REMESH_COMMAND="bash scripts/benchmark-remesh.sh${*:+ $*}" # the report's command line
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source scripts/benchmark-common.sh
solt_benchmark_args "$@"
[ -f "$build/CMakeCache.txt" ] || { echo "benchmark-remesh: no configured build in $build" >&2; exit 1; }
data=$(sed -n "s/^SOLT_SHARED_DATA_DIR:[A-Z]*=//p" "$build/CMakeCache.txt")
export SOLT_SHARED_DATA=${SOLT_SHARED_DATA:-${data:-$root/../shared/data}}
cmake --build "$build" --target BenchmarkRemesh > /dev/null
bench=$build/Testing/Benchmarks/BenchmarkRemesh
[ -x "$bench" ] || { echo "benchmark-remesh: $bench not built" >&2; exit 1; }
solt_ensure_open3d
exec /usr/bin/python3 Testing/Benchmarks/Remesh/remesh_benchmark.py --bench "$bench" \
  --data "$SOLT_SHARED_DATA/meshes" "${args[@]}"
