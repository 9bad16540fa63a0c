#!/usr/bin/env bash
# README command (2): the whole test suite, on a fresh Debian 12 machine.
#   scripts/test.sh            # both modes: ParaView, then VTK (what .ci/run runs)
#   scripts/test.sh paraview   # one mode only
#   scripts/test.sh vtk
# Per mode: install the mode's Debian packages (the two sets conflict, so the second
# mode's install removes the first's), then the CMake workflow preset <mode> (configure,
# build, all tests); in VTK mode then vtk-asan (ASan+UBSan build, C++ and catalogue tests)
# and fuzz (clang build of the libFuzzer targets, a short fixed-seed run of each: ctest -L
# fuzz; the long run is scripts/fuzz.sh). Fails if any fails.
# The sanitizer build runs in one mode only: its tests (labels cxx|layout) are the same
# C++ sources in both modes, differing only in the VTK they link (Debian's or ParaView's
# copy of 9.1), and a second ASan build of them cost 11 of CI's 40 minutes. The preset
# paraview-asan stays for a run by hand: cmake --workflow --preset paraview-asan --fresh.
# Wall time of every phase is printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(paraview vtk)
timings=()
phase() {
  local name=$1; shift
  local t0=$SECONDS
  echo "=== $name"
  "$@"
  timings+=("$(printf '%-36s %5ds' "$name" $((SECONDS - t0)))")
}
for mode in "${modes[@]}"; do
  case "$mode" in paraview|vtk) ;; *) echo "unknown mode '$mode' (paraview|vtk)" >&2; exit 2 ;; esac
  phase "install $mode" bash scripts/install-deps.sh "$mode"
  phase "configure+build+test $mode" cmake --workflow --preset "$mode" --fresh
  if [ "$mode" = vtk ]; then
    phase "configure+build+test vtk-asan" cmake --workflow --preset vtk-asan --fresh
    phase "configure+build+fuzz" cmake --workflow --preset fuzz --fresh
  fi
done
echo "=== phase wall times"
printf '%s\n' "${timings[@]}"
echo "all tests passed in: ${modes[*]}"
