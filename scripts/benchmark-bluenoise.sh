#!/usr/bin/env bash
# Benchmark of blue-noise resampling against Open3D's sample_points_poisson_disk, same
# machine, same run. Needs a configured build (preset vtk or paraview; default:
# the build of the installed mode) and ../shared/data (or $SOLT_SHARED_DATA).
#   scripts/benchmark-bluenoise.sh [--no-peer] [MESH.ply]
# SOLT: the SOLT of the mesh's vertices, then vtkBlueNoiseResampler to 200k and 1M points,
# relaxation 0 and 5, 1 and 2 threads (Testing/Benchmarks/BenchmarkBlueNoise, seconds per
# stage). Open3D: sample_points_poisson_disk on the mesh itself (it needs one), same
# counts, capped at $SOLT_PEER_CAP seconds (default 900). Prints the ratio Open3D / SOLT
# (2 threads, no relaxation; the SOLT stage excluded, as Open3D is given the mesh).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/benchmark-common.sh
peer=1
file=""
for a in "$@"; do
  case "$a" in --no-peer) peer=0 ;; *) file=$a ;; esac
done
data=${SOLT_SHARED_DATA:-$PWD/../shared/data}
[ -n "$file" ] || file="$data/meshes/dragon_437k.ply"
targets=${SOLT_TARGETS:-200000,1000000}
build=$(solt_benchmark_build)
cmake -B "$build" -DSOLT_BUILD_BENCHMARKS=ON > /dev/null
cmake --build "$build" --target BenchmarkBlueNoise > /dev/null
bench=$(find "$build" -name BenchmarkBlueNoise -type f -perm -u+x | head -1)
echo "== SOLT blue noise ($build), $(nproc) cores"
out=$(mktemp)
VTK_SMP_BACKEND_IN_USE=STDThread "$bench" --threads 1,2 --targets "$targets" --relax 0,5 "$file" | tee "$out"
# Farthest-point sampling of the same surface, 2 threads (the selection is sequential).
VTK_SMP_BACKEND_IN_USE=STDThread "$bench" --threads 2 --targets "$targets" --relax 0 --modes farthest "$file" | tail -n +3
if [ "$peer" = 1 ]; then
  solt_ensure_open3d
  cap=${SOLT_PEER_CAP:-900}
  echo "== Open3D $(/usr/bin/python3 -c 'import open3d; print(open3d.__version__)' 2>/dev/null) sample_points_poisson_disk on the mesh, cap ${cap}s"
  for n in ${targets//,/ }; do
    if line=$(timeout "$cap" /usr/bin/python3 Testing/Benchmarks/open3d_poisson_disk.py "$file" "$n" 2>/dev/null | grep '^open3d_poisson_disk'); then
      echo "$line"
      o3d=$(echo "$line" | awk '{print $4}')
      # SOLT row: threads 2, this target, relaxation 0; column 4 = total seconds.
      solt=$(awk -v n="$n" '$1 == 2 && $2 == n && $3 == 0 && $NF == "count" {print $4}' "$out")
      [ -n "$solt" ] && awk -v a="$o3d" -v b="$solt" -v n="$n" \
        'BEGIN {printf "ratio %d points: Open3D %.2f s / SOLT(2 threads) %.3f s = %.1fx\n", n, a, b, a / b}'
    else
      echo "open3d_poisson_disk $n: exceeded the ${cap}s cap or failed"
    fi
  done
fi
rm -f "$out"
