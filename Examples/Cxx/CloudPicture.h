// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   CloudPicture.h
 * @brief  Renders a point cloud to a PNG (offscreen, 800 x 800, points as spheres).
 *
 * Needs an X display (VTK on Debian is GLX only): run under `xvfb-run -a` on a headless
 * machine. The PNG is made in memory, so the caller writes it with its own checked
 * writes. VTK's messages go to the process's output window (VTKMessageCapture in
 * solt-resample).
 */
#ifndef CloudPicture_h
#define CloudPicture_h

#include <string>

class vtkPolyData;

namespace solt_cli
{
/**
 * The X connection pictures are rendered through, opened and checked before any work.
 *
 * VTK's X render window opens a connection of its own and calls abort() when that
 * fails; and an X server resets when its last client disconnects, so a check that
 * opened and closed a connection of its own would leave VTK's connection racing with
 * that reset (Xvfb refuses about 5% of such connections). This class opens one
 * connection (libX11's XOpenDisplay through dlopen: the library VTK has loaded; a few
 * attempts), checks it has the GLX extension and gives an OpenGL 3.2 context to an
 * offscreen window (VTK renders on an older one and crashes), and keeps it open for
 * RenderCloudPicture. When VTK's render window is not an X one (EGL, OSMesa) there is
 * nothing to check and no connection.
 */
class PictureDisplay
{
public:
  PictureDisplay();
  ~PictureDisplay();
  PictureDisplay(const PictureDisplay&) = delete;
  PictureDisplay& operator=(const PictureDisplay&) = delete;

  /// Why no picture can be rendered here, one line ("" when one can). The OpenGL check's
  /// own messages are VTK errors in the process's output window.
  const std::string& GetProblem() const { return this->Problem; }
  /// The connection for vtkRenderWindow::SetDisplayId (nullptr: VTK opens its own).
  void* GetConnection() const { return this->Connection; }

private:
  void Open(const char* display);
  void* Library = nullptr;
  void* Connection = nullptr;
  int (*Close)(void*) = nullptr;
  std::string Problem;
};

/// Renders `cloud` and returns the PNG file's bytes ("" when rendering failed), through
/// `display`'s connection when one is given.
std::string RenderCloudPicture(vtkPolyData* cloud, const PictureDisplay* display = nullptr);

/// RenderCloudPicture() written to `png`; false when it could not be rendered or written.
bool WriteCloudPicture(vtkPolyData* cloud, const std::string& png);
}

#endif
