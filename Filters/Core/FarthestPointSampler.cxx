// SPDX-License-Identifier: BSD-3-Clause
// FarthestPointSampler: exactly Target points chosen among CandidateFactor x Target
// stratified candidates, each the candidate farthest from those chosen before.
#include "IndexedHeap.h"
#include "Sampler.h"
#include "Stopwatch.h"

#include <algorithm>
#include <cmath>

namespace solt
{
namespace
{
//------------------------------------------------------------------------------
// Candidates sorted into a dense grid of cubic cells (at most ~4 per candidate).
struct CandidateCells
{
  double Lo[3] = { 0.0, 0.0, 0.0 };
  double Size = 1.0;
  int Dims[3] = { 1, 1, 1 };
  std::vector<std::int32_t> Start; // cell c holds Sorted[Start[c], Start[c + 1])
  std::vector<std::int32_t> Sorted;

  void Build(const double* x, std::int32_t m, double spacing)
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
    this->Size = std::max(spacing, std::cbrt(volume / (4.0 * std::max(1, m))));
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
  /// f(i) for every candidate in the cells that meet the ball (p, r).
  template <typename F>
  void ForEachNear(const double* p, double r, F&& f) const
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
          for (std::int32_t k = this->Start[c]; k < this->Start[c + 1]; ++k)
          {
            f(this->Sorted[k]);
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
  // d[i]: distance of candidate i to the nearest chosen one; a max-heap of the unchosen.
  std::vector<double> d(m);
  execution.For(0, m, [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t i = b; i < e; ++i)
    {
      d[i] = Distance(&cand[3 * i], &cand[0]);
    }
  });
  CandidateCells cells;
  cells.Build(cand.data(), m, std::sqrt(2.0 * area / (std::sqrt(3.0) * std::max(1, n))));
  std::vector<std::int32_t> rank(m, 0);
  rank[0] = -1; // chosen first: below every other candidate, never popped
  std::vector<std::uint8_t> chosen(m, 0);
  chosen[0] = 1;
  IndexedHeap heap(d, rank);
  std::vector<std::int32_t> kept;
  kept.reserve(n);
  kept.push_back(0);
  double last = -1.0;
  for (std::int32_t k = 1; k < n; ++k)
  {
    const std::int32_t s = heap.Top();
    heap.Pop();
    chosen[s] = 1;
    kept.push_back(s);
    last = d[s];
    const double* x = &cand[3 * static_cast<std::size_t>(s)];
    // Only candidates closer to s than the current maximum can change.
    cells.ForEachNear(x, last, [&](std::int32_t j) {
      if (!chosen[j])
      {
        const double dj = Distance(x, &cand[3 * static_cast<std::size_t>(j)]);
        if (dj < d[j])
        {
          d[j] = dj;
          heap.Decreased(j);
        }
      }
    });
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
