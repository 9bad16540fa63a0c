#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Regenerates the README's pictures in docs/images (docs/pictures.md) with the build's
# solt-resample and solt-picture, under xvfb-run when there is no X display.
#   bash scripts/readme-pictures.sh [--build build/vtk]
set -euo pipefail
build=build/vtk
if [ "${1:-}" = "--build" ]; then build="$2"; fi
bin="$build/Examples/Cxx"
x=()
if [ -z "${DISPLAY:-}" ]; then x=(xvfb-run -a -s "-screen 0 1280x1024x24"); fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
kitten=Testing/Data/kitten.ply
# The kitten scan with 2% points added uniformly in its bounding box (seed 1).
"${PYTHON:-/usr/bin/python3}" Testing/Scans/stress_clouds.py "$kitten" box2 \
  "$work/kitten-box2.ply" --seed 1
"${x[@]}" "$bin/solt-resample" "$work/kitten-box2.ply" "$work/off.ply" --target 20000 \
  --outliers off --triangle-guard 0 --picture docs/images/kitten-outliers-off.png --quiet
"${x[@]}" "$bin/solt-resample" "$work/kitten-box2.ply" "$work/on.ply" --target 20000 \
  --picture docs/images/kitten-outliers-on.png --quiet
# The raw scan (5,210 points) and its resampling to 20,000 blue-noise points.
"${x[@]}" "$bin/solt-picture" "$kitten" docs/images/kitten-scan.png
"${x[@]}" "$bin/solt-resample" "$kitten" "$work/kitten-20k.ply" --target 20000 \
  --picture docs/images/kitten-resampled.png --quiet
ls -l docs/images/kitten-*.png
