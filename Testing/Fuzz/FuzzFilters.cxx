// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   FuzzFilters.cxx
 * @brief  libFuzzer target: the VTK pipeline on an arbitrary cloud with arbitrary
 * parameters (FuzzInput.h decodes both): vtkSOLTSurface -> vtkBlueNoiseResampler ->
 * vtkResamplingMetrics (the SOLT as reference), and vtkFeatureDistanceField on the SOLT.
 *
 * Promises checked (the filters' headers): no crash; the SOLT keeps the input's points,
 * its triangles name three distinct existing points and its normals are finite; the
 * resampler, when it reported no error, gives exactly the target count in the count modes
 * (feature-aware: or only the feature samples, when they reach it) and at least one point
 * with no pair closer than MinimumDistance in distance mode, all points and normals
 * finite and every SourceTriangle an input cell, and gives an empty output when it
 * reported one; the metrics give one row; the feature field's arrays have
 * one value per point, IsFeature is 0/1 and FeatureDistance is -1 or >= 0; vtkSOLTRemesher,
 * on the cloud and on the resampled points, keeps the points and gives triangles whose
 * directed edges are all distinct, with 0 non-manifold edges and vertices.
 *
 * The requested minimum distance is bounded below so that a request implies at most
 * MaxDistanceCandidates candidates (the filter would take minutes, not fail, on a smaller
 * one); the target count is capped by FuzzInput.h. vtkSMPTools runs sequentially: a run
 * is deterministic and its coverage stable. SOLT_FUZZ_VERBOSE=1 prints what each stage did.
 */
#include "FuzzCheck.h"
#include "FuzzInput.h"

#include "vtkBlueNoiseResampler.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFeatureDistanceField.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkResamplingMetrics.h"
#include "vtkSMPTools.h"
#include "vtkSOLTRemesher.h"
#include "vtkSOLTSurface.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

namespace
{
constexpr double MaxDistanceCandidates = 20000.0;
bool Verbose = false; // SOLT_FUZZ_VERBOSE=1: print what each stage did

// Records whether the observed algorithm reported an error; swallows its messages.
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* message) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      this->Error = true;
      this->FirstError = this->FirstError.empty() && message ? static_cast<const char*>(message)
                                                             : this->FirstError;
    }
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  bool Error = false;
  std::string FirstError;
};

bool Finite(const double* x)
{
  return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

// Largest side of the bounding box of the finite points (0 when none).
double FiniteExtent(const std::vector<double>& xyz)
{
  double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
  {
    if (Finite(&xyz[i]))
    {
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::min(lo[c], xyz[i + c]);
        hi[c] = std::max(hi[c], xyz[i + c]);
      }
    }
  }
  double extent = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    extent = lo[c] <= hi[c] ? std::max(extent, hi[c] - lo[c]) : extent;
  }
  return extent;
}

// The area the resampler samples: triangles on finite points, weighted by Multiplicity / 3.
double WeightedArea(vtkPolyData* surface, bool weights)
{
  vtkDataArray* multiplicity = surface->GetCellData()->GetArray("Multiplicity");
  double area = 0.0;
  vtkIdType cell = 0, npts;
  const vtkIdType* pts;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
  {
    double a[3], b[3], c[3];
    surface->GetPoint(pts[0], a);
    surface->GetPoint(pts[1], b);
    surface->GetPoint(pts[2], c);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const double t = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (std::isfinite(t))
    {
      area += t * (weights && multiplicity ? multiplicity->GetTuple1(cell) / 3.0 : 1.0);
    }
  }
  return area;
}

void CheckSurface(vtkPolyData* input, vtkPolyData* surface)
{
  const vtkIdType n = input->GetNumberOfPoints();
  SOLT_FUZZ_CHECK(surface->GetNumberOfPoints() == n, "SOLT has %lld points for %lld",
    static_cast<long long>(surface->GetNumberOfPoints()), static_cast<long long>(n));
  vtkCellArray* polys = surface->GetPolys();
  vtkIdType npts;
  const vtkIdType* pts;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    SOLT_FUZZ_CHECK(npts == 3, "SOLT cells are triangles, not %lld-gons", static_cast<long long>(npts));
    SOLT_FUZZ_CHECK(pts[0] >= 0 && pts[0] < n && pts[1] >= 0 && pts[1] < n && pts[2] >= 0 && pts[2] < n,
      "triangle ids in range");
    SOLT_FUZZ_CHECK(pts[0] != pts[1] && pts[1] != pts[2] && pts[0] != pts[2],
      "triangle (%lld %lld %lld) on three distinct points", static_cast<long long>(pts[0]),
      static_cast<long long>(pts[1]), static_cast<long long>(pts[2]));
    double x[3];
    for (int k = 0; k < 3; ++k)
    {
      input->GetPoint(pts[k], x);
      SOLT_FUZZ_CHECK(Finite(x), "no triangle on a NaN/Inf point");
    }
  }
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  vtkDataArray* multiplicity = surface->GetCellData()->GetArray("Multiplicity");
  if (polys->GetNumberOfCells() > 0)
  {
    SOLT_FUZZ_CHECK(normals && normals->GetNumberOfTuples() == n, "SOLT Normals, one per point");
    SOLT_FUZZ_CHECK(multiplicity && multiplicity->GetNumberOfTuples() == polys->GetNumberOfCells(),
      "Multiplicity, one per triangle");
  }
  for (vtkIdType i = 0; normals && i < n; ++i)
  {
    double v[3];
    normals->GetTuple(i, v);
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    SOLT_FUZZ_CHECK(len == 0.0 || std::fabs(len - 1.0) < 1e-4, "normal %lld has length %g",
      static_cast<long long>(i), len);
  }
}

void CheckResampled(const solt_fuzz::ResamplerParameters& p, double minimumDistance,
  vtkPolyData* surface, vtkPolyData* out)
{
  const vtkIdType n = out->GetNumberOfPoints();
  // Feature-aware: when the feature samples alone reach the target, they are the output
  // (with a warning), however many they are.
  vtkDataArray* isFeature = out->GetPointData()->GetArray("IsFeatureSample");
  bool onlyFeatures = isFeature && n > 0;
  for (vtkIdType i = 0; onlyFeatures && i < n; ++i)
  {
    onlyFeatures = isFeature->GetTuple1(i) != 0.0;
  }
  if (onlyFeatures)
  {
    SOLT_FUZZ_CHECK(n >= p.Target, "%lld feature samples only, under the target %lld",
      static_cast<long long>(n), p.Target);
  }
  else if (p.Mode != vtkBlueNoiseResampler::BLUE_NOISE_DISTANCE)
  {
    SOLT_FUZZ_CHECK(n == p.Target, "mode %d: %lld points for a target of %lld", p.Mode,
      static_cast<long long>(n), p.Target);
  }
  else
  {
    SOLT_FUZZ_CHECK(n >= 1, "distance mode gives at least one point");
  }
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  vtkDataArray* source = out->GetPointData()->GetArray("SourceTriangle");
  SOLT_FUZZ_CHECK(normals && normals->GetNumberOfTuples() == n, "Normals, one per point");
  SOLT_FUZZ_CHECK(source && source->GetNumberOfTuples() == n, "SourceTriangle, one per point");
  double maxAbs = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3], v[3];
    out->GetPoint(i, x);
    SOLT_FUZZ_CHECK(Finite(x), "output point %lld is (%g, %g, %g)", static_cast<long long>(i), x[0],
      x[1], x[2]);
    maxAbs = std::max({ maxAbs, std::fabs(x[0]), std::fabs(x[1]), std::fabs(x[2]) });
    normals->GetTuple(i, v);
    SOLT_FUZZ_CHECK(Finite(v), "output normal %lld is finite", static_cast<long long>(i));
    const double t = source->GetTuple1(i);
    SOLT_FUZZ_CHECK(t >= 0 && t < surface->GetNumberOfCells(), "SourceTriangle %g of %lld cells",
      t, static_cast<long long>(surface->GetNumberOfCells()));
  }
  if (p.Mode == vtkBlueNoiseResampler::BLUE_NOISE_DISTANCE && n <= 1500)
  {
    // Never violated, up to the rounding of the translation back from the soup's centre.
    const double slack = 1e-9 * minimumDistance + 8.0 * maxAbs * 2.3e-16;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double a[3], b[3];
      out->GetPoint(i, a);
      for (vtkIdType j = i + 1; j < n; ++j)
      {
        out->GetPoint(j, b);
        const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2]));
        SOLT_FUZZ_CHECK(d >= minimumDistance - slack, "points %lld and %lld are %.17g apart, "
          "MinimumDistance %.17g", static_cast<long long>(i), static_cast<long long>(j), d,
          minimumDistance);
      }
    }
  }
}

void CheckFeatures(bool computeDistance, vtkPolyData* surface, vtkFeatureDistanceField* features)
{
  vtkPolyData* out = features->GetOutput(0);
  vtkPolyData* lines = features->GetOutput(1);
  const vtkIdType n = surface->GetNumberOfPoints();
  vtkDataArray* score = out->GetPointData()->GetArray("FeatureScore");
  vtkDataArray* isFeature = out->GetPointData()->GetArray("IsFeature");
  vtkDataArray* distance = out->GetPointData()->GetArray("FeatureDistance");
  SOLT_FUZZ_CHECK(score && score->GetNumberOfTuples() == n, "FeatureScore, one per point");
  SOLT_FUZZ_CHECK(isFeature && isFeature->GetNumberOfTuples() == n, "IsFeature, one per point");
  SOLT_FUZZ_CHECK(!computeDistance || (distance && distance->GetNumberOfTuples() == n),
    "FeatureDistance, one per point");
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double f = isFeature->GetTuple1(i);
    SOLT_FUZZ_CHECK(f == 0.0 || f == 1.0, "IsFeature %g", f);
    if (computeDistance)
    {
      const double d = distance->GetTuple1(i);
      SOLT_FUZZ_CHECK(d == -1.0 || (d >= 0.0 && std::isfinite(d)), "FeatureDistance %g", d);
      SOLT_FUZZ_CHECK(f == 0.0 || d == 0.0, "FeatureDistance %g on a feature point", d);
    }
  }
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polylines = lines->GetLines();
  for (polylines->InitTraversal(); polylines->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 0; k < npts; ++k)
    {
      SOLT_FUZZ_CHECK(pts[k] >= 0 && pts[k] < lines->GetNumberOfPoints(), "polyline ids in range");
    }
  }
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> RunSurface(const solt_fuzz::SurfaceParameters& s, vtkPolyData* cloud,
  double extent, MessageObserver* messages)
{
  vtkNew<vtkSOLTSurface> solt;
  messages->Watch(solt);
  solt->SetInputData(cloud);
  solt->SetNeighborhoodMode(s.NeighborhoodMode);
  solt->SetNumberOfNeighbors(s.NumberOfNeighbors);
  solt->SetRadius(s.RadiusFraction * extent);
  solt->SetRadiusFactor(s.RadiusFactor);
  solt->SetTangentThreshold(s.TangentThreshold);
  solt->SetDegeneracyTolerance(s.DegeneracyTolerance);
  solt->SetMinimumMultiplicity(s.MinimumMultiplicity);
  solt->SetOrientNormals(s.OrientNormals);
  solt->Update();
  vtkSmartPointer<vtkPolyData> surface = solt->GetOutput();
  if (!messages->Error)
  {
    CheckSurface(cloud, surface);
  }
  return surface;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> RunResampler(const solt_fuzz::ResamplerParameters& r,
  vtkPolyData* surface, double extent, MessageObserver* messages, double* minimumDistance)
{
  vtkNew<vtkBlueNoiseResampler> resampler;
  messages->Watch(resampler);
  resampler->SetInputData(surface);
  resampler->SetSamplingMode(r.Mode);
  resampler->SetTargetNumberOfPoints(r.Target);
  resampler->SetRelaxationIterations(r.RelaxationIterations);
  resampler->SetSeed(static_cast<int>(r.Seed));
  resampler->SetCandidateFactor(r.CandidateFactor);
  resampler->SetUseMultiplicityWeights(r.MultiplicityWeights);
  resampler->SetFeatureAware(r.FeatureAware);
  resampler->SetFeatureDetectionMethod(r.PlanePairs ? 1 : 0);
  resampler->SetFeatureAngle(r.FeatureAngle);
  resampler->SetMinimumFeatureSize(r.MinimumFeatureSize);
  resampler->SetFeatureDensityFactor(r.FeatureDensityFactor);
  resampler->SetFeatureBandWidth(r.FeatureBandWidth);
  resampler->SetFeatureMinimumMultiplicity(r.FeatureMinimumMultiplicity);
  *minimumDistance = 0.0;
  if (r.DistanceExponent < 3.15) // larger codes: 0, the refused value
  {
    const double area = WeightedArea(surface, r.MultiplicityWeights);
    const double factor = resampler->GetCandidateFactor(); // clamped
    const double smallest = std::sqrt(factor * area / (0.5 * std::sqrt(3.0) * MaxDistanceCandidates));
    *minimumDistance = std::max(
      (extent > 0.0 ? extent : 1.0) * std::pow(10.0, -r.DistanceExponent), smallest);
  }
  resampler->SetMinimumDistance(*minimumDistance);
  resampler->Update();
  vtkSmartPointer<vtkPolyData> resampled = resampler->GetOutput();
  if (messages->Error)
  {
    SOLT_FUZZ_CHECK(resampled->GetNumberOfPoints() == 0, "an error gives an empty output (%s)",
      messages->FirstError.c_str());
  }
  else
  {
    CheckResampled(r, *minimumDistance, surface, resampled);
  }
  return resampled;
}

//------------------------------------------------------------------------------
void RunMetrics(const solt_fuzz::MetricsParameters& m, std::uint32_t seed, vtkPolyData* surface,
  vtkPolyData* resampled)
{
  vtkNew<vtkResamplingMetrics> metrics;
  vtkNew<MessageObserver> messages;
  messages->Watch(metrics);
  metrics->SetReferenceData(surface);
  metrics->SetResultData(resampled);
  metrics->SetCoverageSamples(m.CoverageSamples);
  metrics->SetNumberOfHistogramBins(m.HistogramBins);
  metrics->SetComputeVolume(m.ComputeVolume);
  metrics->SetVolumeResolution(m.VolumeResolution);
  metrics->SetVolumeNeighbors(m.VolumeNeighbors);
  metrics->SetSeed(static_cast<int>(seed));
  metrics->Update();
  if (!messages->Error)
  {
    vtkTable* table = vtkTable::SafeDownCast(metrics->GetOutputDataObject(0));
    SOLT_FUZZ_CHECK(table && table->GetNumberOfRows() == 1, "the metrics table has one row");
  }
}

//------------------------------------------------------------------------------
void RunFeatures(const solt_fuzz::FuzzCase& f, vtkPolyData* surface)
{
  vtkNew<vtkFeatureDistanceField> features;
  vtkNew<MessageObserver> messages;
  messages->Watch(features);
  features->SetInputData(surface);
  features->SetDetectionMethod(f.Resampler.PlanePairs ? 1 : 0);
  features->SetFeatureAngle(f.Resampler.FeatureAngle);
  features->SetMinimumMultiplicity(f.Resampler.FeatureMinimumMultiplicity);
  features->SetMinimumFeatureSize(f.Resampler.MinimumFeatureSize);
  features->SetComputeDistance(f.Metrics.ComputeFeatureDistance);
  features->Update();
  if (!messages->Error)
  {
    CheckFeatures(f.Metrics.ComputeFeatureDistance, surface, features);
  }
}

//------------------------------------------------------------------------------
// vtkSOLTRemesher on `cloud` (the fuzzed cloud itself, or the resampled one): the input's
// points, triangles of three distinct existing points, every directed edge used once
// (edge-manifold, consistently oriented), the counters saying 0 non-manifold edges and
// vertices, one MinimumAngle per triangle.
void RunRemesher(const solt_fuzz::SurfaceParameters& s, vtkPolyData* cloud)
{
  vtkNew<vtkSOLTRemesher> remesher;
  vtkNew<MessageObserver> messages;
  messages->Watch(remesher);
  remesher->SetInputData(cloud);
  remesher->SetNumberOfNeighbors(s.NumberOfNeighbors);
  remesher->SetMinimumMultiplicity(s.MinimumMultiplicity);
  remesher->Update();
  vtkPolyData* mesh = remesher->GetOutput();
  SOLT_FUZZ_CHECK(mesh->GetNumberOfPoints() == cloud->GetNumberOfPoints(),
    "the remesh keeps the input's points");
  std::set<std::pair<vtkIdType, vtkIdType>> directed;
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    SOLT_FUZZ_CHECK(npts == 3, "the remesh has triangles only");
    for (int k = 0; k < 3; ++k)
    {
      SOLT_FUZZ_CHECK(ids[k] >= 0 && ids[k] < mesh->GetNumberOfPoints(), "remesh ids in range");
      SOLT_FUZZ_CHECK(ids[k] != ids[(k + 1) % 3], "remesh triangles have distinct corners");
      SOLT_FUZZ_CHECK(directed.insert({ ids[k], ids[(k + 1) % 3] }).second,
        "every directed edge of the remesh is used once");
    }
  }
  SOLT_FUZZ_CHECK(remesher->GetNumberOfNonManifoldEdges() == 0 &&
      remesher->GetNumberOfNonManifoldVertices() == 0,
    "the remesh is manifold");
  vtkDataArray* angles = mesh->GetCellData()->GetArray("MinimumAngle");
  SOLT_FUZZ_CHECK(angles && angles->GetNumberOfTuples() == mesh->GetNumberOfPolys(),
    "one MinimumAngle per remesh triangle");
}
}

//------------------------------------------------------------------------------
extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkSMPTools::SetBackend("Sequential");
  const char* verbose = std::getenv("SOLT_FUZZ_VERBOSE");
  Verbose = verbose && *verbose && *verbose != '0';
  return 0;
}

//------------------------------------------------------------------------------
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const solt_fuzz::FuzzCase f = solt_fuzz::Decode(data, size);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(f.Points.size() / 3));
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    points->SetPoint(i, &f.Points[3 * static_cast<std::size_t>(i)]);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  const double extent = FiniteExtent(f.Points);

  vtkNew<MessageObserver> soltMessages, resamplerMessages;
  vtkSmartPointer<vtkPolyData> surface = RunSurface(f.Surface, cloud, extent, soltMessages);
  double minimumDistance = 0.0;
  vtkSmartPointer<vtkPolyData> resampled =
    RunResampler(f.Resampler, surface, extent, resamplerMessages, &minimumDistance);
  if (Verbose)
  {
    std::fprintf(stderr,
      "cloud %lld points -> SOLT %lld triangles%s%s -> mode %d target %lld distance %g -> %lld "
      "points%s%s\n",
      static_cast<long long>(cloud->GetNumberOfPoints()),
      static_cast<long long>(surface->GetNumberOfPolys()), soltMessages->Error ? ", error: " : "",
      soltMessages->FirstError.c_str(), f.Resampler.Mode, f.Resampler.Target, minimumDistance,
      static_cast<long long>(resampled->GetNumberOfPoints()),
      resamplerMessages->Error ? ", error: " : "", resamplerMessages->FirstError.c_str());
  }
  RunMetrics(f.Metrics, f.Resampler.Seed, surface, resampled);
  RunFeatures(f, surface);
  RunRemesher(f.Surface, cloud);
  RunRemesher(f.Surface, resampled);
  return 0;
}
