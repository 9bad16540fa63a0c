#!/usr/bin/env bash
# SOLT Surface and the blue-noise resampler over MPI ranks against one process
# (docs/design/distributed.md, "Speed-up"): the cloud split over 1 and 2 ranks (more with
# --ranks), medians of --repeat runs of the slowest rank's wall-clock seconds.
#   scripts/benchmark-distributed.sh [--ranks 1,2] [--repeat 3] [--target N] [--build DIR] [FILE.ply]
# Defaults: the 437k dragon, target 200,000. One rank runs with as many threads as there
# are cores, and with one thread (the same work per core as a rank of a 2-rank run);
# N ranks run with cores / N threads each. Needs a configured VTK-mode build with MPI
# (build/vtk) and ../shared/data (or $SOLT_SHARED_DATA).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/benchmark-common.sh
ranks=1,2
repeat=3
target=200000
file=""
build=""
while [ $# -gt 0 ]; do
  case "$1" in
    --ranks) ranks=$2; shift ;;
    --repeat) repeat=$2; shift ;;
    --target) target=$2; shift ;;
    --build) build=$2; shift ;;
    *) file=$1 ;;
  esac
  shift
done
data=${SOLT_SHARED_DATA:-$PWD/../shared/data}
[ -n "$file" ] || file=$data/meshes/dragon_437k.ply
[ -f "$file" ] || { echo "benchmark-distributed: no such file: $file" >&2; exit 1; }
[ -n "$build" ] || build=$(solt_benchmark_build)
cmake --build "$build" --target SOLTBlueNoiseMPITest > /dev/null
bench=$(find "$build" -name SOLTBlueNoiseMPITest -type f -perm -u+x | head -1)
[ -n "$bench" ] || { echo "no SOLTBlueNoiseMPITest in $build (VTK without MPI?)" >&2; exit 1; }
cores=$(nproc)
echo "== SOLT Surface + resampler over MPI ranks ($(basename "$file") -> $target points), $cores cores, medians of $repeat"
runs=()
for n in ${ranks//,/ }; do
  if [ "$n" -eq 1 ]; then
    runs+=("1:$cores" "1:1")
  else
    runs+=("$n:$(( cores / n > 0 ? cores / n : 1 ))")
  fi
done
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for run in "${runs[@]}"; do
  n=${run%%:*}
  t=${run##*:}
  for _ in $(seq "$repeat"); do
    VTK_SMP_BACKEND_IN_USE=${VTK_SMP_BACKEND_IN_USE:-STDThread} mpirun --allow-run-as-root --bind-to none \
      --oversubscribe -np "$n" "$bench" "$file" "$target" "$t" 2> /dev/null |
      sed -n "s/^figures /threads=$t /p" >> "$out"
  done
done
/usr/bin/python3 - "$out" <<'PY'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    f = dict(kv.split("=") for kv in line.split())
    rows.setdefault((int(f["ranks"]), int(f["threads"])), []).append(f)
def med(rs, key):
    return statistics.median(float(r[key]) for r in rs)
base = {key: med(rows[(1, 1)], key) for key in ("solt_s", "resample_s")} if (1, 1) in rows else None
print("| ranks x threads | SOLT s | resample s | SOLT speed-up (1x1) | resample speed-up (1x1) "
      "| partition s | halo s | halo points / owned | peak MB per rank | same points as 1 rank | uniformity (1 rank) |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for (n, t), rs in sorted(rows.items(), key=lambda kv: (kv[0][0], -kv[0][1])):
    s, r = med(rs, "solt_s"), med(rs, "resample_s")
    owned = med(rs, "owned")
    share = med(rs, "halo_points") / owned if owned else 0.0
    up = lambda k, v: "%.2fx" % (base[k] / v) if base and v else "-"
    print("| %d x %d | %.2f | %.2f | %s | %s | %.2f | %.2f | %.2f | %.0f | %d of %d | %s%% (%s%%) |" % (
        n, t, s, r, up("solt_s", s), up("resample_s", r), med(rs, "partition_s"),
        med(rs, "halo_s"), share, med(rs, "peak_mb"), int(med(rs, "identical")),
        int(med(rs, "points")), rs[0]["uniformity"], rs[0]["uniformity_one"]))
PY
