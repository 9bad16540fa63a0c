# Shared by the scripts/benchmark-*.sh scripts (sourced, not run).

# Prints the configured build tree (an absolute path) of the mode whose packages are
# installed (the VTK and ParaView package sets exclude each other); exits with a message
# when there is none.
solt_benchmark_build() {
  local top order="vtk paraview" b
  top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  dpkg-query -W -f='${Status}' python3-paraview 2> /dev/null | grep -q "ok installed" &&
    order="paraview vtk"
  for b in $order; do
    [ -f "$top/build/$b/CMakeCache.txt" ] && { echo "$top/build/$b"; return 0; }
  done
  echo "configure a build first: cmake --preset vtk (or paraview)" >&2
  exit 1
}

# The arguments of a benchmark script: sets build (--build DIR, else solt_benchmark_build;
# made absolute) and the array args (every other argument, for the script's driver).
solt_benchmark_args() {
  build=""
  args=()
  while [ $# -gt 0 ]; do
    case "$1" in
      --build) build=$2; shift 2 ;;
      *) args+=("$1"); shift ;;
    esac
  done
  [ -n "$build" ] || build=$(solt_benchmark_build)
  build=$(cd "$build" 2> /dev/null && pwd || echo "$build")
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

# For the configured build $1 (messages start with $2, the caller's name): the mode it resolved to (SOLT_MODE may say "auto"), the
# interpreter that reaches our filters, and the backend arguments of the Python drivers.
# Sets solt_mode (VTK or ParaView), solt_python and the array solt_backend_args
# (--backend vtk | --backend paraview --plugin SOLTPlugin.so); exports PYTHONPATH (VTK
# mode: the build's `solt` package) and VTK_SMP_BACKEND_IN_USE (default STDThread).
# ParaView mode runs pvpython; VTK mode Debian's /usr/bin/python3 (python3-vtk9).
solt_benchmark_python() {
  local build=$1 cache=$1/CMakeCache.txt who=${2:-benchmark}
  [ -f "$cache" ] || { echo "$who: no configured build in $build (cmake --preset paraview|vtk)" >&2; exit 1; }
  solt_mode=$(sed -n "s/^SOLT_RESOLVED_MODE:[A-Z]*=//p" "$cache")
  [ -n "$solt_mode" ] || solt_mode=$(sed -n "s/^SOLT_MODE:[A-Z]*=//p" "$cache")
  if [ "$solt_mode" != ParaView ] && [ "$solt_mode" != VTK ]; then
    # Configured with auto before SOLT_RESOLVED_MODE was cached: auto picks ParaView when
    # its find_package(ParaView) found it.
    case "$(sed -n "s/^ParaView_DIR:[A-Z]*=//p" "$cache")" in
      "" | *NOTFOUND) solt_mode=VTK ;;
      *) solt_mode=ParaView ;;
    esac
  fi
  export VTK_SMP_BACKEND_IN_USE=${VTK_SMP_BACKEND_IN_USE:-STDThread}
  if [ "$solt_mode" = ParaView ]; then
    local plugin
    plugin=$(find "$build/lib" -name SOLTPlugin.so -print -quit 2>/dev/null || true)
    [ -n "$plugin" ] || { echo "$who: SOLTPlugin.so not built in $build" >&2; exit 1; }
    solt_python=$(command -v pvpython) || { echo "$who: pvpython not found (python3-paraview)" >&2; exit 1; }
    solt_backend_args=(--backend paraview --plugin "$plugin")
  else
    local site
    site=$(find "$build/lib" -maxdepth 3 -type d -name site-packages -print -quit 2>/dev/null || true)
    [ -n "$site" ] && [ -d "$site/solt" ] || { echo "$who: the solt package is not built in $build" >&2; exit 1; }
    export PYTHONPATH=$site${PYTHONPATH:+:$PYTHONPATH}
    solt_python=/usr/bin/python3
    solt_backend_args=(--backend vtk)
  fi
}
