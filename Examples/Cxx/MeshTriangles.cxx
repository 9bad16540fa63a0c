// SPDX-License-Identifier: BSD-3-Clause
#include "MeshTriangles.h"

#include "PointCloudFiles.h"

#include "vtkBlueNoiseResampler.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>

namespace solt_cli
{
namespace
{
//------------------------------------------------------------------------------
bool HasTriangleOfNonzeroArea(vtkPolyData* triangles)
{
  vtkPoints* points = triangles->GetPoints();
  if (!points)
  {
    return false;
  }
  auto it = vtk::TakeSmartPointer(triangles->GetPolys()->NewIterator());
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(npts, ids);
    if (npts != 3)
    {
      continue;
    }
    double a[3], b[3], c[3];
    points->GetPoint(ids[0], a);
    points->GetPoint(ids[1], b);
    points->GetPoint(ids[2], c);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double w[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const double twiceArea = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (std::isfinite(twiceArea) && twiceArea > 0.0)
    {
      return true;
    }
  }
  return false;
}
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> MeshTriangles(vtkPointSet* data)
{
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(data);
  if (!mesh || mesh->GetNumberOfPoints() == 0 ||
    mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0)
  {
    return nullptr;
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(mesh);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkSmartPointer<vtkPolyData> triangles = triangulate->GetOutput();
  if (!HasTriangleOfNonzeroArea(triangles))
  {
    return nullptr;
  }
  return triangles;
}

//------------------------------------------------------------------------------
// The names of a comma-separated list that are point arrays of `data`, comma-separated.
std::string PointArraysOf(const std::string& list, vtkPolyData* data)
{
  std::string kept;
  std::size_t begin = 0;
  while (begin < list.size())
  {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string name = list.substr(begin, end - begin);
    if (!name.empty() && data->GetPointData()->GetAbstractArray(name.c_str()))
    {
      kept += (kept.empty() ? "" : ",") + name;
    }
    begin = end + 1;
  }
  return kept;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> DensifiedCloud(vtkPolyData* vertices, vtkPolyData* triangles,
  vtkIdType extra, int seed, vtkCommand* observer, const std::string& categorical,
  const std::string& continuous)
{
  vtkNew<vtkBlueNoiseResampler> sampler;
  sampler->SetCategoricalArrays(PointArraysOf(categorical, triangles).c_str());
  sampler->SetContinuousArrays(PointArraysOf(continuous, triangles).c_str());
  sampler->AddObserver(vtkCommand::ProgressEvent, observer);
  sampler->SetInputData(triangles);
  sampler->SetSamplingMode(vtkBlueNoiseResampler::BLUE_NOISE_COUNT);
  sampler->SetTargetNumberOfPoints(extra);
  sampler->SetSeed(seed);
  sampler->Update();
  vtkPolyData* samples = sampler->GetOutput();
  if (samples->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  // Points only: the samples' vertex cells and their SourceTriangle are not the cloud's.
  vtkNew<vtkPolyData> added;
  added->SetPoints(samples->GetPoints());
  added->GetPointData()->PassData(samples->GetPointData());
  added->GetPointData()->RemoveArray("SourceTriangle");
  vtkNew<vtkAppendPolyData> append; // keeps the point arrays that both inputs have
  append->AddInputData(vertices);
  append->AddInputData(added);
  append->Update();
  vtkSmartPointer<vtkPolyData> cloud = append->GetOutput();
  return cloud;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> ReadReferenceMesh(const std::string& path, VTKMessageCapture* capture)
{
  InputCloud read;
  try
  {
    read = ReadPointCloud(path, capture);
  }
  catch (const FileError& e)
  {
    throw FileError(std::string("--reference ") + e.what());
  }
  vtkSmartPointer<vtkPolyData> triangles = MeshTriangles(read.Data);
  if (!triangles)
  {
    throw FileError("--reference " + path +
      ": has no triangle of nonzero area (a point cloud cannot be the reference mesh)");
  }
  return triangles;
}
}
