// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlueNoiseResampler.h"

#include "Core/AttributePolicy.h"
#include "Core/DenoisingProjection.h"
#include "Core/Sampler.h"
#include "Core/Stopwatch.h"
#include "Core/SpacingRefinement.h"
#include "Core/SurfaceRelaxation.h"

#include "SOLTAttributeTransfer.h"
#include "SOLTExecution.h"
#include "SOLTLargeArray.h"
#include "SOLTPolyDataSoup.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include "Core/PointGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBlueNoiseResampler);
vtkCxxSetObjectMacro(vtkBlueNoiseResampler, Controller, vtkMultiProcessController);

namespace
{
//------------------------------------------------------------------------------
// The samples translated back by the soup's centre, in the input's precision.
template <typename ArrayT>
vtkSmartPointer<vtkPoints> MakePoints(const solt::SampleSet& samples, const double* center)
{
  using T = typename ArrayT::ValueType;
  const vtkIdType n = samples.GetNumberOfSamples();
  auto xyz = SOLTLargeArray<ArrayT>(n, 3);
  T* dst = xyz->GetPointer(0);
  const double* pos = samples.Positions.data();
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        dst[3 * i + c] = static_cast<T>(pos[3 * i + c] + center[c]);
      }
    }
  });
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(xyz);
  return points;
}

//------------------------------------------------------------------------------
// One vertex cell per point.
vtkSmartPointer<vtkCellArray> MakeVertices(vtkIdType n)
{
  auto offsets = SOLTLargeArray<vtkTypeInt64Array>(n + 1, 1);
  auto connectivity = SOLTLargeArray<vtkTypeInt64Array>(n, 1);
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
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, connectivity);
  return verts;
}

//------------------------------------------------------------------------------
// The input's normals interpolated and normalised, or the triangle's geometric normal.
vtkSmartPointer<vtkFloatArray> MakeNormals(
  const SOLTPolyDataSoup& gathered, vtkDataArray* inNormals, const solt::SampleSet& samples)
{
  const solt::TriangleSoup& soup = gathered.Soup;
  const vtkIdType n = samples.GetNumberOfSamples();
  auto normals = SOLTLargeArray<vtkFloatArray>(n, 3);
  normals->SetName("Normals");
  const bool interpolate = inNormals && inNormals->GetNumberOfComponents() == 3;
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      const auto* v = soup.Triangle(samples.Triangle[i]);
      double nn[3] = { 0.0, 0.0, 0.0 };
      if (interpolate)
      {
        const double* w = &samples.Barycentric[3 * i];
        for (int k = 0; k < 3; ++k)
        {
          double t[3];
          inNormals->GetTuple(gathered.Original[v[k]], t);
          for (int c = 0; c < 3; ++c)
          {
            nn[c] += w[k] * t[c];
          }
        }
      }
      const double len0 = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
      if (!(len0 > 1e-12) || !std::isfinite(len0)) // none, or NaN/Inf input normals
      {
        const double *a = soup.Point(v[0]), *bb = soup.Point(v[1]), *c = soup.Point(v[2]);
        const double u[3] = { bb[0] - a[0], bb[1] - a[1], bb[2] - a[2] };
        const double w2[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
        nn[0] = u[1] * w2[2] - u[2] * w2[1];
        nn[1] = u[2] * w2[0] - u[0] * w2[2];
        nn[2] = u[0] * w2[1] - u[1] * w2[0];
      }
      // Scaled by its largest component first, in double: a cross product of tiny or huge
      // edges (coordinates near 1e-30 or 1e31) neither underflows nor overflows (an
      // infinite or NaN one gives no normal, (0, 0, 0)).
      const bool finite = std::isfinite(nn[0]) && std::isfinite(nn[1]) && std::isfinite(nn[2]);
      const double big = std::max({ std::fabs(nn[0]), std::fabs(nn[1]), std::fabs(nn[2]) });
      for (double& c : nn)
      {
        c = finite && big > 0.0 ? c / big : 0.0;
      }
      const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
      const double s = len > 0.0 ? 1.0 / len : 0.0;
      normals->SetTypedTuple(i, std::array<float, 3>{ static_cast<float>(nn[0] * s),
                                  static_cast<float>(nn[1] * s), static_cast<float>(nn[2] * s) }
                                  .data());
    }
  });
  return normals;
}

//------------------------------------------------------------------------------
// The input's normals: the normals attribute, else a 3-component floating "Normals".
vtkDataArray* InputNormals(vtkPointData* inPD)
{
  if (vtkDataArray* normals = inPD->GetNormals())
  {
    return normals;
  }
  vtkDataArray* named = inPD->GetArray("Normals");
  return named && named->GetNumberOfComponents() == 3 &&
      !SOLTIsIntegralType(named->GetDataType())
    ? named
    : nullptr;
}

//------------------------------------------------------------------------------
std::string JoinNames(const std::vector<std::string>& names)
{
  std::string joined;
  for (const std::string& name : names)
  {
    joined += (joined.empty() ? "" : ", ") + name;
  }
  return joined.empty() ? "none" : joined;
}

//------------------------------------------------------------------------------
// The input cell of each sample.
vtkSmartPointer<vtkIdTypeArray> MakeSourceTriangles(
  const SOLTPolyDataSoup& gathered, const solt::SampleSet& samples)
{
  const vtkIdType n = samples.GetNumberOfSamples();
  auto source = SOLTLargeArray<vtkIdTypeArray>(n, 1);
  source->SetName("SourceTriangle");
  vtkIdType* ids = source->GetPointer(0);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      ids[i] = gathered.SourceCellOf(samples.Triangle[i]);
    }
  });
  return source;
}

//------------------------------------------------------------------------------
// Feature mode: IsFeatureSample and FeatureDistance (D interpolated, 0 on the features).
void AddFeatureArrays(const solt::TriangleSoup& soup, const solt::SamplingResult& result,
  vtkPointData* outPD)
{
  const solt::SampleSet& samples = result.Samples;
  const vtkIdType n = samples.GetNumberOfSamples();
  vtkNew<vtkUnsignedCharArray> isSample;
  isSample->SetName("IsFeatureSample");
  isSample->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> distance;
  distance->SetName("FeatureDistance");
  distance->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    isSample->SetValue(i, samples.Fixed[i]);
    const auto* v = soup.Triangle(samples.Triangle[i]);
    double d = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double dk = result.FeatureDistance[v[k]];
      d += samples.Barycentric[3 * i + k] * (std::isfinite(dk) ? dk : 0.0);
    }
    distance->SetValue(i, samples.Fixed[i] ? 0.0 : d);
  }
  outPD->AddArray(isSample);
  outPD->AddArray(distance);
}

//------------------------------------------------------------------------------
// The smallest distance between two samples: the sampler's exact figure, else by search.
double SmallestPairDistance(const solt::SamplingResult& result)
{
  if (result.MinimumDistance >= 0.0)
  {
    return result.MinimumDistance;
  }
  const vtkIdType n = result.Samples.GetNumberOfSamples();
  if (n < 2)
  {
    return 0.0;
  }
  solt::PointGrid grid(result.Samples.Positions.data(), static_cast<int>(n));
  std::vector<double> nearest(n, 0.0);
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType i = b; i < e; ++i)
    {
      solt::PointGrid::Index id;
      double d2 = 0.0;
      nearest[i] = grid.FindKNearest(static_cast<int>(i), 1, &id, &d2) ? std::sqrt(d2) : 0.0;
    }
  });
  return *std::min_element(nearest.begin(), nearest.end());
}

//------------------------------------------------------------------------------
void AddFieldValue(vtkPolyData* output, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  output->GetFieldData()->AddArray(a);
}
} // namespace

//------------------------------------------------------------------------------
double vtkBlueNoiseResampler::EstimateMemory(
  int samplingMode, double numberOfPoints, double candidateFactor)
{
  return solt::EstimateSamplingBytes(
    static_cast<solt::SamplingMode>(samplingMode), numberOfPoints, candidateFactor);
}

//------------------------------------------------------------------------------
int vtkBlueNoiseResampler::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::ValidateParameters()
{
  const vtkIdType maxPoints = GetMaximumNumberOfPoints();
  const bool distanceMode = this->SamplingMode == BLUE_NOISE_DISTANCE;
  if (!distanceMode && this->TargetNumberOfPoints <= 0)
  {
    vtkErrorMacro("TargetNumberOfPoints " << this->TargetNumberOfPoints << " must be positive.");
    return false;
  }
  if (!distanceMode && this->TargetNumberOfPoints > maxPoints)
  {
    vtkErrorMacro("TargetNumberOfPoints " << this->TargetNumberOfPoints << " exceeds the cap of "
                                          << maxPoints << " points; nothing allocated.");
    return false;
  }
  if (distanceMode && !(this->MinimumDistance > 0.0))
  {
    vtkErrorMacro("MinimumDistance " << this->MinimumDistance
                                     << " must be positive in BLUE_NOISE_DISTANCE mode.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::ResolveAttributePolicy(
  vtkPointData* inPD, std::vector<solt::AttributeKind>& kinds)
{
  const solt::AttributeOverrides overrides =
    solt::AttributeOverrides::Parse(this->CategoricalArrays, this->ContinuousArrays);
  const std::vector<std::string> both = overrides.Conflicts();
  if (!both.empty())
  {
    vtkErrorMacro("Arrays listed both in CategoricalArrays and in ContinuousArrays: "
      << JoinNames(both) << "; list each in one of them.");
    return false;
  }
  std::vector<std::string> existing;
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    const char* name = inPD->GetArrayName(a);
    existing.emplace_back(name ? name : "");
  }
  const std::vector<std::string> missing = overrides.Missing(existing);
  if (!missing.empty())
  {
    std::vector<std::string> named;
    std::copy_if(existing.begin(), existing.end(), std::back_inserter(named),
      [](const std::string& n) { return !n.empty(); });
    vtkWarningMacro("The attribute policy names arrays the input does not have: "
      << JoinNames(missing) << " (the input point arrays: " << JoinNames(named) << ").");
  }
  vtkDataArray* normals = InputNormals(inPD);
  if (normals && normals->GetName() &&
    std::count(overrides.Categorical.begin(), overrides.Categorical.end(), normals->GetName()))
  {
    vtkWarningMacro("CategoricalArrays names the normals '"
      << normals->GetName() << "': normals are always blended and renormalised.");
  }
  kinds.clear();
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = inPD->GetArray(a);
    const bool integral = array && SOLTIsIntegralType(array->GetDataType());
    kinds.push_back(overrides.Kind(existing[a], integral));
  }
  return true;
}

//------------------------------------------------------------------------------
solt::SamplingParameters vtkBlueNoiseResampler::GetSamplingParameters()
{
  solt::SamplingParameters p;
  p.Mode = static_cast<solt::SamplingMode>(this->SamplingMode);
  p.Target = this->TargetNumberOfPoints;
  p.MinimumDistance = this->MinimumDistance;
  p.CandidateFactor = this->CandidateFactor;
  p.Seed = static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed));
  p.FeatureAware = this->FeatureAware;
  if (this->FeatureAware && this->SamplingMode != BLUE_NOISE_COUNT)
  {
    vtkWarningMacro("FeatureAware applies to the BLUE_NOISE_COUNT mode only; ignored.");
    p.FeatureAware = false;
  }
  p.FeatureAngle = this->FeatureAngle;
  p.FeatureDensityFactor = this->FeatureDensityFactor;
  p.FeatureBandWidth = this->FeatureBandWidth;
  p.MinimumFeatureSize = this->MinimumFeatureSize;
  p.FeatureDetection = static_cast<solt::FeatureMethod>(this->FeatureDetectionMethod);
  p.FeatureMinimumMultiplicity = this->FeatureMinimumMultiplicity;
  return p;
}

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::Refine(const solt::TriangleSoup& soup, double area,
  const solt::Execution& execution, solt::SamplingResult& result)
{
  // The count mode's own last step: the other modes' outputs keep their meaning, and the
  // feature-aware result its feature samples and raised density.
  if (this->RefinementIterations <= 0 || this->SamplingMode != BLUE_NOISE_COUNT ||
    result.FeatureMode || result.Samples.GetNumberOfSamples() <= 1)
  {
    return true;
  }
  solt::Stopwatch clock;
  // The points move: the smallest distance is the refinement's when it can prove it. A
  // relaxation moves every sample afterwards: no close-pair repair before it.
  const bool ok = solt::RefineSpacing(soup, area, this->RefinementIterations, execution,
    result.Samples, 0.6, 0.7, &result.MinimumDistance, this->RelaxationIterations <= 0);
  this->RefinementTime = clock.Seconds();
  return ok;
}

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::Relax(const solt::TriangleSoup& soup, double area,
  const solt::Execution& execution, solt::SamplingResult& result)
{
  if (this->RelaxationIterations > 0 && this->SamplingMode == BLUE_NOISE_DISTANCE)
  {
    vtkWarningMacro("RelaxationIterations is ignored in BLUE_NOISE_DISTANCE mode: it could bring "
                    "points closer than MinimumDistance.");
    return true;
  }
  if (this->RelaxationIterations > 0 && result.FeatureMode)
  {
    vtkWarningMacro("RelaxationIterations is ignored with FeatureAware: relaxation would move the "
                    "feature samples and flatten the density raised near features.");
    return true;
  }
  if (this->RelaxationIterations <= 0 || result.Samples.GetNumberOfSamples() <= 1)
  {
    return true;
  }
  solt::Stopwatch clock;
  result.MinimumDistance = -1.0; // the points move
  const bool ok =
    solt::RelaxSamples(soup, area, this->RelaxationIterations, execution, result.Samples, 0.7, 0.9);
  this->RelaxationTime = clock.Seconds();
  return ok;
}

//------------------------------------------------------------------------------
bool vtkBlueNoiseResampler::ProjectDenoised(vtkPolyData* input, const solt::TriangleSoup& soup,
  const solt::Execution& execution, solt::SamplingResult& result)
{
  vtkDataArray* noise = input->GetFieldData()->GetArray("DenoiseNoiseScale");
  if (!this->ProjectDenoisedSamples || this->SamplingMode == BLUE_NOISE_DISTANCE ||
    !input->GetPointData()->GetArray("DenoiseDisplacement") || !noise ||
    noise->GetNumberOfTuples() < 1)
  {
    return true;
  }
  solt::Stopwatch clock;
  solt::SampleSet& samples = result.Samples;
  solt::DenoisingProjectionOptions options;
  options.NoiseScale = noise->GetTuple1(0);
  solt::DenoisingProjection projection(soup.Points.data(), soup.GetNumberOfPoints(), options);
  const bool ok = projection.Run(execution, samples.Positions.data(),
    samples.Fixed.empty() ? nullptr : samples.Fixed.data(), samples.GetNumberOfSamples(), 0.98,
    0.99);
  this->ProjectionTime = clock.Seconds();
  return ok;
}

//------------------------------------------------------------------------------
void vtkBlueNoiseResampler::WriteOutput(vtkPolyData* input, const SOLTPolyDataSoup& gathered,
  const solt::SamplingResult& result, const std::vector<solt::AttributeKind>& kinds,
  vtkPolyData* output)
{
  const solt::TriangleSoup& soup = gathered.Soup;
  const solt::SampleSet& samples = result.Samples;
  const vtkIdType n = samples.GetNumberOfSamples();
  output->SetPoints(input->GetPoints()->GetDataType() == VTK_DOUBLE
      ? MakePoints<vtkDoubleArray>(samples, soup.Center)
      : MakePoints<vtkFloatArray>(samples, soup.Center));
  output->SetVerts(MakeVertices(n));
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  vtkDataArray* inNormals = InputNormals(inPD);
  const std::vector<vtkIdType> dominant = SOLTDominantSources(soup, gathered.Original, samples);
  vtkNew<vtkStringArray> policy;
  policy->SetName("AttributePolicy");
  for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* src = inPD->GetArray(a);
    // A distributed SOLT's piece marks the other ranks' points (vtkGhostType) and numbers
    // its points (GlobalIds): neither describes a sample, which is owned by its rank.
    const bool pieceBookkeeping = src &&
      (src == inPD->GetGlobalIds() ||
        (src->GetName() && std::string(src->GetName()) == vtkDataSetAttributes::GhostArrayName()));
    if (src && src != inNormals && !pieceBookkeeping)
    {
      outPD->AddArray(
        SOLTTransferAttribute(src, kinds[a], soup, gathered.Original, samples, dominant));
      policy->InsertNextValue(std::string(src->GetName() ? src->GetName() : "") + ":" +
        solt::AttributeKindName(kinds[a]));
    }
  }
  if (inNormals)
  {
    policy->InsertNextValue(std::string(inNormals->GetName() ? inNormals->GetName() : "") +
      ":" + solt::AttributeKindName(solt::AttributeKind::Continuous));
  }
  outPD->SetNormals(MakeNormals(gathered, inNormals, samples));
  outPD->AddArray(MakeSourceTriangles(gathered, samples));
  if (result.FeatureMode)
  {
    AddFeatureArrays(soup, result, outPD);
  }
  // The input's field data is in the output already (vtkDemandDrivenPipeline passes it
  // before RequestData); AddArray replaces an input array of the same name.
  output->GetFieldData()->AddArray(policy);
  AddFieldValue(output, "MinimumDistance", SmallestPairDistance(result));
  if (this->SamplingMode == BLUE_NOISE_DISTANCE)
  {
    AddFieldValue(output, "RequestedMinimumDistance", this->MinimumDistance);
  }
  if (result.FeatureMode)
  {
    AddFieldValue(output, "FeatureSpacing", result.FeatureSpacing);
    AddFieldValue(output, "SurfaceSpacing", result.SurfaceSpacing);
  }
  vtkNew<vtkIntArray> seedArray;
  seedArray->SetName("Seed");
  seedArray->InsertNextValue(this->Seed);
  output->GetFieldData()->AddArray(seedArray);
}

//------------------------------------------------------------------------------
int vtkBlueNoiseResampler::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->CandidateTime = this->EliminationTime = this->RefinementTime = this->RelaxationTime =
    this->ProjectionTime = this->AttributeTime = 0.0;
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  if (!this->ValidateParameters())
  {
    return 1;
  }
  // Distributed when the ranks run this filter together: several processes, and the
  // pipeline asks this rank for one piece of several (a run on one rank alone asks for one).
  if (this->Controller && this->Controller->GetNumberOfProcesses() > 1 &&
    outputVector->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    return this->RequestDistributed(input, output);
  }
  vtkCellArray* polys = input->GetPolys();
  if (input->GetNumberOfPoints() == 0 &&
    outputVector->GetInformationObject(0)->Get(
      vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
  {
    vtkDebugMacro("Empty piece: nothing to resample."); // normal in a distributed run
    return 1;
  }
  if (input->GetNumberOfPoints() == 0 || !polys || polys->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input has no polygons: resample a surface (run SOLT Surface on a cloud first).");
    return 1;
  }
  std::vector<solt::AttributeKind> kinds;
  if (!this->ResolveAttributePolicy(input->GetPointData(), kinds))
  {
    return 1;
  }
  SOLTPolyDataSoup gathered;
  gathered.ImplicitSourceCells = true; // read through SourceCellOf only
  gathered.Gather(input, this->UseMultiplicityWeights);
  std::vector<vtkIdType>().swap(gathered.Compact); // input id -> soup point: not used past here
  // Without a left-out point, soup point i is input point i: the map is rebuilt for the
  // output arrays instead of being held through the sampling and the refinement.
  const bool identity = gathered.SkippedPoints == 0;
  const std::size_t numSoupPoints = gathered.Original.size();
  if (identity)
  {
    std::vector<vtkIdType>().swap(gathered.Original);
  }
  if (gathered.InvalidCells > 0)
  {
    vtkWarningMacro(<< gathered.InvalidCells
                    << " polygons name points the input does not have; they are skipped.");
  }
  if (gathered.SkippedTriangles > 0)
  {
    vtkWarningMacro(<< gathered.SkippedTriangles << " triangles with NaN or Inf vertices are skipped.");
  }
  const solt::TriangleSoup& soup = gathered.Soup;
  const solt::Execution execution = SOLTExecution(
    this, [this](const std::string& m) { vtkWarningMacro(<< m); },
    [this](const std::string& m) { vtkErrorMacro(<< m); });
  auto surface = std::unique_ptr<const solt::SurfaceSampler>(
    new solt::SurfaceSampler(soup.Points.data(), soup.Triangles.data(),
      soup.GetNumberOfTriangles(), soup.Weights.data(), &execution));
  if (surface->GetNumberOfUsableTriangles() == 0)
  {
    vtkErrorMacro("The input's polygons all have zero area (or invalid vertices): nothing to sample.");
    return 1;
  }
  const solt::SamplingParameters parameters = this->GetSamplingParameters();
  if (!parameters.FeatureAware)
  {
    // The triangle weights are in the area CDF already; only the feature-aware sampler
    // reads them (and the multiplicities) again: 9 bytes per triangle less from here.
    std::vector<double>().swap(gathered.Soup.Weights);
    std::vector<std::uint8_t>().swap(gathered.Soup.Multiplicity);
  }
  solt::SamplingResult result;
  if (!solt::MakeSampler(parameters)->Run({ soup, *surface, parameters }, execution, result))
  {
    return 1;
  }
  // The area CDF (and the feature-aware sampler's triangle weights) serve the sampling
  // only: freed before the refinement.
  const double weightedArea = surface->GetWeightedArea();
  surface.reset();
  std::vector<double>().swap(gathered.Soup.Weights);
  this->CandidateTime = result.CandidateSeconds;
  this->EliminationTime = result.EliminationSeconds;
  // The weighted area discounts the overlap of the fans: it estimates the true area.
  if (!this->Refine(soup, weightedArea, execution, result) ||
    !this->Relax(soup, weightedArea, execution, result) ||
    !this->ProjectDenoised(input, soup, execution, result))
  {
    return 1;
  }
  solt::Stopwatch clock;
  if (identity)
  {
    gathered.Original.resize(numSoupPoints);
    std::iota(gathered.Original.begin(), gathered.Original.end(), vtkIdType(0));
  }
  this->WriteOutput(input, gathered, result, kinds, output);
  this->AttributeTime = clock.Seconds();
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
vtkBlueNoiseResampler::vtkBlueNoiseResampler()
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkBlueNoiseResampler::~vtkBlueNoiseResampler()
{
  this->SetController(nullptr);
  this->SetCategoricalArrays(nullptr);
  this->SetContinuousArrays(nullptr);
}

//------------------------------------------------------------------------------
void vtkBlueNoiseResampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplingMode: " << this->SamplingMode << "\n";
  os << indent << "TargetNumberOfPoints: " << this->TargetNumberOfPoints << "\n";
  os << indent << "MinimumDistance: " << this->MinimumDistance << "\n";
  os << indent << "RelaxationIterations: " << this->RelaxationIterations << "\n";
  os << indent << "RefinementIterations: " << this->RefinementIterations << "\n";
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
  os << indent << "FeatureMinimumMultiplicity: " << this->FeatureMinimumMultiplicity << "\n";
  os << indent << "CategoricalArrays: "
     << (this->CategoricalArrays ? this->CategoricalArrays : "(none)") << "\n";
  os << indent << "ContinuousArrays: "
     << (this->ContinuousArrays ? this->ContinuousArrays : "(none)") << "\n";
  os << indent << "ProjectDenoisedSamples: " << (this->ProjectDenoisedSamples ? "On" : "Off")
     << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
}
