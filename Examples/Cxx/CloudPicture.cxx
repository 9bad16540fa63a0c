// SPDX-License-Identifier: BSD-3-Clause
#include "CloudPicture.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <dlfcn.h>
#include <fstream>
#include <unistd.h>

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
std::string RenderCloudPicture(vtkPolyData* cloud, const PictureDisplay* display)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cloud);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.55, 0.25);
  actor->GetProperty()->SetPointSize(4);
  actor->GetProperty()->RenderPointsAsSpheresOn();
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  if (display && display->GetConnection())
  {
    window->SetDisplayId(display->GetConnection());
  }
  window->SetOffScreenRendering(1);
  window->SetSize(800, 800);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(25);
  renderer->ResetCamera();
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
bool WriteCloudPicture(vtkPolyData* cloud, const std::string& png)
{
  const std::string bytes = RenderCloudPicture(cloud);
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
