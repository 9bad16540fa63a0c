// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   MeshTriangles.h
 * @brief  The triangles of a mesh input, for solt-resample's `--surface-from input` and
 *         `--reference`.
 *
 * A file "has triangles" when its polygons and triangle strips, triangulated, give at
 * least one triangle whose area (computed in double from finite corners) is above zero.
 * Polygons with more than three corners are triangulated by vtkTriangleFilter (ear
 * cutting, so a non-convex polygon stays inside its outline; vtkBlueNoiseResampler's own
 * fan triangulation assumes convex polygons), and so are triangle strips (which the
 * filters ignore); vertex and line cells are dropped. The result keeps the input's points
 * (same ids, same precision) and point arrays; cell arrays follow their cells onto the
 * triangles. Zero-area triangles are kept (the resampler gives them no samples).
 *
 * DensifiedCloud() is `--densify`: a CAD mesh's vertices are a poor cloud (long thin
 * triangles leave wide gaps between vertices, which a SOLT of them bridges off the
 * surface), so blue-noise points sampled on the mesh's triangles are added to them.
 */
#ifndef MeshTriangles_h
#define MeshTriangles_h

#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

class VTKMessageCapture;
class vtkCommand;

namespace solt_cli
{
/// The triangulated polygons and strips of `data`; null when it has no triangle of
/// nonzero area (a cloud, only lines or vertices, only degenerate faces).
vtkSmartPointer<vtkPolyData> MeshTriangles(vtkPointSet* data);

/// The points of `vertices` followed by `extra` blue-noise points of `triangles`
/// (vtkBlueNoiseResampler, target count, `seed`; `observer` gets its progress events);
/// point arrays: those both have, the added points' by the attribute policy with the
/// comma-separated overrides `categorical` and `continuous` (--categorical/--continuous;
/// names the mesh lacks are left to the main resampling's warning). Null when the
/// resampler fails (its error is in VTK's messages).
vtkSmartPointer<vtkPolyData> DensifiedCloud(vtkPolyData* vertices, vtkPolyData* triangles,
  vtkIdType extra, int seed, vtkCommand* observer, const std::string& categorical = "",
  const std::string& continuous = "");

/// A --reference mesh: read like an input (PointCloudFiles.h), then its triangles;
/// FileError naming `path` when it cannot be read or has no triangles.
vtkSmartPointer<vtkPolyData> ReadReferenceMesh(const std::string& path, VTKMessageCapture* capture);
}

#endif
