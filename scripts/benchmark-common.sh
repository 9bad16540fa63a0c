# Shared by scripts/benchmark-solt.sh and scripts/benchmark-bluenoise.sh (sourced, not run).

# Prints the configured build tree of the mode whose packages are installed (the VTK and
# ParaView package sets exclude each other); exits with a message when there is none.
solt_benchmark_build() {
  local order="build/vtk build/paraview" b
  dpkg-query -W -f='${Status}' python3-paraview 2> /dev/null | grep -q "ok installed" &&
    order="build/paraview build/vtk"
  for b in $order; do
    [ -f "$b/CMakeCache.txt" ] && { echo "$b"; return 0; }
  done
  echo "configure a build first: cmake --preset vtk (or paraview)" >&2
  exit 1
}

# Installs the Open3D peer (Debian python3-open3d) when /usr/bin/python3 lacks it
# (scripts/install-deps.sh installs it too; this covers older set-ups).
solt_ensure_open3d() {
  if ! /usr/bin/python3 -c "import open3d" 2> /dev/null; then
    echo "== installing the peer (Debian python3-open3d)"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends python3-open3d > /dev/null
  fi
}
