#!/usr/bin/env bash
# Fails when a file of the algorithm core includes a VTK header (or ParaView's).
set -eu
core=$1
bad=$(grep -nE '^\s*#\s*include\s*[<"](vtk|pq|vtkm)[A-Za-z_]*' "$core"/*.h "$core"/*.cxx || true)
if [ -n "$bad" ]; then
  echo "Filters/Core must stay VTK-free, but:"; echo "$bad"; exit 1
fi
n=$(ls "$core"/*.h "$core"/*.cxx | wc -l)
echo "Filters/Core: $n files, no VTK include"
