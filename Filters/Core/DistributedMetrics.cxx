// SPDX-License-Identifier: BSD-3-Clause
#include "DistributedMetrics.h"

#include "CounterRandom.h"
#include "DistributedPoints.h"
#include "PointGrid.h"
#include "SurfaceSampler.h"
#include "TriangleGrid.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace solt
{
namespace
{
using Index = std::int32_t;
constexpr double Infinity = std::numeric_limits<double>::infinity();

void TriangleBox(const MetricsPiece& piece, double box[6])
{
  BoundsOf(nullptr, 0, box);
  for (std::int64_t k = 0; k < 3 * piece.NumberOfTriangles; ++k)
  {
    const double* x = piece.SurfacePoints + 3 * static_cast<std::size_t>(piece.Triangles[k]);
    for (int c = 0; c < 3; ++c)
    {
      box[c] = std::min(box[c], x[c]);
      box[3 + c] = std::max(box[3 + c], x[c]);
    }
  }
}

double BoxDistance2(const double* x, const double* box)
{
  double d2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double d = std::max({ box[c] - x[c], 0.0, x[c] - box[3 + c] });
    d2 += d * d;
  }
  return d2;
}

//------------------------------------------------------------------------------
// d2[i] (on entry: the squared distance from query i to this rank's nearest target,
// infinity for none) becomes the distance to the nearest target of all ranks: each query
// goes to the ranks whose targets' box (inflated for rounding) lies within d2[i], which
// answer with nearest2(x), their own nearest target's squared distance.
bool NearestOverRanks(Communicator& comm, const double* xyz, std::int64_t n,
  std::vector<double>& d2, const double ownBox[6],
  const std::function<double(const double*)>& nearest2, const Execution& execution)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  Bytes mine;
  AppendBytes(mine, ownBox, 6);
  std::vector<Bytes> all;
  if (!comm.AllGather(mine, all))
  {
    return false;
  }
  std::vector<double> boxes(6 * static_cast<std::size_t>(size));
  std::vector<char> empty(size);
  for (int r = 0; r < size; ++r)
  {
    ByteReader(all[r]).Read(&boxes[6 * r], 6);
    double* b = &boxes[6 * r];
    empty[r] = !(b[0] <= b[3] && b[1] <= b[4] && b[2] <= b[5]);
    double reach = 0.0;
    for (int c = 0; c < 6; ++c)
    {
      reach = std::max(reach, std::fabs(b[c]));
    }
    const double slack = empty[r] ? 0.0 : 1e-9 * reach;
    for (int c = 0; c < 3; ++c)
    {
      b[c] -= slack;
      b[3 + c] += slack;
    }
  }
  std::vector<Bytes> send(size), received;
  std::vector<std::vector<std::int64_t>> asked(size);
  for (std::int64_t i = 0; i < n; ++i)
  {
    for (int r = 0; r < size; ++r)
    {
      if (r != me && !empty[r] && BoxDistance2(xyz + 3 * i, &boxes[6 * r]) <= d2[i])
      {
        AppendBytes(send[r], xyz + 3 * i, 3);
        asked[r].push_back(i);
      }
    }
  }
  if (!comm.Exchange(send, received))
  {
    return false;
  }
  std::vector<Bytes> answers(size), replies;
  for (int r = 0; r < size; ++r)
  {
    if (r == me)
    {
      continue;
    }
    const std::int64_t m = static_cast<std::int64_t>(received[r].size() / (3 * sizeof(double)));
    std::vector<double> x(3 * static_cast<std::size_t>(m)), out(static_cast<std::size_t>(m));
    ByteReader(received[r]).Read(x.data(), x.size());
    execution.For(0, m, [&](std::int64_t b, std::int64_t e) {
      for (std::int64_t j = b; j < e; ++j)
      {
        out[j] = nearest2(&x[3 * j]);
      }
    });
    AppendBytes(answers[r], out.data(), out.size());
  }
  if (!comm.Exchange(answers, replies))
  {
    return false;
  }
  for (int r = 0; r < size; ++r)
  {
    ByteReader reader(replies[r]);
    for (std::int64_t i : asked[r])
    {
      d2[i] = std::min(d2[i], reader.Read<double>());
    }
  }
  return true;
}

// This rank's stretch of the CDF of the triangles of all ranks in rank order.
struct ChainedCDF
{
  std::vector<double> CDF;    // this rank's triangles, the running sum of all ranks
  std::vector<double> Ends;   // per rank: its running sum after its last triangle
  double Start = 0.0;         // the running sum before this rank's first triangle
  std::int64_t Usable = 0;    // usable triangles over all ranks
  int LastRank = -1;          // the highest rank with a positive stretch

  double Total() const { return this->Ends.empty() ? 0.0 : this->Ends.back(); }
};

// The running sum continues from rank to rank: rank j sums its areas from rank j - 1's
// end, then every rank learns its end (one gather per rank).
bool ChainCDF(Communicator& comm, const MetricsPiece& piece, ChainedCDF& chain)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  std::vector<double> area(static_cast<std::size_t>(piece.NumberOfTriangles));
  std::int64_t usable = 0;
  for (std::int64_t t = 0; t < piece.NumberOfTriangles; ++t)
  {
    const Index* v = piece.Triangles + 3 * t;
    area[t] = SamplingArea(piece.SurfacePoints + 3 * static_cast<std::size_t>(v[0]),
      piece.SurfacePoints + 3 * static_cast<std::size_t>(v[1]),
      piece.SurfacePoints + 3 * static_cast<std::size_t>(v[2]));
    usable += area[t] > 0.0;
  }
  chain.Usable = usable;
  if (!comm.AllReduce(&chain.Usable, 1, Reduction::Sum))
  {
    return false;
  }
  double start = 0.0;
  for (int j = 0; j < size; ++j)
  {
    Bytes mine;
    if (j == me)
    {
      chain.Start = start;
      double total = start;
      chain.CDF.resize(area.size());
      for (std::size_t t = 0; t < area.size(); ++t)
      {
        total += area[t]; // SurfaceSampler: total += area * 1.0
        chain.CDF[t] = total;
      }
      AppendBytes(mine, total);
    }
    std::vector<Bytes> all;
    if (!comm.AllGather(mine, all))
    {
      return false;
    }
    start = ByteReader(all[j]).Read<double>();
    chain.Ends.push_back(start);
    if (start > (j > 0 ? chain.Ends[j - 1] : 0.0))
    {
      chain.LastRank = j;
    }
  }
  return true;
}

// The owned coverage samples (3 doubles each) of `count` drawn over the chained CDF with
// SurfaceSampler::Sample's rule: target u W, the first triangle whose CDF exceeds it (the
// last usable one when rounding makes target = W).
std::vector<double> OwnedSamples(Communicator& comm, const MetricsPiece& piece,
  const ChainedCDF& chain, std::int64_t count, std::uint64_t seed)
{
  const int me = comm.GetRank();
  const double total = chain.Total(), end = chain.Ends[me];
  std::vector<double> xyz;
  for (std::int64_t i = 0; i < count; ++i)
  {
    const double target = CounterUniform(seed, i, 0) * total;
    std::int64_t t = -1;
    if (chain.Start <= target && target < end)
    {
      t = std::upper_bound(chain.CDF.begin(), chain.CDF.end(), target) - chain.CDF.begin();
    }
    else if (target >= total && me == chain.LastRank)
    {
      t = static_cast<std::int64_t>(chain.CDF.size()) - 1;
      while (t > 0 && chain.CDF[t] == chain.CDF[t - 1])
      {
        --t;
      }
    }
    if (t < 0)
    {
      continue;
    }
    const double r1 = std::sqrt(CounterUniform(seed, i, 1)), r2 = CounterUniform(seed, i, 2);
    const double bary[3] = { 1.0 - r1, r1 * (1.0 - r2), r1 * r2 };
    const Index* v = piece.Triangles + 3 * t;
    const double* a = piece.SurfacePoints + 3 * static_cast<std::size_t>(v[0]);
    const double* b = piece.SurfacePoints + 3 * static_cast<std::size_t>(v[1]);
    const double* c = piece.SurfacePoints + 3 * static_cast<std::size_t>(v[2]);
    for (int k = 0; k < 3; ++k)
    {
      xyz.push_back(bary[0] * a[k] + bary[1] * b[k] + bary[2] * c[k]);
    }
  }
  return xyz;
}

//------------------------------------------------------------------------------
// The local nearest distances (squared) of queries to a point grid (null: none).
std::vector<double> LocalNearest(const PointGrid* grid, const double* xyz, std::int64_t n,
  bool selves, const Execution& execution)
{
  std::vector<double> d2(static_cast<std::size_t>(n), Infinity);
  if (!grid)
  {
    return d2;
  }
  execution.For(0, n, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      Index id;
      double d = Infinity;
      const bool found = selves ? grid->FindKNearest(static_cast<Index>(i), 1, &id, &d)
                                : grid->FindKNearest(xyz + 3 * i, -1, 1, &id, &d);
      d2[i] = found ? d : Infinity;
    }
  });
  return d2;
}

std::function<double(const double*)> PointTarget(const PointGrid* grid)
{
  return [grid](const double* x) {
    Index id;
    double d = Infinity;
    return grid && grid->FindKNearest(x, -1, 1, &id, &d) ? d : Infinity;
  };
}

void ToDistances(std::vector<double>& d2)
{
  for (double& d : d2)
  {
    d = std::sqrt(d);
  }
}

// The nearest-rank percentile q of the values of all ranks (m of them).
bool GlobalPercentile(
  Communicator& comm, const std::vector<double>& values, std::int64_t m, double q, double* out)
{
  const std::int64_t rank = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(m)));
  const std::int64_t k = std::min<std::int64_t>(m - 1, rank > 0 ? rank - 1 : 0);
  if (!GlobalOrderStatistic(comm, values, k, out))
  {
    return false;
  }
  if (std::isnan(*out))
  {
    *out = 0.0;
  }
  return true;
}

// The distances of this rank: per query set, on its own queries.
struct Distances
{
  std::vector<double> ResToRef, NNRes, P2S, RefToRes, SampleToRes;
};

bool ComputeDistances(Communicator& comm, const MetricsPiece& piece, bool surface,
  const std::vector<double>& samples, Distances& d, const Execution& execution)
{
  const std::int64_t nRef = piece.NumberOfReferencePoints, nRes = piece.NumberOfResultPoints;
  const std::int64_t nSamples = static_cast<std::int64_t>(samples.size() / 3);
  std::unique_ptr<PointGrid> refGrid, resGrid;
  std::unique_ptr<TriangleGrid> triangles;
  if (nRef > 0)
  {
    refGrid.reset(new PointGrid(piece.ReferencePoints, static_cast<Index>(nRef)));
  }
  if (nRes > 0)
  {
    resGrid.reset(new PointGrid(piece.ResultPoints, static_cast<Index>(nRes)));
  }
  if (piece.NumberOfTriangles > 0)
  {
    triangles.reset(
      new TriangleGrid(piece.SurfacePoints, piece.Triangles, piece.NumberOfTriangles));
  }
  double box[6];
  // Result points to the reference points.
  d.ResToRef = LocalNearest(refGrid.get(), piece.ResultPoints, nRes, false, execution);
  BoundsOf(piece.ReferencePoints, nRef, box);
  if (!NearestOverRanks(comm, piece.ResultPoints, nRes, d.ResToRef, box,
        PointTarget(refGrid.get()), execution) ||
    !AgreeToGoOn(comm, execution))
  {
    return false;
  }
  // Result points, reference points and coverage samples to the result points.
  std::vector<double> queries(piece.ResultPoints, piece.ResultPoints + 3 * nRes);
  queries.insert(queries.end(), piece.ReferencePoints, piece.ReferencePoints + 3 * nRef);
  queries.insert(queries.end(), samples.begin(), samples.end());
  std::vector<double> toRes =
    LocalNearest(resGrid.get(), piece.ResultPoints, nRes, true, execution);
  for (const auto& set : { std::make_pair(piece.ReferencePoints, nRef),
         std::make_pair(samples.data(), nSamples) })
  {
    const std::vector<double> more =
      LocalNearest(resGrid.get(), set.first, set.second, false, execution);
    toRes.insert(toRes.end(), more.begin(), more.end());
  }
  BoundsOf(piece.ResultPoints, nRes, box);
  if (!NearestOverRanks(comm, queries.data(), nRes + nRef + nSamples, toRes, box,
        PointTarget(resGrid.get()), execution) ||
    !AgreeToGoOn(comm, execution))
  {
    return false;
  }
  d.NNRes.assign(toRes.begin(), toRes.begin() + nRes);
  d.RefToRes.assign(toRes.begin() + nRes, toRes.begin() + nRes + nRef);
  d.SampleToRes.assign(toRes.begin() + nRes + nRef, toRes.end());
  // Result points to the reference triangles.
  if (surface)
  {
    d.P2S.assign(static_cast<std::size_t>(nRes), Infinity);
    if (triangles)
    {
      execution.For(0, nRes, [&](std::int64_t b, std::int64_t e) {
        for (std::int64_t i = b; i < e; ++i)
        {
          d.P2S[i] = triangles->Closest(piece.ResultPoints + 3 * i);
        }
      });
    }
    TriangleBox(piece, box);
    const TriangleGrid* grid = triangles.get();
    if (!NearestOverRanks(comm, piece.ResultPoints, nRes, d.P2S, box,
          [grid](const double* x) { return grid ? grid->Closest(x) : Infinity; }, execution))
    {
      return false;
    }
  }
  for (auto* v : { &d.ResToRef, &d.NNRes, &d.P2S, &d.RefToRes, &d.SampleToRes })
  {
    ToDistances(*v);
  }
  return true;
}

double MaxOf(const std::vector<double>& v)
{
  double m = 0.0;
  for (double x : v)
  {
    m = std::max(m, x);
  }
  return m;
}
// The histogram of the nearest-neighbour distances of all ranks on the bins of their
// global maximum `top` (integer counts summed over the ranks).
bool NearestHistogram(Communicator& comm, const std::vector<double>& nn, double top, int bins,
  DistanceHistogram& h)
{
  h.Width = top > 0.0 ? top / bins : 1.0;
  std::vector<std::int64_t> counts(static_cast<std::size_t>(bins), 0);
  for (double x : nn)
  {
    const double u = x / h.Width; // compared in double, then converted
    ++counts[u < bins - 1 ? static_cast<int>(u) : bins - 1];
  }
  if (!comm.AllReduce(counts.data(), bins, Reduction::Sum))
  {
    return false;
  }
  h.Counts.assign(counts.begin(), counts.end());
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool AllReduceExactSums(Communicator& communicator, ExactSum* values, int n)
{
  std::vector<std::int64_t> digits;
  std::vector<double> special;
  for (int i = 0; i < n; ++i)
  {
    values[i].Carry();
    digits.insert(digits.end(), values[i].Digit, values[i].Digit + ExactSum::Digits);
    special.push_back(values[i].Special);
  }
  if (n == 0 ||
    !communicator.AllReduce(digits.data(), static_cast<int>(digits.size()), Reduction::Sum) ||
    !communicator.AllReduce(special.data(), n, Reduction::Sum))
  {
    return n == 0;
  }
  for (int i = 0; i < n; ++i)
  {
    std::copy_n(digits.data() + ExactSum::Digits * i, ExactSum::Digits, values[i].Digit);
    values[i].Special = special[i];
    values[i].Carry();
  }
  return true;
}

//------------------------------------------------------------------------------
bool DistributedMetricsCounts(
  Communicator& communicator, const MetricsPiece& piece, DistributedMetricsResult& result)
{
  std::int64_t counts[3] = { piece.NumberOfReferencePoints, piece.NumberOfResultPoints,
    piece.NumberOfTriangles };
  if (!communicator.AllReduce(counts, 3, Reduction::Sum))
  {
    return false;
  }
  result.ReferencePoints = counts[0];
  result.ResultPoints = counts[1];
  result.Triangles = counts[2];
  return true;
}

//------------------------------------------------------------------------------
bool ComputeDistributedMetrics(Communicator& comm, const MetricsPiece& piece,
  std::int64_t coverageSamples, std::uint64_t seed, int bins, DistributedMetricsResult& result,
  const Execution& execution)
{
  if (!DistributedMetricsCounts(comm, piece, result))
  {
    return false;
  }
  ResamplingMetricsValues& m = result.Values;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool surface = result.Triangles > 0;
  // The diagonal of the reference's global box.
  double box[6];
  BoundsOf(piece.ReferencePoints, piece.NumberOfReferencePoints, box);
  if (!ReduceBounds(comm, box))
  {
    return false;
  }
  m.Diagonal = result.ReferencePoints > 0
    ? std::sqrt((box[3] - box[0]) * (box[3] - box[0]) + (box[4] - box[1]) * (box[4] - box[1]) +
        (box[5] - box[2]) * (box[5] - box[2]))
    : 0.0;
  // The coverage samples: on the surface when some triangle has an area, else the
  // reference points themselves.
  ChainedCDF chain;
  if (surface && !ChainCDF(comm, piece, chain))
  {
    return false;
  }
  const bool sampled = surface && chain.Usable > 0;
  const std::vector<double> samples = sampled
    ? OwnedSamples(comm, piece, chain, std::max<std::int64_t>(coverageSamples, 1), seed)
    : std::vector<double>();
  Distances d;
  if (!AgreeToGoOn(comm, execution) || !ComputeDistances(comm, piece, surface, samples, d, execution))
  {
    return false;
  }
  if (!sampled)
  {
    d.SampleToRes = d.RefToRes;
  }
  // Exact sums, maxima and the smallest nearest-neighbour distance.
  enum { ResRef, ResRef2, RefRes, RefRes2, P2S, Sample, NN, Sums };
  ExactSum sums[Sums];
  for (double x : d.ResToRef)
  {
    sums[ResRef].Add(x);
    sums[ResRef2].Add(x * x);
  }
  for (double x : d.RefToRes)
  {
    sums[RefRes].Add(x);
    sums[RefRes2].Add(x * x);
  }
  for (auto pair : { std::make_pair(&d.P2S, P2S), std::make_pair(&d.SampleToRes, Sample),
         std::make_pair(&d.NNRes, NN) })
  {
    for (double x : *pair.first)
    {
      sums[pair.second].Add(x);
    }
  }
  double maxima[6] = { MaxOf(d.ResToRef), MaxOf(d.RefToRes), MaxOf(d.P2S), MaxOf(d.SampleToRes),
    MaxOf(d.NNRes), -Infinity };
  for (double x : d.NNRes)
  {
    maxima[5] = std::max(maxima[5], -x);
  }
  std::int64_t nSamples = static_cast<std::int64_t>(d.SampleToRes.size());
  if (!AllReduceExactSums(comm, sums, Sums) || !comm.AllReduce(maxima, 6, Reduction::Max) ||
    !comm.AllReduce(&nSamples, 1, Reduction::Sum))
  {
    return false;
  }
  const double nRef = static_cast<double>(result.ReferencePoints);
  const double nRes = static_cast<double>(result.ResultPoints);
  auto mean = [](const ExactSum& s, double n) { return n > 0.0 ? s.Value() / n : 0.0; };
  m.ChamferDistance = 0.5 * (mean(sums[ResRef], nRes) + mean(sums[RefRes], nRef));
  const double D2 = m.Diagonal > 0.0 ? m.Diagonal * m.Diagonal : 1.0;
  m.ChamferSquaredPaper = 100.0 * (mean(sums[ResRef2], nRes) + mean(sums[RefRes2], nRef)) / D2;
  m.HausdorffDistance = std::max(maxima[0], maxima[1]);
  double p99[2];
  if (!GlobalPercentile(comm, d.ResToRef, result.ResultPoints, 0.99, &p99[0]) ||
    !GlobalPercentile(comm, d.RefToRes, result.ReferencePoints, 0.99, &p99[1]))
  {
    return false;
  }
  m.Hausdorff99Distance = std::max(p99[0], p99[1]);
  m.PointToSurfaceMean = surface ? mean(sums[P2S], nRes) : nan;
  m.PointToSurfaceMax = surface ? maxima[2] : nan;
  m.Coverage = maxima[3];
  const double sampleMean = mean(sums[Sample], static_cast<double>(nSamples));
  m.SurfaceChamferDistance = surface ? 0.5 * (m.PointToSurfaceMean + sampleMean) : nan;
  m.MeanNearestNeighbor = mean(sums[NN], nRes);
  ExactSum var;
  for (double x : d.NNRes)
  {
    var.Add((x - m.MeanNearestNeighbor) * (x - m.MeanNearestNeighbor));
  }
  if (!AllReduceExactSums(comm, &var, 1))
  {
    return false;
  }
  m.StdNearestNeighbor = nRes > 0.0 ? std::sqrt(var.Value() / nRes) : 0.0;
  m.MinNearestNeighbor = nRes > 0.0 ? -maxima[5] : 0.0;
  m.Uniformity = m.MeanNearestNeighbor > 0.0
    ? 100.0 * (1.0 - m.StdNearestNeighbor / m.MeanNearestNeighbor)
    : 0.0;
  const double area = chain.Total();
  m.SurfaceArea = surface ? area : nan;
  m.RelativeRadius = (surface && area > 0.0 && nRes > 0.0)
    ? m.MinNearestNeighbor / std::sqrt(2.0 * area / (std::sqrt(3.0) * nRes))
    : nan;
  m.CompressionRatio = nRes > 0.0 ? nRef / nRes : 0.0;
  return NearestHistogram(comm, d.NNRes, maxima[4], bins, result.Histogram);
}

//------------------------------------------------------------------------------
bool MeasureTrianglesDistributed(Communicator& communicator, const double* points,
  const std::int32_t* triangles, std::int64_t nTriangles, TriangleQuality& quality, int bins,
  double binWidth)
{
  TriangleQualityParts parts = MeasureTriangleParts(points, triangles, nTriangles);
  ExactSum sums[2] = { parts.AngleSum, parts.AreaSum };
  std::int64_t counts[3] = { parts.Triangles, parts.Above20, parts.Above30 };
  double smallest = parts.MinimumAngle;
  if (!AllReduceExactSums(communicator, sums, 2) ||
    !communicator.AllReduce(counts, 3, Reduction::Sum) ||
    !communicator.AllReduce(&smallest, 1, Reduction::Min))
  {
    return false;
  }
  parts.AngleSum = sums[0];
  parts.AreaSum = sums[1];
  parts.Triangles = counts[0];
  parts.Above20 = counts[1];
  parts.Above30 = counts[2];
  parts.MinimumAngle = smallest;
  quality = TriangleQualityOf(parts, bins, binWidth);
  std::vector<double> local(quality.AreaCounts.size(), 0.0);
  CountRelativeAreas(parts.Areas, quality, local);
  std::vector<std::int64_t> binCounts(local.begin(), local.end());
  if (!communicator.AllReduce(binCounts.data(), static_cast<int>(binCounts.size()), Reduction::Sum))
  {
    return false;
  }
  quality.AreaCounts.assign(binCounts.begin(), binCounts.end());
  return true;
}
} // namespace solt
