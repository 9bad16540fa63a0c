#!/usr/bin/env bash
# Builds SOLT::Core and its tests as a standalone CMake project (Filters/Core) with no VTK
# or ParaView anywhere on the compile or link line, then runs the tests.
#   core-builds-without-vtk.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1 work=$2
rm -rf "$work"
cmake -S "$src/Filters/Core" -B "$work" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_DISABLE_FIND_PACKAGE_VTK=ON -DCMAKE_DISABLE_FIND_PACKAGE_ParaView=ON \
  > "$work.configure.log" 2>&1 || { cat "$work.configure.log"; exit 1; }
cmake --build "$work" -j2 > "$work.build.log" 2>&1 || { cat "$work.build.log"; exit 1; }
# Every compile command and link line of the build.
lines=$(ninja -C "$work" -t commands)
# An include directory, a library or a package path of VTK or ParaView (the build folder's
# own name may contain "vtk": it is not matched).
pattern='(-I|-isystem )[^ ]*(vtk|paraview)|libvtk|paraview-5|vtk-9|/vtk[A-Za-z]*\.h'
if grep -qiE "$pattern" <<< "$lines"; then
  echo "SOLT::Core's build names VTK or ParaView:"
  grep -oiE "$pattern" <<< "$lines" | sort -u | head -5
  exit 1
fi
echo "SOLT::Core: $(grep -c -- ' -c ' <<< "$lines") compile commands, none names VTK"
ctest --test-dir "$work" --output-on-failure -j2
