// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   CloudPicture.h
 * @brief  Renders a point cloud to a PNG (offscreen, 800 x 800, points as spheres).
 *
 * Needs an X display (VTK on Debian is GLX only): run under `xvfb-run -a` on a headless
 * machine. VTK aborts the process when its X display cannot be opened, so callers ask
 * PictureDisplayProblem() first, before any work. VTK's messages go to the process's
 * output window (VTKMessageCapture in solt-resample).
 */
#ifndef CloudPicture_h
#define CloudPicture_h

#include <string>

class vtkPolyData;

namespace solt_cli
{
/// Why no picture can be rendered here ("" when one can): VTK's render window is an X one
/// and DISPLAY is unset, or names a display that cannot be opened (probed with libX11's
/// XOpenDisplay, the library VTK itself uses), or one without the GLX extension.
std::string PictureDisplayProblem();

/// Renders `cloud` and returns the PNG file's bytes ("" when rendering failed).
std::string RenderCloudPicture(vtkPolyData* cloud);

/// RenderCloudPicture() written to `png`; false when it could not be rendered or written.
bool WriteCloudPicture(vtkPolyData* cloud, const std::string& png);
}

#endif
