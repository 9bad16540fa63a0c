// SPDX-License-Identifier: BSD-3-Clause
#include "CloudPicture.h"

#include "CloudColoring.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFieldData.h"
#include "vtkCellArray.h"
#include "vtkEDLShading.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPCANormalEstimation.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <dlfcn.h>
#include <fstream>
#include <unistd.h>
#include <vector>

namespace solt_cli
{
//------------------------------------------------------------------------------
PictureDisplay::PictureDisplay()
{
  vtkNew<vtkRenderWindow> probe; // the factory's window; it connects only when asked to
  if (std::string(probe->GetClassName()) != "vtkXOpenGLRenderWindow")
  {
    return; // EGL, OSMesa, ...: no X display involved
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    this->Problem = "--picture needs an X display (DISPLAY is not set; run under xvfb-run -a)";
    return;
  }
  this->Open(display);
  auto* opengl = vtkOpenGLRenderWindow::SafeDownCast(probe);
  if (this->Connection && opengl)
  {
    // An older context is reported as a VTK error by the initialisation.
    opengl->SetDisplayId(this->Connection);
    opengl->SetOffScreenRendering(1);
    opengl->SetSize(8, 8);
    opengl->Initialize();
  }
}

//------------------------------------------------------------------------------
void PictureDisplay::Open(const char* display)
{
  this->Library = ::dlopen("libX11.so.6", RTLD_NOW | RTLD_LOCAL);
  if (!this->Library)
  {
    return; // cannot check: leave it to VTK
  }
  using OpenDisplay = void* (*)(const char*);
  using QueryExtension = int (*)(void*, const char*, int*, int*, int*);
  auto open = reinterpret_cast<OpenDisplay>(::dlsym(this->Library, "XOpenDisplay"));
  auto query = reinterpret_cast<QueryExtension>(::dlsym(this->Library, "XQueryExtension"));
  this->Close = reinterpret_cast<int (*)(void*)>(::dlsym(this->Library, "XCloseDisplay"));
  if (!open || !query || !this->Close)
  {
    return;
  }
  // A server resetting after its last client left refuses connections for a moment.
  for (int attempt = 0; attempt < 5 && !this->Connection; ++attempt)
  {
    if (attempt > 0)
    {
      ::usleep(50000);
    }
    this->Connection = open(display);
  }
  int opcode = 0, event = 0, error = 0;
  if (!this->Connection)
  {
    this->Problem = "--picture: cannot open the X display '" + std::string(display) +
      "' (DISPLAY); start an X server or run under xvfb-run -a";
  }
  else if (!query(this->Connection, "GLX", &opcode, &event, &error))
  {
    this->Problem = "--picture: the X display '" + std::string(display) +
      "' has no GLX extension, VTK cannot render on it";
  }
}

PictureDisplay::~PictureDisplay()
{
  if (this->Connection && this->Close)
  {
    this->Close(this->Connection);
  }
  if (this->Library)
  {
    ::dlclose(this->Library);
  }
}

//------------------------------------------------------------------------------
namespace
{
bool Finite(const double p[3])
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// An eigenvector's sign fixed by its largest component (deterministic, any cloud).
void FixSign(double e[3])
{
  int k = 0;
  for (int i = 1; i < 3; ++i)
  {
    k = std::fabs(e[i]) > std::fabs(e[k]) ? i : k;
  }
  if (e[k] < 0.0)
  {
    e[0] = -e[0], e[1] = -e[1], e[2] = -e[2];
  }
}

// The mean and the principal axes (largest first, signs fixed) of the finite points;
// `sigma` their standard deviations. False when there is no finite point.
bool PrincipalAxes(vtkPolyData* cloud, double mean[3], double axes[3][3], double sigma[3])
{
  double sum[3] = { 0, 0, 0 }, p[3];
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    cloud->GetPoint(i, p);
    if (Finite(p))
    {
      sum[0] += p[0], sum[1] += p[1], sum[2] += p[2], ++count;
    }
  }
  if (count == 0)
  {
    return false;
  }
  double a[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
  for (int k = 0; k < 3; ++k)
  {
    mean[k] = sum[k] / count;
  }
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    cloud->GetPoint(i, p);
    for (int r = 0; Finite(p) && r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        a[r][c] += (p[r] - mean[r]) * (p[c] - mean[c]) / count;
      }
    }
  }
  double v[3][3], w[3];
  double* rowsA[3] = { a[0], a[1], a[2] };
  double* rowsV[3] = { v[0], v[1], v[2] };
  vtkMath::Jacobi(rowsA, w, rowsV); // eigenvalues in decreasing order, vectors in columns
  for (int j = 0; j < 3; ++j)
  {
    axes[j][0] = v[0][j], axes[j][1] = v[1][j], axes[j][2] = v[2][j];
    FixSign(axes[j]);
    sigma[j] = std::sqrt(std::max(0.0, w[j]));
  }
  return true;
}

// The median distance from a point to its nearest other point, over at most 2000 points
// taken at a fixed stride (0 when every sampled point has a duplicate or there are none).
double MedianSpacing(vtkPolyData* cloud)
{
  const vtkIdType n = cloud->GetNumberOfPoints();
  if (n < 2)
  {
    return 0.0;
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  std::vector<double> d;
  for (vtkIdType i = 0; i < n; i += std::max<vtkIdType>(1, n / 2000))
  {
    double p[3], q[3];
    cloud->GetPoint(i, p);
    if (!Finite(p))
    {
      continue;
    }
    locator->FindClosestNPoints(2, p, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      cloud->GetPoint(ids->GetId(k), q);
      const double dist = std::sqrt(vtkMath::Distance2BetweenPoints(p, q));
      if (ids->GetId(k) != i && dist > 0.0 && std::isfinite(dist))
      {
        d.push_back(dist);
      }
    }
  }
  if (d.empty())
  {
    return 0.0;
  }
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

// The camera frame fitted to the finite points seen along `view` (towards the camera).
void FitToPoints(vtkPolyData* cloud, const double mean[3], PictureView& v)
{
  double right[3], up[3];
  vtkMath::Cross(v.Up, v.Direction, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(v.Direction, right, up);
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    if (!Finite(p))
    {
      continue;
    }
    const double d[3] = { p[0] - mean[0], p[1] - mean[1], p[2] - mean[2] };
    const double x[3] = { Dot(d, right), Dot(d, up), Dot(d, v.Direction) };
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], x[k]);
      hi[k] = std::max(hi[k], x[k]);
    }
  }
  const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  v.ParallelScale = extent > 0.0 ? 0.5 * extent * 1.06 : 1.0; // a 3% margin on each side
  const double back = hi[2] + std::max(extent, 1.0);
  for (int k = 0; k < 3; ++k)
  {
    v.Focal[k] = mean[k] + cx * right[k] + cy * up[k];
    v.Position[k] = v.Focal[k] + back * v.Direction[k];
  }
}
}

//------------------------------------------------------------------------------
PictureView ChoosePictureView(vtkPolyData* cloud, int pixels)
{
  PictureView v;
  double mean[3], axes[3][3], sigma[3];
  if (!cloud || !PrincipalAxes(cloud, mean, axes, sigma))
  {
    return v;
  }
  v.Flat = sigma[2] < 0.15 * sigma[0];
  if (v.Flat)
  {
    // From above at 35 degrees, 60 degrees round from the long axis; up is the plane
    // normal pointing to +z (the data's own up when it has a clear one).
    double* n = axes[2];
    if (std::fabs(n[2]) >= 0.1 && n[2] < 0.0)
    {
      n[0] = -n[0], n[1] = -n[1], n[2] = -n[2];
    }
    const double elevation = vtkMath::RadiansFromDegrees(35.0);
    for (int k = 0; k < 3; ++k)
    {
      const double across = 0.5 * axes[0][k] + 0.866 * axes[1][k];
      v.Direction[k] = std::cos(elevation) * across + std::sin(elevation) * n[k];
      v.Up[k] = n[k];
    }
  }
  else if (cloud->GetFieldData() && cloud->GetFieldData()->GetAbstractArray("LASOrigin"))
  {
    // An object in a LAS frame (z is up by the specification): seen from the -y side,
    // turned 30 degrees round and raised 25 degrees, +z up.
    const double a = vtkMath::RadiansFromDegrees(30.0), e = vtkMath::RadiansFromDegrees(25.0);
    const double d[3] = { std::sin(a) * std::cos(e), -std::cos(a) * std::cos(e), std::sin(e) };
    std::copy(d, d + 3, v.Direction);
    v.Up[0] = 0.0, v.Up[1] = 0.0, v.Up[2] = 1.0;
  }
  else
  {
    // An object: the mesh viewers' convention (+y up, seen from +z), turned 30 degrees
    // round and raised 25 degrees.
    const double a = vtkMath::RadiansFromDegrees(30.0), e = vtkMath::RadiansFromDegrees(25.0);
    const double d[3] = { std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e) };
    std::copy(d, d + 3, v.Direction);
    v.Up[0] = 0.0, v.Up[1] = 1.0, v.Up[2] = 0.0;
  }
  vtkMath::Normalize(v.Direction);
  FitToPoints(cloud, mean, v);
  v.Spacing = MedianSpacing(cloud);
  v.ParallelScale += v.Spacing; // room for the half-width of the squares on the rim
  // Squares 2 spacings wide cover a blue-noise surface without gaps; 1 to 48 pixels.
  const double pixelsPerUnit = pixels / (2.0 * v.ParallelScale);
  v.PointSize = std::min(48.0, std::max(1.0, 2.0 * v.Spacing * pixelsPerUnit));
  return v;
}

//------------------------------------------------------------------------------
namespace
{
// Normals for the lighting of a cloud without them: the PCA plane of each point's 16
// nearest neighbours, unoriented (PictureCloud turns them to the camera). Nullptr when a
// coordinate is not finite (the locator needs finite bounds) or there are too few points.
vtkSmartPointer<vtkDataArray> EstimateNormals(vtkPolyData* cloud)
{
  if (cloud->GetNumberOfPoints() < 3)
  {
    return nullptr;
  }
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    if (!Finite(p))
    {
      return nullptr;
    }
  }
  vtkNew<vtkPolyData> points;
  points->SetPoints(cloud->GetPoints());
  vtkNew<vtkPCANormalEstimation> pca;
  pca->SetInputData(points);
  pca->SetSampleSize(16);
  pca->SetNormalOrientationToAsComputed();
  pca->Update();
  vtkDataArray* normals = pca->GetOutput()->GetPointData()->GetArray("PCANormals");
  return normals && normals->GetNumberOfTuples() == cloud->GetNumberOfPoints() ? normals
                                                                                : nullptr;
}

// What is drawn: the points, one vertex each; the normals turned towards the camera
// (a point is lit from its front: points have no back face); the colours.
vtkSmartPointer<vtkPolyData> PictureCloud(
  vtkPolyData* cloud, const PictureView& view, const std::string& colorBy)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  const vtkIdType n = cloud->GetNumberOfPoints();
  out->SetPoints(cloud->GetPoints());
  vtkNew<vtkCellArray> verts;
  verts->AllocateExact(n, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  out->SetVerts(verts);
  vtkSmartPointer<vtkDataArray> normals = cloud->GetPointData()->GetArray("Normals");
  if (!ColorByProblem(cloud, "Normals").empty())
  {
    normals = EstimateNormals(cloud);
  }
  if (normals)
  {
    vtkNew<vtkFloatArray> facing;
    facing->SetName("Normals");
    facing->SetNumberOfComponents(3);
    facing->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double v[3];
      normals->GetTuple(i, v);
      const double s = Dot(v, view.Direction) < 0.0 ? -1.0 : 1.0;
      facing->SetTuple3(i, s * v[0], s * v[1], s * v[2]);
    }
    out->GetPointData()->SetNormals(facing);
  }
  // Elevation: z when the picture's up is within 30 degrees of it (LiDAR's heights).
  const double z[3] = { 0.0, 0.0, 1.0 };
  const bool zUp = view.Up[2] > std::cos(vtkMath::RadiansFromDegrees(30.0));
  if (auto colors = ComputeCloudColors(cloud, colorBy, zUp ? z : view.Up))
  {
    out->GetPointData()->SetScalars(colors);
  }
  return out;
}

// One light above and to the left of the camera, moving with it.
void AddLight(vtkRenderer* renderer)
{
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(-0.5, 0.8, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(light);
}
}

//------------------------------------------------------------------------------
std::string RenderCloudPicture(
  vtkPolyData* cloud, const PictureDisplay* display, const std::string& colorBy)
{
  const int pixels = 800;
  const PictureView view = ChoosePictureView(cloud, pixels);
  const std::string coloring = colorBy.empty() ? DefaultColorBy(cloud, view.Flat) : colorBy;
  if (!cloud || !ColorByProblem(cloud, coloring).empty())
  {
    return std::string();
  }
  vtkSmartPointer<vtkPolyData> drawn = PictureCloud(cloud, view, coloring);
  const bool lit = drawn->GetPointData()->GetNormals() != nullptr;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(drawn);
  mapper->SetScalarVisibility(drawn->GetPointData()->GetScalars() != nullptr);
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  double neutral[3];
  NeutralColor(neutral);
  actor->GetProperty()->SetColor(neutral);
  actor->GetProperty()->SetPointSize(static_cast<float>(view.PointSize));
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetSpecular(0.0);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  AddLight(renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkEDLShading> edl;
  if (!lit)
  {
    // Points without normals (none could be estimated) are not lit: eye-dome lighting
    // shades them by depth.
    edl->SetDelegatePass(steps);
    renderer->SetPass(edl);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(view.Focal);
  camera->SetPosition(view.Position);
  camera->SetViewUp(view.Up);
  camera->OrthogonalizeViewUp();
  camera->SetParallelScale(view.ParallelScale);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkRenderWindow> window;
  if (display && display->GetConnection())
  {
    window->SetDisplayId(display->GetConnection());
  }
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(pixels, pixels);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0)
  {
    return std::string();
  }
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
    static_cast<size_t>(bytes->GetNumberOfValues()));
}

//------------------------------------------------------------------------------
bool WriteCloudPicture(vtkPolyData* cloud, const std::string& png, const std::string& colorBy)
{
  const std::string bytes = RenderCloudPicture(cloud, nullptr, colorBy);
  if (bytes.empty())
  {
    return false;
  }
  std::ofstream out(png, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  return static_cast<bool>(out);
}
}
