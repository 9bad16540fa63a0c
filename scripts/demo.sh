#!/usr/bin/env bash
# README command (1): set up on a fresh Debian 12 machine and run SOLT's command-line tool
# on the bundled data, writing results and pictures to ./out/ (printed at the end).
#   scripts/demo.sh          # VTK mode, or ParaView mode when ParaView is already installed
#   scripts/demo.sh vtk|paraview
# Steps: install the mode's packages, build (preset <mode>'s settings in build/<mode>-demo,
# tests not built), install SOLT into build/<mode>-install, and run the installed
# `solt-resample` on Testing/Data/kitten.ply and Testing/Data/fandisk.ply: blue-noise
# resampling of the surface (the kitten scan's SOLT, the fandisk mesh's own triangles) to
# the input's point count, metrics against the input (JSON) and
# a picture of the resampled cloud (rendered under xvfb-run).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-}
if [ -z "$mode" ]; then
  if dpkg-query -W -f='${Status}' python3-paraview 2>/dev/null | grep -q "ok installed"; then
    mode=paraview
  else
    mode=vtk
  fi
fi
bash scripts/install-deps.sh "$mode"
# Its own build tree (the preset's settings, tests off), so the test build is untouched.
cmake --preset "$mode" -B "build/$mode-demo" -DBUILD_TESTING=OFF -DSOLT_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "build/$mode-demo"
prefix="$PWD/build/$mode-install"
cmake --install "build/$mode-demo" --prefix "$prefix" > /dev/null
tool="$prefix/bin/solt-resample"
mkdir -p out
for cloud in Testing/Data/kitten.ply Testing/Data/fandisk.ply; do
  name=$(basename "$cloud" .ply)
  xvfb-run -a -s "-screen 0 1280x1024x24" "$tool" "$cloud" "out/$name-resampled.vtp" \
    --surface "out/$name-surface.vtp" --metrics "out/$name-metrics.json" \
    --picture "out/$name-resampled.png"
done
echo
echo "SOLT ($mode mode) results in $PWD/out (made by $tool):"
ls -1 "$PWD"/out/*-resampled.vtp "$PWD"/out/*-resampled.png "$PWD"/out/*-surface.vtp \
  "$PWD"/out/*-metrics.json | sed 's/^/  /'
