// SPDX-License-Identifier: BSD-3-Clause
// Image regression of the fandisk SOLT (run under Xvfb; see ImageRegression.h).
#include "ImageRegression.h"
#include "TestData.h"
#include "vtkSOLTSurface.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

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
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(25);
  renderer->ResetCamera();
  const auto result = solt_test::CompareWithBaseline(window, "TestSOLTSurfaceFandisk");
  EXPECT_TRUE(result.Passed) << result.Message;
}
