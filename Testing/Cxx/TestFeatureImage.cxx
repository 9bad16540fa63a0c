// SPDX-License-Identifier: BSD-3-Clause
// Image regression of the fandisk resampled to 4,000 points without and with feature
// awareness (run under Xvfb; see ImageRegression.h). Feature samples are drawn red, the
// others dark grey, over the SOLT surface in light grey: with FeatureAware the creases
// are lines of red samples and the blue noise is denser along them.
#include "ImageRegression.h"
#include "TestData.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkSOLTSurface.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

namespace
{
void Render(bool featureAware, const char* baseline)
{
  auto mesh = solt_test::ReadPLY(solt_test::DataPath("fandisk.ply"));
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(mesh->GetPoints());
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetInputConnection(solt->GetOutputPort());
  resampler->SetTargetNumberOfPoints(4000);
  resampler->SetFeatureAware(featureAware);
  resampler->SetSeed(1);
  resampler->Update();
  vtkPolyData* samples = resampler->GetOutput();
  ASSERT_EQ(samples->GetNumberOfPoints(), 4000);

  // Colours: red feature samples, dark grey others.
  vtkDataArray* flag = samples->GetPointData()->GetArray("IsFeatureSample");
  ASSERT_EQ(flag != nullptr, featureAware);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(samples->GetNumberOfPoints());
  for (vtkIdType i = 0; i < samples->GetNumberOfPoints(); ++i)
  {
    const bool onFeature = flag && flag->GetTuple1(i) != 0.0;
    const unsigned char c[3] = { static_cast<unsigned char>(onFeature ? 220 : 40),
      static_cast<unsigned char>(onFeature ? 20 : 40), static_cast<unsigned char>(onFeature ? 20 : 40) };
    colors->SetTypedTuple(i, c);
  }
  vtkNew<vtkPolyData> shown;
  shown->ShallowCopy(samples);
  shown->GetPointData()->SetScalars(colors);

  vtkNew<vtkPolyDataMapper> pointsMapper;
  pointsMapper->SetInputData(shown);
  pointsMapper->SetColorModeToDirectScalars();
  pointsMapper->SetScalarModeToUsePointData();
  vtkNew<vtkActor> points;
  points->SetMapper(pointsMapper);
  points->GetProperty()->SetPointSize(3);
  points->GetProperty()->SetLighting(false);
  vtkNew<vtkPolyDataMapper> surfaceMapper;
  surfaceMapper->SetInputConnection(solt->GetOutputPort());
  surfaceMapper->ScalarVisibilityOff();
  surfaceMapper->SetResolveCoincidentTopologyToPolygonOffset();
  vtkNew<vtkActor> surface;
  surface->SetMapper(surfaceMapper);
  surface->GetProperty()->SetColor(0.85, 0.85, 0.85);
  const auto result = solt_test::CompareSceneWithBaseline({ surface, points }, baseline);
  EXPECT_TRUE(result.Passed) << result.Message;
}
} // namespace

TEST(FeatureImage, FandiskPlain)
{
  Render(false, "TestFeatureFandiskPlain");
}

TEST(FeatureImage, FandiskFeatureAware)
{
  Render(true, "TestFeatureFandiskFeatureAware");
}
