// SPDX-License-Identifier: BSD-3-Clause
// FarthestPointSampler: exactly Target points chosen among CandidateFactor x Target
// stratified candidates, each the candidate farthest from those chosen before.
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
    double volume = 1.0;
    for (int c = 0; c < 3; ++c)
    {
      volume *= std::max(hi[c] - this->Lo[c], spacing);
    }
    this->Size = std::max({ spacing, minimumCellSize, std::cbrt(volume / (4.0 * std::max(1, m))) });
    if (!(this->Size > 0.0) || !std::isfinite(this->Size))
    {
      this->Size = 1.0;
    }
    for (int c = 0; c < 3; ++c)
    {
      this->Dims[c] = 1 + static_cast<int>((hi[c] - this->Lo[c]) / this->Size);
    }
    const std::size_t cells = static_cast<std::size_t>(this->Dims[0]) * this->Dims[1] * this->Dims[2];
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
  int Coordinate(double v, int c) const
  {
    const int k = static_cast<int>(std::floor((v - this->Lo[c]) / this->Size));
    return std::max(0, std::min(this->Dims[c] - 1, k));
  }
  std::size_t Cell(const double* p) const
  {
    return (static_cast<std::size_t>(this->Coordinate(p[2], 2)) * this->Dims[1] +
             this->Coordinate(p[1], 1)) * this->Dims[0] + this->Coordinate(p[0], 0);
  }
  /// f(i) for every entry i in the cells that meet the ball (p, r): the local id, or
  /// Sorted[local id] when `sorted`.
  template <typename F>
  void ForEachNear(const double* p, double r, bool sorted, F&& f) const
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
          for (std::int32_t l = this->Start[c]; l < this->Start[c + 1]; ++l)
          {
            f(sorted ? this->Sorted[l] : l);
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
} // namespace

//------------------------------------------------------------------------------
bool FarthestPointSampler::Run(
  const SamplingInput& input, const Execution& execution, SamplingResult& result)
{
  const SamplingParameters& p = input.Parameters;
  const double area = input.Surface.GetWeightedArea();
  const SamplingPlan plan = PlanSampling(p, area, PhysicalMemoryBytes());
  if (!plan.Valid())
  {
    execution.Error(plan.Error);
    return false;
  }
  Stopwatch clock;
  const auto m = static_cast<std::int32_t>(std::llround(plan.Candidates));
  const auto n = static_cast<std::int32_t>(std::min<std::int64_t>(p.Target, m));
  std::vector<double> cand(3 * static_cast<std::size_t>(m));
  if (!execution.BatchedFor(m, 0.0, 0.2, [&](std::int64_t b, std::int64_t e) {
        for (std::int64_t i = b; i < e; ++i)
        {
          std::int64_t t;
          double w[3];
          DrawCandidate(input, true, m, i, &t, w, &cand[3 * i]);
        }
      }))
  {
    return false;
  }
  result.CandidateSeconds = clock.Seconds();
  clock.Restart();
  // The selection runs on the candidates in cell order (local ids; memory locality: they
  // were drawn in random order). d[l]: the distance of l to the nearest chosen sample, in
  // a max-heap of the unchosen ones.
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
  std::vector<double> d(m);
  execution.For(0, m, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t l = b; l < e; ++l)
    {
      d[l] = Distance(&local[3 * l], &local[3 * static_cast<std::size_t>(first)]);
    }
  });
  // A lazy max-heap of (distance, local id): an update only lowers d; an entry whose
  // distance is no longer its candidate's goes back in with the current one when it
  // reaches the top. The top's entry, once current, is the largest d (every other entry is
  // at least its candidate's d): exact farthest-point order, ties to the larger local id.
  std::vector<std::pair<double, std::int32_t>> heap;
  heap.reserve(m);
  for (std::int32_t l = 0; l < m; ++l)
  {
    if (l != first)
    {
      heap.emplace_back(d[l], l);
    }
  }
  std::make_heap(heap.begin(), heap.end());
  std::vector<std::uint8_t> chosen(m, 0);
  chosen[first] = 1;
  std::vector<std::int32_t> kept;
  kept.reserve(n);
  kept.push_back(0);
  double last = -1.0;
  for (std::int32_t k = 1; k < n && !heap.empty(); ++k)
  {
    std::pop_heap(heap.begin(), heap.end());
    const auto top = heap.back();
    heap.pop_back();
    const std::int32_t s = top.second;
    if (top.first != d[s])
    {
      heap.emplace_back(d[s], s);
      std::push_heap(heap.begin(), heap.end());
      --k;
      continue;
    }
    chosen[s] = 1;
    kept.push_back(cells.Sorted[s]);
    last = d[s];
    const double* x = &local[3 * static_cast<std::size_t>(s)];
    // Only candidates closer to s than the current maximum can change.
    auto update = [&](std::int32_t j) {
      const double dj = Distance(x, &local[3 * static_cast<std::size_t>(j)]);
      d[j] = std::min(d[j], dj);
    };
    if (last > 4.0 * cells.Size)
    {
      coarse.ForEachNear(x, last, true, update);
    }
    else
    {
      cells.ForEachNear(x, last, false, update);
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
  // The smallest pair distance of a farthest-point set is the last choice's distance.
  result.MinimumDistance = n > 1 ? last : -1.0;
  execution.Report(0.6);
  result.EliminationSeconds = clock.Seconds();
  RedrawCandidates(input, true, m, kept, execution, result.Samples);
  return true;
}
} // namespace solt
