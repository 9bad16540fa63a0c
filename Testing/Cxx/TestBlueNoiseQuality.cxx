// SPDX-License-Identifier: BSD-3-Clause
// Default blue-noise quality on meshes whose surface comes close to itself (a thin plate,
// seams of duplicated vertices, folds): the mesh's own triangles resampled with every
// resampler default, as the CLI does for a mesh, measured against the mesh.
#include "TestData.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkResamplingMetrics.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <gtest/gtest.h>

#include <iostream>
#include <string>

namespace
{
struct OwnTrianglesRun
{
  vtkSmartPointer<vtkPolyData> Output;
  double Uniformity = 0.0;
  double RelativeRadius = 0.0;

  OwnTrianglesRun(vtkPolyData* mesh, vtkIdType target, int threads)
  {
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(threads);
    vtkNew<vtkBlueNoiseResampler> resampler;
    resampler->SetInputData(mesh);
    resampler->SetTargetNumberOfPoints(target);
    vtkNew<vtkResamplingMetrics> metrics;
    metrics->SetReferenceData(mesh);
    metrics->SetResultConnection(resampler->GetOutputPort());
    metrics->ComputeVolumeOff();
    metrics->Update();
    vtkSMPTools::Initialize(0);
    this->Output = vtkSmartPointer<vtkPolyData>::New();
    this->Output->DeepCopy(resampler->GetOutput());
    auto* t = vtkTable::SafeDownCast(metrics->GetOutputDataObject(0));
    auto value = [t](const char* name) {
      auto* a = t ? vtkDataArray::SafeDownCast(t->GetColumnByName(name)) : nullptr;
      return a ? a->GetTuple1(0) : -1.0;
    };
    this->Uniformity = value("Uniformity");
    this->RelativeRadius = value("RelativeRadius");
  }
};

vtkSmartPointer<vtkPolyData> SharedMesh(const std::string& name)
{
  const std::string path = solt_test::SharedDataPath("meshes/" + name + ".ply");
  return path.empty() ? nullptr : solt_test::ReadPLY(path);
}
} // namespace

// The dragon (437,645 vertices) has seams of duplicated vertices that the refinement's
// walk cannot cross: at half its vertices one pair on a seam stayed at 0.758 spacings
// (next closest 0.802); the close-pair repair moves one of its samples into a hole
// (measured 97.72% / 0.811).
TEST(BlueNoiseQuality, DragonAtHalfItsVerticesSeams)
{
  auto mesh = SharedMesh("dragon_437k");
  if (!mesh)
  {
    GTEST_SKIP() << "meshes/dragon_437k.ply is not in ../shared/data (Stanford terms)";
  }
  const OwnTrianglesRun q(mesh, 218822, 2);
  std::cout << "dragon_437k 218822: uniformity " << q.Uniformity << "%, relative radius "
            << q.RelativeRadius << "\n";
  EXPECT_EQ(q.Output->GetNumberOfPoints(), 218822);
  EXPECT_GE(q.Uniformity, 97.5);
  EXPECT_GE(q.RelativeRadius, 0.80);
}

// dragon_100k at 4x its vertices: one pair at 0.774 spacings in a fold before the repair
// (measured 97.80% / 0.804 with it).
TEST(BlueNoiseQuality, Dragon100kAtFourTimesItsVertices)
{
  auto mesh = SharedMesh("dragon_100k");
  if (!mesh)
  {
    GTEST_SKIP() << "meshes/dragon_100k.ply is not in ../shared/data (Stanford terms)";
  }
  const OwnTrianglesRun q(mesh, 401000, 2);
  std::cout << "dragon_100k 401000: uniformity " << q.Uniformity << "%, relative radius "
            << q.RelativeRadius << "\n";
  EXPECT_EQ(q.Output->GetNumberOfPoints(), 401000);
  EXPECT_GE(q.Uniformity, 97.5);
  EXPECT_GE(q.RelativeRadius, 0.80);
}

// The blade at half its vertices is a plate thinner than the spacing: both faces' samples
// are within one spacing of each other everywhere, and the repair runs several rounds.
// Those rounds must not depend on the thread count.
TEST(BlueNoiseQuality, BladeAtHalfItsVerticesThinPlate)
{
  auto mesh = solt_test::ReadPLY(solt_test::DataPath("blade.ply"));
  const OwnTrianglesRun one(mesh, 4116, 1);
  const OwnTrianglesRun two(mesh, 4116, 2);
  std::cout << "blade 4116: uniformity " << two.Uniformity << "%, relative radius "
            << two.RelativeRadius << "\n";
  ASSERT_EQ(one.Output->GetNumberOfPoints(), 4116);
  ASSERT_EQ(two.Output->GetNumberOfPoints(), 4116);
  int differ = 0;
  for (vtkIdType i = 0; i < 4116; ++i)
  {
    double x[3], y[3];
    one.Output->GetPoint(i, x);
    two.Output->GetPoint(i, y);
    differ += (x[0] != y[0] || x[1] != y[1] || x[2] != y[2]) ? 1 : 0;
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GE(two.Uniformity, 97.5);
  // Measured 96.38% / 0.703 before the repair, 97.95% / 0.786 with it.
  EXPECT_GE(two.RelativeRadius, 0.78);
}
