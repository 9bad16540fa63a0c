// SPDX-License-Identifier: BSD-3-Clause
#include "LocalTriangulation.h"

#include "DelaunayFan.h"
#include "NeighborSelection.h"
#include "NormalOrientation.h"
#include "SmallMedian.h"
#include "Vector3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace solt
{
namespace
{
using vector3::Dot;
using vector3::Sub;

// Number of open wedges of a fan of m ring points (m wedges; no fan counts as 64).
int OpenWedges(int m, std::uint64_t closed)
{
  if (m < 2)
  {
    return m == 0 ? 64 : 1;
  }
  const std::uint64_t all = m >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << m) - 1;
  int open = 0;
  for (std::uint64_t bits = all & ~closed; bits; bits &= bits - 1)
  {
    ++open;
  }
  return open;
}
} // namespace

//------------------------------------------------------------------------------
LocalTriangulation::LocalTriangulation(const double* points, const std::uint8_t* valid, Index n,
  Neighborhoods& neighborhoods, const LocalTriangulationOptions& options)
  : Points(points)
  , Valid(valid)
  , N(n)
  , Nbrs(neighborhoods)
  , Options(options)
  , Normals(3 * static_cast<std::size_t>(n), 0.0)
  , HasPlane(n, 0)
  , LengthScales(n, 0.0)
  , RingSize(n, 0)
  , ClosedWedges(n, 0)
  , GuardLengths(options.TriangleGuard > 0.0 ? n : 0, 0.0)
  , WholeRow(n, 0)
  , OtherSheet(options.SheetSeparation ? n : 0, 0)
  , SheetCuts(options.SheetSeparation ? n : 0, 0.0)
  , SheetNormals(options.SheetSeparation ? 3 * static_cast<std::size_t>(n) : 0, 0.0)
  , Spreads(options.SheetSeparation ? n : 0, 0.0f)
  , Counters(new std::atomic<std::int32_t>[static_cast<std::size_t>(n) + 1])
{
  this->Options.MinimumMultiplicity = std::max(1, std::min(3, this->Options.MinimumMultiplicity));
  for (Index i = 0; i <= n; ++i)
  {
    this->Counters[i].store(0, std::memory_order_relaxed);
  }
}

LocalTriangulation::~LocalTriangulation() = default;

//------------------------------------------------------------------------------
Index LocalTriangulation::GetNumberOfDegeneratePoints() const
{
  Index count = 0;
  for (Index p = 0; p < this->N; ++p)
  {
    count += (!this->Valid || this->Valid[p]) && !this->IsExcluded(p) && !this->HasPlane[p];
  }
  return count;
}

//------------------------------------------------------------------------------
// Step 1: PCA tangent plane of {p} u N(p).
void LocalTriangulation::ComputeTangentPlanes(Index begin, Index end)
{
  for (Index p = begin; p < end; ++p)
  {
    this->FitTangentPlane(p);
  }
}

//------------------------------------------------------------------------------
// The PCA plane of one point, from its neighbours that are not excluded (the first 64:
// neighbourhoods hold at most MaxNeighbors).
void LocalTriangulation::FitTangentPlane(Index p)
{
  double* normal = this->Normals.data() + 3 * static_cast<std::size_t>(p);
  normal[0] = normal[1] = normal[2] = 0.0;
  this->HasPlane[p] = 0;
  if ((this->Valid && !this->Valid[p]) || this->IsExcluded(p))
  {
    return;
  }
  const std::int64_t b = this->Nbrs.Offsets[p], e = this->Nbrs.Offsets[p + 1];
  if (e - b < 2)
  {
    return;
  }
  const Index* row = this->Nbrs.Ids.data() + b;
  std::uint64_t skip = 0;
  for (std::int64_t i = 0; this->Excluded && i < std::min<std::int64_t>(e - b, 64); ++i)
  {
    skip |= this->Excluded[row[i]] ? std::uint64_t(1) << i : 0;
  }
  double spread = 0.0;
  if (!FitPlaneNormal(
        this->Points, this->Points + 3 * static_cast<std::size_t>(p), row, e - b, skip, normal, &spread))
  {
    return;
  }
  this->HasPlane[p] = 1;
  if (this->Options.SheetSeparation)
  {
    this->Spreads[p] = static_cast<float>(spread);
  }
}

//------------------------------------------------------------------------------
// Outlier exclusion: excluded points lose their plane; the points that had an excluded
// neighbour refit theirs without it.
void LocalTriangulation::ExcludePoints(const std::uint8_t* excluded)
{
  this->Excluded = excluded;
}

void LocalTriangulation::RefitTangentPlanes(Index begin, Index end)
{
  if (!this->Excluded)
  {
    return;
  }
  for (Index p = begin; p < end; ++p)
  {
    bool refit = this->Excluded[p] != 0;
    for (std::int64_t i = this->Nbrs.Offsets[p]; !refit && i < this->Nbrs.Offsets[p + 1]; ++i)
    {
      refit = this->Excluded[this->Nbrs.Ids[i]] != 0;
    }
    if (refit)
    {
      this->FitTangentPlane(p);
    }
  }
}

//------------------------------------------------------------------------------
// Step 1b: marks the neighbours across a thin sheet; SeparateSheets refits p's plane to
// its own side (the first plane was fitted to both) into SheetNormals, which become p's
// normal after the fans (ApplySheetNormals): meanwhile the filter reads the PCA normals.
void LocalTriangulation::SeparateSheets(Index begin, Index end)
{
  if (!this->Options.SheetSeparation)
  {
    return;
  }
  for (Index p = begin; p < end; ++p)
  {
    this->OtherSheet[p] = 0;
    this->SheetCuts[p] = 0.0;
    if (!this->HasPlane[p])
    {
      continue;
    }
    const std::int64_t b = this->Nbrs.Offsets[p], e = this->Nbrs.Offsets[p + 1];
    const Index* row = this->Nbrs.Ids.data() + b;
    const double* np = this->Normals.data() + 3 * static_cast<std::size_t>(p);
    std::uint64_t similar = 0;
    for (std::int64_t i = 0; i < std::min<std::int64_t>(e - b, 64); ++i)
    {
      similar |= this->IsSimilar(np, row[i]) ? std::uint64_t(1) << i : 0;
    }
    double* refit = this->SheetNormals.data() + 3 * static_cast<std::size_t>(p);
    std::copy(np, np + 3, refit);
    this->OtherSheet[p] = solt::SeparateSheets(this->Points,
      this->Points + 3 * static_cast<std::size_t>(p), refit, row, static_cast<int>(e - b),
      this->Spreads[p], similar, &this->SheetCuts[p]);
  }
}

//------------------------------------------------------------------------------
// The plane p's fan is built in: refitted to p's side of a sheet, or the PCA plane.
const double* LocalTriangulation::FanNormal(Index p) const
{
  const std::size_t o = 3 * static_cast<std::size_t>(p);
  return this->Options.SheetSeparation && this->OtherSheet[p] ? this->SheetNormals.data() + o
                                                              : this->Normals.data() + o;
}

//------------------------------------------------------------------------------
void LocalTriangulation::ApplySheetNormals(Index begin, Index end)
{
  for (Index p = begin; this->Options.SheetSeparation && p < end; ++p)
  {
    if (this->OtherSheet[p])
    {
      const double* refit = this->SheetNormals.data() + 3 * static_cast<std::size_t>(p);
      std::copy(refit, refit + 3, this->Normals.data() + 3 * static_cast<std::size_t>(p));
    }
  }
}

//------------------------------------------------------------------------------
// Step 1b made symmetric: whether p lies across q's own sheet split.
bool LocalTriangulation::IsAcrossSheetOf(Index p, Index q) const
{
  if (!this->Options.SheetSeparation || this->SheetCuts[q] == 0.0)
  {
    return false;
  }
  double d[3];
  Sub(this->Points + 3 * static_cast<std::size_t>(p),
    this->Points + 3 * static_cast<std::size_t>(q), d);
  return IsAcrossSheet(Dot(this->FanNormal(q), d), this->SheetCuts[q]);
}

//------------------------------------------------------------------------------
void LocalTriangulation::BuildFans(Index begin, Index end)
{
  DelaunayFan fan;
  fan.Reserve(MaxNeighbors);
  for (Index p = begin; p < end; ++p)
  {
    this->BuildFan(p, fan);
  }
}

//------------------------------------------------------------------------------
// Step 2 (tangent similarity): whether q's plane is similar to p's (normal np). A
// neighbour without its own plane (e.g. an isolated or degenerate point) is still a valid
// vertex of p's fan.
bool LocalTriangulation::IsSimilar(const double* np, Index q) const
{
  return !this->HasPlane[q] ||
    std::fabs(Dot(np, this->Normals.data() + 3 * static_cast<std::size_t>(q))) >=
    this->Options.TangentThreshold;
}

//------------------------------------------------------------------------------
// Step 2 for one point: adds to the fan the neighbours ids[i] (i < count, bit i of `skip`
// clear) whose plane is similar to p's, and returns h(p), the distance to the farthest.
double LocalTriangulation::GatherSimilarNeighbors(
  Index p, const Index* ids, std::int64_t count, std::uint64_t skip, DelaunayFan& fan) const
{
  const double* np = this->Normals.data() + 3 * static_cast<std::size_t>(p);
  const double* xp = this->Points + 3 * static_cast<std::size_t>(p);
  fan.Clear();
  double h = 0.0;
  for (std::int64_t i = 0; i < count; ++i)
  {
    const Index q = ids[i];
    if ((i < 64 && (skip & (std::uint64_t(1) << i))) || this->IsExcluded(q) ||
      !this->IsSimilar(np, q) || this->IsAcrossSheetOf(p, q))
    {
      continue;
    }
    double d[3];
    Sub(this->Points + 3 * static_cast<std::size_t>(q), xp, d);
    const double dist = std::sqrt(Dot(d, d));
    fan.Add(q, dist);
    h = std::max(h, dist);
  }
  return h;
}

//------------------------------------------------------------------------------
// Steps 3 and 4 for one point whose similar neighbours are in the fan: writes the ring to
// ring[] and its closed wedges to *closed, returns the ring size (0: no fan).
int LocalTriangulation::TriangulateFan(
  Index p, DelaunayFan& fan, double h, Index* ring, std::uint64_t* closed)
{
  *closed = 0;
  if (!(h > 0.0) || fan.GetNumberOfNeighbors() < 2)
  {
    return 0;
  }
  const double* np = this->FanNormal(p);
  const double* xp = this->Points + 3 * static_cast<std::size_t>(p);
  const double tol = this->Options.DegeneracyTolerance;
  fan.Project(this->Points, xp, np, h, tol);
  fan.SeparateCoincident(this->Points, h, tol, this->HashIds);
  if (fan.SortCounterClockwise() < 2)
  {
    return 0;
  }
  fan.LinkRing(MaxWedgeAngle);
  fan.FlipToDelaunay(p);
  return fan.WriteRing(ring, closed);
}

//------------------------------------------------------------------------------
// Steps 2, 3 and 4 for one point; the ring replaces p's neighbour ids.
void LocalTriangulation::BuildFan(Index p, DelaunayFan& fan)
{
  this->RingSize[p] = 0;
  this->ClosedWedges[p] = 0;
  this->LengthScales[p] = 0.0;
  this->WholeRow[p] = 0;
  if (!this->HasPlane[p])
  {
    return;
  }
  Index* row = this->Nbrs.Ids.data() + this->Nbrs.Offsets[p];
  const std::int64_t count = this->Nbrs.Offsets[p + 1] - this->Nbrs.Offsets[p];
  const std::uint64_t skip = this->Options.SheetSeparation ? this->OtherSheet[p] : 0;
  const double h = this->GatherSimilarNeighbors(p, row, count, skip, fan);
  this->LengthScales[p] = h;
  this->WholeRow[p] = static_cast<std::int64_t>(fan.GetNumberOfNeighbors()) == count;
  this->RingSize[p] =
    static_cast<std::uint8_t>(this->TriangulateFan(p, fan, h, row, &this->ClosedWedges[p]));
}

//------------------------------------------------------------------------------
// Step 4b: the points with a plane whose fan has an open wedge (or no fan) although
// every neighbour passed the filters: one-sided sampling, not a crease or a sheet, whose
// filtered side must stay open.
Index LocalTriangulation::CollectOpenFans()
{
  this->OpenFans.clear();
  if (!this->Search)
  {
    return 0;
  }
  for (Index p = 0; p < this->N; ++p)
  {
    if (this->HasPlane[p] && this->WholeRow[p] &&
      OpenWedges(this->RingSize[p], this->ClosedWedges[p]) > 0)
    {
      this->OpenFans.push_back(p);
    }
  }
  return static_cast<Index>(this->OpenFans.size());
}

void LocalTriangulation::WidenOpenFans(Index begin, Index end)
{
  DelaunayFan fan;
  fan.Reserve(MaxNeighbors);
  for (Index i = begin; i < end; ++i)
  {
    this->WidenFan(this->OpenFans[i], fan);
  }
}

//------------------------------------------------------------------------------
// Step 4b for one point: p's fan rebuilt from its row's points plus the sector
// completion of the 64 nearest candidates; kept when it has fewer open wedges and its
// ring fits in p's row. Writes only p's slots.
void LocalTriangulation::WidenFan(Index p, DelaunayFan& fan)
{
  const int keep = static_cast<int>(this->Nbrs.Offsets[p + 1] - this->Nbrs.Offsets[p]);
  std::array<Index, MaxNeighbors> candidates, chosen, ring;
  const int found = std::min(MaxNeighbors, this->Search(p, MaxNeighbors, candidates.data()));
  if (found <= keep)
  {
    return;
  }
  const double* np = this->Normals.data() + 3 * static_cast<std::size_t>(p);
  const double* xp = this->Points + 3 * static_cast<std::size_t>(p);
  std::uint64_t eligible = 0;
  for (int i = 0; i < found; ++i)
  {
    const bool similar =
      this->IsSimilar(np, candidates[i]) && !this->IsAcrossSheetOf(p, candidates[i]);
    eligible |= similar ? std::uint64_t(1) << i : 0;
  }
  const double* fanNormal = this->FanNormal(p);
  if (this->Options.SheetSeparation)
  {
    double n[3] = { fanNormal[0], fanNormal[1], fanNormal[2] }; // p's normal stays
    double cut;
    eligible &= ~solt::SeparateSheets(
      this->Points, xp, n, candidates.data(), found, 1.0, eligible, &cut);
  }
  const std::uint64_t pick = CompleteSectors(this->Points, xp, fanNormal, candidates.data(), found,
    keep, eligible, WideningReach * this->LengthScales[p]);
  if (keep >= 64 || !(pick >> keep))
  {
    return; // no sector gained a point
  }
  int count = 0;
  for (int i = 0; i < found; ++i)
  {
    if (pick & (std::uint64_t(1) << i))
    {
      chosen[count++] = candidates[i];
    }
  }
  const double h = this->GatherSimilarNeighbors(p, chosen.data(), count, 0, fan);
  std::uint64_t closed = 0;
  const int m = this->TriangulateFan(p, fan, h, ring.data(), &closed);
  if (m > keep ||
    OpenWedges(m, closed) >= OpenWedges(this->RingSize[p], this->ClosedWedges[p]))
  {
    return;
  }
  std::copy(ring.begin(), ring.begin() + m, this->Nbrs.Ids.data() + this->Nbrs.Offsets[p]);
  this->RingSize[p] = static_cast<std::uint8_t>(m);
  this->ClosedWedges[p] = closed;
}

//------------------------------------------------------------------------------
// Triangle guard, first pass: the guard length g(p), the median distance from p to its
// ring (at least h(p) / 2). Not h(p) alone: a stray point in p's neighbourhood is also its farthest kept
// neighbour, so it inflates h(p) of the very surface points it would be joined to,
// while it is one ring vertex of several and leaves the median alone.
void LocalTriangulation::ComputeGuardLengths(Index begin, Index end)
{
  if (!(this->Options.TriangleGuard > 0.0))
  {
    return;
  }
  double dist[MaxNeighbors];
  for (Index p = begin; p < end; ++p)
  {
    const int m = this->RingSize[p];
    const Index* ring = this->GetRing(p);
    for (int j = 0; j < m; ++j)
    {
      double d[3];
      Sub(this->Points + 3 * static_cast<std::size_t>(ring[j]),
        this->Points + 3 * static_cast<std::size_t>(p), d);
      dist[j] = std::sqrt(Dot(d, d));
    }
    // Half of h as a floor: where the sampling is clumpy, a point with close neighbours
    // has a short ring median although its fan's gaps are real.
    this->GuardLengths[p] =
      m > 0 ? std::max(SmallMedian(dist, m), 0.5 * this->LengthScales[p]) : 0.0;
  }
}

//------------------------------------------------------------------------------
// Triangle guard, second pass, after every g is known: a fan triangle whose longest
// edge exceeds TriangleGuard x the smallest positive g of its vertices spans empty
// space (a stray point joined to far neighbours); its wedge is opened, so it is neither
// proposed nor used by the orientation.
void LocalTriangulation::GuardFans(Index begin, Index end)
{
  const double guard = this->Options.TriangleGuard;
  if (!(guard > 0.0))
  {
    return;
  }
  std::int64_t rejected = 0;
  for (Index p = begin; p < end; ++p)
  {
    const int m = this->RingSize[p];
    const Index* ring = this->GetRing(p);
    for (int j = 0; j < m; ++j)
    {
      const std::uint64_t bit = std::uint64_t(1) << j;
      if (!(this->ClosedWedges[p] & bit))
      {
        continue;
      }
      const Index t[3] = { p, ring[j], ring[(j + 1) % m] };
      double hMin = std::numeric_limits<double>::infinity();
      double longest = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        const double h = this->GuardLengths[t[c]];
        hMin = h > 0.0 ? std::min(hMin, h) : hMin;
        double d[3];
        Sub(this->Points + 3 * static_cast<std::size_t>(t[c]),
          this->Points + 3 * static_cast<std::size_t>(t[(c + 1) % 3]), d);
        longest = std::max(longest, Dot(d, d));
      }
      if (std::isfinite(hMin) && longest > guard * guard * hMin * hMin)
      {
        this->ClosedWedges[p] &= ~bit;
        ++rejected;
      }
    }
  }
  this->RejectedTriangles.fetch_add(rejected, std::memory_order_relaxed);
}

//------------------------------------------------------------------------------
// Step 5: merge. Proposals are bucketed by their smallest vertex id.
namespace
{
// The second and third vertex of a proposal, in the proposing fan's winding.
inline std::uint64_t ProposalX(std::uint64_t p)
{
  return p >> 33;
}
inline std::uint64_t ProposalY(std::uint64_t p)
{
  return (p >> 2) & ((std::uint64_t(1) << 31) - 1);
}
// The same triangle (the same vertex pair, in either winding).
inline bool SameTriangle(std::uint64_t p, std::uint64_t q)
{
  const std::uint64_t px = ProposalX(p), py = ProposalY(p), qx = ProposalX(q), qy = ProposalY(q);
  return (px == qx && py == qy) || (px == qy && py == qx);
}

// A bucket's order: by (B, C, proposer) with B < C the sorted pair, as the proposers' ids
// order; the whole proposal breaks the remaining ties (one fan proposing a triangle
// twice). Key: B (31 bits), C (31 bits), the role (2 bits); a run of equal Key >> 2 is
// one triangle.
inline std::uint64_t BucketKey(std::uint64_t p)
{
  const std::uint64_t x = ProposalX(p), y = ProposalY(p);
  return (std::min(x, y) << 33) | (std::max(x, y) << 2) | (p & 3);
}

struct KeyedProposal
{
  std::uint64_t Key, Value;
  bool operator<(const KeyedProposal& o) const
  {
    return this->Key < o.Key || (this->Key == o.Key && this->Value < o.Value);
  }
};

// Buckets hold about 6 proposals; up to this many are sorted on the stack.
constexpr std::int64_t SmallBucket = 64;

// Insertion sort for the usual few proposals, std::sort beyond (the order is total:
// equal elements are identical, so any sort gives the same bucket).
void SortKeyed(KeyedProposal* a, std::int64_t count)
{
  if (count > 24)
  {
    std::sort(a, a + count);
    return;
  }
  for (std::int64_t i = 1; i < count; ++i)
  {
    const KeyedProposal v = a[i];
    std::int64_t j = i;
    for (; j > 0 && v < a[j - 1]; --j)
    {
      a[j] = a[j - 1];
    }
    a[j] = v;
  }
}
}

void LocalTriangulation::CountProposals(Index begin, Index end)
{
  for (Index p = begin; p < end; ++p)
  {
    const int m = this->RingSize[p];
    const Index* ring = this->GetRing(p);
    const std::uint64_t closed = this->ClosedWedges[p];
    for (int j = 0; j < m; ++j)
    {
      if (closed & (std::uint64_t(1) << j))
      {
        const Index a = std::min(p, std::min(ring[j], ring[(j + 1) % m]));
        this->Counters[a].fetch_add(1, std::memory_order_relaxed);
      }
    }
  }
}

void LocalTriangulation::PrepareProposalBuckets()
{
  this->BucketOffsets.assign(static_cast<std::size_t>(this->N) + 1, 0);
  for (Index p = 0; p < this->N; ++p)
  {
    this->BucketOffsets[p + 1] =
      this->BucketOffsets[p] + this->Counters[p].load(std::memory_order_relaxed);
    this->Counters[p].store(0, std::memory_order_relaxed);
  }
  this->NumberOfProposals = this->BucketOffsets[this->N];
  this->Proposals.resize(static_cast<std::size_t>(this->NumberOfProposals));
}

void LocalTriangulation::FillProposals(Index begin, Index end)
{
  for (Index p = begin; p < end; ++p)
  {
    const int m = this->RingSize[p];
    const Index* ring = this->GetRing(p);
    const std::uint64_t closed = this->ClosedWedges[p];
    for (int j = 0; j < m; ++j)
    {
      if (!(closed & (std::uint64_t(1) << j)))
      {
        continue;
      }
      // Fan triangle (p, q1, q2) is counter-clockwise about n_p. Rotate it so that its
      // smallest id comes first; the rotation keeps the winding. The proposer's role: p is
      // t[0], or the smaller or the larger of t[1], t[2].
      std::array<Index, 3> t = { p, ring[j], ring[(j + 1) % m] };
      const int k = (t[0] < t[1]) ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
      std::rotate(t.begin(), t.begin() + k, t.end());
      const std::uint64_t role = p == t[0] ? 0 : (p == std::min(t[1], t[2]) ? 1 : 2);
      const Proposal prop = (static_cast<std::uint64_t>(t[1]) << 33) |
        (static_cast<std::uint64_t>(t[2]) << 2) | role;
      const std::int64_t slot =
        this->BucketOffsets[t[0]] + this->Counters[t[0]].fetch_add(1, std::memory_order_relaxed);
      this->Proposals[slot] = prop;
    }
  }
}

void LocalTriangulation::SortProposalBuckets(Index begin, Index end)
{
  const int minMult = this->Options.MinimumMultiplicity;
  std::vector<KeyedProposal> large;
  for (Index a = begin; a < end; ++a)
  {
    Proposal* first = this->Proposals.data() + this->BucketOffsets[a];
    const std::int64_t count = this->BucketOffsets[a + 1] - this->BucketOffsets[a];
    std::array<KeyedProposal, SmallBucket> small;
    KeyedProposal* keyed = small.data();
    if (count > SmallBucket)
    {
      large.resize(static_cast<std::size_t>(count));
      keyed = large.data();
    }
    for (std::int64_t i = 0; i < count; ++i)
    {
      keyed[i] = { BucketKey(first[i]), first[i] };
    }
    SortKeyed(keyed, count);
    std::int32_t unique = 0;
    for (std::int64_t i = 0; i < count;)
    {
      std::int64_t run = i + 1;
      while (run < count && (keyed[run].Key >> 2) == (keyed[i].Key >> 2))
      {
        ++run;
      }
      unique += (run - i) >= minMult;
      i = run;
    }
    for (std::int64_t i = 0; i < count; ++i)
    {
      first[i] = keyed[i].Value;
    }
    this->Counters[a].store(unique, std::memory_order_relaxed);
  }
}

void LocalTriangulation::PrepareTriangles()
{
  this->PrepareTriangleOffsets();
  this->AdvanceEmission(this->N);
}

void LocalTriangulation::PrepareTriangleOffsets()
{
  this->TriangleOffsets.assign(static_cast<std::size_t>(this->N) + 1, 0);
  for (Index p = 0; p < this->N; ++p)
  {
    this->TriangleOffsets[p + 1] =
      this->TriangleOffsets[p] + this->Counters[p].load(std::memory_order_relaxed);
  }
  // Reserved, not yet written: the pages are taken as AdvanceEmission sizes the triangles.
  const std::int64_t t = this->TriangleOffsets[this->N];
  this->Triangles.clear();
  this->Multiplicity.clear();
  this->Triangles.reserve(3 * static_cast<std::size_t>(t));
  this->Multiplicity.reserve(static_cast<std::size_t>(t));
  this->EmittedBuckets = 0;
}

void LocalTriangulation::AdvanceEmission(Index end)
{
  // The buckets below the previous end are emitted: their proposals' pages go back.
  if (this->EmittedBuckets > 0 && !this->Proposals.empty())
  {
    ReleasePages(this->Proposals.data(),
      static_cast<std::size_t>(this->BucketOffsets[this->EmittedBuckets]) * sizeof(Proposal));
  }
  const auto t = static_cast<std::size_t>(this->TriangleOffsets[end]);
  this->Triangles.resize(3 * t);
  this->Multiplicity.resize(t);
  this->EmittedBuckets = end;
}

void LocalTriangulation::EmitTriangles(Index begin, Index end)
{
  const int minMult = this->Options.MinimumMultiplicity;
  for (Index a = begin; a < end; ++a)
  {
    const Proposal* first = this->Proposals.data() + this->BucketOffsets[a];
    const Proposal* last = this->Proposals.data() + this->BucketOffsets[a + 1];
    std::int64_t out = this->TriangleOffsets[a];
    for (const Proposal* it = first; it != last;)
    {
      const Proposal* run = it;
      while (run != last && SameTriangle(*run, *it))
      {
        ++run;
      }
      const std::int64_t mult = run - it;
      if (mult >= minMult)
      {
        Index* tri = this->Triangles.data() + 3 * out;
        tri[0] = a;
        tri[1] = static_cast<Index>(ProposalX(*it));
        tri[2] = static_cast<Index>(ProposalY(*it));
        this->Multiplicity[out] = static_cast<std::uint8_t>(std::min<std::int64_t>(mult, 255));
        ++out;
      }
      it = run;
    }
  }
}

//------------------------------------------------------------------------------
void LocalTriangulation::ReleaseFanBuffers()
{
  LargeVector<double>().swap(this->GuardLengths);
  LargeVector<std::uint8_t>().swap(this->WholeRow);
  LargeVector<std::uint64_t>().swap(this->OtherSheet);
  LargeVector<double>().swap(this->SheetCuts);
  LargeVector<double>().swap(this->SheetNormals);
  LargeVector<float>().swap(this->Spreads);
}

//------------------------------------------------------------------------------
void LocalTriangulation::CompactNeighborRows()
{
  this->Nbrs.CompactRows(this->RingSize.data());
}

//------------------------------------------------------------------------------
void LocalTriangulation::ReleaseProposals()
{
  LargeVector<Proposal>().swap(this->Proposals);
  LargeVector<std::int64_t>().swap(this->BucketOffsets);
  LargeVector<std::int64_t>().swap(this->TriangleOffsets);
  this->Counters.reset(); // the merge's last reader
}

//------------------------------------------------------------------------------
// Step 6: consistent normal orientation per connected component of the fan graph.
void LocalTriangulation::OrientNormals(Index* components)
{
  FanRings fans;
  fans.NumberOfPoints = this->N;
  fans.Points = this->Points;
  fans.Rings = &this->Nbrs;
  fans.RingSize = this->RingSize.data();
  fans.ClosedWedges = this->ClosedWedges.data();
  fans.HasPlane = this->HasPlane.data();
  fans.LengthScales = this->LengthScales.data();
  OrientNormalsPerComponent(fans, this->Normals.data(), components);
}

//------------------------------------------------------------------------------
void LocalTriangulation::OrientTriangles(std::int64_t begin, std::int64_t end)
{
  WindTrianglesLikeNormals(
    this->Points, this->Normals.data(), this->Triangles.data(), begin, end);
}

//------------------------------------------------------------------------------
void LocalTriangulation::Run(bool orientNormals)
{
  this->ComputeTangentPlanes(0, this->N);
  this->RefitTangentPlanes(0, this->N);
  this->SeparateSheets(0, this->N);
  this->BuildFans(0, this->N);
  this->WidenOpenFans(0, this->CollectOpenFans());
  this->ComputeGuardLengths(0, this->N);
  this->GuardFans(0, this->N);
  this->ApplySheetNormals(0, this->N);
  this->ReleaseFanBuffers();
  this->CountProposals(0, this->N);
  this->PrepareProposalBuckets();
  this->FillProposals(0, this->N);
  this->SortProposalBuckets(0, this->N);
  this->PrepareTriangles();
  this->EmitTriangles(0, this->N);
  this->ReleaseProposals();
  if (orientNormals)
  {
    this->OrientNormals();
    this->OrientTriangles(0, this->GetNumberOfTriangles());
  }
}
} // namespace solt
