// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TriangleSoup.h
 * @brief The values that flow between SOLT's stages: a triangle soup (the surface the
 * samplers, the feature detection and the metrics read) and a sample set (what the
 * samplers produce). VTK-free; the filters fill them once from VTK data
 * (Filters/SOLTPolyDataSoup.h) and convert back.
 */
#ifndef solt_TriangleSoup_h
#define solt_TriangleSoup_h

#include "LargeAllocator.h"

#include <cstdint>
#include <vector>

namespace solt
{
/// Triangles on finite points. Points are stored relative to `Center` (double), so
/// clouds far from the origin keep their precision.
struct TriangleSoup
{
  using Index = std::int32_t;

  LargeVector<double> Points;   ///< 3 per point, minus Center
  double Center[3] = { 0.0, 0.0, 0.0 };
  LargeVector<Index> Triangles; ///< 3 point ids per triangle
  /// Per triangle: the sampling weight (1, or the SOLT's Multiplicity / 3, which undoes
  /// the overlap of the fans: every surface point is covered by about three of them).
  std::vector<double> Weights;
  /// Per triangle: the SOLT's Multiplicity clamped to 0..255 (255 when the source has
  /// none); `HasMultiplicity` tells which.
  std::vector<std::uint8_t> Multiplicity;
  bool HasMultiplicity = false;
  /// Per triangle: the source cell it came from (polygons are fan-triangulated).
  std::vector<std::int64_t> SourceCell;

  Index GetNumberOfPoints() const { return static_cast<Index>(this->Points.size() / 3); }
  std::int64_t GetNumberOfTriangles() const
  {
    return static_cast<std::int64_t>(this->Triangles.size() / 3);
  }
  const double* Point(std::int64_t i) const { return &this->Points[3 * static_cast<std::size_t>(i)]; }
  const Index* Triangle(std::int64_t t) const { return &this->Triangles[3 * static_cast<std::size_t>(t)]; }
};

/// Points on a TriangleSoup: position (the soup's frame), source triangle, barycentric
/// weights of its three vertices, and which samples are fixed (the feature samples).
struct SampleSet
{
  LargeVector<double> Positions;     ///< 3 per sample
  std::vector<std::int64_t> Triangle; ///< per sample
  std::vector<double> Barycentric;   ///< 3 per sample
  std::vector<std::uint8_t> Fixed;   ///< per sample, or empty: none fixed

  std::int64_t GetNumberOfSamples() const { return static_cast<std::int64_t>(this->Triangle.size()); }
  void Resize(std::int64_t n)
  {
    this->Positions.resize(3 * static_cast<std::size_t>(n));
    this->Triangle.resize(static_cast<std::size_t>(n));
    this->Barycentric.resize(3 * static_cast<std::size_t>(n));
  }
  void Append(const double x[3], std::int64_t t, const double w[3])
  {
    this->Positions.insert(this->Positions.end(), x, x + 3);
    this->Triangle.push_back(t);
    this->Barycentric.insert(this->Barycentric.end(), w, w + 3);
  }
};
} // namespace solt

#endif
