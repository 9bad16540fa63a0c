#!/usr/bin/env bash
# SOLT's peer benchmark suite: our pipeline and the peers Debian 12 has (Open3D
# 0.16.1 Poisson, ball pivoting, sample_points_poisson_disk, voxel_down_sample; VTK's
# vtkPoissonDiskSampler, vtkVoxelGrid) on every PLY of ../shared/data, same machine, same
# run; writes report.md, report.json and PNG plots (default into out/benchmark).
#   scripts/benchmark-suite.sh [--build DIR] [driver options]
# Driver options (Testing/Benchmarks/Suite/benchmark_suite.py documents them all):
#   --datasets a,b  --out DIR  --quick  --no-peers  --peers LIST  --ratios 0.25,0.5,2,4
#   --relaxation N  --cap SECONDS  --poisson-depth D  --coverage-samples N  --keep-outputs
# The build: --build DIR, else build/paraview when ParaView's Python is installed, else
# build/vtk (configure one first: cmake --preset paraview|vtk && cmake --build build/<mode>).
# ParaView mode runs the driver with pvpython and loads the plugin by path; VTK mode runs
# /usr/bin/python3 with the build's `solt` package on PYTHONPATH.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/benchmark-common.sh"
solt_benchmark_args "$@"
/usr/bin/python3 -c 'import matplotlib, open3d' 2>/dev/null || {
  echo "benchmark-suite: needs python3-matplotlib and python3-open3d (scripts/install-deps.sh vtk|paraview)" >&2; exit 1; }
solt_benchmark_python "$build" benchmark-suite
exec "$solt_python" "$root/Testing/Benchmarks/Suite/benchmark_suite.py" "${solt_backend_args[@]}" \
  --worker-python "$solt_python" "${args[@]}"
