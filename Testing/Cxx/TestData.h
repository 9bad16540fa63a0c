// SPDX-License-Identifier: BSD-3-Clause
// Where the tests find their data, a PLY reader, and clouds made from coordinates.
#ifndef solt_TestData_h
#define solt_TestData_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

namespace solt_test
{
/// Testing/Data of the source tree (CC0 files committed with the project).
std::string DataPath(const std::string& file);
/// ../shared/data (or $SOLT_SHARED_DATA); empty string when the file is absent.
std::string SharedDataPath(const std::string& file);
/// Testing/Data/Baseline of the source tree.
std::string BaselinePath(const std::string& file);
/// Folder for test outputs (produced images, difference images, metrics).
std::string OutputPath(const std::string& file);
/// Reads a PLY file (points, and triangles when present).
vtkSmartPointer<vtkPolyData> ReadPLY(const std::string& path);
/// A cloud of double points, no cells, from 3n coordinates, each shifted by `offset`.
vtkSmartPointer<vtkPolyData> CloudOf(const std::vector<double>& xyz, double offset = 0.0);
}

#endif
