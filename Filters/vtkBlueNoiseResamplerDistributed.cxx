// SPDX-License-Identifier: BSD-3-Clause
// vtkBlueNoiseResampler's distributed run: the ranks sample the whole surface together,
// each on its own piece's triangles (docs/design/distributed.md, "Blue Noise Resampler").
// Every collective call below is reached by every rank, an empty piece's too: local
// failures are agreed on by a reduction before anyone leaves.
#include "vtkBlueNoiseResampler.h"

#include "Core/AttributePolicy.h"
#include "Core/DistributedFeatures.h"
#include "Core/DistributedSampling.h"
#include "Core/DistributedTriangles.h"
#include "Core/SampleElimination.h"
#include "Core/Sampler.h"
#include "Core/SpacingRefinement.h"
#include "Core/SurfaceRelaxation.h"
#include "Core/Stopwatch.h"

#include "SOLTControllerCommunicator.h"
#include "SOLTExecution.h"
#include "SOLTGlobalKeys.h"
#include "SOLTPolyDataSoup.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace
{
//------------------------------------------------------------------------------
// The 3n positions of `samples` in the frame of all ranks (the soup's centre added back).
std::vector<double> GlobalPositions(const double* xyz, std::int64_t n, const double* center)
{
  std::vector<double> out(xyz, xyz + 3 * n);
  for (std::int64_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[3 * i + c] += center[c];
    }
  }
  return out;
}

//------------------------------------------------------------------------------
// This rank's sampling input (it refers to its arguments), none without a surface.
std::unique_ptr<solt::SamplingInput> RankInput(const SOLTPolyDataSoup& gathered,
  const solt::SurfaceSampler* surface, const solt::SamplingParameters& parameters)
{
  return std::unique_ptr<solt::SamplingInput>(
    surface ? new solt::SamplingInput{ gathered.Soup, *surface, parameters } : nullptr);
}

//------------------------------------------------------------------------------
// m stratified candidates on this rank's surface (none without one), and their positions
// in the frame of all ranks.
std::vector<double> DrawCandidates(const solt::SamplingInput* input, std::int64_t m)
{
  std::vector<double> xyz(3 * static_cast<std::size_t>(m));
  for (std::int64_t i = 0; input && i < m; ++i)
  {
    std::int64_t t;
    double w[3];
    solt::DrawCandidate(*input, true, m, i, &t, w, &xyz[3 * i]);
  }
  return input ? GlobalPositions(xyz.data(), m, input->Soup.Center) : xyz;
}

//------------------------------------------------------------------------------
// The owned candidates kept, drawn again as samples.
void KeptSamples(const solt::SamplingInput* input, std::int64_t m, const solt::SampleHalo& halo,
  const std::vector<std::uint8_t>& kept, const solt::Execution& execution,
  solt::SampleSet& samples)
{
  std::vector<std::int32_t> ids;
  for (std::int64_t i = 0; i < m; ++i)
  {
    if (kept[halo.OwnedIndex[i]])
    {
      ids.push_back(static_cast<std::int32_t>(i));
    }
  }
  samples = solt::SampleSet();
  if (input && !ids.empty())
  {
    solt::RedrawCandidates(*input, true, m, ids, execution, samples);
  }
}

//------------------------------------------------------------------------------
// All ranks agree: true when `ok` holds on every rank.
bool Agree(solt::Communicator& comm, bool ok)
{
  std::int64_t failed = ok ? 0 : 1;
  return comm.AllReduce(&failed, 1, solt::Reduction::Max) && failed == 0;
}

} // namespace

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::SampleCountDistributed(solt::Communicator& comm,
  const SOLTPolyDataSoup& gathered, const solt::SurfaceSampler* surface,
  const std::vector<double>& areas, const solt::Execution& execution,
  solt::SamplingResult& result)
{
  // In rank order on every rank: the same sum everywhere (the caller's).
  const double area = std::accumulate(areas.begin(), areas.end(), 0.0);
  const std::int64_t target = this->TargetNumberOfPoints;
  const double factor = this->CandidateFactor;
  const auto all = static_cast<std::int64_t>(std::ceil(factor * static_cast<double>(target)));
  const std::int64_t m = solt::SplitByWeight(all, areas)[comm.GetRank()];
  const solt::SamplingParameters parameters = this->GetSamplingParameters();
  const std::unique_ptr<solt::SamplingInput> input = RankInput(gathered, surface, parameters);
  solt::Stopwatch clock;
  const std::vector<double> candidates = DrawCandidates(input.get(), m);
  solt::SampleHalo halo;
  const double radius = solt::SampleElimination::ListRadiusForCount(area, target, factor);
  if (!solt::BuildSampleHalo(comm, candidates.data(), m, radius, true, halo, execution))
  {
    return false;
  }
  this->CandidateTime = clock.Seconds();
  execution.Report(0.2);
  clock = solt::Stopwatch();
  std::vector<std::uint8_t> kept;
  double achieved = 0.0;
  if (!solt::DistributedCountElimination(comm, halo, target, area, kept, &achieved, execution))
  {
    return false;
  }
  KeptSamples(input.get(), m, halo, kept, execution, result.Samples);
  this->EliminationTime = clock.Seconds();
  execution.Report(0.6);
  if (this->RefinementIterations <= 0)
  {
    return true;
  }
  clock = solt::Stopwatch();
  const bool ok = this->RefineDistributed(comm, gathered.Soup, area, execution, result.Samples);
  this->RefinementTime = clock.Seconds();
  return ok;
}

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::SampleDistanceDistributed(solt::Communicator& comm,
  const SOLTPolyDataSoup& gathered, const solt::SurfaceSampler* surface,
  const std::vector<double>& areas, const solt::Execution& execution,
  solt::SamplingResult& result)
{
  // In rank order on every rank: the same sum everywhere (the caller's).
  const double area = std::accumulate(areas.begin(), areas.end(), 0.0);
  const double d = this->MinimumDistance;
  const double hexCount = area / (0.5 * std::sqrt(3.0) * d * d);
  const double candidates = std::max(1.0, this->CandidateFactor * hexCount);
  if (!(hexCount <= static_cast<double>(GetMaximumNumberOfPoints())))
  {
    if (comm.GetRank() == 0)
    {
      vtkErrorMacro("MinimumDistance " << d << " implies about " << hexCount
                                       << " points over all pieces, beyond the cap of "
                                       << GetMaximumNumberOfPoints() << "; nothing allocated.");
    }
    return false;
  }
  if (hexCount < 1.0 && comm.GetRank() == 0)
  {
    vtkWarningMacro("MinimumDistance " << d << " is larger than the surface (area " << area
                                       << "): the result has very few points.");
  }
  const std::int64_t m = solt::SplitByWeight(
    static_cast<std::int64_t>(std::ceil(candidates)), areas)[comm.GetRank()];
  const solt::SamplingParameters parameters = this->GetSamplingParameters();
  const std::unique_ptr<solt::SamplingInput> input = RankInput(gathered, surface, parameters);
  solt::Stopwatch clock;
  const std::vector<double> xyz = DrawCandidates(input.get(), m);
  solt::SampleHalo halo;
  if (!solt::BuildSampleHalo(comm, xyz.data(), m, d, true, halo, execution))
  {
    return false;
  }
  this->CandidateTime = clock.Seconds();
  clock = solt::Stopwatch();
  std::vector<std::uint8_t> kept;
  std::int64_t count = 0;
  if (!solt::DistributedDistanceElimination(comm, halo, d, nullptr, kept, &count, execution))
  {
    return false;
  }
  KeptSamples(input.get(), m, halo, kept, execution, result.Samples);
  this->EliminationTime = clock.Seconds();
  return true;
}

//------------------------------------------------------------------------------
namespace
{
// The ghost copies of the other ranks' samples within a radius of this rank's, and their
// refresh after the samples moved (both collective).
class SampleGhosts
{
public:
  /// The ghosts of the n `samples` (the soup's frame, centre `center`) within `radius`.
  bool Build(solt::Communicator& comm, const solt::SampleSet& samples, const double* center,
    double radius)
  {
    this->N = samples.GetNumberOfSamples();
    this->Center = center;
    const std::vector<double> xyz = GlobalPositions(samples.Positions.data(), this->N, center);
    if (!solt::BuildSampleHalo(comm, xyz.data(), this->N, radius, false, this->Halo))
    {
      return false;
    }
    for (std::int64_t h = 0; h < this->Halo.GetNumberOfPoints(); ++h)
    {
      if (!this->Halo.IsOwned(h))
      {
        this->Index.push_back(h);
        for (int c = 0; c < 3; ++c)
        {
          this->Positions.push_back(this->Halo.Halo.XYZ[3 * h + c] - center[c]);
        }
      }
    }
    this->ByHalo.resize(3 * static_cast<std::size_t>(this->Halo.GetNumberOfPoints()));
    return true;
  }

  /// positions: the owned samples' new positions, then the ghosts' (overwritten with their
  /// owners' new ones).
  bool Refresh(solt::Communicator& comm, double* positions)
  {
    for (std::int64_t i = 0; i < this->N; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->ByHalo[3 * this->Halo.OwnedIndex[i] + c] = positions[3 * i + c] + this->Center[c];
      }
    }
    if (!this->Halo.Ghosts.Refresh(comm, this->ByHalo.data(), 3))
    {
      return false;
    }
    for (std::size_t k = 0; k < this->Index.size(); ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        positions[3 * (this->N + k) + c] = this->ByHalo[3 * this->Index[k] + c] - this->Center[c];
      }
    }
    return true;
  }

  solt::LargeVector<double> Positions; ///< the ghosts' positions, in the soup's frame

private:
  std::int64_t N = 0;
  const double* Center = nullptr;
  solt::SampleHalo Halo;
  std::vector<std::int64_t> Index; // halo index of ghost k
  std::vector<double> ByHalo;
};

// The hexagonal spacing of all ranks' samples on the whole area (0: fewer than 2 or no
// area); false when the reduction failed.
bool WholeSpacing(solt::Communicator& comm, const solt::SampleSet& samples, double area, double* s)
{
  std::int64_t total = samples.GetNumberOfSamples();
  if (!comm.AllReduce(&total, 1, solt::Reduction::Sum))
  {
    return false;
  }
  *s = total < 2 || !(area > 0.0)
    ? 0.0
    : std::sqrt(2.0 * area / (std::sqrt(3.0) * static_cast<double>(total)));
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::RefineDistributed(solt::Communicator& comm,
  const solt::TriangleSoup& soup, double area, const solt::Execution& execution,
  solt::SampleSet& samples)
{
  // The spacing of the whole target; ghosts: the other ranks' samples within the
  // refinement's list radius (1.6 spacings) of the owned ones.
  double s = 0.0;
  SampleGhosts ghosts;
  if (!WholeSpacing(comm, samples, area, &s))
  {
    return false;
  }
  if (!(s > 0.0))
  {
    return true;
  }
  // The samples walk onto the neighbours' triangles within 2 spacings of the border.
  solt::BorderTriangles border;
  if (!ghosts.Build(comm, samples, soup.Center, 1.6 * s * (1.0 + 1e-6)) ||
    !border.Build(comm, soup, 2.0 * s))
  {
    return false;
  }
  const bool ok = solt::RefineSpacingWithGhosts(border.GetSoup(), s, this->RefinementIterations,
    execution, samples, ghosts.Positions,
    [&](double* positions) { return ghosts.Refresh(comm, positions); }, 0.6, 0.7);
  return Agree(comm, ok) && border.HandOver(comm, samples);
}

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::RelaxDistributed(solt::Communicator& comm,
  const solt::TriangleSoup& soup, double area, const solt::Execution& execution,
  solt::SamplingResult& result)
{
  // As one process: not in distance mode (it could break the distance) nor with features.
  const bool relax = this->RelaxationIterations > 0 &&
    this->SamplingMode != BLUE_NOISE_DISTANCE && !this->GetSamplingParameters().FeatureAware;
  if (this->RelaxationIterations > 0 && !relax && comm.GetRank() == 0)
  {
    vtkWarningMacro("RelaxationIterations is ignored in BLUE_NOISE_DISTANCE mode and with "
                    "FeatureAware.");
  }
  double s = 0.0;
  if (!relax)
  {
    return true;
  }
  solt::Stopwatch clock;
  // Ghosts within 1.6 spacings: the contact distance (0.95) plus what the samples move.
  SampleGhosts ghosts;
  solt::BorderTriangles border;
  if (!WholeSpacing(comm, result.Samples, area, &s) ||
    (s > 0.0 &&
      (!ghosts.Build(comm, result.Samples, soup.Center, 1.6 * s) ||
        !border.Build(comm, soup, 2.0 * s))))
  {
    return false;
  }
  const bool ok = !(s > 0.0) ||
    (Agree(comm,
       solt::RelaxSamplesWithGhosts(border.GetSoup(), s, this->RelaxationIterations, execution,
         result.Samples, ghosts.Positions,
         [&](double* positions) { return ghosts.Refresh(comm, positions); }, 0.7, 0.9)) &&
      border.HandOver(comm, result.Samples));
  this->RelaxationTime = clock.Seconds();
  return ok;
}

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::SampleDistributed(solt::Communicator& comm,
  const SOLTPolyDataSoup& gathered, const solt::SurfaceSampler* surface,
  const std::vector<double>& areas, const solt::Execution& execution,
  solt::SamplingResult& result)
{
  const solt::SamplingParameters parameters = this->GetSamplingParameters();
  const bool together = !parameters.FeatureAware &&
    (this->SamplingMode == BLUE_NOISE_COUNT || this->SamplingMode == BLUE_NOISE_DISTANCE);
  const int me = comm.GetRank();
  bool ok = true;
  if (this->SamplingMode == BLUE_NOISE_COUNT && together)
  {
    ok = this->SampleCountDistributed(comm, gathered, surface, areas, execution, result);
  }
  else if (this->SamplingMode == BLUE_NOISE_DISTANCE)
  {
    ok = this->SampleDistanceDistributed(comm, gathered, surface, areas, execution, result);
  }
  else
  {
    if (!together && this->SamplingMode != RANDOM && me == 0)
    {
      vtkWarningMacro("FARTHEST_POINT sampling is not piece-aware: each piece is sampled on its "
                      "own with its area's share of the target.");
    }
    solt::SamplingParameters p = parameters;
    p.Target = solt::SplitByWeight(this->TargetNumberOfPoints, areas)[me];
    p.Seed += 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(me); // one stream per piece
    if (surface && p.Target > 0)
    {
      ok = solt::MakeSampler(p)->Run({ gathered.Soup, *surface, p }, execution, result);
    }
  }
  return ok;
}

//------------------------------------------------------------------------------
int vtkBlueNoiseResampler::RequestDistributed(vtkPolyData* input, vtkPolyData* output)
{
  SOLTControllerCommunicator comm(this->Controller);
  const int me = comm.GetRank();
  const solt::Execution execution = SOLTExecution(
    this, [this](const std::string& m) { vtkWarningMacro(<< m); },
    [this](const std::string& m) { vtkErrorMacro(<< m); });
  // 1. This piece's triangles (an empty piece has none: it takes part all the same).
  const solt::AttributeOverrides overrides =
    solt::AttributeOverrides::Parse(this->CategoricalArrays, this->ContinuousArrays);
  std::vector<solt::AttributeKind> kinds;
  vtkCellArray* polys = input->GetPolys();
  const bool hasPolys = input->GetNumberOfPoints() > 0 && polys && polys->GetNumberOfCells() > 0;
  if (!overrides.Conflicts().empty())
  {
    this->ResolveAttributePolicy(input->GetPointData(), kinds); // the error, on every rank
    return 1; // parameters only: every rank returns here alike
  }
  if (hasPolys)
  {
    this->ResolveAttributePolicy(input->GetPointData(), kinds); // true: no conflicts
  }
  SOLTPolyDataSoup gathered;
  std::unique_ptr<solt::SurfaceSampler> surface;
  double center[3];
  // Every rank's soup in the frame of the whole surface's box centre (step 6 joins the
  // ranks' triangles at bit-identical shared vertices).
  if (!SOLTGlobalBoxCentre(comm, hasPolys ? input->GetPoints() : nullptr, center))
  {
    vtkErrorMacro("The exchange between the ranks failed.");
    return 1;
  }
  if (hasPolys)
  {
    gathered.Gather(input, this->UseMultiplicityWeights, center);
    if (gathered.SkippedTriangles > 0)
    {
      vtkWarningMacro(<< gathered.SkippedTriangles << " triangles with NaN or Inf vertices are skipped.");
    }
    const solt::TriangleSoup& soup = gathered.Soup;
    surface.reset(new solt::SurfaceSampler(
      soup.Points.data(), soup.Triangles.data(), soup.GetNumberOfTriangles(), soup.Weights.data()));
    if (surface->GetNumberOfUsableTriangles() == 0)
    {
      surface.reset();
    }
  }
  // 2. The pieces' weighted areas, the same list on every rank.
  solt::Bytes mine;
  solt::AppendBytes(mine, surface ? surface->GetWeightedArea() : 0.0);
  std::vector<solt::Bytes> all;
  if (!comm.AllGather(mine, all))
  {
    vtkErrorMacro("The exchange between the ranks failed.");
    return 1;
  }
  std::vector<double> areas;
  double area = 0.0;
  for (const solt::Bytes& b : all)
  {
    areas.push_back(solt::ByteReader(b).Read<double>());
    area += areas.back();
  }
  if (!(area > 0.0) || !std::isfinite(area))
  {
    if (me == 0)
    {
      vtkErrorMacro("No piece has polygons with an area: nothing to sample (run SOLT Surface on a cloud first).");
    }
    return 1;
  }
  // 3. The samples of this piece.
  solt::SamplingResult result;
  bool ok = true, plain = true;
  solt::SamplingParameters parameters = this->GetSamplingParameters();
  if (parameters.FeatureAware && this->SamplingMode == BLUE_NOISE_COUNT)
  {
    // Feature-aware blue noise of the whole surface (without features: the plain count
    // mode, as one process).
    std::vector<std::int64_t> pointKeys, triangleKeys;
    parameters.Target = this->TargetNumberOfPoints;
    ok = SOLTGlobalKeys(comm, input, gathered, pointKeys, triangleKeys) &&
      solt::DistributedFeatureSampling(comm, gathered.Soup, pointKeys.data(),
        triangleKeys.data(), area, parameters, execution, result, &plain);
    if (ok && plain)
    {
      ok = this->SampleCountDistributed(comm, gathered, surface.get(), areas, execution, result);
    }
  }
  else
  {
    ok = this->SampleDistributed(comm, gathered, surface.get(), areas, execution, result);
  }
  if (!Agree(comm, ok) ||
    !Agree(comm, this->RelaxDistributed(comm, gathered.Soup, area, execution, result)))
  {
    return 1;
  }
  // 4. The smallest distance of the whole output, then this piece's points.
  const std::int64_t n = result.Samples.GetNumberOfSamples();
  const std::vector<double> xyz =
    GlobalPositions(result.Samples.Positions.data(), n, gathered.Soup.Center);
  double smallest = HUGE_VAL;
  const double guess = std::sqrt(area / std::max<double>(1.0, this->TargetNumberOfPoints));
  if (!solt::DistributedSmallestDistance(comm, xyz.data(), n, guess, &smallest))
  {
    vtkErrorMacro("The exchange between the ranks failed.");
    return 1;
  }
  result.MinimumDistance = std::isfinite(smallest) ? smallest : 0.0;
  if (surface && n > 0)
  {
    solt::Stopwatch clock;
    this->WriteOutput(input, gathered, result, kinds, output);
    this->AttributeTime = clock.Seconds();
  }
  this->UpdateProgress(1.0);
  return 1;
}
