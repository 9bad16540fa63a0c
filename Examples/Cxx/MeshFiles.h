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
 *
 * `--repair`'s report: the topology counters of the defective input and of the mesh
 * (MeshCounters, CountersSummary).
 */
#ifndef MeshFiles_h
#define MeshFiles_h

#include "StagedOutputs.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

class VTKMessageCapture;
class vtkCommand;
class vtkFieldData;

namespace solt_cli
{
/// Extensions `--mesh` accepts.
bool IsMeshOutputFormat(const std::string& ext);

/// The vtkSOLTRemesher of `cloud` (default parameters but MaximumHoleEdges, default 12,
/// and, for a repair, HoleEmptyRadius 0: every hole up to that size is closed; `observer`
/// gets its progress events, and may abort it).
vtkSmartPointer<vtkPolyData> RemeshCloud(
  vtkPolyData* cloud, vtkCommand* observer, int maximumHoleEdges = 12, bool repair = false);

/// `mesh` without the points in no triangle (--repair: stray points off the surface, a
/// fin's tip); point and cell data follow, field data is kept with `UnusedPoints` 0 and
/// `DroppedPoints` the count removed. `mesh` itself when every point is used.
vtkSmartPointer<vtkPolyData> DropUnusedPoints(vtkPolyData* mesh);

/// Writes `mesh` as the staged output `target` in the format of `ext`; throws FileError.
void WriteMesh(vtkPolyData* mesh, const std::string& target, const std::string& ext,
  StagedOutputs& staged, VTKMessageCapture* capture);

/// One summary line: triangles, genus, boundary loops, components, unused points,
/// non-manifold edges and vertices, and the smallest MinimumAngle (when the mesh has it).
std::string MeshSummary(vtkPolyData* mesh);

/// The topology counters of any mesh (vtkSOLTRemesher::ComputeTopology: non-manifold
/// edges and vertices, boundary loops, components, genus, unused points, duplicate and
/// degenerate triangles) as one-tuple field-data arrays; empty for a mesh too large.
vtkSmartPointer<vtkFieldData> MeshCounters(vtkPolyData* mesh);

/// One line of those counters, for --repair's report.
std::string CountersSummary(vtkFieldData* counters);
}

#endif
