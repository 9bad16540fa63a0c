// SPDX-License-Identifier: BSD-3-Clause
#include "ImageRegression.h"
#include "TestData.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkProp.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace solt_test
{
ImageComparison CompareWithBaseline(vtkRenderWindow* window, const std::string& name, double threshold)
{
  ImageComparison result;
  window->Render();
  const std::string baseline = BaselinePath(name + ".png");
  const char* update = std::getenv("SOLT_UPDATE_BASELINES");
  if ((update && std::string(update) == "1") || !std::ifstream(baseline).good())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->ReadFrontBufferOff();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(baseline.c_str());
    writer->Write();
    result.Passed = update && std::string(update) == "1";
    result.Message = (result.Passed ? "baseline written: " : "baseline missing, written: ") + baseline;
    return result;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(SOLT_TEST_OUTPUT_DIR);
  testing->SetRenderWindow(window);
  std::ostringstream log;
  const int status = testing->RegressionTest(threshold, log);
  result.Passed = status == vtkTesting::PASSED;
  result.Difference = testing->GetImageDifference();
  std::ostringstream msg;
  msg << "image " << name << ": difference " << result.Difference << " (threshold " << threshold
      << ")";
  if (!result.Passed)
  {
    msg << "; produced and difference images kept in " << SOLT_TEST_OUTPUT_DIR << " ("
        << name << ".png, " << name << ".diff.png)\n"
        << log.str();
  }
  result.Message = msg.str();
  return result;
}

ImageComparison CompareSceneWithBaseline(const std::vector<vtkProp*>& props, const std::string& name)
{
  vtkNew<vtkRenderer> renderer;
  for (vtkProp* prop : props)
  {
    renderer->AddViewProp(prop);
  }
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(25);
  renderer->ResetCamera();
  return CompareWithBaseline(window, name);
}
}
