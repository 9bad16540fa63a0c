// SPDX-License-Identifier: BSD-3-Clause
// FarthestPointSampler: exactly Target points chosen among CandidateFactor x Target
// stratified candidates, each the candidate farthest from those chosen before.
#include "GridShells.h"
#include "IndexedHeap.h"
#include "Sampler.h"
#include "Stopwatch.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace solt
{
namespace
{
//------------------------------------------------------------------------------
// Candidates sorted into a dense grid of cubic cells (at most ~4 per candidate): local id
// l is candidate Sorted[l], cell c holds the local ids [Start[c], Start[c + 1]).
struct CandidateCells
{
  double Lo[3] = { 0.0, 0.0, 0.0 };
  double Size = 1.0;
  int Dims[3] = { 1, 1, 1 };
  std::vector<std::int32_t> Start;
  std::vector<std::int32_t> Sorted;

  /// cellSize: at least `spacing`, or larger to keep at most ~4 cells per candidate.
  void Build(const double* x, std::int32_t m, double spacing, double minimumCellSize = 0.0)
  {
    double hi[3];
    for (int c = 0; c < 3; ++c)
    {
      this->Lo[c] = HUGE_VAL;
      hi[c] = -HUGE_VAL;
    }
    for (std::int32_t i = 0; i < m; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->Lo[c] = std::min(this->Lo[c], x[3 * i + c]);
        hi[c] = std::max(hi[c], x[3 * i + c]);
      }
    }
    double volume = 1.0, sideRoots = 1.0, longest = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double side = std::max(hi[c] - this->Lo[c], spacing);
      volume *= side;
      sideRoots *= std::cbrt(side);
      longest = std::max(longest, hi[c] - this->Lo[c]);
    }
    const double perCell = 4.0 * std::max(1, m);
    // The volume overflows for sides beyond ~1e100: its cube root from the sides' then.
    const double root =
      std::isfinite(volume) ? std::cbrt(volume / perCell) : sideRoots / std::cbrt(perCell);
    this->Size = std::max({ spacing, minimumCellSize, root });
    if (!(this->Size > 0.0) || !std::isfinite(this->Size))
    {
      this->Size = 1.0;
    }
    // A box long in one direction and thin in the others: at most maxDims cells a side.
    const int maxDims = static_cast<int>(std::min(perCell + 64.0, 16777216.0));
    this->Size = std::max(this->Size, longest / maxDims);
    // A flat or thin box with a cell floor far below its thickness: the volume's root
    // undercounts the cells of the two long sides; coarsen until at most ~8 per candidate.
    std::size_t cells = this->SetDims(hi, maxDims);
    while (cells > 8 * static_cast<std::size_t>(perCell) + 64)
    {
      this->Size *= 1.25;
      cells = this->SetDims(hi, maxDims);
    }
    this->Start.assign(cells + 1, 0);
    std::vector<std::int32_t> cellOf(m);
    for (std::int32_t i = 0; i < m; ++i)
    {
      cellOf[i] = static_cast<std::int32_t>(this->Cell(&x[3 * static_cast<std::size_t>(i)]));
      ++this->Start[cellOf[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c)
    {
      this->Start[c + 1] += this->Start[c];
    }
    std::vector<std::int32_t> fill(this->Start.begin(), this->Start.end() - 1);
    this->Sorted.resize(m);
    for (std::int32_t i = 0; i < m; ++i)
    {
      this->Sorted[fill[cellOf[i]]++] = i;
    }
  }
  std::size_t SetDims(const double* hi, int maxDims)
  {
    for (int c = 0; c < 3; ++c)
    {
      this->Dims[c] = 1 + ClampedCell((hi[c] - this->Lo[c]) / this->Size, maxDims);
    }
    return static_cast<std::size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
  }
  int Coordinate(double v, int c) const
  {
    return ClampedCell((v - this->Lo[c]) / this->Size, this->Dims[c]);
  }
  std::size_t Cell(const double* p) const
  {
    return (static_cast<std::size_t>(this->Coordinate(p[2], 2)) * this->Dims[1] +
             this->Coordinate(p[1], 1)) * this->Dims[0] + this->Coordinate(p[0], 0);
  }
  /// f(cell, begin, end) for every cell that meets the cube around the ball (p, r).
  template <typename F>
  void ForEachCellNear(const double* p, double r, F&& f) const
  {
    int lo[3], hi[3];
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = this->Coordinate(p[c] - r, c);
      hi[c] = this->Coordinate(p[c] + r, c);
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
    {
      for (int y = lo[1]; y <= hi[1]; ++y)
      {
        const std::size_t row = (static_cast<std::size_t>(z) * this->Dims[1] + y) * this->Dims[0];
        for (std::size_t c = row + lo[0]; c <= row + hi[0]; ++c)
        {
          if (this->Start[c + 1] > this->Start[c])
          {
            f(c, this->Start[c], this->Start[c + 1]);
          }
        }
      }
    }
  }
};

inline double Distance(const double* a, const double* b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
//------------------------------------------------------------------------------
// Farthest-point selection of n of the local candidates, `first` first: kept receives
// local ids in selection order, last the distance of the last choice. Each occupied cell
// keeps the largest distance of its unchosen candidates (ties to the larger local id) in
// an indexed max-heap of cells (only ever decreased); a choice lowers the distances
// within the current largest one of it and refreshes the cells it touched. The heap's
// order (distance, then cell, whose local ids increase with it) is the candidates' order
// (distance, then local id): exact farthest-point order.
bool SelectFarthest(const std::vector<double>& local, const CandidateCells& cells,
  const CandidateCells& coarse, std::int32_t first, std::int32_t n, const Execution& execution,
  std::vector<std::int32_t>& kept, double& last)
{
  const auto m = static_cast<std::int32_t>(local.size() / 3);
  const std::size_t numCells = cells.Start.size() - 1;
  std::vector<std::int32_t> cellBegin, cellOf(m); // the occupied cells' ranges
  for (std::size_t c = 0; c < numCells; ++c)
  {
    if (cells.Start[c + 1] > cells.Start[c])
    {
      cellBegin.push_back(cells.Start[c]);
    }
  }
  const auto numOccupied = static_cast<std::int32_t>(cellBegin.size());
  cellBegin.push_back(m);
  for (std::int32_t o = 0; o < numOccupied; ++o)
  {
    std::fill(cellOf.begin() + cellBegin[o], cellOf.begin() + cellBegin[o + 1], o);
  }
  std::vector<double> d(m);
  execution.For(0, m, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t l = b; l < e; ++l)
    {
      d[l] = Distance(&local[3 * l], &local[3 * static_cast<std::size_t>(first)]);
    }
  });
  std::vector<std::uint8_t> chosen(m, 0);
  chosen[first] = 1;
  std::vector<double> best(numOccupied, -1.0);  // the cell's largest unchosen distance
  std::vector<std::int32_t> arg(numOccupied, -1); // and its local id
  auto refresh = [&](std::int32_t o) {
    double b = -1.0;
    std::int32_t a = -1;
    for (std::int32_t l = cellBegin[o]; l < cellBegin[o + 1]; ++l)
    {
      if (!chosen[l] && d[l] >= b)
      {
        b = d[l];
        a = l;
      }
    }
    best[o] = b;
    arg[o] = a;
  };
  for (std::int32_t o = 0; o < numOccupied; ++o)
  {
    refresh(o);
  }
  std::vector<std::int32_t> rank(numOccupied, 0);
  IndexedHeap heap(best, rank);
  std::vector<std::int32_t> stamp(numOccupied, -1), touched;
  kept.assign(1, first);
  kept.reserve(n);
  for (std::int32_t k = 1; k < n; ++k)
  {
    const std::int32_t top = heap.Top();
    const std::int32_t s = arg[top];
    if (s < 0)
    {
      break; // no unchosen candidate left
    }
    chosen[s] = 1;
    kept.push_back(s);
    last = d[s];
    const double* x = &local[3 * static_cast<std::size_t>(s)];
    touched.assign(1, top);
    stamp[top] = k;
    auto lower = [&](std::int32_t j) {
      const double dj = Distance(x, &local[3 * static_cast<std::size_t>(j)]);
      if (dj < d[j])
      {
        d[j] = dj;
        const std::int32_t o = cellOf[j];
        if (stamp[o] != k)
        {
          stamp[o] = k;
          touched.push_back(o);
        }
      }
    };
    // Only candidates closer to s than the current largest distance can change.
    if (last > 4.0 * cells.Size)
    {
      coarse.ForEachCellNear(x, last, [&](std::size_t, std::int32_t b, std::int32_t e) {
        for (std::int32_t q = b; q < e; ++q)
        {
          lower(coarse.Sorted[q]);
        }
      });
    }
    else
    {
      cells.ForEachCellNear(x, last, [&](std::size_t, std::int32_t b, std::int32_t e) {
        for (std::int32_t l = b; l < e; ++l)
        {
          lower(l);
        }
      });
    }
    for (const std::int32_t o : touched)
    {
      refresh(o);
      heap.Decreased(o);
    }
    if ((k & 4095) == 0)
    {
      execution.Report(0.2 + 0.4 * static_cast<double>(k) / n);
      if (execution.Aborted())
      {
        return false;
      }
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool FarthestPointSampler::Run(
  const SamplingInput& input, const Execution& execution, SamplingResult& result)
{
  const SamplingParameters& p = input.Parameters;
  const double area = input.Surface.GetWeightedArea();
  SamplingPlan plan;
  if (!CheckedPlan(input, execution, plan))
  {
    return false;
  }
  Stopwatch clock;
  const auto m = static_cast<std::int32_t>(std::llround(plan.Candidates));
  const auto n = static_cast<std::int32_t>(std::min<std::int64_t>(p.Target, m));
  std::vector<double> cand(3 * static_cast<std::size_t>(m));
  if (!DrawCandidatePositions(input, m, execution, cand.data()))
  {
    return false;
  }
  result.CandidateSeconds = clock.Seconds();
  clock.Restart();
  // The selection runs on the candidates in cell order (local ids; memory locality: they
  // were drawn in random order).
  CandidateCells cells;
  cells.Build(cand.data(), m, std::sqrt(2.0 * area / (std::sqrt(3.0) * std::max(1, n))));
  std::vector<double> local(3 * static_cast<std::size_t>(m));
  std::int32_t first = 0; // candidate 0's local id
  for (std::int32_t l = 0; l < m; ++l)
  {
    std::copy_n(&cand[3 * static_cast<std::size_t>(cells.Sorted[l])], 3, &local[3 * static_cast<std::size_t>(l)]);
    first = cells.Sorted[l] == 0 ? l : first;
  }
  std::vector<double>().swap(cand);
  // Far-reaching updates (the first choices) scan a coarse grid of the local ids instead.
  CandidateCells coarse;
  coarse.Build(local.data(), m, 8.0 * cells.Size, 8.0 * cells.Size);
  std::vector<std::int32_t> kept;
  double last = -1.0;
  if (!SelectFarthest(local, cells, coarse, first, n, execution, kept, last))
  {
    return false;
  }
  for (std::int32_t& k : kept)
  {
    k = cells.Sorted[k]; // local id -> candidate
  }
  // The smallest pair distance of a farthest-point set is the last choice's distance.
  result.MinimumDistance = n > 1 ? last : -1.0;
  execution.Report(0.6);
  result.EliminationSeconds = clock.Seconds();
  RedrawCandidates(input, true, m, kept, execution, result.Samples);
  return true;
}
} // namespace solt
