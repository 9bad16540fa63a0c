// SPDX-License-Identifier: BSD-3-Clause
#include "CloudPicture.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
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

namespace solt_cli
{
//------------------------------------------------------------------------------
std::string PictureDisplayProblem()
{
  vtkNew<vtkRenderWindow> probe; // the factory's window; it connects only when rendering
  if (std::string(probe->GetClassName()) != "vtkXOpenGLRenderWindow")
  {
    return std::string(); // EGL, OSMesa, ...: no X display involved
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    return "--picture needs an X display (DISPLAY is not set; run under xvfb-run -a)";
  }
  // libX11 through dlopen: VTK has it loaded already, and the tool needs no X headers.
  void* x11 = ::dlopen("libX11.so.6", RTLD_NOW | RTLD_LOCAL);
  if (!x11)
  {
    return std::string(); // cannot probe: leave it to VTK
  }
  using OpenDisplay = void* (*)(const char*);
  using CloseDisplay = int (*)(void*);
  using QueryExtension = int (*)(void*, const char*, int*, int*, int*);
  auto open = reinterpret_cast<OpenDisplay>(::dlsym(x11, "XOpenDisplay"));
  auto close = reinterpret_cast<CloseDisplay>(::dlsym(x11, "XCloseDisplay"));
  auto query = reinterpret_cast<QueryExtension>(::dlsym(x11, "XQueryExtension"));
  std::string problem;
  if (open && close && query)
  {
    void* connection = open(display);
    int opcode = 0, event = 0, error = 0;
    if (!connection)
    {
      problem = "--picture: cannot open the X display '" + std::string(display) +
        "' (DISPLAY); start an X server or run under xvfb-run -a";
    }
    else if (!query(connection, "GLX", &opcode, &event, &error))
    {
      problem = "--picture: the X display '" + std::string(display) +
        "' has no GLX extension, VTK cannot render on it";
    }
    if (connection)
    {
      close(connection);
    }
  }
  ::dlclose(x11);
  // VTK renders on a context older than the OpenGL 3.2 it needs, and crashes.
  probe->SetOffScreenRendering(1);
  if (problem.empty() && !probe->SupportsOpenGL())
  {
    problem = "--picture: the X display '" + std::string(display) +
      "' gives no OpenGL 3.2 context, VTK cannot render on it";
  }
  return problem;
}

//------------------------------------------------------------------------------
std::string RenderCloudPicture(vtkPolyData* cloud)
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
