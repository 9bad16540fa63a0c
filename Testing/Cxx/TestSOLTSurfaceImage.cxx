// SPDX-License-Identifier: BSD-3-Clause
// Image regression of the fandisk SOLT (run under Xvfb; see ImageRegression.h).
#include "ImageRegression.h"
#include "TestData.h"
#include "vtkSOLTSurface.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"

#include <gtest/gtest.h>

TEST(SOLTSurfaceImage, Fandisk)
{
  auto mesh = solt_test::ReadPLY(solt_test::DataPath("fandisk.ply"));
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(solt->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.75, 0.55);
  const auto result = solt_test::CompareSceneWithBaseline({ actor }, "TestSOLTSurfaceFandisk");
  EXPECT_TRUE(result.Passed) << result.Message;
}
