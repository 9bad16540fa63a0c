// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   CloudPicture.h
 * @brief  Renders a point cloud to a PNG (offscreen, 800 x 800, shaded, coloured).
 *
 * The picture: a parallel projection fitted to the points with a 3% margin, from a view
 * chosen by the points' principal axes (ChoosePictureView); every point a square about
 * 2 point spacings wide (1 to 48 pixels), so sparse and dense clouds both read as a
 * surface; lit from one light above left of the camera by its `Normals`, or without
 * them by PCA normals of 16 neighbours (vtkPCANormalEstimation), turned towards the
 * camera (unoriented normals light alike); shaded by eye-dome lighting (vtkEDLShading)
 * when no normals can be estimated (a non-finite coordinate); coloured by
 * CloudColoring.h. The same cloud gives the same picture. Choices and figures:
 * docs/pictures.md.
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

/// The camera of a cloud's picture. A flat scene (the smallest principal standard deviation
/// under 0.15 times the largest: terrain, airborne LiDAR, a wall) is seen from 35 degrees
/// above its plane, up its normal (pointing to +z when the normal has a z component),
/// 60 degrees round from its long axis; an object from the mesh viewers' default (+z,
/// +y up) turned 30 degrees round and raised 25 degrees, or, when the cloud is in a LAS
/// frame (field data `LASOrigin`: z is up), from -y with +z up at the same angles. Signs of principal axes are fixed
/// by their largest component, so the view is deterministic.
struct PictureView
{
  bool Flat = false;
  double Direction[3] = { 0, 0, 1 }; ///< from the focal point towards the camera, unit
  double Up[3] = { 0, 1, 0 };
  double Focal[3] = { 0, 0, 0 };
  double Position[3] = { 0, 0, 1 };
  double ParallelScale = 1.0; ///< half the height seen, in data units
  double Spacing = 0.0;       ///< median nearest-neighbour distance (at most 2000 samples)
  double PointSize = 1.0;     ///< pixels
};

/// The view of the finite points of `cloud` in a `pixels` x `pixels` picture.
PictureView ChoosePictureView(vtkPolyData* cloud, int pixels);

/// Renders `cloud` and returns the PNG file's bytes ("" when rendering failed or
/// `colorBy` cannot colour it: check with ColorByProblem first), through `display`'s
/// connection when one is given. `colorBy`: a name of CloudColoring.h, "" for
/// DefaultColorBy.
std::string RenderCloudPicture(
  vtkPolyData* cloud, const PictureDisplay* display = nullptr, const std::string& colorBy = "");

/// RenderCloudPicture() written to `png`; false when it could not be rendered or written.
bool WriteCloudPicture(vtkPolyData* cloud, const std::string& png, const std::string& colorBy = "");
}

#endif
