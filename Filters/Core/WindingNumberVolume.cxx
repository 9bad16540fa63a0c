// SPDX-License-Identifier: BSD-3-Clause
#include "WindingNumberVolume.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Morton.h"

namespace solt
{
namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr std::int64_t kLeafSize = 8;
constexpr double kOpenFactor = 2.0; // open a node seen from closer than 2 radii
constexpr int kParallelDepth = 4;     // 16 subtrees built in parallel
constexpr std::int64_t kBlock = 2;    // EvaluateAll's coarse blocks: 2^3 cells

inline const double* P(const double* points, std::int32_t i)
{
  return points + 3 * static_cast<std::int64_t>(i);
}

// The class of a winding number for EvaluateAll's fill: 0 |w| < 0.15, 1 w > 0.85, 2 w <
// -0.85, 3 otherwise (a margin of 0.1 from Finish's ambiguity bounds 1/4 and 3/4).
int WindingClass(double w)
{
  return std::fabs(w) < 0.15 ? 0 : (w > 0.85 ? 1 : (w < -0.85 ? 2 : 3));
}

// Where a node over the sorted codes [begin, end) splits: at the highest bit they differ
// in (the range's first code with that bit set starts the right half); equal codes split
// in the middle.
std::int64_t SplitOf(std::int64_t begin, std::int64_t end, const std::vector<std::uint64_t>& codes)
{
  const std::uint64_t diff = codes[begin] ^ codes[end - 1];
  if (diff == 0)
  {
    return begin + (end - begin) / 2;
  }
  int bit = 63;
  while (!((diff >> bit) & 1u))
  {
    --bit;
  }
  return std::partition_point(codes.begin() + begin, codes.begin() + end,
           [bit](std::uint64_t code) { return !((code >> bit) & 1u); }) -
    codes.begin();
}

// The ranges of the subtrees `depth` levels down (or leaves above), in preorder.
void SubtreeRanges(std::int64_t begin, std::int64_t end, int depth,
  const std::vector<std::uint64_t>& codes, std::vector<std::pair<std::int64_t, std::int64_t>>& out)
{
  if (depth == 0 || end - begin <= kLeafSize)
  {
    out.emplace_back(begin, end);
    return;
  }
  const std::int64_t split = SplitOf(begin, end, codes);
  SubtreeRanges(begin, split, depth - 1, codes, out);
  SubtreeRanges(split, end, depth - 1, codes, out);
}
} // namespace

//------------------------------------------------------------------------------
WindingNumberVolume::WindingNumberVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution, const Execution* execution)
  : Points(points)
  , Triangles(triangles)
  , Weights(weights)
  , NTriangles(nTriangles)
{
  if (nTriangles <= 0 || resolution < 1)
  {
    return;
  }
  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  for (std::int64_t i = 0; i < 3 * nTriangles; ++i)
  {
    const double* x = P(points, triangles[i]);
    for (int j = 0; j < 3; ++j)
    {
      lo[j] = std::min(lo[j], x[j]);
      hi[j] = std::max(hi[j], x[j]);
    }
  }
  const double longest = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  if (!(longest > 0.0))
  {
    return;
  }
  this->Spacing = longest / resolution;
  for (int j = 0; j < 3; ++j)
  {
    this->Dims[j] = static_cast<std::int64_t>(std::ceil((hi[j] - lo[j]) / this->Spacing)) + 2;
    const double span = this->Dims[j] * this->Spacing;
    this->Origin[j] = 0.5 * (lo[j] + hi[j]) - 0.5 * span;
  }
  this->NCells = this->Dims[0] * this->Dims[1] * this->Dims[2];
  this->W.assign(static_cast<std::size_t>(this->NCells), 0.0f);

  // The triangles in the Morton order of their centroids, ties by id (deterministic).
  const double inv = static_cast<double>(MortonMaxCell) / longest;
  std::vector<std::pair<std::uint64_t, std::int64_t>> keyed(static_cast<std::size_t>(nTriangles));
  auto code = [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t t = begin; t < end; ++t)
    {
      const std::int32_t* v = triangles + 3 * t;
      const double *a = P(points, v[0]), *b = P(points, v[1]), *e = P(points, v[2]);
      const double c[3] = { (a[0] + b[0] + e[0]) / 3.0, (a[1] + b[1] + e[1]) / 3.0,
        (a[2] + b[2] + e[2]) / 3.0 };
      keyed[t] = { MortonCode(c, lo, inv), t };
    }
  };
  if (execution)
  {
    execution->For(0, nTriangles, code);
  }
  else
  {
    code(0, nTriangles);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint64_t> codes(static_cast<std::size_t>(nTriangles));
  this->Order.resize(static_cast<std::size_t>(nTriangles));
  for (std::int64_t i = 0; i < nTriangles; ++i)
  {
    codes[i] = keyed[i].first;
    this->Order[i] = keyed[i].second;
  }
  std::vector<std::pair<std::uint64_t, std::int64_t>>().swap(keyed);
  // The subtrees kParallelDepth levels down are built in parallel, each from its own slot
  // 0, then the top levels sequentially, appending them in preorder: the same tree as a
  // sequential build.
  std::vector<std::pair<std::int64_t, std::int64_t>> ranges;
  const int depth = execution ? kParallelDepth : 0;
  SubtreeRanges(0, nTriangles, depth, codes, ranges);
  std::vector<Forest> built(ranges.size());
  auto buildRanges = [&](std::int64_t b, std::int64_t e) {
    for (std::int64_t k = b; k < e; ++k)
    {
      const std::int64_t m = ranges[k].second - ranges[k].first;
      built[k].Nodes.reserve(static_cast<std::size_t>(4 * (m / kLeafSize + 1)));
      built[k].Boxes.reserve(6 * built[k].Nodes.capacity());
      this->Build(ranges[k].first, ranges[k].second, codes, built[k], -1, nullptr, nullptr);
    }
  };
  if (execution)
  {
    execution->For(0, static_cast<std::int64_t>(ranges.size()), buildRanges, 1);
  }
  else
  {
    buildRanges(0, static_cast<std::int64_t>(ranges.size()));
  }
  Forest tree;
  std::size_t total = 0;
  for (const Forest& sub : built)
  {
    total += sub.Nodes.size();
  }
  tree.Nodes.reserve(total + ranges.size());
  tree.Boxes.reserve(6 * (total + ranges.size()));
  std::size_t next = 0;
  this->Build(0, nTriangles, codes, tree, depth, &built, &next);
  this->Nodes = std::move(tree.Nodes);
}

//------------------------------------------------------------------------------
std::int32_t WindingNumberVolume::Build(std::int64_t begin, std::int64_t end,
  const std::vector<std::uint64_t>& codes, Forest& f, int depth, std::vector<Forest>* built,
  std::size_t* next)
{
  if (built && (depth == 0 || end - begin <= kLeafSize))
  {
    // A subtree built beforehand (on its own, from slot 0): appended, its links shifted.
    const Forest& sub = (*built)[(*next)++];
    const std::int32_t offset = static_cast<std::int32_t>(f.Nodes.size());
    for (Node node : sub.Nodes)
    {
      node.Left = node.Left < 0 ? -1 : node.Left + offset;
      node.Right = node.Right < 0 ? -1 : node.Right + offset;
      f.Nodes.push_back(node);
    }
    f.Boxes.insert(f.Boxes.end(), sub.Boxes.begin(), sub.Boxes.end());
    return offset;
  }
  const std::int32_t id = static_cast<std::int32_t>(f.Nodes.size());
  f.Nodes.emplace_back();
  f.Boxes.resize(f.Boxes.size() + 6);
  Node node;
  node.Begin = begin;
  node.End = end;
  node.Left = node.Right = -1;
  double* box = &f.Boxes[6 * static_cast<std::size_t>(id)]; // min x, max x, min y, ...
  double c[3] = { 0, 0, 0 }, areaSum = 0.0, d[3] = { 0, 0, 0 };
  double childBound = 0.0; // the children's radii plus their centres' distances
  if (end - begin > kLeafSize)
  {
    const std::int64_t split = SplitOf(begin, end, codes);
    node.Left = this->Build(begin, split, codes, f, depth - 1, built, next);
    node.Right = this->Build(split, end, codes, f, depth - 1, built, next);
    box = &f.Boxes[6 * static_cast<std::size_t>(id)]; // f.Boxes grew
    const Node* kids[2] = { &f.Nodes[node.Left], &f.Nodes[node.Right] };
    const double* kidBoxes[2] = { &f.Boxes[6 * static_cast<std::size_t>(node.Left)],
      &f.Boxes[6 * static_cast<std::size_t>(node.Right)] };
    for (int j = 0; j < 3; ++j)
    {
      box[2 * j] = std::min(kidBoxes[0][2 * j], kidBoxes[1][2 * j]);
      box[2 * j + 1] = std::max(kidBoxes[0][2 * j + 1], kidBoxes[1][2 * j + 1]);
    }
    for (const Node* kid : kids)
    {
      areaSum += kid->Area;
      for (int j = 0; j < 3; ++j)
      {
        d[j] += kid->Dipole[j];
        c[j] += kid->Area * kid->Center[j];
      }
    }
    for (int j = 0; j < 3; ++j)
    {
      node.Center[j] = areaSum > 0.0 ? c[j] / areaSum : 0.5 * (box[2 * j] + box[2 * j + 1]);
    }
    for (const Node* kid : kids)
    {
      const double dx = kid->Center[0] - node.Center[0], dy = kid->Center[1] - node.Center[1],
                   dz = kid->Center[2] - node.Center[2];
      childBound = std::max(childBound, std::sqrt(dx * dx + dy * dy + dz * dz) + kid->Radius);
    }
  }
  else
  {
    for (int j = 0; j < 3; ++j)
    {
      box[2 * j] = std::numeric_limits<double>::max();
      box[2 * j + 1] = -std::numeric_limits<double>::max();
    }
    for (std::int64_t i = begin; i < end; ++i)
    {
      // Centroid, weight x area vector and area, from the vertices.
      const std::int64_t t = this->Order[i];
      const std::int32_t* v = this->Triangles + 3 * t;
      const double *a = P(this->Points, v[0]), *b = P(this->Points, v[1]),
                   *e = P(this->Points, v[2]);
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double w[3] = { e[0] - a[0], e[1] - a[1], e[2] - a[2] };
      const double n[3] = { 0.5 * (u[1] * w[2] - u[2] * w[1]), 0.5 * (u[2] * w[0] - u[0] * w[2]),
        0.5 * (u[0] * w[1] - u[1] * w[0]) };
      const double area = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double weight = this->Weights ? this->Weights[t] : 1.0;
      for (int j = 0; j < 3; ++j)
      {
        d[j] += weight * n[j];
        c[j] += area * (a[j] + b[j] + e[j]) / 3.0;
        box[2 * j] = std::min({ box[2 * j], a[j], b[j], e[j] });
        box[2 * j + 1] = std::max({ box[2 * j + 1], a[j], b[j], e[j] });
      }
      areaSum += area;
    }
    for (int j = 0; j < 3; ++j)
    {
      node.Center[j] = areaSum > 0.0 ? c[j] / areaSum : 0.5 * (box[2 * j] + box[2 * j + 1]);
    }
    double r2 = 0.0;
    for (std::int64_t i = begin; i < end; ++i)
    {
      const std::int32_t* v = this->Triangles + 3 * this->Order[i];
      for (int k = 0; k < 3; ++k)
      {
        const double* x = P(this->Points, v[k]);
        const double dx = x[0] - node.Center[0], dy = x[1] - node.Center[1],
                     dz = x[2] - node.Center[2];
        r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
      }
    }
    childBound = std::sqrt(r2); // exact
  }
  double corner2 = 0.0; // the box's farthest corner from the centre
  for (int j = 0; j < 3; ++j)
  {
    const double e = std::max(node.Center[j] - box[2 * j], box[2 * j + 1] - node.Center[j]);
    corner2 += e * e;
  }
  node.Radius = std::min(childBound, std::sqrt(corner2));
  node.Area = areaSum;
  for (int j = 0; j < 3; ++j)
  {
    node.Dipole[j] = d[j];
  }
  f.Nodes[id] = node;
  return id;
}

//------------------------------------------------------------------------------
double WindingNumberVolume::Exact(std::int64_t t, const double x[3]) const
{
  const std::int32_t* v = this->Triangles + 3 * t;
  double a[3], b[3], c[3];
  for (int j = 0; j < 3; ++j)
  {
    a[j] = P(this->Points, v[0])[j] - x[j];
    b[j] = P(this->Points, v[1])[j] - x[j];
    c[j] = P(this->Points, v[2])[j] - x[j];
  }
  const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const double lc = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
  const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double ac = a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
  const double bc = b[0] * c[0] + b[1] * c[1] + b[2] * c[2];
  const double den = la * lb * lc + ab * lc + ac * lb + bc * la;
  const double omega = 2.0 * std::atan2(det, den);
  return (this->Weights ? this->Weights[t] : 1.0) * omega;
}

//------------------------------------------------------------------------------
double WindingNumberVolume::WindingNumber(const double x[3]) const
{
  if (this->Nodes.empty())
  {
    return 0.0;
  }
  double omega = 0.0;
  std::int32_t stack[256]; // depth at most 64 code bits plus log2 of equal codes
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    const double d[3] = { node.Center[0] - x[0], node.Center[1] - x[1], node.Center[2] - x[2] };
    const double dist2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double open = kOpenFactor * node.Radius;
    if (dist2 > open * open)
    {
      const double dist = std::sqrt(dist2);
      omega += (node.Dipole[0] * d[0] + node.Dipole[1] * d[1] + node.Dipole[2] * d[2]) /
        (dist2 * dist);
    }
    else if (node.Left < 0)
    {
      for (std::int64_t i = node.Begin; i < node.End; ++i)
      {
        omega += this->Exact(this->Order[i], x);
      }
    }
    else
    {
      stack[top++] = node.Left;
      stack[top++] = node.Right;
    }
  }
  return omega / (4.0 * kPi);
}

//------------------------------------------------------------------------------
void WindingNumberVolume::Evaluate(std::int64_t begin, std::int64_t end)
{
  const std::int64_t nx = this->Dims[0], ny = this->Dims[1];
  for (std::int64_t cell = begin; cell < end; ++cell)
  {
    const std::int64_t i = cell % nx, j = (cell / nx) % ny, k = cell / (nx * ny);
    const double x[3] = { this->Origin[0] + (i + 0.5) * this->Spacing,
      this->Origin[1] + (j + 0.5) * this->Spacing, this->Origin[2] + (k + 0.5) * this->Spacing };
    this->W[cell] = static_cast<float>(this->WindingNumber(x));
  }
}

//------------------------------------------------------------------------------
std::vector<std::uint8_t> WindingNumberVolume::NearBlocks(
  std::int64_t bx, std::int64_t by, std::int64_t bz) const
{
  const std::int64_t blocks = bx * by * bz;
  // Blocks a triangle's box, grown by one cell, meets. A budget guards against soups of
  // huge triangles: past it every block counts as near (every cell evaluated).
  std::vector<std::uint8_t> nearBlock(static_cast<std::size_t>(blocks), 0);
  std::int64_t budget = 64 * (blocks + this->NTriangles);
  const double inv = 1.0 / this->Spacing;
  for (std::int64_t t = 0; t < this->NTriangles && budget >= 0; ++t)
  {
    std::int64_t lo[3], hi[3];
    for (int j = 0; j < 3; ++j)
    {
      double a = std::numeric_limits<double>::max(), b = -a;
      for (int k = 0; k < 3; ++k)
      {
        const double x = P(this->Points, this->Triangles[3 * t + k])[j];
        a = std::min(a, x);
        b = std::max(b, x);
      }
      const std::int64_t blocksAlong = j == 0 ? bx : (j == 1 ? by : bz);
      const double c0 = std::floor((a - this->Origin[j]) * inv) - 1.0;
      const double c1 = std::floor((b - this->Origin[j]) * inv) + 1.0;
      lo[j] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::max(0.0, c0)) / kBlock);
      hi[j] = std::min<std::int64_t>(blocksAlong - 1,
        static_cast<std::int64_t>(std::max(0.0, std::min(c1, 1e15))) / kBlock);
    }
    for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    {
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      {
        for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
        {
          nearBlock[(k * by + j) * bx + i] = 1;
          --budget;
        }
      }
    }
  }
  if (budget < 0)
  {
    std::fill(nearBlock.begin(), nearBlock.end(), 1);
  }
  return nearBlock;
}

//------------------------------------------------------------------------------
bool WindingNumberVolume::EvaluateAll(const Execution& execution, double p0, double p1)
{
  this->EvaluatedCells = 0;
  if (this->NCells == 0)
  {
    return true;
  }
  const std::int64_t nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
  const std::int64_t bx = (nx + kBlock - 1) / kBlock, by = (ny + kBlock - 1) / kBlock,
                     bz = (nz + kBlock - 1) / kBlock;
  const std::vector<std::uint8_t> nearBlock = this->NearBlocks(bx, by, bz);
  // w at the block corners (a lattice of (bx + 1)(by + 1)(bz + 1) points, corners on cell
  // centres where they fall inside the grid).
  const std::int64_t cx = bx + 1, cy = by + 1, cz = bz + 1;
  std::vector<float> corner(static_cast<std::size_t>(cx * cy * cz), 0.0f);
  std::vector<std::int64_t> lattice; // corner points some far block needs
  {
    std::vector<std::uint8_t> needed(corner.size(), 0);
    for (std::int64_t k = 0; k < bz; ++k)
    {
      for (std::int64_t j = 0; j < by; ++j)
      {
        for (std::int64_t i = 0; i < bx; ++i)
        {
          if (nearBlock[(k * by + j) * bx + i])
          {
            continue;
          }
          for (int c = 0; c < 8; ++c)
          {
            needed[((k + (c >> 2)) * cy + (j + ((c >> 1) & 1))) * cx + i + (c & 1)] = 1;
          }
        }
      }
    }
    for (std::int64_t c = 0; c < static_cast<std::int64_t>(needed.size()); ++c)
    {
      if (needed[c])
      {
        lattice.push_back(c);
      }
    }
  }
  auto cornerPoint = [&](std::int64_t c, double x[3]) {
    const std::int64_t at[3] = { c % cx, (c / cx) % cy, c / (cx * cy) };
    const std::int64_t dims[3] = { nx, ny, nz };
    for (int j = 0; j < 3; ++j)
    {
      // The block's first cell centre, or its last for the far corner of the grid.
      const std::int64_t cell = std::min(at[j] * kBlock, dims[j] - 1);
      x[j] = this->Origin[j] + (static_cast<double>(cell) + 0.5) * this->Spacing;
    }
  };
  const double pm = p0 + 0.15 * (p1 - p0);
  if (!execution.BatchedFor(static_cast<std::int64_t>(lattice.size()), p0, pm, true,
        [&](std::int64_t b, std::int64_t e) {
          for (std::int64_t q = b; q < e; ++q)
          {
            double x[3];
            cornerPoint(lattice[q], x);
            corner[lattice[q]] = static_cast<float>(this->WindingNumber(x));
          }
        },
        2048, 512))
  {
    return false;
  }
  // Far blocks whose corners agree are filled; the cells of the others are evaluated.
  std::vector<std::int64_t> cells;
  for (std::int64_t k = 0; k < bz; ++k)
  {
    for (std::int64_t j = 0; j < by; ++j)
    {
      for (std::int64_t i = 0; i < bx; ++i)
      {
        bool fill = !nearBlock[(k * by + j) * bx + i];
        double mean = 0.0;
        int cls = -1;
        for (int c = 0; c < 8 && fill; ++c)
        {
          const float w = corner[((k + (c >> 2)) * cy + (j + ((c >> 1) & 1))) * cx + i + (c & 1)];
          const int wc = WindingClass(w);
          fill = wc != 3 && (cls < 0 || wc == cls);
          cls = wc;
          mean += w / 8.0;
        }
        for (std::int64_t z = k * kBlock; z < std::min(nz, (k + 1) * kBlock); ++z)
        {
          for (std::int64_t y = j * kBlock; y < std::min(ny, (j + 1) * kBlock); ++y)
          {
            for (std::int64_t x = i * kBlock; x < std::min(nx, (i + 1) * kBlock); ++x)
            {
              const std::int64_t cell = (z * ny + y) * nx + x;
              if (fill)
              {
                this->W[cell] = static_cast<float>(mean);
              }
              else
              {
                cells.push_back(cell);
              }
            }
          }
        }
      }
    }
  }
  this->EvaluatedCells = static_cast<std::int64_t>(cells.size());
  return execution.BatchedFor(this->EvaluatedCells, pm, p1, true,
    [&](std::int64_t b, std::int64_t e) {
      for (std::int64_t q = b; q < e; ++q)
      {
        this->Evaluate(cells[q], cells[q] + 1);
      }
    },
    2048, 512);
}

//------------------------------------------------------------------------------
WindingNumberVolume::Estimate WindingNumberVolume::Finish() const
{
  Estimate e;
  e.CellVolume = this->Spacing * this->Spacing * this->Spacing;
  std::int64_t inside = 0, ambiguous = 0;
  for (std::int64_t cell = 0; cell < this->NCells; ++cell)
  {
    const float w = std::fabs(this->W[cell]);
    inside += w >= 0.5f ? 1 : 0;
    ambiguous += (w > 0.25f && w < 0.75f) ? 1 : 0;
  }
  e.Volume = static_cast<double>(inside) * e.CellVolume;
  e.Ambiguity = inside > 0 ? 100.0 * static_cast<double>(ambiguous) / static_cast<double>(inside)
                           : (ambiguous > 0 ? 100.0 : 0.0);
  return e;
}

//------------------------------------------------------------------------------
VolumeEstimate SoupVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution, const Execution& execution,
  double p0, double p1)
{
  VolumeEstimate out;
  if (nTriangles <= 0)
  {
    return out;
  }
  WindingNumberVolume wn(points, triangles, weights, nTriangles, resolution, &execution);
  if (wn.GetNumberOfCells() == 0)
  {
    return out; // a degenerate box
  }
  // A cell evaluates the winding number over the whole soup: batches of 2,048 cells keep
  // an abort request waiting well under a second on large soups.
  if (!wn.EvaluateAll(execution, p0, p1))
  {
    return out;
  }
  const WindingNumberVolume::Estimate e = wn.Finish();
  out = { e.Volume, e.Ambiguity, false, true, true };
  return out;
}

//------------------------------------------------------------------------------
VolumeEstimate SurfaceVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution, const Execution& execution,
  double p0, double p1)
{
  const ClosedUpVolume closedUp = ClosedUpMeshVolume(points, triangles, nTriangles, &execution);
  if (closedUp.Oriented && closedUp.BoundaryEdges == 0)
  {
    return { std::fabs(closedUp.Volume), 0.0, true, true };
  }
  // Weights other than 1 make a soup (SOLT fans, whose overlaps count by weight): left to
  // the winding number, as are large holes.
  bool unweighted = true;
  for (std::int64_t t = 0; weights && unweighted && t < nTriangles; ++t)
  {
    unweighted = weights[t] == 1.0;
  }
  if (unweighted && closedUp.Oriented && closedUp.AddedAreaPercent <= MaximumClosingAreaPercent)
  {
    return { std::fabs(closedUp.Volume), closedUp.AddedAreaPercent, false, true };
  }
  return SoupVolume(points, triangles, weights, nTriangles, resolution, execution, p0, p1);
}

//------------------------------------------------------------------------------
VolumeEstimate ReconstructionVolume(const double* points, const std::int32_t* triangles,
  const double* weights, std::int64_t nTriangles, int resolution, const Execution& execution,
  double p0, double p1, bool closeUp)
{
  const ClosedUpVolume closedUp =
    closeUp ? ClosedUpSoupVolume(points, triangles, weights, nTriangles, &execution) : ClosedUpVolume();
  if (closeUp && closedUp.Oriented && closedUp.AddedAreaPercent <= MaximumClosingAreaPercent)
  {
    return { std::fabs(closedUp.Volume), closedUp.AddedAreaPercent, false, true };
  }
  return SoupVolume(points, triangles, weights, nTriangles, resolution, execution, p0, p1);
}

//------------------------------------------------------------------------------
VolumePreservation CompareVolumes(const VolumeEstimate& reference, const VolumeEstimate& result)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool both = reference.Valid && result.Valid;
  VolumePreservation p;
  p.ReferenceVolume = reference.Valid ? reference.Volume : nan;
  p.ResultVolume = result.Valid ? result.Volume : nan;
  p.Error = both && reference.Volume > 0.0
    ? 100.0 * std::fabs(result.Volume - reference.Volume) / reference.Volume
    : nan;
  p.Ambiguity = both ? std::max(reference.Ambiguity, result.Ambiguity) : nan;
  p.ReferenceExact = reference.Valid ? (reference.Exact ? 1.0 : 0.0) : nan;
  return p;
}
} // namespace solt
