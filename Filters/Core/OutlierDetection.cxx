// SPDX-License-Identifier: BSD-3-Clause
#include "OutlierDetection.h"

#include "DisjointSets.h"
#include "LocalTriangulation.h"
#include "SmallMedian.h"
#include "Vector3.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

namespace solt
{
namespace
{
using vector3::Dot;
using vector3::Sub;

// The median of v[0..m) (m > 0): the upper median for even m, which keeps the statistic
// robust to a minority up to half the neighbourhood minus one.
double Median(double* v, int m)
{
  return SmallMedian(v, m);
}

// The value of rank `rank` (0-based, below v.size()) of v by std::less, the value
// std::nth_element puts at v.begin() + rank, without a copy of v (the cloud's spacings:
// 8 bytes per point): a radix selection on 64-bit keys that order the values as doubles
// do (both zeros as +0), 16 bits per pass.
double RankedValue(const LargeVector<double>& v, std::uint64_t rank)
{
  auto key = [](double x) {
    std::uint64_t bits;
    x = x == 0.0 ? 0.0 : x;
    std::memcpy(&bits, &x, sizeof(bits));
    return (bits >> 63) ? ~bits : bits | (std::uint64_t(1) << 63);
  };
  std::uint64_t prefix = 0;
  std::vector<std::uint64_t> histogram(std::size_t(1) << 16);
  for (int shift = 48; shift >= 0; shift -= 16)
  {
    std::fill(histogram.begin(), histogram.end(), 0);
    const int high = shift + 16; // the bits above this pass's digit, fixed by the passes before
    for (const double x : v)
    {
      const std::uint64_t k = key(x);
      if (high == 64 || (k >> high) == (prefix >> high))
      {
        ++histogram[(k >> shift) & 0xffff];
      }
    }
    std::uint64_t digit = 0;
    while (rank >= histogram[digit])
    {
      rank -= histogram[digit++];
    }
    prefix |= digit << shift;
  }
  const std::uint64_t bits = (prefix >> 63) ? prefix & ~(std::uint64_t(1) << 63) : ~prefix;
  double x;
  std::memcpy(&x, &bits, sizeof(x));
  return x;
}

double Sq(double x)
{
  return x * x;
}
} // namespace

//------------------------------------------------------------------------------
OutlierDetection::OutlierDetection(const double* points, const double* normals, Index n,
  const Neighborhoods& neighborhoods, const OutlierDetectionOptions& options)
  : Points(points)
  , Normals(normals)
  , N(n)
  , Nbrs(neighborhoods)
  , Options(options)
  , Spacings(n, 0.0)
  , Radii(n, 0.0f)
  , Scores(n, 0.0f)
  , Flags(n, 0)
{
}

//------------------------------------------------------------------------------
// Pass 1: s(p), the mean distance to the neighbours.
void OutlierDetection::ComputeSpacings(Index begin, Index end)
{
  for (Index p = begin; p < end; ++p)
  {
    const std::int64_t b = this->Nbrs.Offsets[p], e = this->Nbrs.Offsets[p + 1];
    const double* xp = this->Points + 3 * static_cast<std::size_t>(p);
    double sum = 0.0, farthest = 0.0;
    for (std::int64_t i = b; i < e; ++i)
    {
      double d[3];
      Sub(this->Points + 3 * static_cast<std::size_t>(this->Nbrs.Ids[i]), xp, d);
      const double dist = std::sqrt(Dot(d, d));
      sum += dist;
      farthest = std::max(farthest, dist);
    }
    this->Spacings[p] = e > b ? sum / static_cast<double>(e - b) : 0.0;
    this->Radii[p] = static_cast<float>(farthest);
  }
}

//------------------------------------------------------------------------------
// Pass 2: the median spacing of the cloud, the largest neighbourhood.
void OutlierDetection::PrepareScores()
{
  if (this->Options.CloudMedianSpacing >= 0.0)
  {
    this->MedianSpacing = this->Options.CloudMedianSpacing;
  }
  else
  {
    // Median's value (the upper median), without its copy of the spacings.
    this->MedianSpacing =
      this->Spacings.empty() ? 0.0 : RankedValue(this->Spacings, this->Spacings.size() / 2);
  }
  std::int64_t largest = 0;
  for (Index p = 0; p < this->N; ++p)
  {
    largest = std::max(largest, this->Nbrs.Offsets[p + 1] - this->Nbrs.Offsets[p]);
  }
  this->NeighborhoodSize = static_cast<int>(largest);
  this->ComputeMedianSpread();
}

//------------------------------------------------------------------------------
// The smallest PCA eigenvalue over the trace of the points ids[0..m) and p (0 on a plane,
// 1/3 for an isotropic scatter); -1 when they coincide.
double OutlierDetection::Spread(Index p, const Index* ids, std::size_t m) const
{
  const double* xp = this->Points + 3 * static_cast<std::size_t>(p);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < m; ++i)
  {
    const double* xq = this->Points + 3 * static_cast<std::size_t>(ids[i]);
    const Eigen::Vector3d d(xq[0] - xp[0], xq[1] - xp[1], xq[2] - xp[2]);
    mean += d;
    scatter += d * d.transpose();
  }
  const double count = static_cast<double>(m + 1); // p itself at the origin
  mean /= count;
  const Eigen::Matrix3d cov = scatter / count - mean * mean.transpose();
  const double trace = cov.trace();
  if (!(trace > 0.0))
  {
    return -1.0;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov, Eigen::EigenvaluesOnly);
  return std::max(0.0, eig.eigenvalues()(0)) / trace;
}

//------------------------------------------------------------------------------
// S16 and S64 medians over every (n / 4096)-th point (a fixed subsample: deterministic).
// The wide neighbourhood is N(p) and its neighbours' N(q), without repeats: about four
// times as many points, twice the radius.
bool OutlierDetection::SampleSpreads(Index p, double* narrow, double* wide) const
{
  const std::int64_t b = this->Nbrs.Offsets[p], e = this->Nbrs.Offsets[p + 1];
  if (e == b)
  {
    return false;
  }
  std::vector<Index> ring(this->Nbrs.Ids.begin() + b, this->Nbrs.Ids.begin() + e);
  for (std::int64_t i = b; i < e; ++i)
  {
    const Index q = this->Nbrs.Ids[i];
    ring.insert(ring.end(), this->Nbrs.Ids.begin() + this->Nbrs.Offsets[q],
      this->Nbrs.Ids.begin() + this->Nbrs.Offsets[q + 1]);
  }
  std::sort(ring.begin(), ring.end());
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  ring.erase(std::remove(ring.begin(), ring.end(), p), ring.end());
  *narrow = this->Spread(p, this->Nbrs.Ids.data() + b, static_cast<std::size_t>(e - b));
  *wide = this->Spread(p, ring.data(), ring.size());
  return *narrow >= 0.0 && *wide >= 0.0;
}

//------------------------------------------------------------------------------
void OutlierDetection::ComputeMedianSpread()
{
  this->MedianSpread = 0.0;
  if (!(this->Options.VolumeSpreadLimit > 0.0))
  {
    return;
  }
  if (this->Options.CloudMedianSpread >= 0.0)
  {
    this->MedianSpread = this->Options.CloudMedianSpread;
    return;
  }
  if (this->N < SpreadMinimumPoints)
  {
    return;
  }
  const Index stride = std::max<Index>(1, this->N / SpreadSampleSize);
  std::vector<double> narrow, wide;
  for (Index p = 0; p < this->N; p += stride)
  {
    double s16, s64;
    if (this->SampleSpreads(p, &s16, &s64))
    {
      narrow.push_back(s16);
      wide.push_back(s64);
    }
  }
  if (!narrow.empty())
  {
    const int m = static_cast<int>(narrow.size());
    this->MedianSpread = std::min(Median(narrow.data(), m), Median(wide.data(), m));
  }
}

//------------------------------------------------------------------------------
bool OutlierDetection::IsVolume() const
{
  return this->Options.VolumeSpreadLimit > 0.0 &&
    this->MedianSpread > this->Options.VolumeSpreadLimit;
}

//------------------------------------------------------------------------------
// One pass over p's row for both neighbour statistics (each neighbour's spacing, normal
// and position read once):
//  - R(p) = s(p) / median of the neighbours' s(q), into *ratio; infinite when the
//    neighbours all coincide with their own neighbours but p does not;
//  - C(p) = median over the neighbours with a plane of |n_q . (x_p - x_q)| / s(q), the
//    return value; 0 when no neighbour has a plane.
// spacings and residuals: scratch of LocalTriangulation::MaxNeighbors values each.
double OutlierDetection::NeighborStatistics(
  Index p, double* spacings, double* residuals, double* ratio) const
{
  const std::int64_t b = this->Nbrs.Offsets[p], e = this->Nbrs.Offsets[p + 1];
  const double* xp = this->Points + 3 * static_cast<std::size_t>(p);
  int m = 0, planes = 0;
  for (std::int64_t i = b; i < e; ++i)
  {
    const Index q = this->Nbrs.Ids[i];
    const double sq = this->Spacings[q];
    spacings[m++] = sq;
    const double* nq = this->Normals + 3 * static_cast<std::size_t>(q);
    if (Dot(nq, nq) == 0.0 || !(sq > 0.0))
    {
      continue;
    }
    double d[3];
    Sub(xp, this->Points + 3 * static_cast<std::size_t>(q), d);
    residuals[planes++] = std::fabs(Dot(nq, d)) / sq;
  }
  const double median = Median(spacings, m);
  const double sp = this->Spacings[p];
  if (!(median > 0.0))
  {
    *ratio = sp > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  }
  else
  {
    *ratio = sp / median;
  }
  return planes > 0 ? Median(residuals, planes) : 0.0;
}

//------------------------------------------------------------------------------
// Pass 3: the score and the flag.
void OutlierDetection::ComputeScores(Index begin, Index end)
{
  double spacings[LocalTriangulation::MaxNeighbors], residuals[LocalTriangulation::MaxNeighbors];
  const double ratioLimit = this->Options.RatioLimit;
  const double residualLimit = this->Options.ResidualLimit;
  const double sparseSpacing = this->Options.SparseSpacingLimit * this->MedianSpacing;
  const double sparseResidual = this->Options.SparseResidualLimit;
  const double volume = this->Options.VolumeSpreadLimit > 0.0
    ? this->MedianSpread / this->Options.VolumeSpreadLimit
    : 0.0;
  for (Index p = begin; p < end; ++p)
  {
    const std::int64_t count = this->Nbrs.Offsets[p + 1] - this->Nbrs.Offsets[p];
    double score = std::numeric_limits<double>::infinity();
    if (count > 0 && count <= LocalTriangulation::MaxNeighbors)
    {
      double ratio;
      const double residual = this->NeighborStatistics(p, spacings, residuals, &ratio);
      // min(G / G0, G C / (G0 C0)): above 1 when G > G0 and G C > G0 C0, so the sparser
      // a point, the less off-plane it must be to be flagged.
      const double g = sparseSpacing > 0.0 ? this->Spacings[p] / sparseSpacing : 0.0;
      const double sparse = std::min(g, g * residual / sparseResidual);
      score = std::max(
        std::max(ratio / ratioLimit, residual / residualLimit),
        std::max(sparse, volume));
    }
    this->Scores[p] = static_cast<float>(std::min(score, 1e30));
    this->Flags[p] = score > this->Options.Threshold ? 1 : 0;
  }
}

//------------------------------------------------------------------------------
void OutlierDetection::Run()
{
  this->ComputeSpacings(0, this->N);
  this->PrepareScores();
  this->ComputeScores(0, this->N);
}

//------------------------------------------------------------------------------
std::vector<std::uint8_t> OutlierDetection::GetSparsePoints() const
{
  std::vector<std::uint8_t> sparse(static_cast<std::size_t>(this->N));
  for (Index p = 0; p < this->N; ++p)
  {
    sparse[p] = this->Spacings[p] > 3.0 * this->MedianSpacing ? 1 : 0;
  }
  return sparse;
}

//------------------------------------------------------------------------------
bool OutlierDetection::IsIsolatedPiece(const Index* members, std::size_t m,
  const std::function<int(Index, int, Index*)>& search,
  const std::function<bool(Index)>& inLargerPiece) const
{
  const int k = std::min(this->NeighborhoodSize, LocalTriangulation::MaxNeighbors);
  Index ids[LocalTriangulation::MaxNeighbors];
  std::size_t mutual = 0;
  for (std::size_t i = 0; i < m && k > 0; ++i)
  {
    const Index v = members[i];
    const double* xv = this->Points + 3 * static_cast<std::size_t>(v);
    const int found = search(v, LocalTriangulation::MaxNeighbors, ids);
    bool nearest = true;
    for (int j = 0; j < found; ++j)
    {
      const Index q = ids[j];
      if (!inLargerPiece(q))
      {
        continue;
      }
      double d[3];
      Sub(this->Points + 3 * static_cast<std::size_t>(q), xv, d);
      const double d2 = Dot(d, d);
      // The gap: v's nearest point of a larger piece is farther than that point's mean
      // neighbour distance (a fold of the surface, half a spacing off, is no ghost).
      if (nearest && d2 <= Sq(this->Spacings[q]))
      {
        return false;
      }
      nearest = false;
      // Within q's radius (float, rounded up by a relative 1e-6): v is among q's nearest.
      mutual += j < k && d2 <= Sq(1.000001 * static_cast<double>(this->Radii[q])) ? 1 : 0;
    }
    if (8 * mutual > m)
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Per triangle corner v: whether v stands off both other vertices' planes (steeply and
// by more than SpikeHeight h); per point, the counts of its corners and of those fins.
Index OutlierDetection::FlagSpikeApexes(const Index* triangles, std::size_t numTriangles,
  const double* normals, const double* lengthScales, std::uint8_t* apexes) const
{
  const double minScore = this->Options.SpikeScore;
  if (!(minScore > 0.0) || this->Scores.empty())
  {
    return 0;
  }
  const double elevation = this->Options.SpikeElevation;
  const double height = this->Options.SpikeHeight;
  const std::int32_t minTriangles = std::max(1, this->Options.SpikeTriangles);
  std::vector<std::int32_t> corners(static_cast<std::size_t>(this->N), 0);
  std::vector<std::int32_t> fins(static_cast<std::size_t>(this->N), 0);
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    const Index* tri = triangles + 3 * t;
    for (int c = 0; c < 3; ++c)
    {
      const Index v = tri[c];
      ++corners[v];
      if (!(this->Scores[v] > minScore))
      {
        continue;
      }
      bool fin = true;
      for (int o = 1; o < 3 && fin; ++o)
      {
        const Index u = tri[(c + o) % 3];
        const double* nu = normals + 3 * static_cast<std::size_t>(u);
        double d[3];
        Sub(this->Points + 3 * static_cast<std::size_t>(v),
          this->Points + 3 * static_cast<std::size_t>(u), d);
        const double off = std::fabs(Dot(nu, d));
        fin = Dot(nu, nu) > 0.0 && lengthScales[u] > 0.0 &&
          off > elevation * std::sqrt(Dot(d, d)) && off > height * lengthScales[u];
      }
      fins[v] += fin ? 1 : 0;
    }
  }
  Index flagged = 0;
  for (Index p = 0; p < this->N; ++p)
  {
    if (corners[p] >= minTriangles && fins[p] == corners[p] && !apexes[p])
    {
      apexes[p] = 1;
      ++flagged;
    }
  }
  return flagged;
}

//------------------------------------------------------------------------------
// Whether x stands steeply on w's plane (BridgeElevation, BridgeHeight).
namespace
{
bool SteepFrom(const double* points, const double* normals, const double* lengthScales,
  Index w, Index x, double elevation, double height)
{
  const double* nw = normals + 3 * static_cast<std::size_t>(w);
  double d[3];
  Sub(points + 3 * static_cast<std::size_t>(x), points + 3 * static_cast<std::size_t>(w), d);
  const double off = std::fabs(Dot(nw, d));
  return Dot(nw, nw) > 0.0 && lengthScales[w] > 0.0 && off > elevation * std::sqrt(Dot(d, d)) &&
    off > height * lengthScales[w];
}
} // namespace

//------------------------------------------------------------------------------
Index OutlierDetection::FlagSteepBridgedPieces(const Index* triangles, std::size_t numTriangles,
  const double* normals, const double* lengthScales, int maxVertices,
  std::uint8_t* apexes) const
{
  const double elevation = this->Options.BridgeElevation;
  const double height = this->Options.BridgeHeight;
  if (!(elevation > 0.0) || maxVertices < 1)
  {
    return 0;
  }
  // Steep edges, one bit per triangle edge (edge c: corner c to corner c + 1).
  std::vector<std::uint8_t> steep(numTriangles, 0);
  std::vector<std::uint8_t> used(static_cast<std::size_t>(this->N), 0);
  BasicDisjointSets<Index> pieces(this->N);
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    const Index* tri = triangles + 3 * t;
    for (int c = 0; c < 3; ++c)
    {
      const Index a = tri[c], b = tri[(c + 1) % 3];
      used[a] = 1;
      if (SteepFrom(this->Points, normals, lengthScales, a, b, elevation, height) ||
        SteepFrom(this->Points, normals, lengthScales, b, a, elevation, height))
      {
        steep[t] |= static_cast<std::uint8_t>(1 << c);
      }
      else
      {
        pieces.Unite(a, b);
      }
    }
  }
  std::vector<std::int32_t> size(static_cast<std::size_t>(this->N), 0);
  for (Index v = 0; v < this->N; ++v)
  {
    size[pieces.Find(v)] += used[v];
  }
  // The distinct steep edges from small pieces to large ones, counted per small piece.
  std::vector<std::pair<Index, Index>> bridges;
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    const Index* tri = triangles + 3 * t;
    for (int c = 0; c < 3 && steep[t]; ++c)
    {
      const Index a = tri[c], b = tri[(c + 1) % 3];
      const Index ra = pieces.Find(a), rb = pieces.Find(b);
      const bool small = size[ra] <= maxVertices, otherSmall = size[rb] <= maxVertices;
      if ((steep[t] >> c) & 1 && small != otherSmall)
      {
        bridges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  }
  std::sort(bridges.begin(), bridges.end());
  bridges.erase(std::unique(bridges.begin(), bridges.end()), bridges.end());
  std::vector<std::int32_t> count(static_cast<std::size_t>(this->N), 0);
  for (const auto& e : bridges)
  {
    const Index ra = pieces.Find(e.first), rb = pieces.Find(e.second);
    ++count[size[ra] <= maxVertices ? ra : rb];
  }
  const std::int32_t minVertices = std::max(1, this->Options.BridgeMinimumVertices);
  const double ratio = this->Options.BridgeRatio;
  Index flagged = 0;
  for (Index v = 0; v < this->N; ++v)
  {
    const Index r = pieces.Find(v);
    if (used[v] && size[r] >= minVertices && size[r] <= maxVertices &&
      count[r] >= ratio * size[r] && !apexes[v])
    {
      apexes[v] = 1;
      ++flagged;
    }
  }
  return flagged;
}

//------------------------------------------------------------------------------
void OutlierDetection::ReleaseSpacings()
{
  LargeVector<double>().swap(this->Spacings);
  LargeVector<float>().swap(this->Radii);
}

//------------------------------------------------------------------------------
Index OutlierDetection::GetNumberOfOutliers() const
{
  Index count = 0;
  for (Index p = 0; p < this->N; ++p)
  {
    count += this->Flags[p];
  }
  return count;
}
} // namespace solt
