// SPDX-License-Identifier: BSD-3-Clause
// vtkSOLTSurface and vtkBlueNoiseResampler do not depend on the order of the input
// points: a permuted cloud gives the same triangles (in its own ids, cell for cell, with
// the same Multiplicity), the same point arrays, and the same resampled points for the
// same seed, for 1 and 2 threads. Exact duplicate points are interchangeable, so ids are
// compared through their duplicate class (the smallest id with the same coordinates).
#include "AnalyticShapes.h"
#include "TestData.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace
{
using Triple = std::array<vtkIdType, 3>;

// A torus of staggered rows (co-circular quads: the Delaunay tie rule matters), with exact
// duplicates of some points and near-coincident copies (1e-9 apart) of others.
std::vector<double> TorusWithDuplicates()
{
  std::vector<double> xyz = solt_test::Torus(90, 36);
  const std::size_t n = xyz.size() / 3;
  for (std::size_t i = 7; i < n; i += 97)
  {
    xyz.insert(xyz.end(), { xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] });
  }
  for (std::size_t i = 3; i < n; i += 211)
  {
    xyz.insert(xyz.end(), { xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] }); // twice: triples
    xyz.insert(xyz.end(), { xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] });
  }
  for (std::size_t i = 50; i < n; i += 131)
  {
    xyz.insert(xyz.end(), { xyz[3 * i] + 1e-9, xyz[3 * i + 1] - 1e-9, xyz[3 * i + 2] });
  }
  return xyz;
}

// perm[j]: the point of `cloud` that becomes point j of the result (point data too).
vtkSmartPointer<vtkPolyData> Permuted(vtkPolyData* cloud, const std::vector<vtkIdType>& perm)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(cloud->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(perm.size()));
  for (std::size_t j = 0; j < perm.size(); ++j)
  {
    points->SetPoint(static_cast<vtkIdType>(j), cloud->GetPoint(perm[j]));
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  return out;
}

std::vector<vtkIdType> RandomPermutation(vtkIdType n, unsigned seed)
{
  std::vector<vtkIdType> perm(n);
  std::iota(perm.begin(), perm.end(), vtkIdType(0));
  std::shuffle(perm.begin(), perm.end(), std::mt19937(seed));
  return perm;
}

// The duplicate class of each point: the smallest id with the same coordinates.
std::vector<vtkIdType> DuplicateClasses(vtkPolyData* cloud)
{
  std::map<std::array<double, 3>, vtkIdType> first;
  std::vector<vtkIdType> cls(cloud->GetNumberOfPoints());
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    std::array<double, 3> x;
    cloud->GetPoint(i, x.data());
    cls[i] = first.emplace(x, i).first->second;
  }
  return cls;
}

// The triangles of a SOLT output in cell order, each vertex id mapped through `map`.
std::vector<Triple> Triangles(vtkPolyData* surface, const std::vector<vtkIdType>& map)
{
  std::vector<Triple> tris;
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = surface->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(npts, ids))
  {
    EXPECT_EQ(npts, 3);
    tris.push_back({ map[ids[0]], map[ids[1]], map[ids[2]] });
  }
  return tris;
}

std::vector<double> Multiplicities(vtkPolyData* surface)
{
  vtkDataArray* m = surface->GetCellData()->GetArray("Multiplicity");
  std::vector<double> v(m ? m->GetNumberOfTuples() : 0);
  for (std::size_t c = 0; c < v.size(); ++c)
  {
    v[c] = m->GetTuple1(static_cast<vtkIdType>(c));
  }
  return v;
}

// The tuples of a point array gathered per duplicate class (sorted within a class), in class order:
// the same for both clouds when the array does not depend on the order.
std::map<vtkIdType, std::vector<std::vector<double>>> PerClass(
  vtkPolyData* surface, const char* name, const std::vector<vtkIdType>& cls)
{
  std::map<vtkIdType, std::vector<std::vector<double>>> out;
  vtkDataArray* a = surface->GetPointData()->GetArray(name);
  EXPECT_NE(a, nullptr) << name;
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    std::vector<double> t(a->GetNumberOfComponents());
    a->GetTuple(i, t.data());
    out[cls[i]].push_back(t);
  }
  for (auto& entry : out)
  {
    std::sort(entry.second.begin(), entry.second.end());
  }
  return out;
}

std::vector<std::array<double, 3>> SortedPoints(vtkPolyData* pd)
{
  std::vector<std::array<double, 3>> pts(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    pd->GetPoint(i, pts[i].data());
  }
  std::sort(pts.begin(), pts.end());
  return pts;
}

struct Options
{
  int Mode = vtkSOLTSurface::K_NEAREST;
  bool Adaptive = false;
  bool Sheets = false;
  bool Denoise = false;
  bool Locator = false; // a vtkStaticPointLocator instead of SOLT's grid
  std::string Name() const
  {
    return std::string(Mode == vtkSOLTSurface::RADIUS ? "radius" : "knn") +
      (Adaptive ? " adaptive" : "") + (Sheets ? " sheets" : "") + (Denoise ? " denoise" : "") +
      (Locator ? " locator" : "");
  }
};

vtkSmartPointer<vtkPolyData> RunSOLT(vtkPolyData* cloud, const Options& o, int threads)
{
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkSOLTSurface> solt;
  solt->SetNeighborhoodMode(o.Mode);
  solt->SetAdaptiveNeighborhoods(o.Adaptive);
  solt->SetSheetSeparation(o.Sheets);
  solt->SetDenoise(o.Denoise);
  if (o.Locator)
  {
    solt->SetLocator(vtkSmartPointer<vtkStaticPointLocator>::New());
  }
  solt->SetInputData(cloud);
  solt->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(solt->GetOutput());
  return out;
}

vtkSmartPointer<vtkPolyData> Resample(vtkPolyData* surface, vtkIdType target, int threads)
{
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetTargetNumberOfPoints(target);
  resampler->SetSeed(7);
  resampler->SetInputData(surface);
  resampler->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(resampler->GetOutput());
  return out;
}

// a: SOLT of cloud, b: SOLT of Permuted(cloud, perm). Same triangles cell for cell, same
// Multiplicity, same point arrays per duplicate class, same (denoised) points.
void ExpectSameSurface(vtkPolyData* cloud, const std::vector<vtkIdType>& perm, vtkPolyData* a,
  vtkPolyData* b, const std::string& what)
{
  const std::vector<vtkIdType> cls = DuplicateClasses(cloud);
  std::vector<vtkIdType> clsOfPermuted(perm.size());
  for (std::size_t j = 0; j < perm.size(); ++j)
  {
    clsOfPermuted[j] = cls[perm[j]];
  }
  const std::vector<Triple> ta = Triangles(a, cls), tb = Triangles(b, clsOfPermuted);
  ASSERT_GT(ta.size(), 1000u) << what;
  ASSERT_EQ(ta.size(), tb.size()) << what;
  EXPECT_TRUE(ta == tb) << what << ": triangles differ (cell order or vertices)";
  EXPECT_TRUE(Multiplicities(a) == Multiplicities(b)) << what;
  // As sets of sorted vertex triples too (the order-free statement).
  auto sortedSet = [](std::vector<Triple> t)
  {
    for (auto& v : t)
    {
      std::sort(v.begin(), v.end());
    }
    std::sort(t.begin(), t.end());
    return t;
  };
  EXPECT_TRUE(sortedSet(ta) == sortedSet(tb)) << what;
  for (const char* name : { "Normals", "LocalLengthScale", "OutlierScore", "IsOutlier" })
  {
    EXPECT_TRUE(PerClass(a, name, cls) == PerClass(b, name, clsOfPermuted)) << what << " " << name;
  }
  // Points (moved by the denoising when on) follow their ids; exact duplicates may be exchanged.
  std::vector<int> classSize(cls.size(), 0);
  for (const vtkIdType c : cls)
  {
    ++classSize[c];
  }
  for (std::size_t j = 0; j < perm.size(); ++j)
  {
    double x[3], y[3];
    a->GetPoint(perm[j], x);
    b->GetPoint(static_cast<vtkIdType>(j), y);
    if (classSize[cls[perm[j]]] == 1)
    {
      ASSERT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) << what << " point " << j;
    }
  }
}
} // namespace

TEST(SOLTSurfaceOrder, PermutedCloudGivesTheSameSurfaceAndResampling)
{
  auto cloud = solt_test::CloudOf(TorusWithDuplicates());
  const vtkIdType n = cloud->GetNumberOfPoints();
  const std::vector<vtkIdType> perm = RandomPermutation(n, 11);
  auto permuted = Permuted(cloud, perm);
  for (const Options& o : { Options{}, Options{ vtkSOLTSurface::RADIUS, true, true, true },
         Options{ vtkSOLTSurface::K_NEAREST, false, false, false, true } })
  {
    for (int threads : { 1, 2 })
    {
      const std::string what = o.Name() + ", " + std::to_string(threads) + " thread(s)";
      auto a = RunSOLT(cloud, o, 1);
      auto b = RunSOLT(permuted, o, threads);
      ExpectSameSurface(cloud, perm, a, b, what);
      auto ra = Resample(a, n / 2, 1);
      auto rb = Resample(b, n / 2, threads);
      ASSERT_GT(ra->GetNumberOfPoints(), 0) << what;
      EXPECT_TRUE(SortedPoints(ra) == SortedPoints(rb)) << what << ": resampled points differ";
    }
  }
  vtkSMPTools::Initialize(0);
}

TEST(SOLTSurfaceOrder, PermutedBunnyGivesTheSameSurfaceAndResampling)
{
  const std::string path = solt_test::SharedDataPath("meshes/bunny.ply");
  if (path.empty())
  {
    GTEST_SKIP() << "meshes/bunny.ply is not in ../shared/data (Stanford "
                    "terms: not committed)";
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(solt_test::ReadPLY(path)->GetPoints());
  const vtkIdType n = cloud->GetNumberOfPoints();
  const std::vector<vtkIdType> perm = RandomPermutation(n, 5);
  auto permuted = Permuted(cloud, perm);
  auto a = RunSOLT(cloud, Options{}, 2);
  auto b = RunSOLT(permuted, Options{}, 2);
  ExpectSameSurface(cloud, perm, a, b, "bunny");
  auto ra = Resample(a, 10000, 2);
  auto rb = Resample(b, 10000, 2);
  ASSERT_GT(ra->GetNumberOfPoints(), 0);
  EXPECT_TRUE(SortedPoints(ra) == SortedPoints(rb)) << "bunny: resampled points differ";
  vtkSMPTools::Initialize(0);
}
