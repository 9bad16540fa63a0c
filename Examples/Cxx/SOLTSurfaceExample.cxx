// SPDX-License-Identifier: BSD-3-Clause
// solt-surface: triangulate a point cloud with vtkSOLTSurface, from a C++ VTK application.
//   solt-surface INPUT.ply|.vtp OUTPUT.vtp [PICTURE.png]
// The picture needs an X display (run under xvfb-run on a headless machine).
#include "vtkSOLTSurface.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  vtkSmartPointer<vtkPolyData> data;
  if (EndsWith(path, ".ply"))
  {
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutput();
  }
  else if (EndsWith(path, ".vtp"))
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutput();
  }
  return data;
}

bool Render(vtkPolyData* surface, const std::string& png)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.75, 0.55);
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
  writer->SetFileName(png.c_str());
  writer->Write();
  return std::ifstream(png).good();
}
}

int main(int argc, char* argv[])
{
  if (argc < 3 || argc > 4)
  {
    std::cerr << "usage: solt-surface INPUT.ply|.vtp OUTPUT.vtp [PICTURE.png]\n";
    return 2;
  }
  const std::string input = argv[1], output = argv[2];
  if (!std::ifstream(input).good())
  {
    std::cerr << "solt-surface: cannot read " << input << "\n";
    return 1;
  }
  auto cloud = Read(input);
  if (!cloud || cloud->GetNumberOfPoints() == 0)
  {
    std::cerr << "solt-surface: " << input << " is not a PLY/VTP file with points\n";
    return 1;
  }
  vtkNew<vtkPolyData> points; // the cloud only: existing cells are not needed
  points->SetPoints(cloud->GetPoints());
  points->GetPointData()->PassData(cloud->GetPointData());

  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(points);
  const auto t0 = std::chrono::steady_clock::now();
  solt->Update();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  vtkPolyData* surface = solt->GetOutput();
  std::cout << input << ": " << surface->GetNumberOfPoints() << " points -> "
            << surface->GetNumberOfCells() << " SOLT triangles in " << seconds << " s"
            << " (neighbours " << solt->GetNeighborsTime() << ", PCA "
            << solt->GetTangentPlaneTime() << ", fans " << solt->GetFanTime() << ", merge "
            << solt->GetMergeTime() << ", orientation " << solt->GetOrientationTime() << ")\n";

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(surface);
  writer->SetFileName(output.c_str());
  if (!writer->Write())
  {
    std::cerr << "solt-surface: cannot write " << output << "\n";
    return 1;
  }
  std::cout << "wrote " << output << "\n";
  if (argc == 4)
  {
    if (!Render(surface, argv[3]))
    {
      std::cerr << "solt-surface: cannot write " << argv[3] << "\n";
      return 1;
    }
    std::cout << "wrote " << argv[3] << "\n";
  }
  return 0;
}
