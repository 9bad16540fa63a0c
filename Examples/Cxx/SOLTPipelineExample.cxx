// SPDX-License-Identifier: BSD-3-Clause
// solt-pipeline: the whole SOLT pipeline from a C++ VTK application.
//   solt-pipeline INPUT.ply|.vtp OUTPUT_DIR [TARGET_POINTS] [--no-picture]
// Reads a point cloud (existing cells are ignored), builds its SOLT surface, resamples it
// to TARGET_POINTS blue-noise points (default: the input count), measures the result
// against the input and writes OUTPUT_DIR/<name>-solt.vtp (surface),
// OUTPUT_DIR/<name>-resampled.vtp (cloud) and OUTPUT_DIR/<name>-resampled.png (picture;
// needs an X display, e.g. xvfb-run). Exits non-zero with one line on any failure.
#include "CloudPicture.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkResamplingMetrics.h"
#include "vtkSOLTSurface.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <cstdlib>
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

bool Write(vtkPolyData* data, const std::string& path)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  // Inline binary, not VTK's default appended raw data: Debian 12's patched expat (2.5.0
  // +deb12u5, the 2.6 reparse deferral) makes VTK's readers reject appended files.
  writer->SetDataModeToBinary();
  return writer->Write() == 1;
}

double Seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}

int main(int argc, char* argv[])
{
  bool picture = true;
  std::string args[3];
  int count = 0;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if (arg == "--no-picture")
    {
      picture = false;
    }
    else if (count < 3)
    {
      args[count++] = arg;
    }
    else
    {
      count = 4;
    }
  }
  if (count < 2 || count > 3)
  {
    std::cerr << "usage: solt-pipeline INPUT.ply|.vtp OUTPUT_DIR [TARGET_POINTS] [--no-picture]\n";
    return 2;
  }
  const std::string input = args[0], dir = args[1];
  if (!std::ifstream(input).good())
  {
    std::cerr << "solt-pipeline: cannot read " << input << "\n";
    return 1;
  }
  auto data = Read(input);
  if (!data || data->GetNumberOfPoints() < 3)
  {
    std::cerr << "solt-pipeline: " << input << " is not a PLY/VTP file with at least 3 points\n";
    return 1;
  }
  long long target = data->GetNumberOfPoints();
  if (count == 3)
  {
    char* end = nullptr;
    target = std::strtoll(args[2].c_str(), &end, 10);
    if (!end || *end != '\0' || target <= 0)
    {
      std::cerr << "solt-pipeline: TARGET_POINTS must be a positive integer, not '" << args[2] << "'\n";
      return 2;
    }
  }
  std::string name = input.substr(input.find_last_of('/') + 1);
  name = name.substr(0, name.find_last_of('.'));

  vtkNew<vtkPolyData> cloud; // the points only: existing cells are not needed
  cloud->SetPoints(data->GetPoints());
  cloud->GetPointData()->PassData(data->GetPointData());
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);
  auto t0 = std::chrono::steady_clock::now();
  solt->Update();
  const double soltTime = Seconds(t0);
  vtkNew<vtkBlueNoiseResampler> resampler;
  resampler->SetInputConnection(solt->GetOutputPort());
  resampler->SetTargetNumberOfPoints(target);
  t0 = std::chrono::steady_clock::now();
  resampler->Update();
  const double resampleTime = Seconds(t0);
  vtkPolyData* resampled = resampler->GetOutput();
  if (resampled->GetNumberOfPoints() == 0)
  {
    std::cerr << "solt-pipeline: resampling produced no points\n";
    return 1;
  }
  vtkNew<vtkResamplingMetrics> metrics;
  metrics->SetReferenceData(data); // the input itself: its triangles too when it has any
  metrics->SetResultConnection(resampler->GetOutputPort());
  metrics->Update();
  vtkTable* m = vtkTable::SafeDownCast(metrics->GetOutputDataObject(0));
  auto value = [m](const char* col) { return m->GetValueByName(0, col).ToDouble(); };

  std::cout << input << ": " << cloud->GetNumberOfPoints() << " points -> "
            << solt->GetOutput()->GetNumberOfCells() << " SOLT triangles in " << soltTime
            << " s -> " << resampled->GetNumberOfPoints() << " blue-noise points in "
            << resampleTime << " s\n"
            << "  uniformity " << value("Uniformity") << "%, Chamfer "
            << value("ChamferDistancePercent") << "% and Hausdorff "
            << value("HausdorffDistancePercent") << "% of the diagonal, relative radius "
            << value("RelativeRadius") << "\n";
  const std::string surfacePath = dir + "/" + name + "-solt.vtp";
  const std::string cloudPath = dir + "/" + name + "-resampled.vtp";
  const std::string picturePath = dir + "/" + name + "-resampled.png";
  if (!Write(solt->GetOutput(), surfacePath) || !Write(resampled, cloudPath))
  {
    std::cerr << "solt-pipeline: cannot write into " << dir << "\n";
    return 1;
  }
  std::cout << "wrote " << surfacePath << "\nwrote " << cloudPath << "\n";
  if (picture)
  {
    if (!solt_cli::WriteCloudPicture(resampled, picturePath))
    {
      std::cerr << "solt-pipeline: cannot write " << picturePath << "\n";
      return 1;
    }
    std::cout << "wrote " << picturePath << "\n";
  }
  return 0;
}
