// SPDX-License-Identifier: BSD-3-Clause
#include "SpatialOrder.h"

#include "Morton.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

namespace solt
{
namespace
{
constexpr int DigitBits = 11;
constexpr std::size_t Buckets = std::size_t(1) << DigitBits;
// Ranges up to this size are sorted by comparisons (a radix pass costs ~3 x 2^11).
constexpr std::size_t ComparisonSortSize = 4096;
// Points per task of the code and distribution passes.
constexpr std::int64_t Chunk = 1 << 18;

// An uninitialised large buffer (every slot is written before it is read).
template <typename T>
struct Buffer
{
  explicit Buffer(std::size_t n)
    : Data(static_cast<T*>(AllocateLarge(n * sizeof(T))))
  {
  }
  ~Buffer() { std::free(this->Data); }
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;
  T* Data;
};

//------------------------------------------------------------------------------
// MortonCode (Morton.h) without std::floor, which compilers call out of line without
// SSE4.1: truncation is the floor of the non-negative cell coordinates, and NaN and
// negative ones go to cell 0 as there. The same codes, about three times faster.
inline std::uint64_t FastMortonCode(const double x[3], const double lo[3], double inv)
{
  std::int64_t cell[3];
  for (int c = 0; c < 3; ++c)
  {
    const double v = (x[c] - lo[c]) * inv;
    cell[c] =
      v >= 0.0 ? static_cast<std::int64_t>(std::min(v, static_cast<double>(MortonMaxCell))) : 0;
  }
  return MortonCodeOfCell(cell);
}

//------------------------------------------------------------------------------
// The grid of the codes: the lowest corner and cells per unit (0: every point in cell 0,
// for a box of zero or infinite size).
void CodeGrid(const double* xyz, std::int64_t n, const double* box, double lo[3], double* inv)
{
  double bounds[6];
  if (box)
  {
    std::copy_n(box, 6, bounds);
  }
  else
  {
    for (int c = 0; c < 3; ++c)
    {
      bounds[c] = bounds[3 + c] = xyz[c];
    }
    for (std::int64_t i = 1; i < n; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        bounds[c] = std::min(bounds[c], xyz[3 * i + c]);
        bounds[3 + c] = std::max(bounds[3 + c], xyz[3 * i + c]);
      }
    }
  }
  const SpatialGrid grid = SpatialGridOf(bounds);
  std::copy_n(grid.Lo, 3, lo);
  *inv = grid.Inv;
}

//------------------------------------------------------------------------------
// Sorts (codes, ids)[begin, end) by (code, id), which is the stable order by code since
// the ids increase in the range; (codes2, ids2)[begin, end) is scratch. Least-significant
// digit radix passes over the code bits [0, bits), or a comparison sort for small ranges.
void SortRange(std::uint64_t* codes, std::uint32_t* ids, std::uint64_t* codes2, std::uint32_t* ids2,
  std::size_t begin, std::size_t end, int bits)
{
  const std::size_t n = end - begin;
  if (n <= ComparisonSortSize)
  {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> pairs(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      pairs[i] = { codes[begin + i], ids[begin + i] };
    }
    std::sort(pairs.begin(), pairs.end());
    for (std::size_t i = 0; i < n; ++i)
    {
      codes[begin + i] = pairs[i].first;
      ids[begin + i] = pairs[i].second;
    }
    return;
  }
  std::vector<std::size_t> count(Buckets);
  for (int shift = 0; shift < bits; shift += DigitBits)
  {
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t i = begin; i < end; ++i)
    {
      ++count[(codes[i] >> shift) & (Buckets - 1)];
    }
    if (std::find(count.begin(), count.end(), n) != count.end())
    {
      continue; // the same digit everywhere: this pass would not move anything
    }
    std::size_t start = begin;
    for (auto& c : count)
    {
      start += std::exchange(c, start);
    }
    for (std::size_t i = begin; i < end; ++i)
    {
      const std::size_t to = count[(codes[i] >> shift) & (Buckets - 1)]++;
      codes2[to] = codes[i];
      ids2[to] = ids[i];
    }
    std::copy(codes2 + begin, codes2 + end, codes + begin);
    std::copy(ids2 + begin, ids2 + end, ids + begin);
  }
}

//------------------------------------------------------------------------------
// The points split into fixed chunks for the parallel distribution pass, with the
// histogram of each chunk's digits (then its output cursors).
struct Chunks
{
  std::int64_t N;
  std::int64_t Count;
  std::vector<std::vector<std::size_t>> Histograms; // per chunk, then its output cursor
  std::int64_t Begin(std::int64_t c) const { return c * Chunk; }
  std::int64_t End(std::int64_t c) const { return std::min(this->N, (c + 1) * Chunk); }
};

//------------------------------------------------------------------------------
// Stable radix sort of (codes, ids) by code, ids starting as 0..n-1, result in (codes2,
// ids2): one most-significant digit pass on the highest bits that differ distributes the
// points (in parallel chunks, stably) into at most 2^11 spatial buckets, each then sorted
// in cache, in parallel.
void RadixSort(std::uint64_t* codes, std::uint32_t* ids, std::uint64_t* codes2, std::uint32_t* ids2,
  std::int64_t n, const Execution& execution)
{
  std::uint64_t differ = 0;
  for (std::int64_t i = 0; i < n; ++i)
  {
    differ |= codes[i] ^ codes[0];
  }
  if (differ == 0)
  {
    std::copy(codes, codes + n, codes2);
    std::copy(ids, ids + n, ids2);
    return; // one code: the input order
  }
  int top = 64;
  while (!((differ >> (top - 1)) & 1))
  {
    --top;
  }
  const int shift = std::max(0, top - DigitBits);
  Chunks chunks{ n, (n + Chunk - 1) / Chunk, {} };
  chunks.Histograms.assign(chunks.Count, std::vector<std::size_t>(Buckets, 0));
  execution.For(
    0, chunks.Count,
    [&](std::int64_t c0, std::int64_t c1)
    {
      for (std::int64_t c = c0; c < c1; ++c)
      {
        auto& h = chunks.Histograms[c];
        for (std::int64_t i = chunks.Begin(c); i < chunks.End(c); ++i)
        {
          ++h[(codes[i] >> shift) & (Buckets - 1)];
        }
      }
    },
    1);
  // Bucket b of chunk c starts after bucket b of the chunks before c (stable).
  std::vector<std::size_t> start(Buckets + 1, 0);
  for (std::size_t b = 0, at = 0; b < Buckets; ++b)
  {
    start[b] = at;
    for (auto& h : chunks.Histograms)
    {
      at += std::exchange(h[b], at);
    }
    start[b + 1] = at;
  }
  execution.For(
    0, chunks.Count,
    [&](std::int64_t c0, std::int64_t c1)
    {
      for (std::int64_t c = c0; c < c1; ++c)
      {
        auto& cursor = chunks.Histograms[c];
        for (std::int64_t i = chunks.Begin(c); i < chunks.End(c); ++i)
        {
          const std::size_t to = cursor[(codes[i] >> shift) & (Buckets - 1)]++;
          codes2[to] = codes[i];
          ids2[to] = ids[i];
        }
      }
    },
    1);
  execution.For(
    0, static_cast<std::int64_t>(Buckets),
    [&](std::int64_t b0, std::int64_t b1)
    {
      for (std::int64_t b = b0; b < b1; ++b)
      {
        SortRange(codes2, ids2, codes, ids, start[b], start[b + 1], shift);
      }
    },
    16);
}
} // namespace

//------------------------------------------------------------------------------
SpatialGrid SpatialGridOf(const double box[6])
{
  SpatialGrid grid;
  std::copy_n(box, 3, grid.Lo);
  const double extent = std::max({ box[3] - box[0], box[4] - box[1], box[5] - box[2] });
  grid.Inv = extent > 0.0 ? static_cast<double>(MortonMaxCell + 1) / extent : 0.0;
  if (!std::isfinite(grid.Inv) || !std::isfinite(extent))
  {
    grid.Inv = 0.0;
  }
  return grid;
}

//------------------------------------------------------------------------------
std::uint64_t SpatialCode(const double x[3], const SpatialGrid& grid)
{
  return FastMortonCode(x, grid.Lo, grid.Inv);
}

//------------------------------------------------------------------------------
void SpatialOrder(const double* xyz, std::int64_t n, LargeVector<std::int64_t>& order,
  const Execution& execution, const double* box)
{
  order.resize(static_cast<std::size_t>(std::max<std::int64_t>(n, 0)));
  auto lexicographic = [xyz](std::int64_t a, std::int64_t b)
  {
    return std::lexicographical_compare(xyz + 3 * a, xyz + 3 * a + 3, xyz + 3 * b, xyz + 3 * b + 3);
  };
  if (n <= 1 || n > static_cast<std::int64_t>(std::numeric_limits<std::uint32_t>::max()))
  {
    std::iota(order.begin(), order.end(), std::int64_t(0));
    std::stable_sort(order.begin(), order.end(),
      lexicographic); // beyond the radix ids
    return;
  }
  double lo[3], inv;
  CodeGrid(xyz, n, box, lo, &inv);
  const std::size_t size = static_cast<std::size_t>(n);
  Buffer<std::uint64_t> codes(size), codes2(size);
  Buffer<std::uint32_t> ids(size), ids2(size);
  execution.For(
    0, n,
    [&](std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t i = begin; i < end; ++i)
      {
        codes.Data[i] = FastMortonCode(xyz + 3 * i, lo, inv);
        ids.Data[i] = static_cast<std::uint32_t>(i);
      }
    },
    Chunk);
  RadixSort(codes.Data, ids.Data, codes2.Data, ids2.Data, n, execution);
  std::copy(ids2.Data, ids2.Data + n, order.begin());
  // Points sharing a cell: by coordinates; exact duplicates keep their input order (the
  // radix sort is stable and started from the input order).
  for (std::size_t r = 0; r < size;)
  {
    std::size_t e = r + 1;
    while (e < size && codes2.Data[e] == codes2.Data[r])
    {
      ++e;
    }
    if (e - r > 1)
    {
      std::stable_sort(order.begin() + r, order.begin() + e, lexicographic);
    }
    r = e;
  }
}
} // namespace solt
