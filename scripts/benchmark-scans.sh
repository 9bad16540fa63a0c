#!/usr/bin/env bash
# SOLT on scan-like clouds: the stress kinds of Testing/Scans/stress_clouds.py (outliers,
# ghosts, noise, a 20x density ramp) made from ground-truth meshes, resampled to 20k points
# by solt-resample (defaults; `--outliers off` when the CLI has it), by
# vtkStatisticalOutlierRemoval + solt-resample and by Open3D (outlier removal + normals +
# orientation + Poisson + Poisson-disk sampling, capped), measured against the clean mesh;
# then the share of SOLT area a triangle guard would reject on the real scans. Writes
# report.json and report.md (default into out/benchmark-scans).
#   scripts/benchmark-scans.sh [--build DIR] [driver options]
# Driver options (Testing/Benchmarks/Scans/scans_benchmark.py documents them all):
#   --full (bunny, fandisk, dragon_100k; default bunny)  --datasets a,b  --kinds a,b
#   --target N  --cap SECONDS  --no-peers  --no-real-scans  --out DIR  --keep-outputs
#   --report-only  --docs docs/scans-benchmark.md (the docs page, generated from the report)
# The build: --build DIR, else the build of the installed mode (scripts/benchmark-common.sh).
# The data: $SOLT_SHARED_DATA, else the build's SOLT_SHARED_DATA_DIR, else ../shared/data.
set -euo pipefail
export SOLT_SCANS_COMMAND="bash scripts/benchmark-scans.sh${*:+ $*}" # the report's command line
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
source scripts/benchmark-common.sh
solt_benchmark_args "$@"
solt_benchmark_python "$build" benchmark-scans
# The data: $SOLT_SHARED_DATA, else the build's SOLT_SHARED_DATA_DIR, else ../shared/data.
data=$(sed -n "s/^SOLT_SHARED_DATA_DIR:[A-Z]*=//p" "$build/CMakeCache.txt")
export SOLT_SHARED_DATA=${SOLT_SHARED_DATA:-${data:-$root/../shared/data}}
cmake --build "$build" --target solt-resample > /dev/null
cli=$build/Examples/Cxx/solt-resample
[ -x "$cli" ] || { echo "benchmark-scans: $cli not built" >&2; exit 1; }
solt_ensure_open3d
exec "$solt_python" Testing/Benchmarks/Scans/scans_benchmark.py "${solt_backend_args[@]}" \
  --cli "$cli" "${args[@]}"
