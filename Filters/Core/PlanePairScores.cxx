// SPDX-License-Identifier: BSD-3-Clause
#include "PlanePairScores.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace solt
{
namespace
{
constexpr double RadToDeg = 57.29577951308232;
constexpr int Hypothesis = 8;       // planes through p and two of its 8 nearest
constexpr double InlierBand = 0.15; // inlier distance, mean spacings
constexpr double Extremal = 0.5;    // allowed lead beyond p along the outer bisector, spacings
constexpr int MinCluster = 3;

struct Crease
{
  double Deviation = 0.0;
  Eigen::Vector3d Line = Eigen::Vector3d::Zero();
  double Ahead = 0.0;
};

Eigen::Vector3d At(const double* points, PlanePairScores::Index i)
{
  const double* x = points + 3 * static_cast<std::size_t>(i);
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

/// Least-squares plane of the points: centroid into c, unit normal into n. False when
/// degenerate.
template <typename Get>
bool FitPlane(int count, Get&& get, Eigen::Vector3d& c, Eigen::Vector3d& n)
{
  if (count < 3)
  {
    return false;
  }
  c.setZero();
  for (int i = 0; i < count; ++i)
  {
    c += get(i);
  }
  c /= count;
  // The scatter matrix s += d d^T, element by element in scalars (each element the same
  // products and sums in the same order as the matrix expression: the same values; the
  // expression went through the stack with stalled store forwarding).
  double sxx = 0.0, sxy = 0.0, sxz = 0.0, syy = 0.0, syz = 0.0, szz = 0.0;
  for (int i = 0; i < count; ++i)
  {
    const Eigen::Vector3d& q = get(i);
    const double dx = q[0] - c[0], dy = q[1] - c[1], dz = q[2] - c[2];
    sxx += dx * dx;
    sxy += dx * dy;
    sxz += dx * dz;
    syy += dy * dy;
    syz += dy * dz;
    szz += dz * dz;
  }
  Eigen::Matrix3d s;
  s << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(s);
  if (eig.info() != Eigen::Success)
  {
    return false;
  }
  n = eig.eigenvectors().col(0);
  return n.allFinite() && n.squaredNorm() > 0.5;
}

/// The number of set bits of x (SWAR: no library call without a popcount instruction).
inline int BitCount(std::uint32_t x)
{
  x = x - ((x >> 1) & 0x55555555u);
  x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
  return static_cast<int>((((x + (x >> 4)) & 0x0F0F0F0Fu) * 0x01010101u) >> 24);
}

/// Clusters of p (index 0) and its neighbours by normal (within 20 degrees, either
/// sign): p's own, then greedily the best-agreeing point of the rest and its agreeing
/// points, while such a seed agrees with at least MinCluster of the rest. cluster[a] = the
/// cluster of a, -1 if none; returns the number of clusters.
int ClusterByNormal(int count, const Eigen::Vector3d* nrm, int* cluster)
{
  constexpr int M = PlanePairScores::K + 1;
  static_assert(M <= 32, "one agreement row per 32-bit mask");
  const double cosCluster = std::cos(20.0 / RadToDeg);
  // agree[a] bit b: a and b agree (the table as bit rows: a seed's count of agreeing
  // unclustered points is one popcount).
  std::uint32_t agree[M] = {};
  for (int a = 0; a < count; ++a)
  {
    for (int b = a; b < count; ++b) // symmetric: a.b and b.a are the same products and sums
    {
      const std::uint32_t bit = std::abs(nrm[a].dot(nrm[b])) > cosCluster ? 1u : 0u;
      agree[a] |= bit << b;
      agree[b] |= bit << a;
    }
  }
  std::fill(cluster, cluster + count, -1);
  std::uint32_t free = (count < 32 ? (1u << count) : 0u) - 1u;
  auto assign = [&](std::uint32_t members, int c) {
    for (std::uint32_t m = members; m; m &= m - 1)
    {
      cluster[__builtin_ctz(m)] = c;
    }
    free &= ~members;
  };
  assign(agree[0] & free, 0);
  int numClusters = 1;
  for (;;)
  {
    // The first unclustered point (by index) agreeing with most of the unclustered ones.
    int seed = -1, seedCount = 0;
    for (std::uint32_t m = free; m; m &= m - 1)
    {
      const int a = __builtin_ctz(m);
      const int c = BitCount(agree[a] & free);
      if (c > seedCount)
      {
        seed = a;
        seedCount = c;
      }
    }
    if (seed < 0 || seedCount < MinCluster)
    {
      break;
    }
    assign(agree[seed] & free, numClusters);
    ++numClusters;
  }
  return numClusters;
}

/// The line L where two planes (centre c, unit normal n) meet: its unit direction u and
/// the unit directions da, db from L to each centre, across L. False when the planes are
/// within 10 degrees of parallel or a centre lies on L.
bool PlanesCrease(const Eigen::Vector3d& ca, const Eigen::Vector3d& na, const Eigen::Vector3d& cb,
  const Eigen::Vector3d& nb, Eigen::Vector3d& u, Eigen::Vector3d& da, Eigen::Vector3d& db)
{
  const double sinParallel = std::sin(10.0 / RadToDeg);
  u = na.cross(nb);
  const double lu = u.norm();
  if (!(lu > sinParallel))
  {
    return false;
  }
  u /= lu;
  // The point of L nearest to p (the origin of these coordinates).
  Eigen::Matrix3d A;
  A.row(0) = na.transpose();
  A.row(1) = nb.transpose();
  A.row(2) = u.transpose();
  const Eigen::Vector3d rhs(na.dot(ca), nb.dot(cb), 0.0);
  const Eigen::Vector3d x0 = A.colPivHouseholderQr().solve(rhs);
  auto across = [&](const Eigen::Vector3d& v) {
    Eigen::Vector3d d = v - x0;
    d -= d.dot(u) * u;
    const double l = d.norm();
    return l > 0.0 ? Eigen::Vector3d(d / l) : Eigen::Vector3d(Eigen::Vector3d::Zero());
  };
  da = across(ca);
  db = across(cb);
  return da.squaredNorm() != 0.0 && db.squaredNorm() != 0.0;
}

/// Whether ClusterByNormal can make a second cluster: its first step gives p's cluster (index 0)
/// every point agreeing with p, and a further cluster needs a seed among the rest agreeing with at
/// least MinCluster of the rest (itself included). Most points of smooth parts have no such seed,
/// and then no crease: the same answer as the clustering without its 21 x 21 agreement table.
bool MaySplit(int count, const Eigen::Vector3d* nrm)
{
  const double cosCluster = std::cos(20.0 / RadToDeg);
  int rest[PlanePairScores::K + 1];
  int numRest = 0;
  for (int a = 1; a < count; ++a)
  {
    rest[numRest] = a;
    numRest += !(std::abs(nrm[0].dot(nrm[a])) > cosCluster);
  }
  for (int u = 0; u < numRest && numRest >= MinCluster; ++u)
  {
    int agreeing = 0;
    for (int v = 0; v < numRest; ++v)
    {
      agreeing += std::abs(nrm[rest[u]].dot(nrm[rest[v]])) > cosCluster;
    }
    if (agreeing >= MinCluster)
    {
      return true;
    }
  }
  return false;
}

/// The crease p lies on, from p (x[0] = 0) and its neighbours x[1..count) (relative
/// positions) with their one-sided normals: the largest deviation (degrees, 0 if none)
/// of a pair of neighbour planes whose crease p is extremal to, that crease's line, and
/// how far ahead of p the two clusters reach (data units, at most lead).
Crease FindCrease(int count, const Eigen::Vector3d* x, const Eigen::Vector3d* nrm, double lead)
{
  constexpr int M = PlanePairScores::K + 1;
  int cluster[M];
  const int numClusters = ClusterByNormal(count, nrm, cluster);
  if (numClusters < 2)
  {
    return Crease(); // no pair of planes
  }
  // Planes of the clusters with at least MinCluster points.
  Eigen::Vector3d centre[M], normal[M];
  bool valid[M];
  for (int c = 0; c < numClusters; ++c)
  {
    int members[M];
    int nm = 0;
    for (int a = 0; a < count; ++a)
    {
      if (cluster[a] == c)
      {
        members[nm++] = a;
      }
    }
    valid[c] = nm >= MinCluster &&
      FitPlane(
        nm, [&](int j) -> const Eigen::Vector3d& { return x[members[j]]; }, centre[c], normal[c]);
  }
  double bestDeviation = 0.0, bestAhead = 0.0;
  Eigen::Vector3d bestLine = Eigen::Vector3d::Zero();
  for (int ca = 0; ca < numClusters; ++ca)
  {
    for (int cb = ca + 1; cb < numClusters && valid[ca]; ++cb)
    {
      Eigen::Vector3d u, da, db;
      if (!valid[cb] || !PlanesCrease(centre[ca], normal[ca], centre[cb], normal[cb], u, da, db))
      {
        continue;
      }
      const double deviation =
        180.0 - std::acos(std::max(-1.0, std::min(1.0, da.dot(db)))) * RadToDeg;
      if (deviation <= bestDeviation)
      {
        continue;
      }
      Eigen::Vector3d m = -(da + db);
      const double lm = m.norm();
      if (!(lm > 1e-9))
      {
        continue;
      }
      m /= lm;
      double ahead = 0.0;
      for (int a = 1; a < count && ahead <= lead; ++a)
      {
        if (cluster[a] == ca || cluster[a] == cb)
        {
          ahead = std::max(ahead, m.dot(x[a]));
        }
      }
      if (ahead <= lead)
      {
        bestDeviation = deviation;
        bestLine = u;
        bestAhead = ahead;
      }
    }
  }
  Crease out;
  if (bestDeviation > 0.0 && bestLine.allFinite())
  {
    out.Deviation = bestDeviation;
    out.Line = bestLine;
    out.Ahead = bestAhead;
  }
  return out;
}
/// The one-sided normal's hypotheses of a point: the planes through p and two of its
/// Hypothesis nearest neighbours q (relative positions), pairs at less than 17 degrees
/// skipped, in pair order, each scored by sum(max(0, 1 - (d / band)^2)) over the
/// neighbours' distances d. The scores are accumulated for all hypotheses at once, one
/// neighbour after the other (independent lanes the compiler vectorises).
struct Hypotheses
{
  static constexpr int Max = Hypothesis * (Hypothesis - 1) / 2;
  int Count = 0;
  double X[Max], Y[Max], Z[Max], Score[Max];

  Hypotheses(const Eigen::Vector3d* q, int count, double band)
  {
    if (!(band > 0.0))
    {
      return;
    }
    const int m = std::min(Hypothesis, count);
    double norms[Hypothesis];
    for (int a = 0; a < m; ++a)
    {
      norms[a] = q[a].norm();
    }
    // The pairs (a, b), a < b, in order, as lanes: their unit cross products and whether
    // they are kept, then the kept ones in order.
    Pairs pairs;
    for (int a = 0; a < m; ++a)
    {
      for (int b = a + 1; b < m; ++b)
      {
        const int l = pairs.Count++;
        pairs.A[0][l] = q[a][0];
        pairs.A[1][l] = q[a][1];
        pairs.A[2][l] = q[a][2];
        pairs.B[0][l] = q[b][0];
        pairs.B[1][l] = q[b][1];
        pairs.B[2][l] = q[b][2];
        pairs.Least[l] = 0.3 * norms[a] * norms[b];
      }
    }
    UnitCrossProducts(pairs);
    for (int l = 0; l < pairs.Count; ++l)
    {
      this->X[this->Count] = pairs.H[0][l];
      this->Y[this->Count] = pairs.H[1][l];
      this->Z[this->Count] = pairs.H[2][l];
      this->Score[this->Count] = 0.0;
      this->Count += pairs.Keep[l] ? 1 : 0;
    }
    double qs[3 * PlanePairScores::K];
    const double inv = 1.0 / band;
    for (int k = 0; k < count; ++k)
    {
      qs[3 * k] = q[k][0] * inv;
      qs[3 * k + 1] = q[k][1] * inv;
      qs[3 * k + 2] = q[k][2] * inv;
    }
    ScoreHypotheses(this->Count, this->X, this->Y, this->Z, count, qs, this->Score);
  }

  /// Pairs of neighbours a, b as lanes; Least: 0.3 |a| |b|.
  struct Pairs
  {
    int Count = 0;
    double A[3][Max], B[3][Max], Least[Max], H[3][Max];
    std::int64_t Keep[Max]; // 64-bit lanes like the doubles'
  };

  /// H = a x b / |a x b| for each pair, Keep = |a x b| > Least (a pair at less than 17
  /// degrees, or degenerate, is not kept), in the operations of Eigen's cross(), norm()
  /// and /= (the same values). Built for AVX2 too where the processor has it, without
  /// FMA: the same values.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
  __attribute__((target_clones("avx2", "default")))
#endif
  static void
  UnitCrossProducts(Pairs& p)
  {
    double len[Max];
    for (int l = 0; l < p.Count; ++l)
    {
      const double x = p.A[1][l] * p.B[2][l] - p.A[2][l] * p.B[1][l];
      const double y = p.A[2][l] * p.B[0][l] - p.A[0][l] * p.B[2][l];
      const double z = p.A[0][l] * p.B[1][l] - p.A[1][l] * p.B[0][l];
      p.H[0][l] = x;
      p.H[1][l] = y;
      p.H[2][l] = z;
      len[l] = x * x + y * y + z * z;
    }
    for (int l = 0; l < p.Count; ++l)
    {
      len[l] = std::sqrt(len[l]); // its own loop: sqrt keeps errno, the others vectorise
    }
    for (int l = 0; l < p.Count; ++l)
    {
      p.Keep[l] = len[l] > p.Least[l] ? 1 : 0;
      p.H[0][l] /= len[l];
      p.H[1][l] /= len[l];
      p.H[2][l] /= len[l];
    }
  }

  /// Score[h] += max(0, 1 - (h . q)^2) for each scaled neighbour q, in neighbour order.
  /// Built for AVX2 too where the processor has it (4 hypotheses per instruction instead
  /// of 2): without FMA, so the same operations in the same order, the same values.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
  __attribute__((target_clones("avx2", "default")))
#endif
  static void
  ScoreHypotheses(int nh,
    const double* hx,
    const double* hy,
    const double* hz,
    int count,
    const double* qs,
    double* score)
  {
    for (int k = 0; k < count; ++k)
    {
      const double qx = qs[3 * k], qy = qs[3 * k + 1], qz = qs[3 * k + 2];
      for (int h = 0; h < nh; ++h)
      {
        const double r = hx[h] * qx + hy[h] * qy + hz[h] * qz;
        score[h] += std::max(0.0, 1.0 - r * r);
      }
    }
  }
};
} // namespace

//------------------------------------------------------------------------------
PlanePairScores::PlanePairScores(const double* points, Index n)
  : Points(points)
  , N(n)
  , Neighbours(static_cast<std::size_t>(n) * K, -1)
  , NearestDistance(n, 0.0f)
  , Normals(3 * static_cast<std::size_t>(n), 0.0)
{
  this->BuildGrid();
}

//------------------------------------------------------------------------------
PlanePairScores::~PlanePairScores() = default;

//------------------------------------------------------------------------------
void PlanePairScores::ComputeNormals(Index begin, Index end)
{
  const double band = InlierBand * this->Spacing;
  Eigen::Vector3d q[K];
  for (Index i = begin; i < end; ++i)
  {
    const Index* ids = &this->Neighbours[static_cast<std::size_t>(i) * K];
    const Eigen::Vector3d p = At(this->Points, i);
    int count = 0;
    while (count < K && ids[count] >= 0)
    {
      q[count] = At(this->Points, ids[count]) - p;
      ++count;
    }
    const Hypotheses hyp(q, count, band);
    // The first best hypothesis, and its inliers (without branches: both are unpredictable).
    double bestScore = -1.0;
    int bestH = 0;
    for (int h = 0; h < hyp.Count; ++h)
    {
      const bool better = hyp.Score[h] > bestScore;
      bestScore = better ? hyp.Score[h] : bestScore;
      bestH = better ? h : bestH;
    }
    Eigen::Vector3d c, n;
    bool ok = false;
    if (bestScore >= 0.0)
    {
      const Eigen::Vector3d best(hyp.X[bestH], hyp.Y[bestH], hyp.Z[bestH]);
      int inliers[K + 1];
      int ni = 0;
      for (int k = 0; k < count; ++k)
      {
        inliers[ni] = k;
        ni += std::abs(best.dot(q[k])) < band ? 1 : 0;
      }
      // p itself (q = 0) is an inlier too.
      const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
      ok = FitPlane(ni + 1,
        [&](int j) -> const Eigen::Vector3d& { return j < ni ? q[inliers[j]] : zero; }, c, n);
      if (!ok)
      {
        n = best;
        ok = true;
      }
    }
    else
    {
      ok = FitPlane(count, [&](int j) -> const Eigen::Vector3d& { return q[j]; }, c, n);
    }
    double* out = &this->Normals[3 * static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k)
    {
      out[k] = ok ? n[k] : 0.0;
    }
  }
}

//------------------------------------------------------------------------------
void PlanePairScores::ComputeScores(
  Index begin, Index end, float* scores, float* directions, float* leads) const
{
  const double lead = Extremal * this->Spacing;
  constexpr int M = K + 1;
  Index ids[M];
  Eigen::Vector3d x[M], nrm[M];
  for (Index i = begin; i < end; ++i)
  {
    scores[i] = 0.0f;
    leads[i] = 0.0f;
    float* dir = directions + 3 * static_cast<std::size_t>(i);
    dir[0] = dir[1] = dir[2] = 0.0f;
    ids[0] = i;
    int count = 1;
    const Index* nb = &this->Neighbours[static_cast<std::size_t>(i) * K];
    for (int k = 0; k < K && nb[k] >= 0; ++k)
    {
      ids[count++] = nb[k];
    }
    for (int a = 0; a < count; ++a)
    {
      const double* n = &this->Normals[3 * static_cast<std::size_t>(ids[a])];
      nrm[a] = Eigen::Vector3d(n[0], n[1], n[2]);
    }
    if (count < 2 * MinCluster || nrm[0].squaredNorm() == 0.0 || !MaySplit(count, nrm))
    {
      continue;
    }
    const Eigen::Vector3d p = At(this->Points, i);
    for (int a = 0; a < count; ++a)
    {
      x[a] = At(this->Points, ids[a]) - p;
    }
    const Crease full = FindCrease(count, x, nrm, lead);
    if (full.Deviation <= 0.0)
    {
      continue;
    }
    scores[i] = static_cast<float>(full.Deviation);
    leads[i] = static_cast<float>(full.Ahead / this->Spacing);
    for (int k = 0; k < 3; ++k)
    {
      dir[k] = static_cast<float>(full.Line[k]);
    }
  }
}
} // namespace solt
