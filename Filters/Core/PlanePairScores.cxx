// SPDX-License-Identifier: BSD-3-Clause
#include "PlanePairScores.h"

#include "GridShells.h"
#include "NearestSet.h"

#include <Eigen/Dense>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <limits>

namespace solt
{
namespace
{
constexpr double RadToDeg = 57.29577951308232;
constexpr int Hypothesis = 8;       // planes through p and two of its 8 nearest
constexpr double InlierBand = 0.15; // inlier distance, mean spacings
constexpr double Extremal = 0.5;    // allowed lead beyond p along the outer bisector, spacings
constexpr int MinCluster = 3;
constexpr int MaxRanked = 64; // neighbour candidates selected by rank, at most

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

/// Squared distances dd[j] from x to the candidates (px, py, pz)[j], in the operations of a point
/// grid's query (the same values), and a squared radius holding more than K of them (x itself is
/// one): a guess from the previous query's K-th squared distance `previous` (negative: none),
/// infinity if no guess holds enough. Built for AVX2 too where the processor has it, without FMA:
/// the same values.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
double CandidateDistances(int m, const double* px, const double* py, const double* pz,
  const double* x, double previous, double* dd)
{
  const double qx = x[0], qy = x[1], qz = x[2];
  for (int j = 0; j < m; ++j)
  {
    const double dx = px[j] - qx, dy = py[j] - qy, dz = pz[j] - qz;
    dd[j] = dx * dx + dy * dy + dz * dz;
  }
  for (const double grow : { 1.1, 1.3, 1.69 })
  {
    const double guess = previous * grow;
    std::int64_t count = 0; // 64-bit lanes like the doubles'
    for (int j = 0; j < m; ++j)
    {
      count += dd[j] <= guess ? 1 : 0;
    }
    if (count > PlanePairScores::K)
    {
      return guess;
    }
  }
  return std::numeric_limits<double>::infinity();
}

/// Copies the candidates j with dd[j] <= limit and id[j] != self, in order, to outD and
/// outId (room for m + 4); returns how many. Exact copies: with AVX2 four lanes at a time
/// (a compare mask picks a permutation), else one by one.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SOLT_PLANE_PAIRS_AVX2_COMPACTION 1
__attribute__((target("avx2"))) int CompactInside(int m, const double* dd, const double* id,
  double limit, double self, double* outD, double* outId)
{
  // For each 4-bit mask, the 32-bit halves of the selected lanes, packed first.
  alignas(32) static const std::int32_t Pack[16][8] = { { 0, 1, 2, 3, 4, 5, 6, 7 },
    { 0, 1, 0, 1, 0, 1, 0, 1 }, { 2, 3, 2, 3, 2, 3, 2, 3 }, { 0, 1, 2, 3, 0, 1, 0, 1 },
    { 4, 5, 4, 5, 4, 5, 4, 5 }, { 0, 1, 4, 5, 0, 1, 0, 1 }, { 2, 3, 4, 5, 2, 3, 2, 3 },
    { 0, 1, 2, 3, 4, 5, 0, 1 }, { 6, 7, 6, 7, 6, 7, 6, 7 }, { 0, 1, 6, 7, 0, 1, 0, 1 },
    { 2, 3, 6, 7, 2, 3, 2, 3 }, { 0, 1, 2, 3, 6, 7, 0, 1 }, { 4, 5, 6, 7, 4, 5, 4, 5 },
    { 0, 1, 4, 5, 6, 7, 0, 1 }, { 2, 3, 4, 5, 6, 7, 2, 3 }, { 0, 1, 2, 3, 4, 5, 6, 7 } };
  const __m256d limits = _mm256_set1_pd(limit), selves = _mm256_set1_pd(self);
  int n = 0, j = 0;
  for (; j + 4 <= m; j += 4)
  {
    const __m256d d = _mm256_loadu_pd(dd + j), i = _mm256_loadu_pd(id + j);
    const int mask = _mm256_movemask_pd(
      _mm256_and_pd(_mm256_cmp_pd(d, limits, _CMP_LE_OQ), _mm256_cmp_pd(i, selves, _CMP_NEQ_OQ)));
    const __m256i perm = _mm256_load_si256(reinterpret_cast<const __m256i*>(Pack[mask]));
    _mm256_storeu_pd(outD + n,
      _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(d), perm)));
    _mm256_storeu_pd(outId + n,
      _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(i), perm)));
    n += (0x4332322132212110u >> (4 * mask)) & 15u; // the bits set in the 4-bit mask
  }
  for (; j < m; ++j)
  {
    outD[n] = dd[j];
    outId[n] = id[j];
    n += dd[j] <= limit && id[j] != self ? 1 : 0;
  }
  return n;
}
__attribute__((target("default")))
#endif
int CompactInside(int m, const double* dd, const double* id, double limit, double self,
  double* outD, double* outId)
{
  int n = 0;
  for (int j = 0; j < m; ++j)
  {
    outD[n] = dd[j];
    outId[n] = id[j];
    n += dd[j] <= limit && id[j] != self ? 1 : 0;
  }
  return n;
}

/// The k first of m candidates (distinct ids) in the order of (squared distance d, id),
/// in that order into ids and d2; returns min(m, k). Each candidate's slot is its rank,
/// the number of candidates before it (a total order: the same k in the same order as a
/// sort or NearestSet). m^2 distance comparisons without branches, the ids compared only
/// for a distance that ties with another: for the few candidates inside a query's radius.
/// Built for AVX2 too where the processor has it.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
__attribute__((target_clones("avx2", "default")))
#endif
int SelectNearest(int m, const double* d, const double* id, int k, PlanePairScores::Index* ids,
  double* d2)
{
  for (int j = 0; j < m; ++j)
  {
    const double dj = d[j], ij = id[j];
    std::int64_t rank = 0, equal = 0; // 64-bit lanes like the doubles'
    for (int t = 0; t < m; ++t)
    {
      rank += d[t] < dj ? 1 : 0;
      equal += d[t] == dj ? 1 : 0;
    }
    for (int t = 0; t < m && equal > 1; ++t) // ties (beyond j itself) go by id
    {
      rank += d[t] == dj && id[t] < ij ? 1 : 0;
    }
    if (rank < k)
    {
      ids[rank] = static_cast<PlanePairScores::Index>(ij);
      d2[rank] = dj;
    }
  }
  return std::min(m, k);
}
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
void PlanePairScores::BuildGrid()
{
  const Index n = this->N;
  const double* points = this->Points;
  double lo[3] = { 0.0, 0.0, 0.0 }, hi[3] = { 0.0, 0.0, 0.0 };
  for (Index i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double v = points[3 * static_cast<std::size_t>(i) + c];
      lo[c] = i == 0 ? v : std::min(lo[c], v);
      hi[c] = i == 0 ? v : std::max(hi[c], v);
    }
  }
  double ext[3], maxExt = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    ext[c] = hi[c] - lo[c];
    maxExt = std::max(maxExt, ext[c]);
    this->Origin[c] = lo[c];
  }
  maxExt = maxExt > 0.0 ? maxExt : 1.0; // all points coincide: one cell
  // About 2n cells over the box; extents below 1e-3 of the largest are flat.
  const double target = 2.0 * std::max<Index>(n, 1);
  double volume = 1.0;
  int active = 0;
  for (const double e : ext)
  {
    if (e > 1e-3 * maxExt)
    {
      volume *= e;
      ++active;
    }
  }
  double cell = std::pow(volume / target, 1.0 / std::max(1, active));
  cell = cell > 0.0 && std::isfinite(cell) ? cell : maxExt;
  std::int64_t cells = 0;
  do
  {
    cells = 1;
    for (int c = 0; c < 3; ++c)
    {
      this->Dims[c] = static_cast<int>(std::min(std::floor(ext[c] / cell) + 1.0, 1048576.0));
      cells *= this->Dims[c];
    }
    cell *= cells > 8 * static_cast<std::int64_t>(target) + 64 ? 1.25 : 1.0;
  } while (cells > 8 * static_cast<std::int64_t>(target) + 64);
  this->CellSize = cell;

  // Counting sort into the cells (by id within a cell).
  this->CellStart.assign(static_cast<std::size_t>(cells) + 1, 0);
  LargeVector<std::int32_t> cellOf(n);
  for (Index i = 0; i < n; ++i)
  {
    const double* x = points + 3 * static_cast<std::size_t>(i);
    int c[3];
    for (int a = 0; a < 3; ++a)
    {
      c[a] = ClampedCell((x[a] - this->Origin[a]) / cell, this->Dims[a]);
    }
    cellOf[i] = (c[2] * this->Dims[1] + c[1]) * this->Dims[0] + c[0];
    ++this->CellStart[cellOf[i] + 1];
  }
  double load = 0.0; // the mean load of a point's own cell: a few tens on a surface
  for (std::int64_t c = 0; c < cells; ++c)
  {
    const double count = this->CellStart[c + 1];
    load += count * count;
    this->CellStart[c + 1] += this->CellStart[c];
  }
  if (n > 0 && load / n > 2048.0) // as PointGrid::UnbalancedCellLoad
  {
    this->Tree.reset(new PointKdTree(points, n));
  }
  this->Sorted.resize(3 * static_cast<std::size_t>(n));
  this->SortedIds.resize(n);
  this->SortedCell.resize(n);
  LargeVector<std::int32_t> cursor(this->CellStart.begin(), this->CellStart.end() - 1);
  for (Index i = 0; i < n; ++i)
  {
    const std::int32_t slot = cursor[cellOf[i]]++;
    this->SortedIds[slot] = i;
    this->SortedCell[slot] = cellOf[i];
    for (int c = 0; c < 3; ++c)
    {
      this->Sorted[3 * static_cast<std::size_t>(slot) + c] =
        points[3 * static_cast<std::size_t>(i) + c];
    }
  }
}

//------------------------------------------------------------------------------
void PlanePairScores::CellCoordinates(std::int32_t cell, int c[3]) const
{
  c[0] = cell % this->Dims[0];
  c[1] = (cell / this->Dims[0]) % this->Dims[1];
  c[2] = cell / (this->Dims[0] * this->Dims[1]);
}

//------------------------------------------------------------------------------
double PlanePairScores::OutsideBound(const double* x, const int c[3], int r, bool* covered) const
{
  // A point's cell can differ from its box by the rounding of (x - Origin) / CellSize
  // and of Origin + c CellSize: far less than this margin.
  double scale = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    scale = std::max(
      scale, std::fabs(this->Origin[a]) + this->Dims[a] * this->CellSize + std::fabs(x[a]));
  }
  const double bound = ShellBound(x, c, r, this->Dims, this->Origin, this->CellSize, covered);
  return std::max(0.0, bound - 1e-10 * scale);
}

//------------------------------------------------------------------------------
int PlanePairScores::ShellSearch(Index i, const int c[3], Index* ids, double* d2) const
{
  const double* x = this->Points + 3 * static_cast<std::size_t>(i);
  NearestSet best(K);
  auto scanCell = [&](int cx, int cy, int cz) {
    const std::int32_t cell = (cz * this->Dims[1] + cy) * this->Dims[0] + cx;
    for (std::int32_t s = this->CellStart[cell]; s < this->CellStart[cell + 1]; ++s)
    {
      const double* y = this->Sorted.data() + 3 * static_cast<std::size_t>(s);
      const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
      if (this->SortedIds[s] != i)
      {
        best.Offer(dx * dx + dy * dy + dz * dz, this->SortedIds[s]);
      }
    }
  };
  const int maxR = std::max(this->Dims[0], std::max(this->Dims[1], this->Dims[2]));
  for (int r = 0; r <= maxR; ++r)
  {
    ForEachShellCell(c, r, this->Dims, scanCell);
    bool covered;
    const double bound = this->OutsideBound(x, c, r, &covered);
    if (covered || (best.Full() && best.Worst() < bound * bound))
    {
      break;
    }
  }
  return best.Write(ids, d2);
}

//------------------------------------------------------------------------------
void PlanePairScores::FindNeighbours(Index begin, Index end)
{
  // Positions [begin, end) of the grid's cell order. The points of a cell share their
  // candidates, the points of the 3 x 3 x 3 cells around it (SoA copies). The squared
  // distances to all of them are computed at once, in the same operations as a point
  // grid's query (the same values); a radius holding more than K of them (a guess from
  // the previous query's K-th distance, else all) leaves a few to sort by (distance, id).
  // The result is the K nearest of the whole cloud when the K-th distance is below the
  // distance to the cells outside the block (nearly always); otherwise the query scans
  // shells of cells until it is. Each point writes its own slots: exact for any order.
  std::vector<double> cx, cy, cz, dist;
  std::vector<double> cidD, insideDist, insideIds; // ids as doubles: lanes like the distances'
  std::int32_t current = -1;
  int c[3] = { 0, 0, 0 };
  double previousWorst = -1.0;
  double d2[K];
  for (Index s = begin; s < end; ++s)
  {
    const Index i = this->SortedIds[s];
    const double* x = this->Points + 3 * static_cast<std::size_t>(i);
    Index* ids = &this->Neighbours[static_cast<std::size_t>(i) * K];
    int found = 0;
    if (this->Tree)
    {
      found = this->Tree->FindKNearest(x, i, K, ids, d2);
    }
    else
    {
      if (this->SortedCell[s] != current)
      {
        current = this->SortedCell[s];
        this->CellCoordinates(current, c);
        cx.clear();
        cy.clear();
        cz.clear();
        cidD.clear();
        const int x0 = std::max(0, c[0] - 1), x1 = std::min(this->Dims[0] - 1, c[0] + 1);
        for (int z = std::max(0, c[2] - 1); z <= std::min(this->Dims[2] - 1, c[2] + 1); ++z)
        {
          for (int y = std::max(0, c[1] - 1); y <= std::min(this->Dims[1] - 1, c[1] + 1); ++y)
          {
            const std::int32_t row = (z * this->Dims[1] + y) * this->Dims[0];
            for (std::int32_t t = this->CellStart[row + x0]; t < this->CellStart[row + x1 + 1]; ++t)
            {
              const double* p = this->Sorted.data() + 3 * static_cast<std::size_t>(t);
              cx.push_back(p[0]);
              cy.push_back(p[1]);
              cz.push_back(p[2]);
              cidD.push_back(this->SortedIds[t]);
            }
          }
        }
        dist.resize(cidD.size());
        insideDist.resize(cidD.size() + 4); // CompactInside writes up to 4 lanes past its count
        insideIds.resize(cidD.size() + 4);
      }
      double* insideD = insideDist.data();
      double* insideId = insideIds.data();
      const int m = static_cast<int>(cidD.size());
      double* dd = dist.data();
      const double limit =
        CandidateDistances(m, cx.data(), cy.data(), cz.data(), x, previousWorst, dd);
      // The candidates inside (but the point itself), the K first by (distance, id): by
      // rank when they are few (nearly always), else through a NearestSet.
      const int numInside = CompactInside(m, dd, cidD.data(), limit, i, insideD, insideId);
      int numBest = 0;
      if (numInside <= MaxRanked)
      {
        numBest = SelectNearest(numInside, insideD, insideId, K, ids, d2);
      }
      else
      {
        NearestSet best(K);
        for (int k = 0; k < numInside; ++k)
        {
          best.Offer(insideD[k], static_cast<Index>(insideId[k]));
        }
        numBest = best.Write(ids, d2);
      }
      bool covered;
      const double bound = this->OutsideBound(x, c, 1, &covered);
      const bool full = numBest == K;
      if (covered || (full && d2[K - 1] < bound * bound))
      {
        found = numBest;
        previousWorst = full ? d2[K - 1] : previousWorst;
      }
      else
      {
        found = this->ShellSearch(i, c, ids, d2);
      }
    }
    std::fill(ids + found, ids + K, -1);
    this->NearestDistance[i] = found > 0 ? static_cast<float>(std::sqrt(d2[0])) : 0.0f;
  }
}

//------------------------------------------------------------------------------
void PlanePairScores::FinishNeighbours()
{
  double sum = 0.0;
  std::int64_t count = 0;
  for (Index i = 0; i < this->N; ++i)
  {
    if (this->NearestDistance[i] > 0.0f)
    {
      sum += this->NearestDistance[i];
      ++count;
    }
  }
  this->Spacing = count ? sum / static_cast<double>(count) : 0.0;
}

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
