// SPDX-License-Identifier: BSD-3-Clause
#include "CloudColoring.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace solt_cli
{
namespace
{
using RGB = std::array<double, 3>;

// Viridis (matplotlib's perceptually uniform map) sampled at 9 evenly spaced stops.
const RGB Viridis[9] = { { 0.267, 0.005, 0.329 }, { 0.279, 0.175, 0.483 },
  { 0.230, 0.322, 0.546 }, { 0.173, 0.449, 0.558 }, { 0.128, 0.567, 0.551 },
  { 0.135, 0.659, 0.518 }, { 0.267, 0.749, 0.441 }, { 0.478, 0.821, 0.318 },
  { 0.993, 0.906, 0.144 } };

// The ASPRS LAS 1.4 standard classes 0..18.
const RGB Classes[19] = { { 0.55, 0.55, 0.60 }, { 0.72, 0.72, 0.72 }, { 0.60, 0.42, 0.22 },
  { 0.60, 0.85, 0.45 }, { 0.30, 0.70, 0.25 }, { 0.10, 0.45, 0.15 }, { 0.88, 0.22, 0.15 },
  { 0.85, 0.20, 0.75 }, { 0.95, 0.85, 0.30 }, { 0.15, 0.40, 0.85 }, { 0.50, 0.25, 0.60 },
  { 0.30, 0.30, 0.30 }, { 0.95, 0.60, 0.70 }, { 0.55, 0.90, 0.90 }, { 0.00, 0.65, 0.70 },
  { 0.40, 0.20, 0.10 }, { 0.75, 0.75, 0.20 }, { 0.98, 0.80, 0.10 }, { 1.00, 0.45, 0.60 } };

// Other values: a 10-colour qualitative cycle (Tableau 10).
const RGB Cycle[10] = { { 0.12, 0.47, 0.71 }, { 1.00, 0.50, 0.05 }, { 0.17, 0.63, 0.17 },
  { 0.84, 0.15, 0.16 }, { 0.58, 0.40, 0.74 }, { 0.55, 0.34, 0.29 }, { 0.89, 0.47, 0.76 },
  { 0.50, 0.50, 0.50 }, { 0.74, 0.74, 0.13 }, { 0.09, 0.75, 0.81 } };

const RGB Neutral = { 0.82, 0.78, 0.70 };

RGB Perceptual(double t)
{
  t = std::isfinite(t) ? std::min(1.0, std::max(0.0, t)) * 8.0 : 0.0;
  const int i = std::min(7, static_cast<int>(t));
  const double f = t - i;
  RGB c;
  for (int k = 0; k < 3; ++k)
  {
    c[k] = (1.0 - f) * Viridis[i][k] + f * Viridis[i + 1][k];
  }
  return c;
}

void Put(vtkUnsignedCharArray* out, vtkIdType i, const RGB& c)
{
  for (int k = 0; k < 3; ++k)
  {
    out->SetValue(3 * i + k, static_cast<unsigned char>(std::lround(255.0 * c[k])));
  }
}

// The 2nd and 98th percentiles of the finite values (lo == hi when they are all equal).
void RobustRange(const std::vector<double>& values, double& lo, double& hi)
{
  std::vector<double> v;
  v.reserve(values.size());
  std::copy_if(values.begin(), values.end(), std::back_inserter(v),
    [](double x) { return std::isfinite(x); });
  lo = hi = 0.0;
  if (v.empty())
  {
    return;
  }
  const size_t a = static_cast<size_t>(0.02 * (v.size() - 1));
  const size_t b = static_cast<size_t>(0.98 * (v.size() - 1));
  std::nth_element(v.begin(), v.begin() + a, v.end());
  lo = v[a];
  std::nth_element(v.begin(), v.begin() + b, v.end());
  hi = v[b];
}

// `values` through `map` over their robust range.
template <typename Map>
void MapRange(vtkUnsignedCharArray* out, const std::vector<double>& values, Map map)
{
  double lo, hi;
  RobustRange(values, lo, hi);
  const double span = hi > lo ? hi - lo : 1.0;
  for (size_t i = 0; i < values.size(); ++i)
  {
    Put(out, static_cast<vtkIdType>(i), map((values[i] - lo) / span));
  }
}

// The value of each tuple, or its magnitude.
std::vector<double> Magnitudes(vtkDataArray* array)
{
  std::vector<double> v(static_cast<size_t>(array->GetNumberOfTuples()));
  const int comps = array->GetNumberOfComponents();
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    double sum = 0.0;
    for (int k = 0; k < comps; ++k)
    {
      const double x = array->GetComponent(i, k);
      sum += comps == 1 ? x : x * x;
    }
    v[static_cast<size_t>(i)] = comps == 1 ? sum : std::sqrt(sum);
  }
  return v;
}

void OwnColors(vtkUnsignedCharArray* out, vtkDataArray* array)
{
  const vtkIdType n = array->GetNumberOfTuples();
  double largest = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double x = array->GetComponent(i, k);
      largest = std::isfinite(x) ? std::max(largest, x) : largest;
    }
  }
  const bool real = array->GetDataType() == VTK_FLOAT || array->GetDataType() == VTK_DOUBLE;
  const double scale = array->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0
    : real && largest <= 1.0                                      ? 255.0
    : largest > 255.0                                             ? 1.0 / 257.0
                                                                  : 1.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double x = array->GetComponent(i, k) * scale;
      const double clamped = std::isfinite(x) ? std::min(255.0, std::max(0.0, x)) : 0.0;
      out->SetValue(3 * i + k, static_cast<unsigned char>(std::lround(clamped)));
    }
  }
}

void Categories(vtkUnsignedCharArray* out, vtkDataArray* array)
{
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    const double x = array->GetComponent(i, 0);
    const long long c = std::isfinite(x) ? std::llround(x) : 0;
    Put(out, i, c >= 0 && c < 19 ? Classes[c] : Cycle[((c % 10) + 10) % 10]);
  }
}

vtkDataArray* Find(vtkPolyData* cloud, const std::string& name)
{
  vtkPointData* pd = cloud->GetPointData();
  vtkDataArray* array = pd->GetArray(name.c_str());
  if (!array && name == "Colors")
  {
    array = pd->GetArray("RGB");
  }
  return array;
}
}

//------------------------------------------------------------------------------
void NeutralColor(double rgb[3])
{
  std::copy(Neutral.begin(), Neutral.end(), rgb);
}

//------------------------------------------------------------------------------
std::string ColorByProblem(vtkPolyData* cloud, const std::string& name)
{
  if (name == "none" || name == "Elevation")
  {
    return std::string();
  }
  vtkDataArray* array = cloud ? Find(cloud, name) : nullptr;
  if (array && (name != "Colors" || array->GetNumberOfComponents() >= 3) &&
    (name != "Normals" || array->GetNumberOfComponents() == 3))
  {
    return std::string();
  }
  std::string names;
  vtkPointData* pd = cloud ? cloud->GetPointData() : nullptr;
  for (int i = 0; pd && i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    if (a && a->GetName())
    {
      names += std::string(a->GetName()) + ", ";
    }
  }
  const std::string why = array ? "has the point array '" + name + "' with " +
      std::to_string(array->GetNumberOfComponents()) + " component(s), which cannot colour it"
                                : "has no point array '" + name + "'";
  return "--color-by " + name + ": the cloud " + why + " (it can be coloured by " + names +
    "Elevation or none)";
}

//------------------------------------------------------------------------------
std::string DefaultColorBy(vtkPolyData* cloud, bool flat)
{
  if (ColorByProblem(cloud, "Colors").empty())
  {
    return "Colors";
  }
  return flat ? "Elevation" : "none";
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkUnsignedCharArray> ComputeCloudColors(
  vtkPolyData* cloud, const std::string& name, const double up[3])
{
  if (name == "none" || !ColorByProblem(cloud, name).empty())
  {
    return nullptr;
  }
  const vtkIdType n = cloud->GetNumberOfPoints();
  auto out = vtkSmartPointer<vtkUnsignedCharArray>::New();
  out->SetName("PictureColors");
  out->SetNumberOfComponents(3);
  out->SetNumberOfTuples(n);
  if (name == "Elevation")
  {
    std::vector<double> height(static_cast<size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      cloud->GetPoint(i, p);
      height[static_cast<size_t>(i)] = p[0] * up[0] + p[1] * up[1] + p[2] * up[2];
    }
    MapRange(out, height, Perceptual);
    return out;
  }
  vtkDataArray* array = Find(cloud, name);
  if (name == "Colors")
  {
    OwnColors(out, array);
  }
  else if (name == "Classification")
  {
    Categories(out, array);
  }
  else if (name == "Intensity")
  {
    MapRange(out, Magnitudes(array), [](double t) {
      t = std::isfinite(t) ? std::min(1.0, std::max(0.0, t)) : 0.0;
      return RGB{ t, t, t };
    });
  }
  else if (name == "Normals")
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      RGB c;
      for (int k = 0; k < 3; ++k)
      {
        const double x = std::fabs(array->GetComponent(i, k));
        c[k] = std::isfinite(x) ? std::min(1.0, x) : 0.0;
      }
      Put(out, i, c);
    }
  }
  else
  {
    MapRange(out, Magnitudes(array), Perceptual);
  }
  return out;
}
}
