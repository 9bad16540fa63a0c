#!/usr/bin/env bash
# Benchmark of the SOLT stage against Open3D's Poisson reconstruction, same machine, same
# run. Needs a configured build (preset vtk or paraview; default: the build
# of the installed mode) and ../shared/data (or $SOLT_SHARED_DATA).
#   scripts/benchmark-solt.sh [--no-peer] [FILE.ply ...]
# Prints the SOLT table (1 and 2 threads, per stage, peak bytes per point), the Open3D
# figures (normal estimation + orientation + Poisson depth 9, capped at $SOLT_PEER_CAP
# seconds, default 600), and the ratio Open3D / SOLT(2 threads) per file.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/benchmark-common.sh
peer=1
files=()
for a in "$@"; do
  case "$a" in --no-peer) peer=0 ;; *) files+=("$a") ;; esac
done
data=${SOLT_SHARED_DATA:-$PWD/../shared/data}
[ ${#files[@]} -gt 0 ] || files=("$data/meshes/dragon_437k.ply" "$data/clouds/table_scene_lms400.ply")
build=$(solt_benchmark_build)
cmake --build "$build" --target BenchmarkSOLTSurface > /dev/null
bench=$(find "$build" -name BenchmarkSOLTSurface -type f -perm -u+x | head -1)
echo "== SOLT ($build), $(nproc) cores"
out=$(mktemp)
"$bench" --threads 1,2 --repeat 3 "${files[@]}" | tee "$out"
if [ "$peer" = 1 ]; then
  solt_ensure_open3d
  cap=${SOLT_PEER_CAP:-600}
  echo "== Open3D $(/usr/bin/python3 -c 'import open3d; print(open3d.__version__)' 2>/dev/null): estimate_normals(knn 16) + orient_normals_consistent_tangent_plane(16) + Poisson depth 9, cap ${cap}s"
  for f in "${files[@]}"; do
    name=$(basename "$f")
    if line=$(timeout "$cap" /usr/bin/python3 Testing/Benchmarks/open3d_poisson.py "$f" 2>/dev/null | grep '^open3d_poisson'); then
      echo "$line"
      o3d=$(echo "$line" | awk '{print $7}')
      solt=$(awk -v n="$name" '$1 == n && $4 == 2 {print $5}' "$out")
      [ -n "$solt" ] && awk -v a="$o3d" -v b="$solt" -v n="$name" \
        'BEGIN {printf "ratio %s: Open3D %.2f s / SOLT(2 threads) %.3f s = %.1fx\n", n, a, b, a / b}'
    else
      echo "open3d_poisson $name: exceeded the ${cap}s cap or failed"
    fi
  done
fi
rm -f "$out"
