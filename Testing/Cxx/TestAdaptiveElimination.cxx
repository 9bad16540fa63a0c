// SPDX-License-Identifier: BSD-3-Clause
// solt::AdaptiveElimination (feature-aware weighted elimination): exactly the target,
// no candidate kept within the exclusion of a fixed sample, pairs of kept candidates not
// closer than a share of their spacing, and the same set whatever the ranges the lists
// and the rounds are split into, on which threads, on the grid's cells and on the k-d
// tree fallback (unbalanced cells); MinimumDistance is the result's exact smallest pair
// distance.
#include "AdaptiveElimination.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>
#include <thread>
#include <vector>

namespace
{
using Index = solt::AdaptiveElimination::Index;
using ParallelFor = solt::SampleElimination::ParallelFor;

// A unit square with fixed samples along y = 0.5 every `step` (default 0.01) and random
// candidates; sigma 0.02 within 0.05 of that line, 0.04 beyond. `outlier`: one more fixed
// sample 1e7 away, which makes the grid's cells so coarse that the k-d tree is used.
struct Problem
{
  std::vector<double> Points, Sigma;
  Index F = 0, M = 0;

  Problem(Index m, bool outlier, double step = 0.01)
  {
    const int steps = static_cast<int>(std::lround(1.0 / step));
    for (int k = 0; k <= steps; ++k)
    {
      this->Points.insert(this->Points.end(), { step * k, 0.5, 0.0 });
      this->Sigma.push_back(0.02);
    }
    if (outlier)
    {
      this->Points.insert(this->Points.end(), { 1e7, 0.5, 0.0 });
      this->Sigma.push_back(0.02);
    }
    this->F = static_cast<Index>(this->Sigma.size());
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (Index i = 0; i < m; ++i)
    {
      const double x = u(random), y = u(random);
      this->Points.insert(this->Points.end(), { x, y, 0.0 });
      this->Sigma.push_back(std::abs(y - 0.5) < 0.05 ? 0.02 : 0.04);
    }
    this->M = m;
  }

  const double* Candidate(Index c) const
  {
    return &this->Points[3 * static_cast<std::size_t>(this->F + c)];
  }
};

double Distance(const double* a, const double* b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Ranges of `chunk` items, the last first, on the calling thread.
ParallelFor Reversed(Index chunk)
{
  return [chunk](Index n, const std::function<void(Index, Index)>& f) {
    for (Index b = (n - 1) / chunk * chunk; b >= 0; b -= chunk)
    {
      f(b, std::min(n, b + chunk));
    }
  };
}

// Two halves on two threads.
void TwoThreads(Index n, const std::function<void(Index, Index)>& f)
{
  std::thread other([&] { f(n / 2, n); });
  f(0, n / 2);
  other.join();
}

std::vector<Index> Run(const Problem& p, Index target, const ParallelFor& parallelFor,
  Index listChunk, double listFactor = 1.0, bool passes = true, double* alpha = nullptr)
{
  solt::AdaptiveElimination elimination(
    p.Points.data(), p.F, p.M, p.Sigma.data(), parallelFor, listFactor);
  elimination.SetDistancePasses(passes);
  for (Index b = (p.M - 1) / listChunk * listChunk; b >= 0; b -= listChunk)
  {
    elimination.BuildNeighbors(b, std::min(p.M, b + listChunk));
  }
  auto kept = elimination.Eliminate(target, 0.75);
  if (alpha)
  {
    *alpha = elimination.GetPassDistance();
  }
  return kept;
}

struct Spacing
{
  double ClosestPair = HUGE_VAL; // of kept candidates, in sigma_ij
  double Uniformity = 0.0;       // 1 - std / mean of the kept candidates' nearest d / sigma_ij
};

Spacing ExpectContract(const Problem& p, Index target, const std::vector<Index>& kept)
{
  Spacing spacing;
  std::vector<double> nearest(kept.size(), HUGE_VAL);
  EXPECT_EQ(static_cast<Index>(kept.size()), target);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  double closestFixed = HUGE_VAL, closestPair = HUGE_VAL;
  for (std::size_t k = 0; k < kept.size(); ++k)
  {
    const Index c = kept[k];
    const double sc = p.Sigma[p.F + c];
    for (Index f = 0; f < p.F; ++f)
    {
      const double d = Distance(p.Candidate(c), &p.Points[3 * static_cast<std::size_t>(f)]);
      closestFixed = std::min(closestFixed, d / std::min(sc, p.Sigma[f]));
      nearest[k] = std::min(nearest[k], d / std::min(sc, p.Sigma[f]));
    }
    for (std::size_t l = 0; l < kept.size(); ++l)
    {
      const Index o = kept[l];
      const double q = Distance(p.Candidate(c), p.Candidate(o)) / std::min(sc, p.Sigma[p.F + o]);
      if (l != k)
      {
        nearest[k] = std::min(nearest[k], q);
      }
      if (l > k)
      {
        closestPair = std::min(closestPair, q);
      }
    }
  }
  EXPECT_GE(closestFixed, 0.75);
  EXPECT_GT(closestPair, 0.35);
  double sum = 0.0, sum2 = 0.0;
  for (const double d : nearest)
  {
    sum += d;
    sum2 += d * d;
  }
  const double n = std::max<double>(1.0, static_cast<double>(nearest.size()));
  const double mean = sum / n;
  spacing.ClosestPair = closestPair;
  spacing.Uniformity = 1.0 - std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
  std::cout << "closest kept candidate to a fixed sample " << closestFixed
            << " sigma, closest kept pair " << closestPair << " sigma, uniformity "
            << spacing.Uniformity << "\n";
  return spacing;
}

void ExpectSameForAnySplit(bool outlier, double listFactor = 1.0, bool passes = true)
{
  const Problem p(12000, outlier);
  const Index target = 1500;
  const auto reference = Run(p, target, {}, p.M, listFactor, passes);
  ExpectContract(p, target, reference);
  EXPECT_EQ(Run(p, target, Reversed(13), 997, listFactor, passes), reference);
  EXPECT_EQ(Run(p, target, Reversed(1000), 1, listFactor, passes), reference);
  EXPECT_EQ(Run(p, target, TwoThreads, 5000, listFactor, passes), reference);
}
// The smallest distance between two of the fixed samples and the kept candidates, by
// brute force, against MinimumDistance (which must prove it here: -1 fails).
void ExpectExactMinimumDistance(const Problem& p, Index target)
{
  solt::AdaptiveElimination elimination(p.Points.data(), p.F, p.M, p.Sigma.data(), TwoThreads);
  elimination.BuildNeighbors(0, p.M);
  const auto kept = elimination.Eliminate(target, 0.75);
  std::vector<const double*> left;
  for (Index f = 0; f < p.F; ++f)
  {
    left.push_back(&p.Points[3 * static_cast<std::size_t>(f)]);
  }
  for (const Index c : kept)
  {
    left.push_back(p.Candidate(c));
  }
  double smallest = HUGE_VAL;
  for (std::size_t a = 0; a < left.size(); ++a)
  {
    for (std::size_t b = a + 1; b < left.size(); ++b)
    {
      smallest = std::min(smallest, Distance(left[b], left[a]));
    }
  }
  EXPECT_EQ(elimination.MinimumDistance(), smallest);
  std::cout << "smallest pair distance " << smallest << "\n";
}
} // namespace

TEST(AdaptiveElimination, SameForAnyRangesAndThreads)
{
  ExpectSameForAnySplit(false);
}

TEST(AdaptiveElimination, UnbalancedCellsGoThroughTheTreeWithTheSameContract)
{
  ExpectSameForAnySplit(true);
}

TEST(AdaptiveElimination, SameForAnySplitWithShortListsAndWithoutPasses)
{
  // The resampler's lists (ListFactorFor 8 candidates per point, 0.79 sigma_ij), on the
  // cells and on the tree; and the weighted elimination alone.
  const double listFactor = solt::AdaptiveElimination::ListFactorFor(8.0, 0.75);
  EXPECT_NEAR(listFactor, 1.1 * (0.800 - 0.348 / 8.0), 1e-12);
  ExpectSameForAnySplit(false, listFactor);
  ExpectSameForAnySplit(true, listFactor);
  ExpectSameForAnySplit(false, 1.0, false);
}

TEST(AdaptiveElimination, DistancePassesRaiseTheClosestPairAndTheUniformity)
{
  // A pass keeps no pair closer than its alpha and the weighted elimination after it only
  // removes: the closest pair of the result is at least that, where the weighted
  // elimination of the whole surplus leaves closer pairs and a less even spacing.
  const Problem p(12000, false);
  const Index target = 1500;
  const double listFactor = solt::AdaptiveElimination::ListFactorFor(8.0, 0.75);
  double alpha = 0.0, none = -1.0;
  const Spacing with =
    ExpectContract(p, target, ::Run(p, target, TwoThreads, 4000, listFactor, true, &alpha));
  const Spacing without =
    ExpectContract(p, target, ::Run(p, target, TwoThreads, 4000, 1.0, false, &none));
  std::cout << "pass distance " << alpha << " sigma\n";
  EXPECT_GT(alpha, 0.5);
  EXPECT_EQ(none, 0.0);
  EXPECT_GE(with.ClosestPair, alpha * (1.0 - 1e-6));
  EXPECT_GT(with.ClosestPair, without.ClosestPair);
  EXPECT_GT(with.Uniformity, without.Uniformity);
}

TEST(AdaptiveElimination, MinimumDistanceIsTheExactSmallestPairDistance)
{
  // With fixed samples 0.03 apart the closest pair is two kept candidates (0.0117: only
  // the lists can prove it); with fixed samples 0.01 and 0.005 apart it is two of those
  // (their own grid proves it).
  ExpectExactMinimumDistance(Problem(12000, false), 1500);
  ExpectExactMinimumDistance(Problem(12000, false, 0.03), 1500);
  ExpectExactMinimumDistance(Problem(12000, false, 0.005), 1500);
}
