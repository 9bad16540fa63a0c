// SPDX-License-Identifier: BSD-3-Clause
// vtkSOLTSurface's tiled run (vtkSOLTSurface.h, NumberOfTiles; the design:
// docs/design/distributed.md, "Tiles"): the distributed run's parts, one process, one part
// after another. The cloud-wide figures are those of a one-rank distributed run; each
// tile's part (its range of the global order and its halo, Core/TileHalo.h) goes through
// the one-process pipeline; the owned results are gathered into one output over the
// input's points, and the components' orientations are joined by the same votes as
// across ranks.
#include "vtkSOLTSurface.h"

#include "Core/DistributedPoints.h"
#include "Core/SpatialOrder.h"
#include "Core/TileHalo.h"
#include "Core/TilePlan.h"

#include "SOLTDistributedOrientation.h"
#include "SOLTExecution.h"
#include "SOLTSurfaceContext.h"
#include "SOLTSurfaceParts.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt32Array.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace
{
//------------------------------------------------------------------------------
// The one rank of a one-process run: every collective is the identity.
class SoloCommunicator : public solt::Communicator
{
public:
  int GetSize() const override { return 1; }
  int GetRank() const override { return 0; }
  bool AllReduce(double*, int, solt::Reduction) override { return true; }
  bool AllReduce(std::int64_t*, int, solt::Reduction) override { return true; }
  bool AllGather(const solt::Bytes& mine, std::vector<solt::Bytes>& all) override
  {
    all.assign(1, mine);
    return true;
  }
  bool Exchange(const std::vector<solt::Bytes>& send, std::vector<solt::Bytes>& received) override
  {
    received = send;
    return true;
  }
};

//------------------------------------------------------------------------------
// The output being assembled over the input's points, tile after tile.
struct TiledOutput
{
  std::vector<vtkIdType> InputId;   // global rank -> input id
  std::vector<std::int64_t> Node;   // global rank -> its component (tile << 40 | seed), -1
  vtkNew<vtkPointData> Arrays;      // the pipeline's point arrays over the input's points
  vtkNew<vtkCellData> CellArrays;   // and its triangles' arrays
  std::vector<std::int32_t> Triangles; // 3 input ids per owned triangle
  vtkSmartPointer<vtkPoints> Points; // the input's, or moved by the denoising
  vtkSmartPointer<vtkFieldData> Fields;
  std::string NormalsName;
  vtkIdType NumberOfOutliers = 0;
  // The first two rings' ghosts: (global rank, component here, normal here).
  std::vector<std::tuple<std::int64_t, std::int64_t, std::array<double, 3>>> Ghosts;

  void Allocate(vtkPolyData* partOut, vtkIdType numPts)
  {
    vtkPointData* pd = partOut->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* source = pd->GetArray(a);
      if (!source || !source->GetName())
      {
        continue;
      }
      auto array = vtkSmartPointer<vtkDataArray>::Take(source->NewInstance());
      array->SetName(source->GetName());
      array->SetNumberOfComponents(source->GetNumberOfComponents());
      array->SetNumberOfTuples(numPts);
      array->Fill(0.0);
      this->Arrays->AddArray(array);
    }
    if (pd->GetNormals() && pd->GetNormals()->GetName())
    {
      this->NormalsName = pd->GetNormals()->GetName();
    }
    vtkCellData* cd = partOut->GetCellData();
    for (int a = 0; a < cd->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* source = cd->GetArray(a);
      if (source && source->GetName())
      {
        auto array = vtkSmartPointer<vtkDataArray>::Take(source->NewInstance());
        array->SetName(source->GetName());
        array->SetNumberOfComponents(source->GetNumberOfComponents());
        this->CellArrays->AddArray(array);
      }
    }
  }

  // The tile's owned points' arrays and coordinates, its owned triangles (lowest global
  // rank owned here), its components and its ghosts' votes.
  void Add(int tile, vtkPolyData* partOut, const solt::HaloCloud& halo,
    const std::vector<std::int64_t>& components, bool moved)
  {
    const vtkIdType n = halo.GetNumberOfPoints();
    vtkPointData* pd = partOut->GetPointData();
    vtkDataArray* normals = pd->GetNormals();
    vtkDataArray* flags = pd->GetArray("IsOutlier");
    const auto node = [tile, &components](vtkIdType i) {
      return components.empty() || components[i] < 0
        ? std::int64_t(-1)
        : (static_cast<std::int64_t>(tile) << 40) | components[i];
    };
    for (vtkIdType i = 0; i < n; ++i)
    {
      const std::int64_t g = halo.GlobalRank[i];
      if (halo.Ring[i] != 0)
      {
        if (halo.Ring[i] <= 2 && node(i) >= 0 && normals)
        {
          std::array<double, 3> v;
          normals->GetTuple(i, v.data());
          this->Ghosts.emplace_back(g, node(i), v);
        }
        continue;
      }
      const vtkIdType id = this->InputId[g];
      for (int a = 0; a < this->Arrays->GetNumberOfArrays(); ++a)
      {
        vtkDataArray* target = this->Arrays->GetArray(a);
        vtkDataArray* source = pd->GetArray(target->GetName());
        if (source)
        {
          target->SetTuple(id, i, source);
        }
      }
      if (moved)
      {
        this->Points->SetPoint(id, partOut->GetPoint(i));
      }
      this->Node[g] = node(i);
      this->NumberOfOutliers += (flags && flags->GetTuple1(i) != 0.0) ? 1 : 0;
    }
    this->AddTriangles(partOut, halo);
    this->Fields = partOut->GetFieldData();
  }

  void AddTriangles(vtkPolyData* partOut, const solt::HaloCloud& halo)
  {
    vtkCellArray* polys = partOut->GetPolys();
    if (!polys)
    {
      return;
    }
    vtkCellData* cd = partOut->GetCellData();
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    vtkIdType cell = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
    {
      vtkIdType count;
      const vtkIdType* v;
      it->GetCurrentCell(count, v);
      const vtkIdType lowest = *std::min_element(v, v + count,
        [&halo](vtkIdType a, vtkIdType b) { return halo.GlobalRank[a] < halo.GlobalRank[b]; });
      if (count != 3 || halo.Ring[lowest] != 0)
      {
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        this->Triangles.push_back(static_cast<std::int32_t>(this->InputId[halo.GlobalRank[v[c]]]));
      }
      for (int a = 0; a < this->CellArrays->GetNumberOfArrays(); ++a)
      {
        vtkDataArray* target = this->CellArrays->GetArray(a);
        vtkDataArray* source = cd->GetArray(target->GetName());
        if (source)
        {
          target->InsertNextTuple(cell, source);
        }
      }
    }
  }

  // The triangles as cells in 32-bit storage (as one process stores them); the list is freed.
  vtkSmartPointer<vtkCellArray> TakeCells()
  {
    const auto m = static_cast<vtkIdType>(this->Triangles.size() / 3);
    vtkNew<vtkTypeInt32Array> offsets, connectivity;
    offsets->SetNumberOfValues(m + 1);
    for (vtkIdType t = 0; t <= m; ++t)
    {
      offsets->SetValue(t, static_cast<std::int32_t>(3 * t));
    }
    connectivity->SetNumberOfValues(3 * m);
    std::copy(this->Triangles.begin(), this->Triangles.end(), connectivity->GetPointer(0));
    std::vector<std::int32_t>().swap(this->Triangles);
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, connectivity);
    return cells;
  }

  // output: the input's points and arrays, the tiles' arrays, cells and field data.
  void AttachTo(vtkPointSet* input, vtkPolyData* output)
  {
    output->SetPoints(this->Points);
    output->GetPointData()->PassData(input->GetPointData());
    for (int a = 0; a < this->Arrays->GetNumberOfArrays(); ++a)
    {
      output->GetPointData()->AddArray(this->Arrays->GetArray(a));
    }
    if (!this->NormalsName.empty())
    {
      output->GetPointData()->SetActiveNormals(this->NormalsName.c_str());
    }
    output->SetPolys(this->TakeCells());
    output->GetCellData()->ShallowCopy(this->CellArrays);
    for (int a = 0; this->Fields && a < this->Fields->GetNumberOfArrays(); ++a)
    {
      output->GetFieldData()->AddArray(this->Fields->GetAbstractArray(a));
    }
  }

  // The components joined across the tiles (SOLTOrientAcrossRanks' votes, gathered here
  // from every tile), each given the sign of its flux over its points, as one process.
  void Orient(const double* center)
  {
    vtkDataArray* normals = this->Arrays->GetArray(this->NormalsName.c_str());
    vtkDataArray* lengths = this->Arrays->GetArray("LocalLengthScale");
    if (!normals)
    {
      return;
    }
    std::map<std::pair<std::int64_t, std::int64_t>, double> sums;
    for (const auto& ghost : this->Ghosts)
    {
      const std::int64_t g = std::get<0>(ghost);
      if (this->Node[g] < 0)
      {
        continue;
      }
      double w[3];
      normals->GetTuple(this->InputId[g], w);
      const auto& v = std::get<2>(ghost);
      sums[{ this->Node[g], std::get<1>(ghost) }] += v[0] * w[0] + v[1] * w[1] + v[2] * w[2];
    }
    decltype(this->Ghosts)().swap(this->Ghosts);
    std::vector<std::tuple<std::int64_t, std::int64_t, double>> votes;
    for (const auto& s : sums)
    {
      votes.emplace_back(s.first.first, s.first.second, s.second);
    }
    std::map<std::int64_t, std::pair<std::int64_t, int>> group;
    SOLTJoinComponents(votes, group);
    const auto of = [&group](std::int64_t node) {
      const auto it = group.find(node);
      return it == group.end() ? std::make_pair(node, 0) : it->second;
    };
    std::map<std::int64_t, std::array<double, 5>> state; // root -> x, y, z, count, flux
    const auto n = static_cast<std::int64_t>(this->Node.size());
    for (std::int64_t g = 0; g < n; ++g)
    {
      if (this->Node[g] >= 0)
      {
        auto& s = state[of(this->Node[g]).first];
        const double* x = this->Points->GetPoint(this->InputId[g]);
        for (int c = 0; c < 3; ++c)
        {
          s[c] += x[c] - center[c];
        }
        s[3] += 1.0;
      }
    }
    for (std::int64_t g = 0; g < n; ++g)
    {
      if (this->Node[g] < 0)
      {
        continue;
      }
      const auto root = of(this->Node[g]);
      auto& s = state[root.first];
      double v[3], x[3];
      normals->GetTuple(this->InputId[g], v);
      this->Points->GetPoint(this->InputId[g], x);
      const double h = lengths ? lengths->GetTuple1(this->InputId[g]) : 1.0;
      double d = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        d += v[c] * (x[c] - center[c] - s[c] / s[3]);
      }
      s[4] += (root.second ? -d : d) * h * h;
    }
    for (std::int64_t g = 0; g < n; ++g)
    {
      const auto root = this->Node[g] < 0 ? std::make_pair(std::int64_t(-1), 0) : of(this->Node[g]);
      if (this->Node[g] >= 0 && (root.second != 0) != (state[root.first][4] < 0.0))
      {
        double v[3];
        normals->GetTuple(this->InputId[g], v);
        for (double& c : v)
        {
          c = -c;
        }
        normals->SetTuple(this->InputId[g], v);
      }
    }
  }
};
//------------------------------------------------------------------------------
// The finite points (xyz, ids: coordinates and input ids, both freed) ranked in the order
// of PartitionInSpatialOrder on one rank (SpatialOrder on the cloud's box), without its
// copies of the ids and records: the cloud, and the input id of every global rank.
bool RankPoints(std::vector<double>& xyz, std::vector<vtkIdType>& ids,
  const solt::Execution& execution, solt::DistributedCloud& cloud, std::vector<vtkIdType>& inputId)
{
  const auto count = static_cast<std::int64_t>(ids.size());
  solt::BoundsOf(xyz.data(), count, cloud.Box);
  cloud.GlobalCount = count;
  {
    solt::LargeVector<std::int64_t> order;
    solt::SpatialOrder(xyz.data(), count, order, execution, cloud.Box);
    if (execution.Aborted())
    {
      return false;
    }
    cloud.XYZ.resize(static_cast<std::size_t>(3 * count));
    inputId.resize(static_cast<std::size_t>(count));
    for (std::int64_t g = 0; g < count; ++g)
    {
      std::copy_n(xyz.data() + 3 * order[g], 3, cloud.XYZ.data() + 3 * g);
      inputId[g] = ids[order[g]];
    }
  }
  std::vector<double>().swap(xyz);
  std::vector<vtkIdType>().swap(ids);
  return true;
}
} // namespace

//------------------------------------------------------------------------------
int vtkSOLTSurface::RequestTiled(vtkPointSet* input, vtkPolyData* output, vtkInformation* outInfo)
{
  using namespace SOLTPart;
  SoloCommunicator solo;
  auto warn = [this](const std::string& m) { vtkWarningMacro(<< m); };
  auto fail = [this](const std::string& m) { vtkErrorMacro(<< m); };
  const solt::Execution execution = SOLTExecution(this, warn, fail);

  // The finite points in the global spatial order of a one-rank distributed run.
  const vtkIdType numPts = input->GetNumberOfPoints();
  std::vector<double> xyz;
  std::vector<vtkIdType> ids;
  for (vtkIdType i = 0; i < numPts; ++i)
  {
    double x[3];
    input->GetPoint(i, x);
    if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]))
    {
      xyz.insert(xyz.end(), x, x + 3);
      ids.push_back(i);
    }
  }
  const auto count = static_cast<std::int64_t>(ids.size());
  if (count < numPts && count >= solt::TilePlan::MinimumTilePoints * 2)
  {
    vtkWarningMacro(<< numPts - count << " of " << numPts
                    << " points have NaN or Inf coordinates; they are skipped (no triangles, "
                       "zero normal).");
  }
  const int tiles = static_cast<int>(std::min<std::int64_t>(
    this->NumberOfTiles, count / std::max<std::int64_t>(1, solt::TilePlan::MinimumTilePoints)));
  if (tiles < 2 || numPts >= (vtkIdType(1) << 31))
  {
    return this->RunPipeline(input, output, outInfo, nullptr); // too small to cut
  }
  solt::DistributedCloud cloud;
  TiledOutput result;
  if (!RankPoints(xyz, ids, execution, cloud, result.InputId))
  {
    return 1; // aborted
  }

  // The cloud-wide figures.
  double center[3];
  const int k = PartNeighbors(this->NumberOfNeighbors, cloud.GlobalCount);
  const bool radiusMode = this->NeighborhoodMode == RADIUS;
  double radius = radiusMode ? this->Radius : 0.0;
  if (!WholeCloudCentre(solo, cloud, center) ||
    (radiusMode && radius == 0.0 &&
      !AutomaticRadius(this, solo, cloud, center, this->RadiusFactor, &radius)))
  {
    return 1;
  }
  const solt::HaloOptions options = PartHaloOptions(k, radiusMode ? radius : 0.0,
    { this->RemoveOutliers, this->AdaptiveNeighborhoods, this->Denoise, this->DenoiseIterations });
  auto halos = std::unique_ptr<solt::TileHalo>(
    new solt::TileHalo(cloud.XYZ.data(), count, options, execution));
  const std::vector<std::int64_t> starts = solt::TileStarts(count, tiles);
  SOLTSurfaceContext context;
  context.Box = cloud.Box;
  context.Center = center;
  context.Radius = radius;
  context.CloudSize = cloud.GlobalCount;
  if (this->RemoveOutliers)
  {
    OutlierSampleSet samples;
    for (int t = 0; t < tiles && !this->GetAbortExecute(); ++t)
    {
      solt::HaloCloud halo;
      halos->Gather(starts, t, halo);
      OutlierSamples(this, PartOf(halo), halo, cloud, center, k,
        radiusMode ? radius : 0.0, samples);
    }
    OutlierMedians(solo, samples, &context.CloudMedianSpacing, &context.CloudMedianSpread);
  }

  // The tiles' parts through the pipeline.
  result.Node.assign(static_cast<std::size_t>(count), -1);
  // About two triangles per point on a closed surface: reserved once, not doubled.
  result.Triangles.reserve(static_cast<std::size_t>(6.2 * static_cast<double>(count)));
  result.Points = input->GetPoints();
  std::vector<std::int64_t> components;
  vtkIdType haloPoints = 0;
  for (int t = 0; t < tiles && !this->GetAbortExecute(); ++t)
  {
    solt::HaloCloud halo;
    halos->Gather(starts, t, halo);
    haloPoints = std::max<vtkIdType>(haloPoints, halo.GetNumberOfPoints() - halo.NumberOfOwned);
    vtkSmartPointer<vtkPolyData> part = PartOf(halo);
    context.GlobalRanks = halo.GlobalRank.data();
    components.clear();
    context.Components = this->OrientNormals ? &components : nullptr;
    vtkNew<vtkPolyData> partOut;
    this->RunPipeline(part, partOut, outInfo, &context);
    if (partOut->GetNumberOfPoints() != halo.GetNumberOfPoints())
    {
      return 1; // the pipeline reported why
    }
    if (t == 0)
    {
      result.Allocate(partOut, numPts);
      if (this->Denoise)
      {
        result.Points = vtkSmartPointer<vtkPoints>::New();
        result.Points->DeepCopy(input->GetPoints());
      }
    }
    components.resize(static_cast<std::size_t>(halo.GetNumberOfPoints()), -1);
    result.Add(t, partOut, halo, this->OrientNormals ? components : std::vector<std::int64_t>(),
      this->Denoise);
    this->UpdateProgress(static_cast<double>(t + 1) / tiles);
  }
  // The halos' grid and the ranked coordinates are not read again: freed before the
  // orientation and the cells (the peak of the end).
  halos.reset();
  solt::LargeVector<double>().swap(cloud.XYZ);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  if (this->OrientNormals)
  {
    result.Orient(center);
  }

  result.AttachTo(input, output);
  if (this->OrientNormals)
  {
    SOLTWindLikeNormals(output);
  }
  this->NumberOfOutliers = result.NumberOfOutliers;
  this->NumberOfOwnedPoints = static_cast<vtkIdType>(count);
  this->NumberOfHaloPoints = haloPoints;
  return 1;
}

//------------------------------------------------------------------------------
int vtkSOLTSurface::PlanNumberOfTiles(double numberOfPoints, double maximumBytes)
{
  solt::TilePlan plan;
  const bool fits = std::isfinite(numberOfPoints) && numberOfPoints >= 0.0 &&
    numberOfPoints < 9e18 &&
    solt::PlanTiles(static_cast<std::int64_t>(numberOfPoints), maximumBytes, plan, nullptr);
  return fits ? plan.NumberOfTiles : 0;
}

//------------------------------------------------------------------------------
double vtkSOLTSurface::MinimumTiledMemory(double numberOfPoints)
{
  const double n = std::max(0.0, numberOfPoints);
  return std::min(solt::TilePlan::TileBytesPerPoint * n,
    solt::TilePlan::WholeCloudBytesPerPoint * n +
      solt::TilePlan::TileBytesPerPoint * (1.0 + solt::TilePlan::HaloAllowance) *
        static_cast<double>(solt::TilePlan::MinimumTilePoints));
}
