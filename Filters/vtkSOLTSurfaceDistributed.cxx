// SPDX-License-Identifier: BSD-3-Clause
// vtkSOLTSurface's distributed run (vtkSOLTSurface.h, SetController; the design and its
// limits: docs/design/distributed.md). Every step below is collective over the
// controller's ranks and runs on every rank, empty ones included; the single-process
// pipeline (RunPipeline) then runs on each rank's part alone, with no communication.
#include "vtkSOLTSurface.h"

#include "Core/DistributedPoints.h"
#include "Core/LocalTriangulation.h"
#include "Core/OutlierDetection.h"
#include "Core/Stopwatch.h"

#include "SOLTControllerCommunicator.h"
#include "SOLTDistributedOrientation.h"
#include "SOLTExecution.h"
#include "SOLTFinitePoints.h"
#include "SOLTNeighborQuery.h"
#include "SOLTSurfaceContext.h"
#include "SOLTSurfaceParts.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

//------------------------------------------------------------------------------
// The point arrays that travel with the points: the numeric arrays that every rank with
// points has, with the same type and components, in the lowest such rank's order.
struct SOLTRecordLayout
{
  struct Field
  {
    std::string Name;
    int Type;
    int Components;
    std::size_t TupleBytes;
    std::size_t Offset;
  };
  std::vector<Field> Fields;
  std::size_t Size = 0;
  std::vector<std::string> Dropped; // arrays some rank lacks (or not numeric)
};

namespace
{
using RecordLayout = SOLTRecordLayout;

std::string Describe(vtkPointData* pd, vtkIdType numPoints)
{
  std::ostringstream text;
  text << (numPoints > 0 ? 1 : 0) << "\n";
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && array->GetName())
    {
      text << array->GetName() << "\t" << array->GetDataType() << "\t"
           << array->GetNumberOfComponents() << "\t" << array->GetDataTypeSize() << "\n";
    }
  }
  return text.str();
}

bool AgreeOnLayout(solt::Communicator& comm, vtkPointData* pd, vtkIdType numPoints,
  RecordLayout& layout)
{
  const std::string mine = Describe(pd, numPoints);
  std::vector<solt::Bytes> all;
  if (!comm.AllGather(solt::Bytes(mine.begin(), mine.end()), all))
  {
    return false;
  }
  std::vector<std::vector<std::string>> lists;
  for (const solt::Bytes& bytes : all)
  {
    std::istringstream text(std::string(bytes.begin(), bytes.end()));
    std::string line;
    std::getline(text, line);
    if (line != "1")
    {
      continue; // an empty rank's arrays do not count
    }
    lists.emplace_back();
    while (std::getline(text, line))
    {
      lists.back().push_back(line);
    }
  }
  if (lists.empty())
  {
    return true;
  }
  for (const std::string& line : lists[0])
  {
    bool everywhere = true;
    for (const auto& list : lists)
    {
      everywhere = everywhere && std::find(list.begin(), list.end(), line) != list.end();
    }
    std::istringstream fields(line);
    RecordLayout::Field f;
    std::string type, components, size;
    std::getline(fields, f.Name, '\t');
    std::getline(fields, type, '\t');
    std::getline(fields, components, '\t');
    std::getline(fields, size, '\t');
    if (!everywhere)
    {
      layout.Dropped.push_back(f.Name);
      continue;
    }
    f.Type = std::stoi(type);
    f.Components = std::stoi(components);
    f.TupleBytes = static_cast<std::size_t>(f.Components) * std::stoul(size);
    f.Offset = layout.Size;
    layout.Size += f.TupleBytes;
    layout.Fields.push_back(f);
  }
  return true;
}

// The records of the given input points (layout's fields, tuple bytes as in memory). A
// piece without points has none, whatever arrays it lacks: an empty rank's arrays do not
// count in the layout (ParaView's serial readers give the other ranks an empty piece
// without points or arrays).
std::vector<std::uint8_t> PackRecords(
  vtkPointData* pd, const RecordLayout& layout, const std::vector<vtkIdType>& ids)
{
  std::vector<std::uint8_t> records(layout.Size * ids.size());
  for (const auto& f : layout.Fields)
  {
    vtkDataArray* array = ids.empty() ? nullptr : pd->GetArray(f.Name.c_str());
    if (!array)
    {
      continue;
    }
    const auto* data = static_cast<const std::uint8_t*>(array->GetVoidPointer(0));
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
      std::memcpy(records.data() + layout.Size * i + f.Offset,
        data + f.TupleBytes * static_cast<std::size_t>(ids[i]), f.TupleBytes);
    }
  }
  return records;
}

// The arrays of a part's points from their records.
void UnpackRecords(const std::vector<std::uint8_t>& records, const RecordLayout& layout,
  vtkIdType n, vtkPointData* pd)
{
  for (const auto& f : layout.Fields)
  {
    vtkSmartPointer<vtkDataArray> array =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(f.Type));
    array->SetName(f.Name.c_str());
    array->SetNumberOfComponents(f.Components);
    array->SetNumberOfTuples(n);
    auto* data = static_cast<std::uint8_t*>(array->GetVoidPointer(0));
    for (vtkIdType i = 0; i < n; ++i)
    {
      std::memcpy(data + f.TupleBytes * static_cast<std::size_t>(i),
        records.data() + layout.Size * static_cast<std::size_t>(i) + f.Offset, f.TupleBytes);
    }
    pd->AddArray(array);
  }
}

} // namespace

namespace SOLTPart
{
//------------------------------------------------------------------------------
// The translation centre of the whole cloud, as SOLTFinitePoints chooses it for one
// process: the box centre, or the median of a strided sample of the spatial order.
bool WholeCloudCentre(solt::Communicator& comm, const solt::DistributedCloud& cloud, double center[3])
{
  for (int c = 0; c < 3; ++c)
  {
    center[c] = cloud.GlobalCount > 0 ? 0.5 * (cloud.Box[c] + cloud.Box[3 + c]) : 0.0;
  }
  if (cloud.GlobalCount < 4)
  {
    return true;
  }
  const auto step = static_cast<std::int64_t>(
    SOLTFinitePoints::MedianSampleStep(static_cast<std::size_t>(cloud.GlobalCount)));
  solt::Bytes mine;
  for (std::int64_t i = 0; i < cloud.GetNumberOfPoints(); ++i)
  {
    if ((cloud.FirstRank + i) % step == 0)
    {
      solt::AppendBytes(mine, cloud.XYZ.data() + 3 * i, 3);
    }
  }
  std::vector<solt::Bytes> all;
  if (!comm.AllGather(mine, all))
  {
    return false;
  }
  std::vector<double> sample; // in global rank order: the ranks' ranges follow each other
  for (const solt::Bytes& bytes : all)
  {
    const auto* v = reinterpret_cast<const double*>(bytes.data());
    sample.insert(sample.end(), v, v + bytes.size() / sizeof(double));
  }
  SOLTFinitePoints::ChooseCentre(sample, center);
  return true;
}

// The exact sum of values in global order, as one process adds them up (left to right
// from 0): rank r continues from rank r - 1's partial sum.
bool OrderedSum(solt::Communicator& comm, const std::vector<double>& values, double* sum)
{
  double carry = 0.0;
  for (int r = 0; r < comm.GetSize(); ++r)
  {
    double partial = -HUGE_VAL;
    if (r == comm.GetRank())
    {
      partial = carry;
      for (double v : values)
      {
        partial += v;
      }
    }
    if (!comm.AllReduce(&partial, 1, solt::Reduction::Max))
    {
      return false;
    }
    carry = partial;
  }
  *sum = carry;
  return true;
}

// A part's points (owned and ghosts, raw coordinates in global order) with its records.
vtkSmartPointer<vtkPolyData> PartOf(const solt::HaloCloud& halo, const RecordLayout& layout)
{
  const vtkIdType n = halo.GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, halo.XYZ.data() + 3 * i);
  }
  auto part = vtkSmartPointer<vtkPolyData>::New();
  part->SetPoints(points);
  UnpackRecords(halo.Records, layout, n, part->GetPointData());
  return part;
}

vtkSmartPointer<vtkPolyData> PartOf(const solt::HaloCloud& halo)
{
  return PartOf(halo, RecordLayout());
}
} // namespace SOLTPart

//------------------------------------------------------------------------------
int vtkSOLTSurface::RequestDistributed(
  vtkPointSet* input, vtkPolyData* output, vtkInformation* outInfo)
{
  SOLTControllerCommunicator comm(this->Controller);
  auto warn = [this](const std::string& m) { vtkWarningMacro(<< m); };
  auto fail = [this](const std::string& m) { vtkErrorMacro(<< m); };
  const solt::Execution execution = SOLTExecution(this, warn, fail);
  if (this->Locator)
  {
    vtkWarningMacro("A distributed run uses SOLT's own neighbour grid, not the Locator.");
  }

  // 1. This piece's finite points and their arrays; points an upstream filter marked as
  // copies of another rank's (vtkGhostType DUPLICATEPOINT) are that rank's.
  std::vector<double> xyz;
  std::vector<vtkIdType> ids;
  const vtkIdType numPts = input->GetNumberOfPoints();
  vtkUnsignedCharArray* ghostFlags = vtkUnsignedCharArray::SafeDownCast(
    input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  vtkIdType nonFinite = 0;
  for (vtkIdType i = 0; i < numPts; ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    if (ghostFlags && (ghostFlags->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT))
    {
      continue;
    }
    if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
    {
      xyz.insert(xyz.end(), x, x + 3);
      ids.push_back(i);
    }
    else
    {
      ++nonFinite;
    }
  }
  if (nonFinite > 0)
  {
    vtkWarningMacro(<< nonFinite << " points with NaN or Inf coordinates are skipped.");
  }
  RecordLayout layout;
  solt::DistributedCloud cloud;
  if (!AgreeOnLayout(comm, input->GetPointData(), static_cast<vtkIdType>(ids.size()), layout))
  {
    vtkErrorMacro("The ranks could not exchange their array lists.");
    return 0;
  }
  for (const std::string& name : layout.Dropped)
  {
    vtkWarningMacro("Point array '" << name << "' is not on every rank's piece: dropped.");
  }
  const std::vector<std::uint8_t> records = PackRecords(input->GetPointData(), layout, ids);

  // 2. One global spatial order, a range of it per rank.
  solt::Stopwatch clock;
  const bool partitioned = solt::PartitionInSpatialOrder(comm, xyz.data(), static_cast<std::int64_t>(ids.size()),
        cloud, execution, records.data(), layout.Size);
  this->PartitionTime = clock.Seconds();
  if (!partitioned)
  {
    vtkErrorMacro("The distributed partition of the points failed or was aborted.");
    return 1;
  }
  return this->RunDistributedPart(comm, cloud, layout, output, outInfo);
}

namespace SOLTPart
{
//------------------------------------------------------------------------------
// A part's finite points translated and ordered as the pipeline will (global box, centre).
void GatherPart(vtkPolyData* part, const solt::DistributedCloud& cloud, const double* center,
  SOLTFinitePoints& finite)
{
  finite.GatherInSpatialOrder(part->GetPoints(), solt::Execution(), cloud.Box, center);
}

// RadiusFactor times the whole cloud's mean nearest-neighbour spacing, summed in global
// order as one process sums it.
bool AutomaticRadius(vtkAlgorithm* self, solt::Communicator& comm,
  const solt::DistributedCloud& cloud, const double* center, double factor, double* radius)
{
  solt::HaloOptions options;
  options.Neighbors = 1;
  options.Rings = 1;
  solt::HaloCloud halo;
  if (!solt::GatherHalo(comm, cloud, options, halo))
  {
    return false;
  }
  SOLTFinitePoints finite;
  GatherPart(PartOf(halo, RecordLayout()), cloud, center, finite);
  const auto n = static_cast<solt::Index>(finite.GetNumberOfPoints());
  SOLTNeighborQuery query(finite.XYZ, n, nullptr);
  std::vector<double> all, nearest; // every point's, then the owned points' (global order)
  // (An abort leaves zeros; the ranks still sum together, and stop at the next agreement.)
  SOLTFindNearestDistances(self, query, finite.XYZ.data(), n, all);
  for (solt::Index i = 0; i < n; ++i)
  {
    if (halo.Ring[finite.Original[i]] == 0)
    {
      nearest.push_back(all[i]);
    }
  }
  double sum = 0.0;
  if (!OrderedSum(comm, nearest, &sum))
  {
    return false;
  }
  *radius = sum / static_cast<double>(cloud.GlobalCount) * factor;
  return true;
}

// The outlier stage's samples on a part: every owned point's spacing (for s_med), and
// the spreads of the owned points a stride of the global ranks selects (for S_med).
void OutlierSamples(vtkAlgorithm* self, vtkPolyData* part, const solt::HaloCloud& halo,
  const solt::DistributedCloud& cloud, const double* center, int k, double radius,
  OutlierSampleSet& samples)
{
  SOLTFinitePoints finite;
  GatherPart(part, cloud, center, finite);
  const auto n = static_cast<solt::Index>(finite.GetNumberOfPoints());
  SOLTNeighborQuery query(finite.XYZ, n, nullptr);
  solt::Neighborhoods nbrs;
  double effective = 0.0;
  const bool found = n == 0 ||
    (radius > 0.0
        ? SOLTFindRadiusNeighborhoods(self, query, finite.XYZ.data(), n, radius, 0.0, nbrs, &effective)
        : SOLTFindKNearest(self, query, n, k, nbrs));
  std::vector<double>& spacings = samples.Spacings;
  std::vector<double>& narrow = samples.Narrow;
  std::vector<double>& wide = samples.Wide;
  if (found && n > 0)
  {
    solt::OutlierDetection detection(finite.XYZ.data(), nullptr, n, nbrs, {});
    detection.ComputeSpacings(0, n);
    const std::int64_t stride = std::max<std::int64_t>(
      1, cloud.GlobalCount / solt::OutlierDetection::SpreadSampleSize);
    for (solt::Index i = 0; i < n; ++i)
    {
      const vtkIdType o = finite.Original[i];
      if (halo.Ring[o] != 0)
      {
        continue;
      }
      spacings.push_back(detection.GetSpacings()[i]);
      double s16, s64;
      if (cloud.GlobalCount >= solt::OutlierDetection::SpreadMinimumPoints &&
        halo.GlobalRank[o] % stride == 0 && detection.SampleSpreads(i, &s16, &s64))
      {
        narrow.push_back(s16);
        wide.push_back(s64);
      }
    }
  }
}

// The cloud-wide medians of the samples of all ranks.
bool OutlierMedians(solt::Communicator& comm, const OutlierSampleSet& samples, double* spacing,
  double* spread)
{
  double m16, m64;
  if (!solt::GlobalMedian(comm, samples.Spacings, spacing) ||
    !solt::GlobalMedian(comm, samples.Narrow, &m16) || !solt::GlobalMedian(comm, samples.Wide, &m64))
  {
    return false;
  }
  *spacing = std::isnan(*spacing) ? 0.0 : *spacing;
  *spread = std::isnan(m16) ? 0.0 : std::min(m16, m64);
  return true;
}

// output: partOut's owned points, the ghosts its owned triangles use (vtkGhostType
// DUPLICATEPOINT) and those triangles; GlobalIds: the points' global ranks.
void KeepOwned(vtkPolyData* partOut, const solt::HaloCloud& halo, vtkPolyData* output)
{
  const vtkIdType n = halo.GetNumberOfPoints();
  std::vector<vtkIdType> newId(static_cast<std::size_t>(n), -1);
  std::vector<vtkIdType> kept;
  vtkCellArray* polys = partOut->GetPolys();
  std::vector<vtkIdType> triangles;
  std::vector<vtkIdType> cells;
  if (polys)
  {
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    vtkIdType cell = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
    {
      vtkIdType count;
      const vtkIdType* v;
      it->GetCurrentCell(count, v);
      const vtkIdType lowest = *std::min_element(v, v + count,
        [&halo](vtkIdType a, vtkIdType b) { return halo.GlobalRank[a] < halo.GlobalRank[b]; });
      if (count == 3 && halo.Ring[lowest] == 0)
      {
        triangles.insert(triangles.end(), v, v + 3);
        cells.push_back(cell);
      }
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (halo.Ring[i] == 0)
    {
      newId[i] = 0; // marked: kept
    }
  }
  for (vtkIdType v : triangles)
  {
    newId[v] = 0;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (newId[i] == 0)
    {
      newId[i] = static_cast<vtkIdType>(kept.size());
      kept.push_back(i);
    }
  }
  const vtkIdType m = static_cast<vtkIdType>(kept.size());
  vtkNew<vtkPoints> points;
  points->SetDataType(partOut->GetPoints() ? partOut->GetPoints()->GetDataType() : VTK_DOUBLE);
  points->SetNumberOfPoints(m);
  vtkPointData* inPD = partOut->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, m);
  vtkNew<vtkIdTypeArray> globalIds;
  globalIds->SetName("GlobalIds");
  globalIds->SetNumberOfTuples(m);
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(m);
  for (vtkIdType j = 0; j < m; ++j)
  {
    const vtkIdType i = kept[j];
    double x[3];
    partOut->GetPoint(i, x);
    points->SetPoint(j, x);
    outPD->CopyData(inPD, i, j);
    globalIds->SetValue(j, halo.GlobalRank[i]);
    ghosts->SetValue(j, halo.Ring[i] == 0 ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
  }
  outPD->SetGlobalIds(globalIds);
  outPD->AddArray(ghosts);
  output->SetPoints(points);
  vtkNew<vtkCellArray> outPolys;
  for (std::size_t t = 0; t < cells.size(); ++t)
  {
    const vtkIdType tri[3] = { newId[triangles[3 * t]], newId[triangles[3 * t + 1]],
      newId[triangles[3 * t + 2]] };
    outPolys->InsertNextCell(3, tri);
  }
  output->SetPolys(outPolys);
  vtkCellData* inCD = partOut->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD, static_cast<vtkIdType>(cells.size()));
  for (std::size_t t = 0; t < cells.size(); ++t)
  {
    outCD->CopyData(inCD, cells[t], static_cast<vtkIdType>(t));
  }
  vtkFieldData* fd = partOut->GetFieldData();
  for (int a = 0; fd && a < fd->GetNumberOfArrays(); ++a)
  {
    output->GetFieldData()->AddArray(fd->GetAbstractArray(a));
  }
}

// The k of a part's neighbourhoods, as ValidateParameters clamps it for the whole cloud.
int PartNeighbors(int requested, std::int64_t cloudSize)
{
  return std::min<int>(std::max(3, std::min(64, requested)),
    static_cast<int>(std::min<std::int64_t>(cloudSize - 1, 64)));
}

// The stages' reach in neighbourhood hops (docs/design/distributed.md).
solt::HaloOptions PartHaloOptions(int k, double radius, const StageReach& reach)
{
  solt::HaloOptions options;
  options.Neighbors = reach.Adaptive ? solt::LocalTriangulation::MaxNeighbors : k;
  options.Rings = 3 + (reach.Outliers ? 2 : 0) + (reach.Adaptive ? 1 : 0) +
    (reach.Denoise ? 2 * std::max(0, reach.DenoiseIterations) : 0);
  options.Radius = radius;
  options.ReverseNeighbors = true; // their fans name owned points
  return options;
}
} // namespace SOLTPart

//------------------------------------------------------------------------------
int vtkSOLTSurface::RunDistributedPart(solt::Communicator& comm,
  const solt::DistributedCloud& cloud, const SOLTRecordLayout& layout, vtkPolyData* output,
  vtkInformation* outInfo)
{
  if (cloud.GlobalCount < 3)
  {
    if (comm.GetRank() == 0)
    {
      vtkWarningMacro("The whole cloud has " << cloud.GlobalCount
                                             << " valid points: no triangles.");
    }
    return 1;
  }
  using namespace SOLTPart;
  double center[3];
  const int k = PartNeighbors(this->NumberOfNeighbors, cloud.GlobalCount);
  const bool radiusMode = this->NeighborhoodMode == RADIUS;
  double radius = radiusMode ? this->Radius : 0.0;
  if (!WholeCloudCentre(comm, cloud, center) ||
    (radiusMode && radius == 0.0 &&
      !AutomaticRadius(this, comm, cloud, center, this->RadiusFactor, &radius)))
  {
    vtkErrorMacro("The ranks could not agree on the whole cloud's centre or radius.");
    return 1;
  }
  const solt::HaloOptions options = PartHaloOptions(k, radiusMode ? radius : 0.0,
    { this->RemoveOutliers, this->AdaptiveNeighborhoods, this->Denoise, this->DenoiseIterations });
  solt::HaloCloud halo;
  solt::Stopwatch clock;
  const bool gathered = solt::GatherHalo(comm, cloud, options, halo);
  this->HaloTime = clock.Seconds();
  this->NumberOfOwnedPoints = static_cast<vtkIdType>(halo.NumberOfOwned);
  this->NumberOfHaloPoints = static_cast<vtkIdType>(halo.GetNumberOfPoints() - halo.NumberOfOwned);
  if (!gathered)
  {
    vtkErrorMacro("The exchange of the ghost points failed or was aborted.");
    return 1;
  }
  vtkSmartPointer<vtkPolyData> part = PartOf(halo, layout);
  SOLTSurfaceContext context;
  context.Box = cloud.Box;
  context.Center = center;
  context.GlobalRanks = halo.GlobalRank.data();
  context.Radius = radius;
  context.CloudSize = cloud.GlobalCount;
  OutlierSampleSet samples;
  OutlierSamples(this, part, halo, cloud, center, k, radiusMode ? radius : 0.0, samples);
  if (!OutlierMedians(comm, samples, &context.CloudMedianSpacing, &context.CloudMedianSpread))
  {
    vtkErrorMacro("The ranks could not take the cloud-wide outlier statistics.");
    return 1;
  }
  std::vector<std::int64_t> components;
  context.Components = this->OrientNormals ? &components : nullptr;
  vtkNew<vtkPolyData> partOut;
  if (part->GetNumberOfPoints() > 0)
  {
    this->RunPipeline(part, partOut, outInfo, &context);
  }
  if (this->OrientNormals)
  {
    // Collective: every rank takes part, an empty or failed one with no component.
    components.resize(static_cast<std::size_t>(halo.GetNumberOfPoints()), -1);
    vtkDataArray* normals = partOut->GetPointData()->GetNormals();
    if (!normals || normals->GetNumberOfTuples() != halo.GetNumberOfPoints())
    {
      std::fill(components.begin(), components.end(), -1);
    }
    if (!SOLTOrientAcrossRanks(comm, halo, components, partOut, center))
    {
      vtkErrorMacro("The ranks could not agree on the orientation of the normals.");
      return 1;
    }
    SOLTWindLikeNormals(partOut);
  }
  KeepOwned(partOut, halo, output);
  // The outliers over all ranks, each counted by its owner (not as a ghost copy).
  std::int64_t counts[1] = { 0 };
  vtkDataArray* flags = output->GetPointData()->GetArray("IsOutlier");
  vtkUnsignedCharArray* ghosts = vtkUnsignedCharArray::SafeDownCast(
    output->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  for (vtkIdType i = 0; flags && ghosts && i < output->GetNumberOfPoints(); ++i)
  {
    counts[0] += (ghosts->GetValue(i) == 0 && flags->GetTuple1(i) != 0.0) ? 1 : 0;
  }
  comm.AllReduce(counts, 1, solt::Reduction::Sum);
  this->NumberOfOutliers = counts[0];
  return 1;
}
