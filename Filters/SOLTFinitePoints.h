// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTFinitePoints.h
 * @brief (private) The finite points of a vtkPoints, compacted and translated in double
 * precision, shared by the SOLT filters.
 *
 * NaN/Inf points are left out (the caller warns with `Skipped`). Coordinates are
 * translated by the centre of the finite points' bounding box (or a given centre), so
 * clouds far from the origin (1e7 offsets) keep their precision in the VTK-free core.
 * When a few points lie so far from the rest that the box centre would cost the rest
 * their precision (a stray point at 1e16 beside a unit object: every coordinate rounded
 * to the box centre's ulp), the centre is the coordinate-wise median of the points
 * instead (of an evenly strided sample of at most 65,536 of them): taken when the box
 * centre is more than 1e4 interquartile widths from it.
 *
 * Optionally (`GatherInSpatialOrder`), the compact order is a spatial order that depends
 * only on the coordinates (Core/SpatialOrder.h): a computation on the compact points then
 * gives the same result for any order of the input points (up to exchanging exact
 * duplicates), and runs with the locality of a Morton curve. The median centre is then
 * sampled in that order too.
 */
#ifndef SOLTFinitePoints_h
#define SOLTFinitePoints_h

#include "Core/LargeAllocator.h"
#include "Core/SpatialOrder.h"

#include "vtkDataArray.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

struct SOLTFinitePoints
{
  /// The coordinate-wise median (of a strided sample) replaces the box centre when the
  /// box centre lies more than 1e4 interquartile widths from it (see the file comment).
  /// (XYZ holds the raw coordinates in compact order.)
  void UseMedianCentreIfFarFromBox()
  {
    const std::size_t n = this->Original.size();
    if (n < 4)
    {
      return;
    }
    const std::size_t step = MedianSampleStep(n);
    std::vector<double> sample;
    for (std::size_t i = 0; i < n; i += step)
    {
      sample.insert(sample.end(), &this->XYZ[3 * i], &this->XYZ[3 * i] + 3);
    }
    ChooseCentre(sample, this->Center);
  }

  /// The stride of the median centre's sample among n points in spatial order.
  static std::size_t MedianSampleStep(std::size_t n) { return std::max<std::size_t>(1, n / 65536); }

  /// center: the box centre on entry, replaced by the coordinate-wise median of sample
  /// (3 per point) when it lies more than 1e4 interquartile widths from it.
  static void ChooseCentre(const std::vector<double>& sample, double center[3])
  {
    double median[3], width = 0.0, offset = 0.0;
    std::vector<double> v;
    for (int c = 0; c < 3; ++c)
    {
      v.clear();
      for (std::size_t i = c; i < sample.size(); i += 3)
      {
        v.push_back(sample[i]);
      }
      if (v.size() < 4)
      {
        return;
      }
      const std::size_t q1 = v.size() / 4, q2 = v.size() / 2, q3 = (3 * v.size()) / 4;
      std::nth_element(v.begin(), v.begin() + q2, v.end());
      median[c] = v[q2];
      std::nth_element(v.begin(), v.begin() + q1, v.begin() + q2);
      std::nth_element(v.begin() + q2, v.begin() + q3, v.end());
      width = std::max(width, v[q3] - v[q1]);
      offset = std::max(offset, std::fabs(center[c] - median[c]));
    }
    if (offset > 1e4 * width && width > 0.0)
    {
      std::copy_n(median, 3, center);
    }
  }

  solt::LargeVector<double> XYZ;   // 3 per finite point, minus Center, in compact order
  std::vector<vtkIdType> Original; // compact id -> input id
  std::vector<vtkIdType> Compact;  // input id -> compact id, -1 for a NaN/Inf point
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Extent = 0.0; // largest side of the finite points' bounding box (inf on overflow)
  vtkIdType Skipped = 0;

  vtkIdType GetNumberOfPoints() const { return static_cast<vtkIdType>(this->Original.size()); }

  /// points may be null (no points). center: null for the finite points' own centre.
  void Gather(vtkPoints* points, const double* center = nullptr)
  {
    this->GatherInOrder(points, center, nullptr);
  }

  /// Gather with the compact points in spatial order (see the file comment); execution
  /// runs the code pass of the sort. box (xmin, ymin, zmin, xmax, ymax, zmax) and center,
  /// optional: a part of a larger cloud (a rank's points in a distributed run) ordered and
  /// translated as in the whole cloud, whose box and centre these are.
  void GatherInSpatialOrder(vtkPoints* points, const solt::Execution& execution,
    const double* box = nullptr, const double* center = nullptr)
  {
    this->Box = box;
    this->GatherInOrder(points, center, &execution);
    this->Box = nullptr;
  }

  /// Returns XYZ's pages to the system while nothing reads it (same buffer and address;
  /// its values are lost until RestoreXYZ).
  void ReleaseXYZ()
  {
    solt::ReleasePages(this->XYZ.data(), this->XYZ.size() * sizeof(double));
    this->XYZReleased = true;
  }

  /// After ReleaseXYZ: XYZ computed again, as the gather did, from the points it was
  /// gathered from (the same values). Does nothing otherwise.
  void RestoreXYZ(vtkPoints* points)
  {
    if (!this->XYZReleased)
    {
      return;
    }
    this->XYZReleased = false;
    vtkDataArray* in = points->GetData();
    double* xyz = this->XYZ.data();
    const vtkIdType* original = this->Original.data();
    const double* center = this->Center;
    vtkSMPTools::For(0, this->GetNumberOfPoints(), [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        double x[3];
        in->GetTuple(original[i], x); // as the gather read it, then the same shift
        for (int c = 0; c < 3; ++c)
        {
          xyz[3 * i + c] = x[c] - center[c];
        }
      }
    });
  }

private:
  const double* Box = nullptr; // the spatial order's box, during GatherInSpatialOrder
  bool XYZReleased = false;

  // Original: the finite input ids in spatial order (execution given) or in input order;
  // XYZ: their raw coordinates in that order.
  void GatherFinite(vtkPoints* points, const solt::Execution* execution, double lo[3],
    double hi[3])
  {
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    this->Original.clear();
    this->Original.reserve(n);
    this->XYZ.clear();
    this->XYZ.reserve(3 * static_cast<std::size_t>(n));
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = VTK_DOUBLE_MAX;
      hi[c] = VTK_DOUBLE_MIN;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3];
      points->GetPoint(i, x);
      if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
      {
        this->Original.push_back(i);
        for (int c = 0; c < 3; ++c)
        {
          this->XYZ.push_back(x[c]);
          lo[c] = std::min(lo[c], x[c]);
          hi[c] = std::max(hi[c], x[c]);
        }
      }
    }
    if (execution)
    {
      const std::size_t m = this->Original.size();
      solt::LargeVector<std::int64_t> order;
      solt::SpatialOrder(
        this->XYZ.data(), static_cast<std::int64_t>(m), order, *execution, this->Box);
      // The input ids in rank order are written over `order` (a huge-page buffer; a fresh
      // vector of 4 KiB pages would cost a page fault per 512 points), then copied back.
      solt::LargeVector<double> sorted(3 * m);
      execution->For(0, static_cast<std::int64_t>(m), [&](std::int64_t r0, std::int64_t r1) {
        for (std::int64_t r = r0; r < r1; ++r)
        {
          std::copy_n(this->XYZ.data() + 3 * order[r], 3, sorted.data() + 3 * r);
          order[r] = this->Original[order[r]];
        }
      });
      std::copy(order.begin(), order.end(), this->Original.begin());
      this->XYZ.swap(sorted);
    }
    this->Compact.assign(n, -1);
    const vtkIdType* original = this->Original.data();
    vtkIdType* compact = this->Compact.data();
    auto fill = [original, compact](std::int64_t r0, std::int64_t r1) {
      for (std::int64_t r = r0; r < r1; ++r)
      {
        compact[original[r]] = static_cast<vtkIdType>(r); // distinct slots: any split
      }
    };
    const auto m = static_cast<std::int64_t>(this->Original.size());
    execution ? execution->For(0, m, fill) : fill(0, m);
  }

  void GatherInOrder(vtkPoints* points, const double* center, const solt::Execution* execution)
  {
    const vtkIdType n = points ? points->GetNumberOfPoints() : 0;
    double lo[3], hi[3];
    this->GatherFinite(points, execution, lo, hi);
    this->Skipped = n - this->GetNumberOfPoints();
    this->Extent = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const bool any = lo[c] <= hi[c];
      this->Center[c] = center ? center[c] : (any ? 0.5 * (lo[c] + hi[c]) : 0.0);
      this->Extent = any ? std::max(this->Extent, hi[c] - lo[c]) : this->Extent;
    }
    if (!center)
    {
      this->UseMedianCentreIfFarFromBox();
    }
    for (std::size_t i = 0; i < this->Original.size(); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->XYZ[3 * i + c] -= this->Center[c];
      }
    }
  }
};

#endif
