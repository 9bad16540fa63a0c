// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTPolyDataSoup.h
 * @brief (private) A vtkPolyData's polygons as the core's TriangleSoup: the one place the
 * SOLT filters gather a surface from VTK data.
 *
 * Points: the finite ones (SOLTFinitePoints: NaN/Inf left out, translated by the centre of
 * their bounding box or a given centre). Triangles: every polygon fan-triangulated
 * (vertices and lines are ignored); a triangle with a left-out vertex is skipped and
 * counted, and so is a polygon naming a point id the input does not have (InvalidCells). Per triangle: its source cell id (verts and lines come first in VTK's cell
 * numbering), the `Multiplicity` cell array clamped to 0..255 (255 without it), and the
 * sampling weight Multiplicity / 3 when `multiplicityWeights` is on and the array exists
 * (1 otherwise). With `CellMultiplicityOnly` on, the array counts only when it has one
 * tuple per cell (else as if absent) and is read as its first component. With
 * `ImplicitSourceCells` on, a surface of triangles only (every polygon a triangle on
 * finite, valid points: a SOLT or a triangulated mesh) leaves Soup.SourceCell empty, since
 * triangle t is then cell FirstSourceCell + t (8 bytes per triangle less); SourceCellOf
 * reads either form.
 *
 * Any other vtkPointSet gives its points and no triangles.
 */
#ifndef SOLTPolyDataSoup_h
#define SOLTPolyDataSoup_h

#include "Core/TriangleSoup.h"
#include "SOLTFinitePoints.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

struct SOLTPolyDataSoup
{
  solt::TriangleSoup Soup;
  std::vector<vtkIdType> Original; ///< soup point -> input point id
  std::vector<vtkIdType> Compact;  ///< input point id -> soup point, -1 when left out
  vtkIdType SkippedPoints = 0;     ///< NaN/Inf points
  vtkIdType SkippedTriangles = 0;  ///< triangles on them
  vtkIdType InvalidCells = 0;      ///< polygons naming a point the input does not have
  double Extent = 0.0;             ///< largest side of the finite points' bounding box
  /// Option (default off): ignore a `Multiplicity` array without one tuple per cell, read
  /// component 0 of one that has (the metrics' reading of a reference of any origin).
  bool CellMultiplicityOnly = false;
  /// Option (default off): no Soup.SourceCell when it would be FirstSourceCell + t for
  /// every triangle t. For a caller that reads the source cells through SourceCellOf only
  /// and appends no triangle to the soup.
  bool ImplicitSourceCells = false;
  vtkIdType FirstSourceCell = 0; ///< with an empty Soup.SourceCell: triangle t's cell - t

  /// The input cell triangle t comes from.
  vtkIdType SourceCellOf(std::int64_t t) const
  {
    return this->Soup.SourceCell.empty() ? this->FirstSourceCell + static_cast<vtkIdType>(t)
                                         : static_cast<vtkIdType>(this->Soup.SourceCell[t]);
  }

  /// input may have no polygons (an empty soup). center: null for the points' own centre.
  void Gather(vtkPointSet* input, bool multiplicityWeights, const double* center = nullptr)
  {
    SOLTFinitePoints finite;
    finite.Gather(input->GetPoints(), center);
    this->Soup = solt::TriangleSoup();
    this->Soup.Points.swap(finite.XYZ);
    std::copy_n(finite.Center, 3, this->Soup.Center);
    this->Original.swap(finite.Original);
    this->Compact.swap(finite.Compact);
    this->SkippedPoints = finite.Skipped;
    this->Extent = finite.Extent;
    this->SkippedTriangles = this->InvalidCells = 0;
    this->FirstSourceCell = 0;
    vtkPolyData* polyData = vtkPolyData::SafeDownCast(input);
    vtkCellArray* polys = polyData ? polyData->GetPolys() : nullptr;
    if (!polys)
    {
      return;
    }
    vtkDataArray* multiplicity = input->GetCellData()->GetArray("Multiplicity");
    const bool strict = this->CellMultiplicityOnly;
    if (multiplicity && (strict ? multiplicity->GetNumberOfTuples() != input->GetNumberOfCells()
                                : multiplicity->GetNumberOfTuples() < input->GetNumberOfCells()))
    {
      multiplicity = nullptr; // not one value per cell: not the SOLT's array
    }
    const auto numPoints = static_cast<vtkIdType>(this->Compact.size());
    auto value = [strict](vtkDataArray* a, vtkIdType cell) {
      return strict ? a->GetComponent(cell, 0) : a->GetTuple1(cell);
    };
    vtkDataArray* weighting = multiplicityWeights ? multiplicity : nullptr;
    this->Soup.HasMultiplicity = multiplicity != nullptr;
    const vtkIdType cellOffset = polyData->GetNumberOfVerts() + polyData->GetNumberOfLines();
    if ((!multiplicity || multiplicity->GetNumberOfComponents() == 1) &&
      this->GatherTriangles(polys, multiplicity, weighting, cellOffset))
    {
      return;
    }
    // The fan triangulation's count (exact when every polygon has 3 points or more), so
    // that the per-triangle arrays do not grow by doubling (up to 2x their size, and 3x
    // while one is copied).
    const vtkIdType triangles = polys->GetNumberOfConnectivityIds() - 2 * polys->GetNumberOfCells();
    if (triangles > 0)
    {
      const auto count = static_cast<std::size_t>(triangles);
      this->Soup.Triangles.reserve(3 * count);
      this->Soup.SourceCell.reserve(count);
      this->Soup.Weights.reserve(count);
      this->Soup.Multiplicity.reserve(count);
    }
    auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(polys->NewIterator());
    vtkIdType npts;
    const vtkIdType* pts;
    vtkIdType polyIndex = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++polyIndex)
    {
      it->GetCurrentCell(npts, pts);
      if (std::any_of(pts, pts + npts, [numPoints](vtkIdType p) { return p < 0 || p >= numPoints; }))
      {
        ++this->InvalidCells;
        continue;
      }
      const vtkIdType cell = cellOffset + polyIndex;
      const double w = weighting ? value(weighting, cell) / 3.0 : 1.0;
      const double mult = multiplicity ? value(multiplicity, cell) : 255.0;
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        const vtkIdType a = this->Compact[pts[0]], b = this->Compact[pts[k]],
                        c = this->Compact[pts[k + 1]];
        if (a < 0 || b < 0 || c < 0)
        {
          ++this->SkippedTriangles;
          continue;
        }
        using Index = solt::TriangleSoup::Index;
        this->Soup.Triangles.insert(this->Soup.Triangles.end(),
          { static_cast<Index>(a), static_cast<Index>(b), static_cast<Index>(c) });
        this->Soup.SourceCell.push_back(cell);
        this->Soup.Weights.push_back(w);
        this->Soup.Multiplicity.push_back(
          static_cast<std::uint8_t>(std::max(0.0, std::min(255.0, mult))));
      }
    }
  }

private:
  // The common case in parallel: every polygon a triangle on finite, valid points (a
  // SOLT or a triangulated mesh), the same soup as the general loop. False, with the
  // soup's triangles untouched, when one is not (the general loop then counts them).
  // Single-component arrays only: GetComponent(cell, 0) is then GetTuple1, and thread safe.
  bool GatherTriangles(
    vtkCellArray* polys, vtkDataArray* multiplicity, vtkDataArray* weighting, vtkIdType cellOffset)
  {
    const vtkIdType n = polys->GetNumberOfCells();
    if (polys->GetNumberOfConnectivityIds() != 3 * n || n > (vtkIdType(1) << 40))
    {
      return false;
    }
    const auto count = static_cast<std::size_t>(n);
    solt::LargeVector<solt::TriangleSoup::Index> triangles(3 * count);
    const bool implicit = this->ImplicitSourceCells;
    std::vector<std::int64_t> source(implicit ? 0 : count);
    std::vector<double> weights(count);
    std::vector<std::uint8_t> multiplicities(count);
    std::atomic<bool> regular(true);
    const vtkIdType numPoints = static_cast<vtkIdType>(this->Compact.size());
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(polys->NewIterator());
      vtkIdType npts;
      const vtkIdType* pts;
      for (vtkIdType c = begin; c < end && regular.load(std::memory_order_relaxed); ++c)
      {
        it->GetCellAtId(c, npts, pts);
        bool valid = npts == 3;
        for (vtkIdType k = 0; k < 3 && valid; ++k)
        {
          const vtkIdType id = pts[k] >= 0 && pts[k] < numPoints ? this->Compact[pts[k]] : -1;
          valid = id >= 0;
          triangles[3 * c + k] = static_cast<solt::TriangleSoup::Index>(id);
        }
        if (!valid)
        {
          regular.store(false, std::memory_order_relaxed);
        }
        const vtkIdType cell = cellOffset + c;
        if (!implicit)
        {
          source[c] = cell;
        }
        weights[c] = weighting ? weighting->GetComponent(cell, 0) / 3.0 : 1.0;
        const double mult = multiplicity ? multiplicity->GetComponent(cell, 0) : 255.0;
        multiplicities[c] = static_cast<std::uint8_t>(std::max(0.0, std::min(255.0, mult)));
      }
    });
    if (!regular)
    {
      return false;
    }
    this->Soup.Triangles.swap(triangles);
    this->Soup.SourceCell.swap(source);
    this->FirstSourceCell = cellOffset;
    this->Soup.Weights.swap(weights);
    this->Soup.Multiplicity.swap(multiplicities);
    return true;
  }
};

#endif
