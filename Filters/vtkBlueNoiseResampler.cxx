// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlueNoiseResampler.h"

#include "Core/AdaptiveElimination.h"
#include "Core/CounterRandom.h"
#include "Core/FeatureDetection.h"
#include "Core/FeatureDistanceField.h"
#include "Core/LargeAllocator.h"
#include "Core/PointGrid.h"
#include "Core/SampleElimination.h"
#include "Core/SurfaceRelaxation.h"
#include "Core/SurfaceSampler.h"
#include "Core/TriangleGrid.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "SOLTBatchedFor.h"
#include "SOLTFeatureScores.h"
#include "SOLTFinitePoints.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h> // sysconf: the memory check
#endif
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkBlueNoiseResampler);

namespace
{
// A VTK array of tuples x comps values on a large allocation (huge pages), which the
// array frees (std::free) when it goes.
template <typename ArrayT>
vtkSmartPointer<ArrayT> LargeArray(vtkIdType tuples, int comps)
{
  using T = typename ArrayT::ValueType;
  const vtkIdType values = std::max<vtkIdType>(1, tuples * comps);
  auto* p = static_cast<T*>(solt::AllocateLarge(sizeof(T) * static_cast<std::size_t>(values)));
  auto a = vtkSmartPointer<ArrayT>::New();
  a->SetNumberOfComponents(comps);
  a->SetArray(p, tuples * comps, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return a;
}

// Physical memory in bytes (0 when unknown).
double PhysicalMemoryBytes()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
#else
  return 0.0;
#endif
}

using Clock = std::chrono::steady_clock;
// Feature-aware mode: free samples keep at least this fraction of the local spacing from
// the feature samples (the nearest-neighbour distance of blue noise is about 0.7-0.8 of
// the hexagonal spacing, so the full spacing would leave a visible empty band).
constexpr double FeatureExclusion = 0.75;

double Seconds(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}


// Barycentric weights of q (on or near triangle a, b, c) by projection.
void Barycentric(const double* q, const double* a, const double* b, const double* c, double* w)
{
  double v0[3], v1[3], v2[3];
  for (int k = 0; k < 3; ++k)
  {
    v0[k] = b[k] - a[k];
    v1[k] = c[k] - a[k];
    v2[k] = q[k] - a[k];
  }
  auto dot = [](const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  const double d00 = dot(v0, v0), d01 = dot(v0, v1), d11 = dot(v1, v1);
  const double d20 = dot(v2, v0), d21 = dot(v2, v1);
  const double den = d00 * d11 - d01 * d01;
  if (!(std::fabs(den) > 0.0))
  {
    w[0] = 1.0;
    w[1] = w[2] = 0.0;
    return;
  }
  w[1] = std::min(1.0, std::max(0.0, (d11 * d20 - d01 * d21) / den));
  w[2] = std::min(1.0 - w[1], std::max(0.0, (d00 * d21 - d01 * d20) / den));
  w[0] = 1.0 - w[1] - w[2];
}
} // namespace

//------------------------------------------------------------------------------
int vtkBlueNoiseResampler::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBlueNoiseResampler::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->CandidateTime = this->EliminationTime = this->RelaxationTime = this->AttributeTime = 0.0;
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  const vtkIdType maxPoints = GetMaximumNumberOfPoints();
  const bool distanceMode = this->SamplingMode == BLUE_NOISE_DISTANCE;
  if (!distanceMode && this->TargetNumberOfPoints <= 0)
  {
    vtkErrorMacro("TargetNumberOfPoints " << this->TargetNumberOfPoints << " must be positive.");
    return 1;
  }
  if (!distanceMode && this->TargetNumberOfPoints > maxPoints)
  {
    vtkErrorMacro("TargetNumberOfPoints " << this->TargetNumberOfPoints << " exceeds the cap of "
                                          << maxPoints << " points; nothing allocated.");
    return 1;
  }
  if (distanceMode && !(this->MinimumDistance > 0.0))
  {
    vtkErrorMacro("MinimumDistance " << this->MinimumDistance
                                     << " must be positive in BLUE_NOISE_DISTANCE mode.");
    return 1;
  }

  // Surface: finite points translated to the bounding-box centre, triangles on them.
  const vtkIdType numPts = input->GetNumberOfPoints();
  vtkCellArray* polys = input->GetPolys();
  if (numPts == 0 &&
    outputVector->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    vtkDebugMacro("Empty piece: nothing to resample."); // normal in a distributed run
    return 1;
  }
  if (numPts == 0 || !polys || polys->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input has no polygons: resample a surface (run SOLT Surface on a cloud first).");
    return 1;
  }
  // Triangles refer to compact ids of the finite points; attributes to input ids.
  SOLTFinitePoints finite;
  finite.Gather(input->GetPoints());
  const solt::LargeVector<double>& xyz = finite.XYZ;
  const double* center = finite.Center;
  vtkDataArray* soltMultiplicity = input->GetCellData()->GetArray("Multiplicity");
  vtkDataArray* multiplicity = this->UseMultiplicityWeights ? soltMultiplicity : nullptr;
  std::vector<std::uint8_t> triMultiplicity; // for the feature detection
  const vtkIdType cellOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  solt::LargeVector<solt::SurfaceSampler::Index> tris;
  std::vector<vtkIdType> triCell;
  std::vector<double> weights;
  vtkIdType skipped = 0;
  {
    auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(polys->NewIterator());
    vtkIdType npts;
    const vtkIdType* pts;
    vtkIdType polyIndex = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++polyIndex)
    {
      it->GetCurrentCell(npts, pts);
      const double w = multiplicity ? multiplicity->GetTuple1(cellOffset + polyIndex) / 3.0 : 1.0;
      const double mult =
        soltMultiplicity ? soltMultiplicity->GetTuple1(cellOffset + polyIndex) : 255.0;
      for (vtkIdType k = 1; k + 1 < npts; ++k)
      {
        const vtkIdType a = finite.Compact[pts[0]], b = finite.Compact[pts[k]],
                        c = finite.Compact[pts[k + 1]];
        if (a < 0 || b < 0 || c < 0)
        {
          ++skipped;
          continue;
        }
        tris.insert(tris.end(), { static_cast<solt::SurfaceSampler::Index>(a),
                                  static_cast<solt::SurfaceSampler::Index>(b),
                                  static_cast<solt::SurfaceSampler::Index>(c) });
        triCell.push_back(cellOffset + polyIndex);
        weights.push_back(w);
        triMultiplicity.push_back(static_cast<std::uint8_t>(std::max(0.0, std::min(255.0, mult))));
      }
    }
  }
  if (skipped > 0)
  {
    vtkWarningMacro(<< skipped << " triangles with NaN or Inf vertices are skipped.");
  }
  const std::int64_t numTris = static_cast<std::int64_t>(triCell.size());
  solt::SurfaceSampler sampler(xyz.data(), tris.data(), numTris, weights.data());
  if (sampler.GetNumberOfUsableTriangles() == 0)
  {
    vtkErrorMacro("The input's polygons all have zero area (or invalid vertices): nothing to sample.");
    return 1;
  }
  // The weighted area: with multiplicity weights it discounts the overlap of the fans, so
  // it estimates the true surface area (spacing estimates, candidate counts).
  const double area = sampler.GetWeightedArea();

  // Feature-aware blue noise (paper section 2.5, Algorithm 4): samples on the feature
  // polylines first, then blue noise around them with the density raised near features.
  const std::uint64_t seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
  vtkIdType n = 0;
  double keptMinimumDistance = -1.0; // set by the plain blue-noise path
  solt::LargeVector<double> pos;
  std::vector<std::int64_t> tri;
  std::vector<double> bary;
  std::vector<std::uint8_t> onFeature; // per output point (feature mode)
  std::vector<double> featureDistance; // D at the input's finite points (feature mode)
  double featureSpacing = 0.0, surfaceSpacing = 0.0;
  bool featureMode = false;
  const vtkIdType goal = this->TargetNumberOfPoints;
  bool ok = true;
  auto t0 = Clock::now();
  if (this->FeatureAware && this->SamplingMode != BLUE_NOISE_COUNT)
  {
    vtkWarningMacro("FeatureAware applies to the BLUE_NOISE_COUNT mode only; ignored.");
  }
  else if (this->FeatureAware)
  {
    double factor = this->FeatureDensityFactor, band = this->FeatureBandWidth;
    if (!(factor >= 1.0 && factor <= 5.0))
    {
      const double c = std::isnan(factor) ? 1.0 : std::max(1.0, std::min(5.0, factor));
      vtkWarningMacro("FeatureDensityFactor " << factor << " is outside [1, 5]; using " << c << ".");
      factor = c;
    }
    if (!(band >= 0.5 && band <= 50.0))
    {
      const double c = std::isnan(band) ? 0.5 : std::max(0.5, std::min(50.0, band));
      vtkWarningMacro("FeatureBandWidth " << band << " is outside [0.5, 50] spacings; using " << c << ".");
      band = c;
    }
    const auto np = static_cast<solt::FeatureDetection::Index>(finite.GetNumberOfPoints());
    solt::FeatureDetection detection(xyz.data(), np, tris.data(), numTris,
      soltMultiplicity ? triMultiplicity.data() : nullptr, 2);
    ok = SOLTFeatureScores(this, detection, xyz.data(), np, this->FeatureDetectionMethod, 0.0, 0.05);
    if (!ok)
    {
      return 1;
    }
    const bool anyFeature = detection.Classify(this->FeatureAngle) > 0;
    if (anyFeature)
    {
      detection.ChainPolylines(this->FeatureAngle, this->MinimumFeatureSize);
    }
    featureMode = anyFeature && !detection.GetPolylines().empty();
    // No feature (a sphere): the plain blue-noise path below, identical to FeatureAware off.
    if (featureMode)
    {
      solt::FeatureDistanceField field(xyz.data(), np, tris.data(), numTris, &detection.GetPointTriangles());
      featureDistance = field.Compute(detection.GetIsFeature(), [this](double) {
        return !this->GetAbortExecute();
      });
      if (this->GetAbortExecute())
      {
        return 1;
      }
      // Spacing function: sigma(x) = c rho(D(x)), rho = 1 / factor within the band,
      // linear up to 1 at twice the band; c from the goal count and the area weighted
      // by rho^-2 (the count of a hexagonal arrangement of local spacing sigma).
      const double s0 = std::sqrt(2.0 * area / (std::sqrt(3.0) * static_cast<double>(goal)));
      const double bandWidth = band * s0;
      auto rho = [&](double d) {
        if (!(d > bandWidth))
        {
          return 1.0 / factor;
        }
        if (d < 2.0 * bandWidth)
        {
          return 1.0 / factor + (1.0 - 1.0 / factor) * (d - bandWidth) / bandWidth;
        }
        return 1.0;
      };
      double integral = 0.0, weightedArea = 0.0;
      for (std::int64_t t = 0; t < numTris; ++t)
      {
        const auto* v = &tris[3 * t];
        const double* a = &xyz[3 * static_cast<std::size_t>(v[0])];
        const double* b = &xyz[3 * static_cast<std::size_t>(v[1])];
        const double* c = &xyz[3 * static_cast<std::size_t>(v[2])];
        const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
        const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
        const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2],
                     cz = u[0] * w[1] - u[1] * w[0];
        const double tArea = 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz) * weights[t];
        if (!std::isfinite(tArea))
        {
          continue;
        }
        double inv2 = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          const double r = rho(featureDistance[v[k]]);
          inv2 += 1.0 / (3.0 * r * r);
        }
        integral += tArea * inv2;
        weightedArea += tArea;
      }
      const double scale = std::sqrt(2.0 * integral / (std::sqrt(3.0) * static_cast<double>(goal)));
      featureSpacing = scale / factor;
      surfaceSpacing = scale;

      // 1. Fixed samples along every polyline at <= featureSpacing, ends shared.
      std::vector<std::uint8_t> endTaken(np, 0);
      for (const auto& line : detection.GetPolylines())
      {
        std::vector<double> arc(line.size(), 0.0);
        for (std::size_t k = 1; k < line.size(); ++k)
        {
          const double* a = &xyz[3 * static_cast<std::size_t>(line[k - 1])];
          const double* b = &xyz[3 * static_cast<std::size_t>(line[k])];
          arc[k] = arc[k - 1] +
            std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
              (a[2] - b[2]) * (a[2] - b[2]));
        }
        const double length = arc.back();
        const std::int64_t segments =
          std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(length / featureSpacing - 1e-9)));
        std::size_t seg = 1;
        for (std::int64_t k = 0; k <= segments; ++k)
        {
          const double at = length * static_cast<double>(k) / static_cast<double>(segments);
          while (seg + 1 < line.size() && arc[seg] < at)
          {
            ++seg;
          }
          const auto a = line[seg - 1], b = line[seg];
          const double span = arc[seg] - arc[seg - 1];
          const double f = span > 0.0 ? std::max(0.0, std::min(1.0, (at - arc[seg - 1]) / span)) : 0.0;
          // Polyline ends (and closed loops' start) are vertices shared with other
          // polylines: placed once.
          if (k == 0 || k == segments)
          {
            const auto vertex = (k == 0) ? line.front() : line.back();
            if (endTaken[vertex])
            {
              continue;
            }
            endTaken[vertex] = 1;
          }
          std::int64_t t = detection.TriangleOfEdge(a, b);
          double w[3] = { 0.0, 0.0, 0.0 };
          if (t >= 0)
          {
            for (int c = 0; c < 3; ++c)
            {
              w[c] = tris[3 * t + c] == a ? 1.0 - f : (tris[3 * t + c] == b ? f : 0.0);
            }
          }
          else
          {
            // Not a soup edge (plane-pair chains link points along the crease): the
            // attributes of the nearer end, from one of its triangles.
            const auto v = f < 0.5 ? a : b;
            if (detection.IncidentBegin(v) == detection.IncidentBegin(v + 1))
            {
              continue;
            }
            t = detection.IncidentTriangles()[detection.IncidentBegin(v)];
            for (int c = 0; c < 3; ++c)
            {
              w[c] = tris[3 * t + c] == v ? 1.0 : 0.0;
            }
          }
          double x[3];
          for (int c = 0; c < 3; ++c)
          {
            x[c] = (1.0 - f) * xyz[3 * static_cast<std::size_t>(a) + c] + f * xyz[3 * static_cast<std::size_t>(b) + c];
          }
          pos.insert(pos.end(), x, x + 3);
          bary.insert(bary.end(), w, w + 3);
          tri.push_back(t);
        }
      }
      const auto numFixed = static_cast<solt::AdaptiveElimination::Index>(tri.size());
      if (numFixed >= goal)
      {
        vtkWarningMacro("The " << numFixed << " feature samples reach the target of " << goal
                               << " points: the output holds only them (raise the goal or "
                                  "lower FeatureDensityFactor).");
      }
      else
      {
        // 2. Candidates with density proportional to rho^-2 (uniform ones thinned with
        // probability (rho factor)^-2), CandidateFactor per output point everywhere.
        const double meanInv2 = weightedArea > 0.0 ? integral / weightedArea : 1.0;
        const double uniform =
          this->CandidateFactor * static_cast<double>(goal) * factor * factor / meanInv2;
        if (!(uniform <= static_cast<double>(maxPoints) * 20.0))
        {
          vtkErrorMacro("Feature-aware sampling needs " << uniform
                                                        << " uniform candidates, beyond the cap; nothing allocated.");
          return 1;
        }
        const auto mu = static_cast<vtkIdType>(std::llround(uniform));
        std::vector<std::int64_t> uTri(mu);
        std::vector<double> uBary(3 * static_cast<std::size_t>(mu)), uPos(3 * static_cast<std::size_t>(mu));
        std::vector<std::uint8_t> keep(mu, 0);
        ok = SOLTBatchedFor(this, mu, 0.05, 0.2, [&](vtkIdType b, vtkIdType e) {
          for (vtkIdType i = b; i < e; ++i)
          {
            sampler.Sample(seed, i, &uTri[i], &uBary[3 * i], &uPos[3 * i]);
            const double r = rho(field.Interpolate(featureDistance, uTri[i], &uBary[3 * i])) * factor;
            keep[i] = solt::CounterUniform(seed, static_cast<std::uint64_t>(i), 7) < 1.0 / (r * r);
          }
        });
        if (!ok)
        {
          return 1;
        }
        std::vector<vtkIdType> candIds;
        for (vtkIdType i = 0; i < mu; ++i)
        {
          if (keep[i])
          {
            candIds.push_back(i);
          }
        }
        const auto mk = static_cast<solt::AdaptiveElimination::Index>(candIds.size());
        std::vector<double> all(pos.begin(), pos.end());
        std::vector<double> sigma(numFixed, featureSpacing);
        all.reserve(all.size() + 3 * candIds.size());
        for (const vtkIdType i : candIds)
        {
          all.insert(all.end(), &uPos[3 * i], &uPos[3 * i] + 3);
          sigma.push_back(scale * rho(field.Interpolate(featureDistance, uTri[i], &uBary[3 * i])));
        }
        this->CandidateTime = Seconds(t0);
        t0 = Clock::now();
        // 3. Elimination around the fixed samples to exactly goal points.
        solt::AdaptiveElimination elimination(all.data(), numFixed, mk, sigma.data(),
          [](solt::AdaptiveElimination::Index count, const std::function<void(int, int)>& f) {
            vtkSMPTools::For(0, count, [&f](vtkIdType b, vtkIdType e) { f(static_cast<int>(b), static_cast<int>(e)); });
          });
        elimination.SetProgress([this](double f) {
          if (this->GetAbortExecute())
          {
            return false;
          }
          this->UpdateProgress(0.5 + 0.1 * f);
          return !this->GetAbortExecute();
        });
        ok = SOLTBatchedFor(this, mk, 0.2, 0.5, [&](vtkIdType b, vtkIdType e) {
          elimination.BuildNeighbors(static_cast<solt::AdaptiveElimination::Index>(b),
            static_cast<solt::AdaptiveElimination::Index>(e));
        });
        if (!ok)
        {
          return 1;
        }
        const auto keptFree = elimination.Eliminate(
          static_cast<solt::AdaptiveElimination::Index>(goal) - numFixed, FeatureExclusion);
        if (this->GetAbortExecute())
        {
          return 1;
        }
        for (const auto c : keptFree)
        {
          const vtkIdType i = candIds[c];
          pos.insert(pos.end(), &uPos[3 * i], &uPos[3 * i] + 3);
          bary.insert(bary.end(), &uBary[3 * i], &uBary[3 * i] + 3);
          tri.push_back(uTri[i]);
        }
        this->UpdateProgress(0.6);
        this->EliminationTime = Seconds(t0);
      }
      n = static_cast<vtkIdType>(tri.size());
      onFeature.assign(n, 0);
      std::fill(onFeature.begin(), onFeature.begin() + numFixed, 1);
    }
  }

  if (!featureMode)
  {
    // How many candidates, and how many points.
    vtkIdType target = this->TargetNumberOfPoints;
    double candidates = static_cast<double>(target);
    if (distanceMode)
    {
      const double d = this->MinimumDistance;
      const double hexCount = area / (0.5 * std::sqrt(3.0) * d * d); // hexagonal packing
      candidates = std::max(1.0, this->CandidateFactor * hexCount);
      if (hexCount < 1.0)
      {
        vtkWarningMacro("MinimumDistance " << d << " is larger than the surface (area " << area
                                           << "): the result has very few points.");
      }
    }
    else if (this->SamplingMode == BLUE_NOISE_COUNT)
    {
      candidates = this->CandidateFactor * static_cast<double>(target);
    }
    if (!(candidates <= static_cast<double>(maxPoints) * 20.0) ||
      candidates > static_cast<double>(std::numeric_limits<std::int32_t>::max() - 1) ||
      (distanceMode && candidates / this->CandidateFactor > static_cast<double>(maxPoints)))
    {
      vtkErrorMacro("The request implies " << candidates
                                           << " candidate points, beyond the cap (at most "
                                           << maxPoints << " output points); nothing allocated.");
      return 1;
    }
    // Memory: about 250 + 29 f bytes per candidate in the blue-noise modes (positions,
    // triangles, barycentrics, the cell-ordered copy and grid, ~3.6 f neighbours of 8
    // bytes, the elimination's per-candidate state; measured 1.3 kB per output point at
    // f = 4), 200 per point in random mode. Refused above 80% of the physical memory.
    const double bytes = this->SamplingMode == RANDOM
      ? 200.0 * candidates
      : candidates * (250.0 + 29.0 * this->CandidateFactor);
    const double physical = PhysicalMemoryBytes();
    if (physical > 0.0 && bytes > 0.8 * physical)
    {
      vtkErrorMacro("The request needs about " << bytes / 1e9 << " GB (" << candidates
                                               << " candidate points), more than 80% of this machine's "
                                               << physical / 1e9 << " GB; nothing allocated.");
      return 1;
    }
    const solt::PointGrid::Index m = static_cast<solt::PointGrid::Index>(std::llround(candidates));

    // Candidates (or the random result itself).
    t0 = Clock::now();
    // Candidate i depends only on (seed, i): only positions are stored, and the kept
    // candidates' triangles and barycentric weights are drawn again at the end (saves 32
    // of 56 bytes per candidate, written and page-faulted in).
    auto draw = [&](vtkIdType i, std::int64_t* t, double* w, double* x) {
      if (this->SamplingMode == RANDOM) // Algorithm 2: independent draws
      {
        sampler.Sample(seed, i, t, w, x);
      }
      else
      {
        sampler.SampleStratified(seed, i, m, t, w, x);
      }
    };
    solt::LargeVector<double> cand(3 * static_cast<std::size_t>(m));
    ok = SOLTBatchedFor(this, m, 0.0, 0.2, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        std::int64_t t;
        double w[3];
        draw(i, &t, w, &cand[3 * i]);
      }
    });
    this->CandidateTime = Seconds(t0);
    if (!ok)
    {
      return 1;
    }

    // Blue noise: weighted sample elimination.
    std::vector<solt::PointGrid::Index> kept;
    if (this->SamplingMode == RANDOM)
    {
      kept.resize(m);
      for (solt::PointGrid::Index i = 0; i < m; ++i)
      {
        kept[i] = i;
      }
    }
    else
    {
      t0 = Clock::now();
      // Count mode: lists 10% beyond the distance the search is expected to end at.
      const double radius = distanceMode
        ? this->MinimumDistance
        : solt::SampleElimination::ListRadiusForCount(area, target, this->CandidateFactor);
      solt::SampleElimination elimination(cand.data(), m, radius,
        [](solt::SampleElimination::Index n, const std::function<void(int, int)>& f) {
          vtkSMPTools::For(0, n, [&f](vtkIdType b, vtkIdType e) { f(static_cast<int>(b), static_cast<int>(e)); });
        });
      solt::LargeVector<double>().swap(cand); // copied in cell order by the elimination
      double shown = 0.5; // progress through the passes, never backwards
      elimination.SetProgress([this, &shown](double f) {
        if (this->GetAbortExecute())
        {
          return false; // already stopping: no more progress events
        }
        shown = std::max(shown, 0.5 + 0.1 * f);
        this->UpdateProgress(shown);
        return !this->GetAbortExecute();
      });
      // One range (one list block) per thread and batch: large blocks sit on huge pages.
      const vtkIdType threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
      ok = SOLTBatchedFor(this, m, 0.2, 0.5, false, [&](vtkIdType b, vtkIdType e) {
        vtkSMPTools::For(b, e, std::max<vtkIdType>(1, (e - b + threads - 1) / threads),
          [&](vtkIdType bb, vtkIdType ee) { elimination.CollectNeighbors(static_cast<int>(bb), static_cast<int>(ee)); });
      });
      if (!ok)
      {
        return 1;
      }
      double achieved = 0.0;
      kept = distanceMode ? elimination.EliminateToDistance(this->MinimumDistance)
                          : elimination.EliminateToCountMaxMin(static_cast<int>(target), area, &achieved);
      if (this->GetAbortExecute())
      {
        return 1;
      }
      // The result's smallest pair distance, from the lists (unknown, -1, when no two
      // kept points are within the list radius).
      keptMinimumDistance = elimination.MinimumDistance(kept);
      this->UpdateProgress(0.6);
      this->EliminationTime = Seconds(t0);
    }
    solt::LargeVector<double>().swap(cand);
    n = static_cast<vtkIdType>(kept.size());
    pos.resize(3 * static_cast<std::size_t>(n));
    tri.resize(n);
    bary.resize(3 * static_cast<std::size_t>(n));
    vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        std::int64_t t;
        draw(kept[i], &t, &bary[3 * i], &pos[3 * i]);
        tri[i] = t;
      }
    });
  } // plain path

  // Relaxation on the surface.
  if (this->RelaxationIterations > 0 && distanceMode)
  {
    vtkWarningMacro("RelaxationIterations is ignored in BLUE_NOISE_DISTANCE mode: it could bring "
                    "points closer than MinimumDistance.");
  }
  else if (this->RelaxationIterations > 0 && featureMode)
  {
    vtkWarningMacro("RelaxationIterations is ignored with FeatureAware: relaxation would move the "
                    "feature samples and flatten the density raised near features.");
  }
  else if (this->RelaxationIterations > 0 && n > 1)
  {
    t0 = Clock::now();
    keptMinimumDistance = -1.0; // the points move
    solt::TriangleGrid surface(xyz.data(), tris.data(), numTris);
    const double spacing = std::sqrt(2.0 * area / (std::sqrt(3.0) * n));
    solt::SurfaceRelaxation relax(pos.data(), tri.data(), static_cast<int>(n), surface, spacing);
    for (int it = 0; it < this->RelaxationIterations && ok; ++it)
    {
      relax.BeginIteration();
      const double p0 = 0.6 + 0.3 * it / this->RelaxationIterations;
      ok = SOLTBatchedFor(this, n, p0, p0 + 0.3 / this->RelaxationIterations,
        [&](vtkIdType b, vtkIdType e) { relax.Move(static_cast<int>(b), static_cast<int>(e)); });
      relax.EndIteration();
    }
    if (!ok)
    {
      return 1;
    }
    vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        const auto* v = &tris[3 * tri[i]];
        Barycentric(&pos[3 * i], &xyz[3 * static_cast<std::size_t>(v[0])],
          &xyz[3 * static_cast<std::size_t>(v[1])], &xyz[3 * static_cast<std::size_t>(v[2])],
          &bary[3 * i]);
      }
    });
    this->RelaxationTime = Seconds(t0);
  }

  // Output: points (double for double input, float otherwise), vertices, attributes.
  t0 = Clock::now();
  // The output arrays are filled in parallel, on huge pages (LargeArray): at 1M points
  // their page faults alone cost ~0.2 s.
  vtkNew<vtkPoints> points;
  if (input->GetPoints()->GetDataType() == VTK_DOUBLE)
  {
    auto xyzOut = LargeArray<vtkDoubleArray>(n, 3);
    double* dst = xyzOut->GetPointer(0);
    vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          dst[3 * i + c] = pos[3 * i + c] + center[c];
        }
      }
    });
    points->SetData(xyzOut);
  }
  else
  {
    auto xyzOut = LargeArray<vtkFloatArray>(n, 3);
    float* dst = xyzOut->GetPointer(0);
    vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          dst[3 * i + c] = static_cast<float>(pos[3 * i + c] + center[c]);
        }
      }
    });
    points->SetData(xyzOut);
  }
  output->SetPoints(points);
  {
    auto offsets = LargeArray<vtkTypeInt64Array>(n + 1, 1);
    auto connectivity = LargeArray<vtkTypeInt64Array>(n, 1);
    vtkTypeInt64* o = offsets->GetPointer(0);
    vtkTypeInt64* c = connectivity->GetPointer(0);
    vtkSMPTools::For(0, n + 1, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        o[i] = i;
        if (i < n)
        {
          c[i] = i;
        }
      }
    });
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);
    output->SetVerts(verts);
  }
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  vtkDataArray* inNormals = inPD->GetNormals();
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* src = inPD->GetArray(a);
    if (!src || src == inNormals)
    {
      continue;
    }
    auto dst = vtkSmartPointer<vtkDataArray>::Take(src->NewInstance());
    dst->SetName(src->GetName());
    dst->SetNumberOfComponents(src->GetNumberOfComponents());
    dst->SetNumberOfTuples(n);
    const bool categorical = !(src->GetDataType() == VTK_FLOAT || src->GetDataType() == VTK_DOUBLE);
    const int comps = src->GetNumberOfComponents();
    vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      std::vector<double> va(comps), vb(comps), vc(comps), out(comps);
      for (vtkIdType i = b; i < e; ++i)
      {
        const auto* v = &tris[3 * tri[i]];
        const double* w = &bary[3 * i];
        if (categorical)
        {
          const int k = (w[0] >= w[1] && w[0] >= w[2]) ? 0 : (w[1] >= w[2] ? 1 : 2);
          src->GetTuple(finite.Original[v[k]], out.data());
        }
        else
        {
          src->GetTuple(finite.Original[v[0]], va.data());
          src->GetTuple(finite.Original[v[1]], vb.data());
          src->GetTuple(finite.Original[v[2]], vc.data());
          for (int c = 0; c < comps; ++c)
          {
            out[c] = w[0] * va[c] + w[1] * vb[c] + w[2] * vc[c];
          }
        }
        dst->SetTuple(i, out.data());
      }
    });
    outPD->AddArray(dst);
  }
  auto normals = LargeArray<vtkFloatArray>(n, 3);
  normals->SetName("Normals");
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      const auto* v = &tris[3 * tri[i]];
      double nn[3] = { 0.0, 0.0, 0.0 };
      if (inNormals && inNormals->GetNumberOfComponents() == 3)
      {
        const double* w = &bary[3 * i];
        for (int k = 0; k < 3; ++k)
        {
          double t[3];
          inNormals->GetTuple(finite.Original[v[k]], t);
          for (int c = 0; c < 3; ++c)
          {
            nn[c] += w[k] * t[c];
          }
        }
      }
      const double len0 = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
      if (!(len0 > 1e-12))
      {
        const double* a = &xyz[3 * static_cast<std::size_t>(v[0])];
        const double* bb = &xyz[3 * static_cast<std::size_t>(v[1])];
        const double* c = &xyz[3 * static_cast<std::size_t>(v[2])];
        const double u[3] = { bb[0] - a[0], bb[1] - a[1], bb[2] - a[2] };
        const double w2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
        nn[0] = u[1] * w2[2] - u[2] * w2[1];
        nn[1] = u[2] * w2[0] - u[0] * w2[2];
        nn[2] = u[0] * w2[1] - u[1] * w2[0];
      }
      const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
      const float s = len > 0.0 ? static_cast<float>(1.0 / len) : 0.0f;
      normals->SetTypedTuple(i, std::array<float, 3>{ static_cast<float>(nn[0]) * s,
                                  static_cast<float>(nn[1]) * s, static_cast<float>(nn[2]) * s }
                                  .data());
    }
  });
  outPD->SetNormals(normals);
  auto source = LargeArray<vtkIdTypeArray>(n, 1);
  source->SetName("SourceTriangle");
  vtkIdType* sourceIds = source->GetPointer(0);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      sourceIds[i] = triCell[tri[i]];
    }
  });
  outPD->AddArray(source);
  if (featureMode)
  {
    vtkNew<vtkUnsignedCharArray> isSample;
    isSample->SetName("IsFeatureSample");
    isSample->SetNumberOfTuples(n);
    vtkNew<vtkDoubleArray> distance;
    distance->SetName("FeatureDistance");
    distance->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      isSample->SetValue(i, onFeature[i]);
      const auto* v = &tris[3 * tri[i]];
      double d = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const double dk = featureDistance[v[k]];
        d += bary[3 * i + k] * (std::isfinite(dk) ? dk : 0.0);
      }
      distance->SetValue(i, onFeature[i] ? 0.0 : d);
    }
    outPD->AddArray(isSample);
    outPD->AddArray(distance);
  }

  // Field data: the achieved minimum distance, the request, the seed.
  double minDist = 0.0;
  if (keptMinimumDistance >= 0.0)
  {
    minDist = keptMinimumDistance; // exact, from the elimination's lists
  }
  else if (n > 1)
  {
    solt::PointGrid grid(pos.data(), static_cast<int>(n));
    std::vector<double> nearest(n, 0.0);
    vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType i = b; i < e; ++i)
      {
        solt::PointGrid::Index id;
        double d2 = 0.0;
        nearest[i] = grid.FindKNearest(static_cast<int>(i), 1, &id, &d2) ? std::sqrt(d2) : 0.0;
      }
    });
    minDist = *std::min_element(nearest.begin(), nearest.end());
  }
  auto field = [output](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  field("MinimumDistance", minDist);
  if (distanceMode)
  {
    field("RequestedMinimumDistance", this->MinimumDistance);
  }
  if (featureMode)
  {
    field("FeatureSpacing", featureSpacing);
    field("SurfaceSpacing", surfaceSpacing);
  }
  vtkNew<vtkIntArray> seedArray;
  seedArray->SetName("Seed");
  seedArray->InsertNextValue(this->Seed);
  output->GetFieldData()->AddArray(seedArray);
  this->AttributeTime = Seconds(t0);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBlueNoiseResampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplingMode: " << this->SamplingMode << "\n";
  os << indent << "TargetNumberOfPoints: " << this->TargetNumberOfPoints << "\n";
  os << indent << "MinimumDistance: " << this->MinimumDistance << "\n";
  os << indent << "ExactCount: " << (this->ExactCount ? "On" : "Off") << "\n";
  os << indent << "RelaxationIterations: " << this->RelaxationIterations << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "CandidateFactor: " << this->CandidateFactor << "\n";
  os << indent << "UseMultiplicityWeights: " << (this->UseMultiplicityWeights ? "On" : "Off")
     << "\n";
  os << indent << "FeatureAware: " << (this->FeatureAware ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "FeatureDensityFactor: " << this->FeatureDensityFactor << "\n";
  os << indent << "FeatureBandWidth: " << this->FeatureBandWidth << "\n";
  os << indent << "MinimumFeatureSize: " << this->MinimumFeatureSize << "\n";
  os << indent << "FeatureDetectionMethod: " << this->FeatureDetectionMethod << "\n";
}
