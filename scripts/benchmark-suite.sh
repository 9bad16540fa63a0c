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
build=""
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
if [ -z "$build" ]; then
  if dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q 'install ok installed'; then
    build=$root/build/paraview
  else
    build=$root/build/vtk
  fi
fi
build=$(cd "$build" 2>/dev/null && pwd || echo "$build")
cache=$build/CMakeCache.txt
[ -f "$cache" ] || { echo "benchmark-suite: no configured build in $build (cmake --preset paraview|vtk)" >&2; exit 1; }
# The mode the build resolved to: SOLT_MODE holds what was asked for, possibly "auto".
cached() { sed -n "s/^$1:[A-Z]*=//p" "$cache"; }
mode=$(cached SOLT_RESOLVED_MODE)
[ -n "$mode" ] || mode=$(cached SOLT_MODE)
if [ "$mode" != ParaView ] && [ "$mode" != VTK ]; then
  # Configured with auto before SOLT_RESOLVED_MODE was cached: auto picks ParaView when
  # its find_package(ParaView) found it.
  case "$(cached ParaView_DIR)" in
    "" | *NOTFOUND) mode=VTK ;;
    *) mode=ParaView ;;
  esac
fi
driver=$root/Testing/Benchmarks/Suite/benchmark_suite.py
/usr/bin/python3 -c 'import matplotlib, open3d' 2>/dev/null || {
  echo "benchmark-suite: needs python3-matplotlib and python3-open3d (scripts/install-deps.sh $( [ "$mode" = ParaView ] && echo paraview || echo vtk ))" >&2; exit 1; }
if [ "$mode" = "ParaView" ]; then
  plugin=$(find "$build/lib" -name SOLTPlugin.so -print -quit 2>/dev/null || true)
  [ -n "$plugin" ] || { echo "benchmark-suite: SOLTPlugin.so not built in $build" >&2; exit 1; }
  pvpython=$(command -v pvpython) || { echo "benchmark-suite: pvpython not found (python3-paraview)" >&2; exit 1; }
  export VTK_SMP_BACKEND_IN_USE=${VTK_SMP_BACKEND_IN_USE:-STDThread}
  exec "$pvpython" "$driver" --backend paraview --plugin "$plugin" --worker-python "$pvpython" "${args[@]}"
else
  site=$(find "$build/lib" -maxdepth 3 -type d -name site-packages -print -quit 2>/dev/null || true)
  [ -n "$site" ] && [ -d "$site/solt" ] || { echo "benchmark-suite: the solt package is not built in $build" >&2; exit 1; }
  export PYTHONPATH=$site${PYTHONPATH:+:$PYTHONPATH}
  export VTK_SMP_BACKEND_IN_USE=${VTK_SMP_BACKEND_IN_USE:-STDThread}
  exec /usr/bin/python3 "$driver" --backend vtk --worker-python /usr/bin/python3 "${args[@]}"
fi
