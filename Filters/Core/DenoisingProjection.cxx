// SPDX-License-Identifier: BSD-3-Clause
#include "DenoisingProjection.h"

#include "Execution.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace solt
{
namespace
{
constexpr int MaxNeighbors = 128;
constexpr int MinNeighbors = 10; // fewer points than that: a quadric is not determined
constexpr int SeedNeighbors = 16; // nearest points that measure the local spacing
constexpr double MaxMoveRatio = 0.25; // largest accepted move, in units of r_K
constexpr double MoveFactor = 3.0;    // largest accepted move, in noise scales
constexpr int KernelLevels = 3;        // K, K / 2, K / 4 nearest
constexpr double LevelKernelRatio = 2.0 / 3.0; // KernelFactor of each narrower level

//------------------------------------------------------------------------------
// The quadric MLS fit at x of the count points ids (squared distances d2, all <= r2, the
// kernel's squared radius): *move gets the move onto the fit (data units), *misfit the
// weighted RMS residual, *radius sqrt(r2). False when the fit is degenerate.
bool FitQuadric(const double* points, const double* x, const PointGrid::Index* ids,
  const double* d2, int count, double r2, double kernel, double* move, double* misfit,
  double* radius)
{
  if (!(r2 > 0.0) || !std::isfinite(r2))
  {
    return false;
  }
  const double r = std::sqrt(r2);
  double X[MaxNeighbors][3], w[MaxNeighbors];
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double sw = 0.0;
  for (int i = 0; i < count; ++i)
  {
    const double* y = points + 3 * static_cast<std::size_t>(ids[i]);
    for (int k = 0; k < 3; ++k)
    {
      X[i][k] = (y[k] - x[k]) / r;
    }
    w[i] = std::exp(-kernel * d2[i] / r2);
    c += w[i] * Eigen::Map<const Eigen::Vector3d>(X[i]);
    sw += w[i];
  }
  c /= sw;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < count; ++i)
  {
    const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(X[i]) - c;
    cov.noalias() += w[i] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov);
  if (!(eig.eigenvalues()[1] > 1e-12 * sw))
  {
    return false; // collinear or coincident points: no plane
  }
  const Eigen::Vector3d n = eig.eigenvectors().col(0);
  const Eigen::Vector3d t1 = eig.eigenvectors().col(2);
  const Eigen::Vector3d t2 = eig.eigenvectors().col(1);
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  // The normal equations' upper triangle, accumulated by hand (21 products per point).
  double up[21] = { 0.0 }, bb[6] = { 0.0 }, hh = 0.0;
  for (int i = 0; i < count; ++i)
  {
    const Eigen::Map<const Eigen::Vector3d> p(X[i]);
    const double u = p.dot(t1), v = p.dot(t2), h = p.dot(n);
    const double f[6] = { 1.0, u, v, u * u, u * v, v * v };
    int e = 0;
    for (int r = 0; r < 6; ++r)
    {
      const double wf = w[i] * f[r];
      bb[r] += wf * h;
      for (int c = r; c < 6; ++c)
      {
        up[e++] += wf * f[c];
      }
    }
    hh += w[i] * h * h;
  }
  Eigen::Matrix<double, 6, 6> A;
  Vector6 b;
  for (int r = 0, e = 0; r < 6; ++r)
  {
    b[r] = bb[r];
    for (int c = r; c < 6; ++c, ++e)
    {
      A(r, c) = A(c, r) = up[e];
    }
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>, Eigen::Upper> ldlt(A);
  const Vector6 d = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(d.minCoeff() > 1e-10 * d.maxCoeff()))
  {
    return false;
  }
  const Vector6 a = ldlt.solve(b);
  // Weighted RSS = h'Wh - b'a at the least-squares solution.
  const double rss = std::max(0.0, hh - b.dot(a));
  for (int k = 0; k < 3; ++k)
  {
    move[k] = a[0] * r * n[k];
  }
  *misfit = std::sqrt(rss / sw) * r;
  *radius = r;
  return std::isfinite(*misfit) && std::isfinite(a[0]);
}
} // namespace

//------------------------------------------------------------------------------
DenoisingProjection::DenoisingProjection(
  const double* points, Index n, const DenoisingProjectionOptions& options)
  : Points(points)
  , N(n)
  , Options(options)
{
  this->Options.Neighbors = std::clamp(options.Neighbors, MinNeighbors, MaxNeighbors);
  this->Options.KernelFactor = std::isfinite(options.KernelFactor)
    ? std::clamp(options.KernelFactor, 0.5, 20.0)
    : DenoisingProjectionOptions().KernelFactor;
  this->Options.MisfitFactor = std::isfinite(options.MisfitFactor)
    ? std::clamp(options.MisfitFactor, 0.0, 10.0)
    : DenoisingProjectionOptions().MisfitFactor;
  this->Options.NoiseScale =
    std::isfinite(options.NoiseScale) ? std::max(0.0, options.NoiseScale) : 0.0;
  if (n > 0)
  {
    this->Grid.reset(new PointGrid(points, n));
  }
}

//------------------------------------------------------------------------------
DenoisingProjection::~DenoisingProjection() = default;

//------------------------------------------------------------------------------
void DenoisingProjection::Reset(std::int64_t count)
{
  this->Moves.assign(3 * static_cast<std::size_t>(count), 0.0);
  this->Misfits.assign(static_cast<std::size_t>(count), -1.0);
}

//------------------------------------------------------------------------------
int DenoisingProjection::Gather(const double* x, Index* ids, double* d2, double* r2,
  std::vector<std::pair<double, Index>>& scratch) const
{
  // The SeedNeighbors nearest give the local spacing; the points within the radius that
  // holds Neighbors of them at that density are collected (no top-K insertion) and, when
  // more, the Neighbors nearest of those kept.
  const int seed = this->Grid->FindKNearest(x, -1, SeedNeighbors, ids, d2);
  if (seed < SeedNeighbors || !(d2[seed - 1] > 0.0))
  {
    return 0;
  }
  *r2 = d2[seed - 1] * this->Options.Neighbors / SeedNeighbors;
  scratch.clear();
  this->Grid->CollectWithinRadius(x, -1, std::sqrt(*r2), scratch);
  // Ordered by (squared distance, coordinates), never by id or grid order, so that the fit
  // sums in the same order for a permuted cloud.
  const double* pts = this->Points;
  const auto before = [pts](const std::pair<double, Index>& a, const std::pair<double, Index>& b) {
    if (a.first != b.first)
    {
      return a.first < b.first;
    }
    const double* pa = pts + 3 * static_cast<std::size_t>(a.second);
    const double* pb = pts + 3 * static_cast<std::size_t>(b.second);
    return std::lexicographical_compare(pa, pa + 3, pb, pb + 3);
  };
  const std::size_t k = std::min<std::size_t>(scratch.size(), this->Options.Neighbors);
  if (k < scratch.size())
  {
    std::nth_element(scratch.begin(), scratch.begin() + (k - 1), scratch.end(), before);
    *r2 = scratch[k - 1].first;
  }
  std::sort(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k), before);
  for (std::size_t i = 0; i < k; ++i)
  {
    d2[i] = scratch[i].first;
    ids[i] = scratch[i].second;
  }
  return static_cast<int>(k);
}

//------------------------------------------------------------------------------
void DenoisingProjection::Fit(
  const double* samples, const std::uint8_t* fixed, std::int64_t begin, std::int64_t end)
{
  const double misfitLimit = this->Options.MisfitFactor * this->Options.NoiseScale;
  const double moveLimit = MoveFactor * this->Options.NoiseScale;
  if (!this->Grid || this->N < MinNeighbors || !(misfitLimit > 0.0))
  {
    return;
  }
  Index ids[MaxNeighbors];
  double d2[MaxNeighbors];
  std::vector<std::pair<double, Index>> scratch;
  for (std::int64_t s = begin; s < end; ++s)
  {
    const double* x = samples + 3 * static_cast<std::size_t>(s);
    double* move = this->Moves.data() + 3 * static_cast<std::size_t>(s);
    if ((fixed && fixed[s]) || !std::isfinite(x[0] + x[1] + x[2]))
    {
      continue;
    }
    double r2 = 0.0;
    int count = this->Gather(x, ids, d2, &r2, scratch);
    // The widest kernel whose fit explains its points to within the noise; the narrower
    // ones keep the points within 1/sqrt(2) of the radius (about half of them).
    double kernel = this->Options.KernelFactor;
    for (int level = 0; level < KernelLevels && count >= MinNeighbors; ++level)
    {
      double misfit = 0.0, radius = 0.0;
      if (FitQuadric(this->Points, x, ids, d2, count, r2, kernel, move, &misfit, &radius) &&
        misfit <= misfitLimit &&
        std::sqrt(move[0] * move[0] + move[1] * move[1] + move[2] * move[2]) <=
          std::min(moveLimit, MaxMoveRatio * radius))
      {
        this->Misfits[s] = misfit;
        break;
      }
      std::fill_n(move, 3, 0.0);
      r2 *= 0.5;
      int kept = 0;
      for (int i = 0; i < count; ++i)
      {
        if (d2[i] <= r2)
        {
          ids[kept] = ids[i];
          d2[kept++] = d2[i];
        }
      }
      count = kept;
      kernel *= LevelKernelRatio;
    }
  }
}

//------------------------------------------------------------------------------
std::int64_t DenoisingProjection::Apply(double* samples, std::int64_t count)
{
  this->Moved = 0;
  for (std::int64_t s = 0; s < count; ++s)
  {
    if (this->Misfits[s] < 0.0)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      samples[3 * s + k] += this->Moves[3 * static_cast<std::size_t>(s) + k];
    }
    ++this->Moved;
  }
  return this->Moved;
}

//------------------------------------------------------------------------------
bool DenoisingProjection::Run(const Execution& execution, double* samples,
  const std::uint8_t* fixed, std::int64_t count, double p0, double p1)
{
  this->Reset(count);
  if (!execution.BatchedFor(count, p0, p1, [&](std::int64_t b, std::int64_t e) {
        this->Fit(samples, fixed, b, e);
      }))
  {
    return false;
  }
  this->Apply(samples, count);
  execution.Report(p1);
  return true;
}
} // namespace solt
