// SPDX-License-Identifier: BSD-3-Clause
// Runs the remote-module build of vtkSOLTSurface on a small sphere: exit 0 on success.
#include "vtkSOLTSurface.h"

#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>

int main()
{
  vtkNew<vtkPoints> pts;
  const int n = 500;
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z), a = 2.39996323 * i;
    pts->InsertNextPoint(r * std::cos(a), r * std::sin(a), z);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);
  solt->Update();
  const vtkIdType tris = solt->GetOutput()->GetNumberOfCells();
  std::cout << "remote-module build of SOLT::Filters: " << tris << " triangles\n";
  return tris > n ? 0 : 1;
}
