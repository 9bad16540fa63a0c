// SPDX-License-Identifier: BSD-3-Clause
// vtkResamplingMetrics' distributed run: each rank holds a piece of the reference and of
// the result, and every rank gets the metrics of the union of the pieces (appended in rank
// order) by reductions (Core/DistributedMetrics.h, docs/design/distributed.md "Resampling
// Metrics"); only the volume step gathers what it needs on rank 0. Every collective call
// below is reached by every rank, an empty piece's too.
#include "vtkResamplingMetrics.h"

#include "Core/DistributedMetrics.h"
#include "Core/Stopwatch.h"
#include "Core/WindingNumberVolume.h"

#include "SOLTControllerCommunicator.h"
#include "SOLTExecution.h"
#include "SOLTFinitePoints.h"
#include "SOLTPolyDataSoup.h"

#include "vtkAbstractArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace
{
using Index = std::int32_t;

// Whether input point i is a ghost copy of another rank's point.
struct GhostFlags
{
  explicit GhostFlags(vtkPointSet* data)
    : Flags(vtkUnsignedCharArray::SafeDownCast(
        data->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName())))
  {
  }
  bool operator()(vtkIdType i) const
  {
    return this->Flags && i < this->Flags->GetNumberOfTuples() &&
      (this->Flags->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT);
  }
  vtkUnsignedCharArray* Flags;
};

// The points (3 each) of `xyz` whose input ids (`original`) are not ghosts.
std::vector<double> OwnedPoints(const double* xyz, const std::vector<vtkIdType>& original,
  const GhostFlags& ghost, std::vector<char>* owned = nullptr)
{
  std::vector<double> out;
  if (owned)
  {
    owned->assign(original.size(), 0);
  }
  for (std::size_t s = 0; s < original.size(); ++s)
  {
    if (!ghost(original[s]))
    {
      out.insert(out.end(), xyz + 3 * s, xyz + 3 * s + 3);
      if (owned)
      {
        (*owned)[s] = 1;
      }
    }
  }
  return out;
}

// Whether the points of all ranks span less than the double range on every axis.
bool GlobalFiniteSpan(solt::Communicator& comm, const std::vector<double>& a,
  const std::vector<double>& b, bool* finite)
{
  double box[6] = { HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL };
  for (const std::vector<double>* set : { &a, &b })
  {
    for (std::size_t i = 0; i < set->size(); i += 3)
    {
      for (int c = 0; c < 3; ++c)
      {
        box[c] = std::min(box[c], (*set)[i + c]);
        box[3 + c] = std::min(box[3 + c], -(*set)[i + c]);
      }
    }
  }
  if (!comm.AllReduce(box, 6, solt::Reduction::Min))
  {
    return false;
  }
  *finite = true;
  for (int c = 0; c < 3; ++c)
  {
    *finite = *finite && (box[c] > -box[3 + c] || std::isfinite(-box[3 + c] - box[c]));
  }
  return true;
}

// What rank 0 needs for the volumes: the owned result and reference points, and the
// reference triangles on one point set (a ghost vertex is the owned point at its
// coordinates), all in rank order.
struct VolumeInput
{
  std::vector<double> Result, Reference; // owned points
  std::vector<double> Points;            // Reference, then ghosts no rank owns
  std::vector<Index> Triangles;          // on Points
  std::vector<double> Weights;
  bool HasMultiplicity = false;
};

solt::Bytes PackVolumeInput(const std::vector<double>& res, const SOLTPolyDataSoup& soup,
  const std::vector<char>& owned)
{
  solt::Bytes b;
  const solt::TriangleSoup& s = soup.Soup;
  auto vector = [&b](const auto& v) {
    solt::AppendBytes(b, static_cast<std::int64_t>(v.size()));
    solt::AppendBytes(b, v.data(), v.size());
  };
  vector(res);
  vector(std::vector<double>(s.Points.begin(), s.Points.end()));
  vector(owned);
  vector(std::vector<Index>(s.Triangles.begin(), s.Triangles.end()));
  vector(s.Weights);
  solt::AppendBytes(b, static_cast<std::int32_t>(s.HasMultiplicity));
  return b;
}

template <typename T>
std::vector<T> ReadVector(solt::ByteReader& reader)
{
  const auto n = reader.Read<std::int64_t>();
  std::vector<T> v(reader.Ok() && n > 0 ? static_cast<std::size_t>(n) : 0);
  reader.Read(v.data(), v.size());
  return v;
}

VolumeInput UnpackVolumeInputs(const std::vector<solt::Bytes>& all)
{
  VolumeInput in;
  struct Part
  {
    std::vector<double> Points;
    std::vector<char> Owned;
    std::vector<Index> Triangles, Map;
  };
  std::vector<Part> parts(all.size());
  std::map<std::array<double, 3>, Index> at; // owned coordinates -> union point
  for (std::size_t r = 0; r < all.size(); ++r)
  {
    solt::ByteReader reader(all[r]);
    const std::vector<double> res = ReadVector<double>(reader);
    in.Result.insert(in.Result.end(), res.begin(), res.end());
    Part& p = parts[r];
    p.Points = ReadVector<double>(reader);
    p.Owned = ReadVector<char>(reader);
    p.Triangles = ReadVector<Index>(reader);
    const std::vector<double> weights = ReadVector<double>(reader);
    in.Weights.insert(in.Weights.end(), weights.begin(), weights.end());
    in.HasMultiplicity = reader.Read<std::int32_t>() != 0 || in.HasMultiplicity;
    p.Map.assign(p.Owned.size(), -1);
    for (std::size_t s = 0; s < p.Owned.size() && 3 * s < p.Points.size(); ++s)
    {
      if (p.Owned[s])
      {
        const std::array<double, 3> x = { p.Points[3 * s], p.Points[3 * s + 1],
          p.Points[3 * s + 2] };
        p.Map[s] = static_cast<Index>(in.Reference.size() / 3);
        at.emplace(x, p.Map[s]);
        in.Reference.insert(in.Reference.end(), x.begin(), x.end());
      }
    }
  }
  in.Points = in.Reference;
  for (Part& p : parts)
  {
    for (Index v : p.Triangles)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= p.Map.size())
      {
        continue;
      }
      if (p.Map[v] < 0)
      {
        const std::array<double, 3> x = { p.Points[3 * v], p.Points[3 * v + 1],
          p.Points[3 * v + 2] };
        const auto found = at.find(x);
        if (found != at.end())
        {
          p.Map[v] = found->second;
        }
        else
        {
          p.Map[v] = static_cast<Index>(in.Points.size() / 3);
          at.emplace(x, p.Map[v]);
          in.Points.insert(in.Points.end(), x.begin(), x.end());
        }
      }
      in.Triangles.push_back(p.Map[v]);
    }
  }
  return in;
}
} // namespace

//------------------------------------------------------------------------------
int vtkResamplingMetrics::RequestDistributed(vtkPointSet* reference, vtkPointSet* result,
  vtkTable* table, vtkTable* histogram, vtkTable* areaHistogram)
{
  SOLTControllerCommunicator comm(this->Controller);
  const int me = comm.GetRank();
  const solt::Execution execution = SOLTExecution(
    this, [this](const std::string& m) { vtkWarningMacro(<< m); },
    [this](const std::string& m) { vtkErrorMacro(<< m); });
  auto failed = [this, me]() {
    if (me == 0)
    {
      vtkErrorMacro("The exchange between the ranks failed (or the run was aborted).");
    }
    return 1;
  };
  // 1. This piece, translated by the centre of all ranks' reference box (as one process
  // translates the union); ghost copies of other ranks' points are left to their owners.
  double centre[3];
  // The finite points' box centre over all ranks: the one-process translation.
  if (!SOLTGlobalBoxCentre(comm, reference->GetPoints(), centre))
  {
    return failed();
  }
  SOLTPolyDataSoup refSurface;
  refSurface.CellMultiplicityOnly = true;
  refSurface.Gather(reference, true, centre);
  std::vector<char> refOwned;
  const std::vector<double> ref = OwnedPoints(
    refSurface.Soup.Points.data(), refSurface.Original, GhostFlags(reference), &refOwned);
  SOLTFinitePoints resPoints;
  resPoints.Gather(result->GetPoints(), centre);
  const std::vector<double> res =
    OwnedPoints(resPoints.XYZ.data(), resPoints.Original, GhostFlags(result));
  std::int64_t counts[4] = { refSurface.SkippedPoints, resPoints.Skipped,
    refSurface.InvalidCells, 0 };
  const std::int64_t limit = std::numeric_limits<Index>::max() - 1;
  counts[3] = static_cast<std::int64_t>(std::max(ref.size(), res.size()) / 3) > limit;
  bool finite = false;
  if (!comm.AllReduce(counts, 4, solt::Reduction::Sum) ||
    !GlobalFiniteSpan(comm, ref, res, &finite))
  {
    return failed();
  }
  if (me == 0 && counts[2] > 0)
  {
    vtkWarningMacro(<< counts[2]
                    << " reference polygons name points it does not have; they are skipped.");
  }
  if (me == 0 && counts[0] + counts[1] > 0)
  {
    vtkWarningMacro(<< counts[0] << " reference and " << counts[1]
                    << " result points have NaN or Inf coordinates; they are skipped.");
  }
  solt::MetricsPiece piece;
  piece.ReferencePoints = ref.data();
  piece.NumberOfReferencePoints = static_cast<Index>(std::min<std::size_t>(ref.size() / 3, limit));
  piece.SurfacePoints = refSurface.Soup.Points.data();
  piece.Triangles = refSurface.Soup.Triangles.data();
  piece.NumberOfTriangles = refSurface.Soup.GetNumberOfTriangles();
  piece.ResultPoints = res.data();
  piece.NumberOfResultPoints = static_cast<Index>(std::min<std::size_t>(res.size() / 3, limit));
  solt::DistributedMetricsResult metrics;
  if (!solt::DistributedMetricsCounts(comm, piece, metrics))
  {
    return failed();
  }
  // 2. The same checks as one process, on the whole (every rank decides alike).
  std::string problem;
  if (counts[3] > 0)
  {
    problem = "At most " + std::to_string(limit) + " points per input and rank are supported.";
  }
  else if (metrics.ReferencePoints < 1 || metrics.ResultPoints < 2)
  {
    problem = "The reference needs at least 1 valid point and the result at least 2 (got " +
      std::to_string(metrics.ReferencePoints) + " and " + std::to_string(metrics.ResultPoints) +
      " over all ranks); no metrics.";
  }
  else if (!finite)
  {
    problem = "The coordinates span more than the double range; no metrics.";
  }
  if (!problem.empty())
  {
    if (me == 0)
    {
      vtkErrorMacro(<< problem);
    }
    return 1;
  }
  // 3. The metrics, by reductions.
  solt::Stopwatch clock;
  this->UpdateProgress(0.05);
  if (!solt::ComputeDistributedMetrics(comm, piece, this->CoverageSamples,
        static_cast<std::uint64_t>(static_cast<std::uint32_t>(this->Seed)),
        this->NumberOfHistogramBins, metrics, execution))
  {
    return failed();
  }
  this->MetricsTime = clock.Seconds();
  this->UpdateProgress(0.65);
  // 4. The volumes, on rank 0 (their reconstructions and winding numbers need the whole
  // surface), sent back to every rank.
  VolumeEstimate volumes[2];
  if (this->ComputeVolume)
  {
    clock.Restart();
    if (!this->VolumesOnRankZero(comm, PackVolumeInput(res, refSurface, refOwned), volumes))
    {
      return failed();
    }
    this->VolumeTime = clock.Seconds();
  }
  // 5. The result's triangles (each rank its own, on its points and ghosts).
  solt::TriangleQuality quality;
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(result);
  SOLTPolyDataSoup resultSurface;
  if (mesh && mesh->GetNumberOfPolys() > 0)
  {
    resultSurface.Gather(mesh, false, centre);
  }
  const solt::TriangleSoup& rs = resultSurface.Soup;
  if (!solt::MeasureTrianglesDistributed(
        comm, rs.Points.data(), rs.Triangles.data(), rs.GetNumberOfTriangles(), quality))
  {
    return failed();
  }
  this->WriteTables(table, histogram, areaHistogram, metrics.ReferencePoints,
    metrics.ResultPoints, metrics.Values, volumes[0], volumes[1], quality, metrics.Histogram);
  if (me != 0)
  {
    // The whole cloud's tables are rank 0's; the others keep the columns with no rows, so
    // that ParaView's views and Fetch, which append every rank's rows, show them once (as
    // Integrate Variables leaves its result on rank 0).
    for (vtkTable* t : { table, histogram, areaHistogram })
    {
      for (vtkIdType c = 0; c < t->GetNumberOfColumns(); ++c)
      {
        t->GetColumn(c)->SetNumberOfValues(0);
      }
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkResamplingMetrics::VolumesOnRankZero(
  solt::Communicator& comm, const std::vector<std::uint8_t>& input, VolumeEstimate volumes[2])
{
  const int me = comm.GetRank();
  std::vector<solt::Bytes> send(comm.GetSize()), received;
  send[0] = input;
  if (!comm.Exchange(send, received))
  {
    return false;
  }
  solt::Bytes answer;
  if (me == 0)
  {
    vtkWarningMacro("Volume preservation gathers the result's points and the reference's "
                    "(triangles or points) on rank 0: its reconstructions need the whole "
                    "surface (ComputeVolume off avoids it).");
    const VolumeInput in = UnpackVolumeInputs(received);
    const auto nTris = static_cast<std::int64_t>(in.Triangles.size() / 3);
    volumes[0] = nTris > 0
      ? this->SurfaceVolumeOf(in.Points.data(), in.Triangles.data(),
          in.HasMultiplicity ? in.Weights.data() : nullptr, nTris, 0.65, 0.75)
      : this->ReconstructedVolume(in.Reference.data(), in.Reference.size() / 3, 0.65, 0.8);
    volumes[1] = this->ReconstructedVolume(
      in.Result.data(), in.Result.size() / 3, 0.8, 0.98, !volumes[0].OnGrid);
    solt::AppendBytes(answer, volumes, 2);
  }
  std::vector<solt::Bytes> all;
  if (!comm.AllGather(answer, all))
  {
    return false;
  }
  solt::ByteReader(all[0]).Read(volumes, 2);
  return true;
}
