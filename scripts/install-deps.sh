#!/usr/bin/env bash
# Installs what SOLT needs on a fresh Debian 12 machine, for one build mode.
#   scripts/install-deps.sh paraview   # ParaView 5.11 mode (plugin, pvpython tests)
#   scripts/install-deps.sh vtk        # VTK 9.1 mode (python3-vtk9 wrapping)
# Idempotent: packages already present are not fetched again, and `apt-get update`
# runs at most once per machine boot (stamp in /tmp). The two sets conflict on Debian
# (python3-paraview vs python3-vtk9): installing one removes the other.
set -euo pipefail
mode=${1:-}
# python3-open3d and python3-matplotlib: the benchmark suite's Open3D peers and its plots;
# both modes need them because its smoke test (ctest label "benchmark") runs in both.
# clang, libclang-rt-14-dev (libFuzzer and the sanitizer runtimes) and llvm-14
# (llvm-symbolizer-14): the fuzz preset (Testing/Fuzz, scripts/fuzz.sh).
common=(cmake g++ make ninja-build pkg-config libeigen3-dev libgtest-dev googletest
        xvfb xauth libgl1-mesa-dri python3 python3-numpy python3-open3d python3-matplotlib
        clang libclang-rt-14-dev llvm-14)
paraview=(paraview paraview-dev python3-paraview qtbase5-dev qttools5-dev libqt5svg5-dev
          libqt5opengl5-dev libqt5x11extras5-dev libqt5xmlpatterns5-dev
          qtxmlpatterns5-dev-tools qtmultimedia5-dev libutfcpp-dev libdouble-conversion-dev
          zlib1g-dev libtiff-dev libtheora-dev python3-dev libpng-dev libgl-dev
          libglu1-mesa-dev libnetcdf-dev mpi-default-dev mpi-default-bin libxml2-dev liblzma-dev
          liblz4-dev libjpeg-dev libhdf5-openmpi-dev libglew-dev libgl2ps-dev libgdal-dev
          libfreetype-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
          libexpat1-dev libboost-dev libx11-dev libxt-dev libxcursor-dev)
vtk=(libvtk9-dev python3-vtk9 python3-dev mpi-default-bin)
case "$mode" in
  paraview) want=("${common[@]}" "${paraview[@]}") ;;
  vtk) want=("${common[@]}" "${vtk[@]}") ;;
  *) echo "usage: $0 paraview|vtk" >&2; exit 2 ;;
esac
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
missing=()
for p in "${want[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#want[@]} packages for '$mode' mode already installed"
  exit 0
fi
stamp=/tmp/solt-apt-updated
if [ ! -e "$stamp" ]; then
  $sudo apt-get update -qq
  touch "$stamp"
fi
echo "install-deps: installing ${#missing[@]} packages for '$mode' mode"
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${want[@]}"
