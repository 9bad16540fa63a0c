// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSOLTSurface.h"

#include "Core/LargeAllocator.h"
#include "Core/LocalTriangulation.h"
#include "Core/PointGrid.h"

#include "vtkAbstractPointLocator.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "SOLTBatchedFor.h"
#include "SOLTFinitePoints.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStaticPointLocator.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkSOLTSurface);
vtkCxxSetObjectMacro(vtkSOLTSurface, Locator, vtkAbstractPointLocator);

namespace
{
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

//------------------------------------------------------------------------------
// Gives a VTK array storage from solt::AllocateLarge (huge pages for big buffers; see
// Core/LargeAllocator.h), owned and freed by VTK.
template <typename ArrayT>
void AllocateLargeArray(ArrayT* array, vtkIdType tuples, int components)
{
  using T = typename ArrayT::ValueType;
  const vtkIdType values = tuples * components;
  T* storage = static_cast<T*>(solt::AllocateLarge(sizeof(T) * std::max<vtkIdType>(values, 1)));
  array->SetNumberOfComponents(components);
  array->SetArray(storage, values, 0, ArrayT::VTK_DATA_ARRAY_FREE);
}
} // namespace

//------------------------------------------------------------------------------
vtkSOLTSurface::vtkSOLTSurface() = default;

//------------------------------------------------------------------------------
vtkSOLTSurface::~vtkSOLTSurface()
{
  this->SetLocator(nullptr);
}

//------------------------------------------------------------------------------
int vtkSOLTSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkSOLTSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NeighborsTime = this->TangentPlaneTime = this->FanTime = this->MergeTime =
    this->OrientationTime = this->EffectiveRadius = 0.0;
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }

  const vtkIdType numPts = input->GetNumberOfPoints();
  if (numPts <= 0 || !input->GetPoints())
  {
    // An empty piece is normal in a distributed (MPI) run: no warning then.
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    if (outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
    {
      vtkDebugMacro("Empty piece: no points to triangulate.");
    }
    else
    {
      vtkWarningMacro("Empty input: no points to triangulate.");
    }
    return 1;
  }
  if (numPts >= static_cast<vtkIdType>(std::numeric_limits<solt::Index>::max()))
  {
    vtkErrorMacro("Input has " << numPts << " points; at most "
                               << std::numeric_limits<solt::Index>::max() - 1
                               << " are supported.");
    return 1;
  }

  // Same points, same ids, every input point array passed through.
  output->SetPoints(input->GetPoints());
  output->GetPointData()->PassData(input->GetPointData());

  vtkNew<vtkFloatArray> normalsArray;
  normalsArray->SetName("Normals");
  AllocateLargeArray(normalsArray.Get(), numPts, 3);
  normalsArray->Fill(0.0);
  vtkNew<vtkFloatArray> lengthArray;
  lengthArray->SetName("LocalLengthScale");
  AllocateLargeArray(lengthArray.Get(), numPts, 1);
  lengthArray->Fill(0.0);
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> multiplicityArray;
  multiplicityArray->SetName("Multiplicity");
  auto attach = [&]() {
    output->SetPolys(polys);
    output->GetPointData()->AddArray(lengthArray);
    output->GetPointData()->SetNormals(normalsArray);
    output->GetCellData()->AddArray(multiplicityArray);
  };

  // Finite points, translated to the bounding-box centre in double precision.
  SOLTFinitePoints finite;
  finite.Gather(input->GetPoints());
  const std::vector<vtkIdType>& original = finite.Original; // compact id -> input id
  solt::LargeVector<double>& xyz = finite.XYZ;
  if (finite.Skipped > 0)
  {
    vtkWarningMacro(<< finite.Skipped << " of " << numPts
                    << " points have NaN or Inf coordinates; they are skipped (no triangles, "
                       "zero normal).");
  }
  const solt::Index n = static_cast<solt::Index>(finite.GetNumberOfPoints());
  if (n < 3)
  {
    vtkWarningMacro("Only " << n << " valid point(s): at least 3 are needed for a triangle.");
    attach();
    return 1;
  }
  if (!std::isfinite(finite.Extent))
  {
    vtkErrorMacro("Coordinates span more than the double range; nothing done.");
    attach();
    return 1;
  }

  // Parameters, validated with a clear message.
  int k = this->NumberOfNeighbors;
  if (k < 3 || k > solt::LocalTriangulation::MaxNeighbors)
  {
    const int clamped = std::max(3, std::min(solt::LocalTriangulation::MaxNeighbors, k));
    vtkWarningMacro("NumberOfNeighbors " << k << " is outside [3, "
                                         << solt::LocalTriangulation::MaxNeighbors
                                         << "]; using " << clamped << ".");
    k = clamped;
  }
  if (this->NeighborhoodMode == K_NEAREST && k > n - 1)
  {
    vtkWarningMacro("NumberOfNeighbors " << k << " exceeds the " << n - 1
                                         << " other valid points; using " << n - 1 << ".");
    k = n - 1;
  }
  int minMult = this->MinimumMultiplicity;
  if (minMult < 1 || minMult > 3)
  {
    const int clamped = std::max(1, std::min(3, minMult));
    vtkWarningMacro("MinimumMultiplicity " << minMult << " is outside [1, 3]; using " << clamped
                                           << ".");
    minMult = clamped;
  }
  if (this->NeighborhoodMode == RADIUS && !(this->Radius >= 0.0))
  {
    vtkErrorMacro("Radius " << this->Radius
                            << " is invalid in radius mode: use a positive radius, or 0 for "
                               "automatic.");
    attach();
    return 1;
  }

  // Stage 1: neighbourhoods, from SOLT's bucket grid (default) or the user's locator.
  auto t0 = Clock::now();
  std::unique_ptr<solt::PointGrid> grid;
  vtkNew<vtkPolyData> compact;
  vtkAbstractPointLocator* locator = this->Locator;
  if (locator)
  {
    vtkNew<vtkPoints> compactPoints;
    compactPoints->SetDataTypeToDouble();
    compactPoints->SetNumberOfPoints(n);
    std::copy(xyz.begin(), xyz.end(),
      static_cast<vtkDoubleArray*>(compactPoints->GetData())->GetPointer(0));
    compact->SetPoints(compactPoints);
    locator->SetDataSet(compact);
    locator->BuildLocator();
  }
  else
  {
    grid.reset(new solt::PointGrid(xyz.data(), n));
  }
  // Only SOLT's grid and vtkStaticPointLocator are documented thread safe for queries.
  const bool parallelQueries = !locator || vtkStaticPointLocator::SafeDownCast(locator);
  vtkSMPThreadLocalObject<vtkIdList> tlList;
  vtkSMPThreadLocal<std::vector<std::pair<double, solt::Index>>> tlHits;
  // The `cap` nearest neighbours of point i within radius r (r < 0: no radius), i
  // excluded, by increasing (distance, id). Returns the count; *truncated when more
  // were inside the radius.
  auto query = [&](vtkIdType i, int cap, double r, solt::Index* out, bool* truncated) -> int {
    *truncated = false;
    if (grid)
    {
      return r < 0.0 ? grid->FindKNearest(static_cast<solt::Index>(i), cap, out)
                     : grid->FindWithinRadius(
                         static_cast<solt::Index>(i), r, cap, out, truncated, tlHits.Local());
    }
    vtkIdList* list = tlList.Local();
    auto& hits = tlHits.Local();
    const double* a = xyz.data() + 3 * i;
    if (r < 0.0)
    {
      locator->FindClosestNPoints(cap + 1, a, list);
    }
    else
    {
      locator->FindPointsWithinRadius(r, a, list);
    }
    hits.clear();
    for (vtkIdType j = 0; j < list->GetNumberOfIds(); ++j)
    {
      const vtkIdType q = list->GetId(j);
      if (q != i)
      {
        const double* b = xyz.data() + 3 * q;
        hits.emplace_back((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
            (a[2] - b[2]) * (a[2] - b[2]),
          static_cast<solt::Index>(q));
      }
    }
    const std::size_t keep = std::min<std::size_t>(hits.size(), cap);
    std::partial_sort(hits.begin(), hits.begin() + keep, hits.end());
    for (std::size_t j = 0; j < keep; ++j)
    {
      out[j] = hits[j].second;
    }
    *truncated = r >= 0.0 && hits.size() > keep;
    return static_cast<int>(keep);
  };

  solt::Neighborhoods nbrs;
  nbrs.Offsets.resize(static_cast<std::size_t>(n) + 1);
  bool ok = true;
  if (this->NeighborhoodMode == K_NEAREST)
  {
    nbrs.Ids.resize(static_cast<std::size_t>(n) * k);
    for (solt::Index i = 0; i <= n; ++i)
    {
      nbrs.Offsets[i] = static_cast<std::int64_t>(i) * k;
    }
    ok = SOLTBatchedFor(this, n, 0.0, 0.3, parallelQueries, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        solt::Index* out = nbrs.Ids.data() + i * k;
        bool truncated;
        int count = query(i, k, -1.0, out, &truncated);
        // Fewer hits than asked (only with a foreign locator) would leave the slots
        // undefined: repeat the last hit; duplicated ids are harmless to the fans.
        for (; count < k; ++count)
        {
          out[count] = count > 0 ? out[count - 1] : static_cast<solt::Index>((i + 1) % n);
        }
      }
    });
  }
  else
  {
    double r = this->Radius;
    if (r == 0.0)
    {
      std::vector<double> nearest(n, 0.0);
      ok = SOLTBatchedFor(this, n, 0.0, 0.1, parallelQueries, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType i = begin; i < end; ++i)
        {
          solt::Index q;
          bool truncated;
          if (query(i, 1, -1.0, &q, &truncated) == 1)
          {
            const double* a = xyz.data() + 3 * i;
            const double* b = xyz.data() + 3 * static_cast<std::size_t>(q);
            nearest[i] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
              (a[2] - b[2]) * (a[2] - b[2]));
          }
        }
      });
      const double mean = std::accumulate(nearest.begin(), nearest.end(), 0.0) / n;
      r = mean * this->RadiusFactor;
      if (!(r > 0.0))
      {
        vtkWarningMacro("All points coincide: the automatic radius is 0, no triangles.");
        attach();
        return 1;
      }
    }
    this->EffectiveRadius = r;
    constexpr int cap = solt::LocalTriangulation::MaxNeighbors;
    solt::LargeVector<solt::Index> slots(static_cast<std::size_t>(n) * cap);
    std::vector<std::uint8_t> counts(n, 0);
    std::vector<std::uint8_t> truncated(n, 0);
    ok = ok &&
      SOLTBatchedFor(this, n, 0.1, 0.3, parallelQueries, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType i = begin; i < end; ++i)
        {
          bool more;
          counts[i] = static_cast<std::uint8_t>(query(i, cap, r, slots.data() + i * cap, &more));
          truncated[i] = more;
        }
      });
    if (ok)
    {
      nbrs.Offsets[0] = 0;
      vtkIdType numTruncated = 0;
      for (solt::Index i = 0; i < n; ++i)
      {
        nbrs.Offsets[i + 1] = nbrs.Offsets[i] + counts[i];
        numTruncated += truncated[i];
      }
      nbrs.Ids.resize(static_cast<std::size_t>(nbrs.Offsets[n]));
      for (solt::Index i = 0; i < n; ++i)
      {
        std::copy(slots.begin() + static_cast<std::size_t>(i) * cap,
          slots.begin() + static_cast<std::size_t>(i) * cap + counts[i],
          nbrs.Ids.begin() + nbrs.Offsets[i]);
      }
      if (numTruncated > 0)
      {
        vtkWarningMacro(<< numTruncated << " neighbourhoods had more than " << cap
                        << " points within radius " << r << "; the " << cap
                        << " nearest were kept.");
      }
    }
  }
  if (locator)
  {
    locator->SetDataSet(nullptr); // do not keep the compact copy alive
  }
  grid.reset();
  this->NeighborsTime = Seconds(t0);
  if (!ok)
  {
    attach();
    return 1;
  }

  // Stages 2-5.
  solt::LocalTriangulationOptions options;
  options.TangentThreshold = this->TangentThreshold;
  options.DegeneracyTolerance = this->DegeneracyTolerance;
  options.MinimumMultiplicity = minMult;
  solt::LocalTriangulation solt(xyz.data(), nullptr, n, nbrs, options);

  t0 = Clock::now();
  ok = SOLTBatchedFor(this, n, 0.3, 0.4, true,
    [&solt](vtkIdType b, vtkIdType e) { solt.ComputeTangentPlanes(b, e); });
  this->TangentPlaneTime = Seconds(t0);
  t0 = Clock::now();
  ok = ok &&
    SOLTBatchedFor(
      this, n, 0.4, 0.7, true, [&solt](vtkIdType b, vtkIdType e) { solt.BuildFans(b, e); });
  this->FanTime = Seconds(t0);
  t0 = Clock::now();
  ok = ok &&
    SOLTBatchedFor(
      this, n, 0.7, 0.75, true, [&solt](vtkIdType b, vtkIdType e) { solt.CountProposals(b, e); });
  if (ok)
  {
    solt.PrepareProposalBuckets();
  }
  ok = ok &&
    SOLTBatchedFor(
      this, n, 0.75, 0.8, true, [&solt](vtkIdType b, vtkIdType e) { solt.FillProposals(b, e); });
  ok = ok &&
    SOLTBatchedFor(this, n, 0.8, 0.85, true,
      [&solt](vtkIdType b, vtkIdType e) { solt.SortProposalBuckets(b, e); });
  if (ok)
  {
    solt.PrepareTriangles();
  }
  ok = ok &&
    SOLTBatchedFor(
      this, n, 0.85, 0.9, true, [&solt](vtkIdType b, vtkIdType e) { solt.EmitTriangles(b, e); });
  if (ok)
  {
    solt.ReleaseProposals();
  }
  this->MergeTime = Seconds(t0);
  if (ok && this->OrientNormals)
  {
    t0 = Clock::now();
    solt.OrientNormals();
    ok = SOLTBatchedFor(this, solt.GetNumberOfTriangles(), 0.9, 0.95, true,
      [&solt](vtkIdType b, vtkIdType e) { solt.OrientTriangles(b, e); });
    this->OrientationTime = Seconds(t0);
  }
  if (!ok)
  {
    attach();
    return 1;
  }

  // Output arrays, in input ids.
  const auto& normals = solt.GetNormals();
  const auto& lengths = solt.GetLengthScales();
  float* nOut = normalsArray->GetPointer(0);
  float* lOut = lengthArray->GetPointer(0);
  for (solt::Index i = 0; i < n; ++i)
  {
    const vtkIdType o = original[i];
    for (int c = 0; c < 3; ++c)
    {
      nOut[3 * o + c] = static_cast<float>(normals[3 * static_cast<std::size_t>(i) + c]);
    }
    lOut[o] = static_cast<float>(lengths[i]);
  }
  const std::int64_t numTris = solt.GetNumberOfTriangles();
  const auto& tris = solt.GetTriangles();
  // 32-bit cell storage when the connectivity fits (halves the output's largest array).
  auto fillCells = [&](auto offsets, auto connectivity) {
    using T = typename std::remove_reference<decltype(*offsets->GetPointer(0))>::type;
    AllocateLargeArray(offsets.Get(), numTris + 1, 1);
    AllocateLargeArray(connectivity.Get(), 3 * numTris, 1);
    T* off = offsets->GetPointer(0);
    T* conn = connectivity->GetPointer(0);
    vtkSMPTools::For(0, numTris + 1, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType t = b; t < e; ++t)
      {
        off[t] = static_cast<T>(3 * t);
      }
    });
    vtkSMPTools::For(0, 3 * numTris, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType t = b; t < e; ++t)
      {
        conn[t] = static_cast<T>(original[tris[t]]);
      }
    });
    polys->SetData(offsets.Get(), connectivity.Get());
  };
  if (3 * numTris < static_cast<std::int64_t>(std::numeric_limits<std::int32_t>::max()))
  {
    fillCells(vtkSmartPointer<vtkTypeInt32Array>::New(), vtkSmartPointer<vtkTypeInt32Array>::New());
  }
  else
  {
    fillCells(vtkSmartPointer<vtkTypeInt64Array>::New(), vtkSmartPointer<vtkTypeInt64Array>::New());
  }
  multiplicityArray->SetNumberOfTuples(numTris);
  std::copy(solt.GetMultiplicity().begin(), solt.GetMultiplicity().end(),
    multiplicityArray->GetPointer(0));
  attach();

  const solt::Index degenerate = solt.GetNumberOfDegeneratePoints();
  if (numTris == 0)
  {
    vtkWarningMacro("No triangles: the points are coincident or collinear, or too sparse for "
                    "the chosen neighbourhood.");
  }
  else if (degenerate > 0)
  {
    vtkWarningMacro(<< degenerate << " points have a collinear or coincident neighbourhood "
                                     "and no tangent plane (zero normal).");
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSOLTSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NeighborhoodMode: "
     << (this->NeighborhoodMode == K_NEAREST ? "KNearest" : "Radius") << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent << "TangentThreshold: " << this->TangentThreshold << "\n";
  os << indent << "DegeneracyTolerance: " << this->DegeneracyTolerance << "\n";
  os << indent << "MinimumMultiplicity: " << this->MinimumMultiplicity << "\n";
  os << indent << "OrientNormals: " << (this->OrientNormals ? "On" : "Off") << "\n";
  os << indent << "Locator: " << this->Locator << "\n";
  os << indent << "EffectiveRadius: " << this->EffectiveRadius << "\n";
  os << indent << "NeighborsTime: " << this->NeighborsTime << "\n";
  os << indent << "TangentPlaneTime: " << this->TangentPlaneTime << "\n";
  os << indent << "FanTime: " << this->FanTime << "\n";
  os << indent << "MergeTime: " << this->MergeTime << "\n";
  os << indent << "OrientationTime: " << this->OrientationTime << "\n";
}
