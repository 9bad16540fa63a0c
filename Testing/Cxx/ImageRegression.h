// SPDX-License-Identifier: BSD-3-Clause
/**
 * Image regression through vtkTesting, the mechanism of VTK's own tests.
 *
 * The render window (fixed size, multisampling off) is compared with
 * Testing/Data/Baseline/<name>.png. Threshold: vtkTesting's image difference metric,
 * SOLT uses 0.15 like VTK (`vtkRegressionTestImage`); the difference is the summed
 * per-pixel colour error after vtkImageDifference's small-shift tolerance, normalised by
 * the image size. On failure the produced image (<name>.png) and the difference image
 * (<name>.diff.png) are kept in the test output folder (printed). With
 * SOLT_UPDATE_BASELINES=1 the baseline is (re)written instead.
 */
#ifndef solt_ImageRegression_h
#define solt_ImageRegression_h

#include <string>
#include <vector>

class vtkProp;
class vtkRenderWindow;

namespace solt_test
{
constexpr double DefaultImageThreshold = 0.15;

struct ImageComparison
{
  bool Passed = false;
  double Difference = -1.0;
  std::string Message;
};

ImageComparison CompareWithBaseline(
  vtkRenderWindow* window, const std::string& name, double threshold = DefaultImageThreshold);

/// The image tests' scene: the props on white in a 400 x 400 window without
/// multisampling, the camera reset and turned 30 degrees in azimuth and 25 in elevation;
/// compared with the baseline `name`.
ImageComparison CompareSceneWithBaseline(const std::vector<vtkProp*>& props, const std::string& name);
}

#endif
