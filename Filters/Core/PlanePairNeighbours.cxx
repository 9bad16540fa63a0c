// SPDX-License-Identifier: BSD-3-Clause
// PlanePairScores' neighbour search (pass 1): its grid, the K nearest from each cell's
// 3 x 3 x 3 block of candidates, shells of cells where the block does not prove them,
// and the mean spacing.
#include "PlanePairScores.h"

#include "GridShells.h"
#include "NearestSet.h"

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
constexpr int MaxRanked = 64; // neighbour candidates selected by rank, at most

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
} // namespace solt
