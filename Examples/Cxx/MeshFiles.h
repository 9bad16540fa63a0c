// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   MeshFiles.h
 * @brief  solt-resample's `--mesh FILE`: the remesh of the resampled points
 *         (vtkSOLTRemesher) and its file, .ply, .vtp, .stl or .obj.
 *
 * .ply and .vtp are written like `--surface` (PointCloudFiles.h: .vtp keeps the
 * remesher's cell and field data); .stl is binary (float corners, facet normals from the
 * corners); .obj is text (`v x y z` with 17 significant digits, `f a b c`, 1-based), both
 * through StagedOutputs' checked writes. A LAS input's `LASOrigin` is added back to the
 * coordinates of .ply, .stl and .obj (which hold no field data).
 */
#ifndef MeshFiles_h
#define MeshFiles_h

#include "StagedOutputs.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

class VTKMessageCapture;
class vtkCommand;

namespace solt_cli
{
/// Extensions `--mesh` accepts.
bool IsMeshOutputFormat(const std::string& ext);

/// The vtkSOLTRemesher of `cloud` (default parameters; `observer` gets its progress
/// events, and may abort it).
vtkSmartPointer<vtkPolyData> RemeshCloud(vtkPolyData* cloud, vtkCommand* observer);

/// Writes `mesh` as the staged output `target` in the format of `ext`; throws FileError.
void WriteMesh(vtkPolyData* mesh, const std::string& target, const std::string& ext,
  StagedOutputs& staged, VTKMessageCapture* capture);

/// One summary line: triangles, genus, boundary loops, components, unused points.
std::string MeshSummary(vtkPolyData* mesh);
}

#endif
