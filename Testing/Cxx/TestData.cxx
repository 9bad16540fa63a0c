// SPDX-License-Identifier: BSD-3-Clause
#include "TestData.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"

#include <cstdlib>
#include <fstream>

namespace solt_test
{
std::string DataPath(const std::string& file)
{
  return std::string(SOLT_TEST_DATA_DIR) + "/" + file;
}

std::string SharedDataPath(const std::string& file)
{
  const char* env = std::getenv("SOLT_SHARED_DATA");
  const std::string path = std::string(env ? env : SOLT_SHARED_DATA_DIR) + "/" + file;
  return std::ifstream(path).good() ? path : std::string();
}

std::string BaselinePath(const std::string& file)
{
  return std::string(SOLT_TEST_DATA_DIR) + "/Baseline/" + file;
}

std::string OutputPath(const std::string& file)
{
  return std::string(SOLT_TEST_OUTPUT_DIR) + "/" + file;
}

vtkSmartPointer<vtkPolyData> ReadPLY(const std::string& path)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> result = reader->GetOutput();
  return result;
}

vtkSmartPointer<vtkPolyData> CloudOf(const std::vector<double>& xyz, double offset)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(xyz.size() / 3));
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    pts->SetPoint(i, xyz[3 * i] + offset, xyz[3 * i + 1] + offset, xyz[3 * i + 2] + offset);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  return pd;
}
}
