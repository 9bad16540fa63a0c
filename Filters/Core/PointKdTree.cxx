// SPDX-License-Identifier: BSD-3-Clause
#include "PointKdTree.h"

#include "NearestSet.h"

#include <algorithm>
#include <cmath>

namespace solt
{
namespace
{
constexpr int LeafSize = 8;

// Squared distance from x to the box [lo, hi].
inline double BoxDistance2(const double* x, const double* lo, const double* hi)
{
  double d2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double d = x[c] < lo[c] ? lo[c] - x[c] : (x[c] > hi[c] ? x[c] - hi[c] : 0.0);
    d2 += d * d;
  }
  return d2;
}
} // namespace

//------------------------------------------------------------------------------
PointKdTree::PointKdTree(const double* points, Index n)
  : Points(points)
  , Order(static_cast<std::size_t>(std::max<Index>(n, 0)))
{
  for (Index i = 0; i < n; ++i)
  {
    this->Order[i] = i;
  }
  this->Nodes.reserve(static_cast<std::size_t>(2 * (n / LeafSize + 1)));
  if (n > 0)
  {
    this->Build(0, n, 0);
  }
}

//------------------------------------------------------------------------------
PointKdTree::Index PointKdTree::Build(Index begin, Index end, int depth)
{
  const Index id = static_cast<Index>(this->Nodes.size());
  this->Nodes.emplace_back();
  Node node;
  node.Begin = begin;
  node.End = end;
  for (int c = 0; c < 3; ++c)
  {
    node.Lo[c] = HUGE_VAL;
    node.Hi[c] = -HUGE_VAL;
  }
  node.MinId = this->Order[begin];
  for (Index k = begin; k < end; ++k)
  {
    node.MinId = std::min(node.MinId, this->Order[k]);
    const double* p = this->Points + 3 * static_cast<std::size_t>(this->Order[k]);
    for (int c = 0; c < 3; ++c)
    {
      node.Lo[c] = std::min(node.Lo[c], p[c]);
      node.Hi[c] = std::max(node.Hi[c], p[c]);
    }
  }
  int axis = 0;
  for (int c = 1; c < 3; ++c)
  {
    axis = node.Hi[c] - node.Lo[c] > node.Hi[axis] - node.Lo[axis] ? c : axis;
  }
  // Coincident points (a zero-width box) stay in one leaf, however many.
  if (end - begin > LeafSize && node.Hi[axis] > node.Lo[axis] && depth < 64)
  {
    const Index mid = begin + (end - begin) / 2;
    const double* pts = this->Points;
    std::nth_element(this->Order.begin() + begin, this->Order.begin() + mid,
      this->Order.begin() + end, [pts, axis](Index a, Index b) {
        const double va = pts[3 * static_cast<std::size_t>(a) + axis];
        const double vb = pts[3 * static_cast<std::size_t>(b) + axis];
        return va != vb ? va < vb : a < b;
      });
    node.Left = this->Build(begin, mid, depth + 1);
    node.Right = this->Build(mid, end, depth + 1);
  }
  else if (end - begin > LeafSize && !(node.Hi[axis] > node.Lo[axis]))
  {
    node.Coincident = true;
    std::sort(this->Order.begin() + begin, this->Order.begin() + end);
  }
  this->Nodes[id] = node;
  return id;
}

//------------------------------------------------------------------------------
int PointKdTree::FindKNearest(const double* x, Index exclude, int k, Index* ids, double* d2) const
{
  NearestSet best(k); // top-k by (squared distance, id)
  k = best.K;
  if (k == 0 || this->Nodes.empty())
  {
    return 0;
  }
  // Depth-first, nearer child first; a node is skipped when it cannot hold a point at
  // most as far as the current k-th (ties by id may still enter).
  std::pair<double, Index> stack[2 * 64 + 4];
  int top = 0;
  stack[top++] = { 0.0, 0 };
  while (top > 0)
  {
    const auto entry = stack[--top];
    const Node& node = this->Nodes[entry.second];
    // Nothing nearer than the k-th, nor as near with a smaller id, can be in the node.
    if (best.Full() &&
      (entry.first > best.Worst() || (entry.first == best.Worst() && node.MinId > best.WorstId())))
    {
      continue;
    }
    if (node.Left < 0)
    {
      // Identical points share one distance: only the k smallest ids (and the excluded
      // one) can enter.
      const Index last = node.Coincident ? std::min<Index>(node.End, node.Begin + k + 1) : node.End;
      for (Index q = node.Begin; q < last; ++q)
      {
        const Index i = this->Order[q];
        if (i == exclude)
        {
          continue;
        }
        const double* y = this->Points + 3 * static_cast<std::size_t>(i);
        const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
        best.Offer(dx * dx + dy * dy + dz * dz, i);
      }
      continue;
    }
    const Node& l = this->Nodes[node.Left];
    const Node& r = this->Nodes[node.Right];
    const double dl = BoxDistance2(x, l.Lo, l.Hi), dr = BoxDistance2(x, r.Lo, r.Hi);
    // Push the farther first so the nearer is visited next.
    if (dl <= dr)
    {
      stack[top++] = { dr, node.Right };
      stack[top++] = { dl, node.Left };
    }
    else
    {
      stack[top++] = { dl, node.Left };
      stack[top++] = { dr, node.Right };
    }
  }
  return best.Write(ids, d2);
}

//------------------------------------------------------------------------------
void PointKdTree::FindWithinRadius(const double* x, Index exclude, double r2,
  std::vector<std::pair<double, Index>>& out) const
{
  if (this->Nodes.empty())
  {
    return;
  }
  Index stack[2 * 64 + 4];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    if (BoxDistance2(x, node.Lo, node.Hi) > r2)
    {
      continue;
    }
    if (node.Left >= 0)
    {
      stack[top++] = node.Left;
      stack[top++] = node.Right;
      continue;
    }
    for (Index q = node.Begin; q < node.End; ++q)
    {
      const Index i = this->Order[q];
      const double* y = this->Points + 3 * static_cast<std::size_t>(i);
      const double dx = y[0] - x[0], dy = y[1] - x[1], dz = y[2] - x[2];
      const double d = dx * dx + dy * dy + dz * dz;
      if (i != exclude && d <= r2)
      {
        out.emplace_back(d, i);
      }
    }
  }
}
} // namespace solt
