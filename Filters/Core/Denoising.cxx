// SPDX-License-Identifier: BSD-3-Clause
#include "Denoising.h"

#include "Execution.h"
#include "Vector3.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace solt
{
namespace
{
constexpr int MaxSamples = 65;          // p and at most 64 neighbours
constexpr int MinSamples = 6;           // p and 5 neighbours: fewer, p stays
constexpr int QuadricSamples = 10;      // fewer: always a plane
constexpr int MinGroupSize = 4;         // neighbours on each side of a crease
constexpr int RobustPasses = 1;         // Tukey refits after the plain fit
constexpr int SplitRounds = 3;          // reassignments of the two crease groups
constexpr double TukeyCut = 4.685;      // Tukey biweight cut, in MAD scales
constexpr double MadToSigma = 1.4826;   // MAD to standard deviation (Gaussian)
constexpr double ScaleFloor = 1e-6;     // residual scale floor (units of r_k)
constexpr double FCritical = 1.0;       // F test of quadric against plane (see Denoising.h)
constexpr double CreaseNoise = 2.0;     // crease candidate: plain quadric scale / noise scale
constexpr double CreaseScaleRatio = 0.7; // crease: two-plane scale / plain quadric scale
constexpr double MisfitFactor = 1.5;    // fits with residual scales above this x noise: no move

enum Order
{
  PLANE = 1,
  QUADRIC = 2,
  SIGNIFICANT = 3 // the quadric when the F test finds it significant, else the plane
};

// p's neighbourhood in units of r_k, relative to p: sample 0 is p itself (the origin).
struct Local
{
  int Count = 0;
  double R = 0.0; // r_k, the distance to the farthest usable neighbour
  double X[MaxSamples][3];
  const double* Normal[MaxSamples]; // the samples' unit normals (null when none)
};

// A plane through C with unit normal M, its robust residual scale and sample count.
struct Plane
{
  double C[3] = { 0.0, 0.0, 0.0 };
  double M[3] = { 0.0, 0.0, 1.0 };
  double Scale = 0.0;
  int Count = 0;
  bool Ok = false;
};

//------------------------------------------------------------------------------
// 1.4826 x the median of |r_i| over the samples with w_i > 0 (at least ScaleFloor).
double RobustScale(const double* r, const double* w, int count)
{
  double a[MaxSamples];
  int m = 0;
  for (int i = 0; i < count; ++i)
  {
    if (w[i] > 0.0)
    {
      a[m++] = std::fabs(r[i]);
    }
  }
  if (m == 0)
  {
    return ScaleFloor;
  }
  std::nth_element(a, a + m / 2, a + m);
  return std::max(ScaleFloor, MadToSigma * a[m / 2]);
}

//------------------------------------------------------------------------------
// Tukey biweights w_i = w0_i (1 - (r_i / c)^2)^2 for |r_i| < c = TukeyCut x scale, else 0.
void TukeyWeights(const double* r, const double* w0, int count, double scale, double* w)
{
  const double c = TukeyCut * scale;
  for (int i = 0; i < count; ++i)
  {
    const double t = r[i] / c;
    w[i] = std::fabs(t) < 1.0 ? w0[i] * (1.0 - t * t) * (1.0 - t * t) : 0.0;
  }
}

//------------------------------------------------------------------------------
// Two unit vectors t1, t2 completing n to an orthonormal frame.
void Frame(const double* n, double* t1, double* t2)
{
  const double a[3] = { std::fabs(n[0]) < 0.9 ? 1.0 : 0.0, std::fabs(n[0]) < 0.9 ? 0.0 : 1.0,
    0.0 };
  vector3::Cross(n, a, t1);
  const double l = std::sqrt(vector3::Dot(t1, t1));
  for (int c = 0; c < 3; ++c)
  {
    t1[c] /= l;
  }
  vector3::Cross(n, t1, t2);
}

//------------------------------------------------------------------------------
// The passes of FitHeightField with M basis functions (3: plane, 6: quadric) on the rows
// phi of the samples, heights h: a plain weighted fit, then FitPasses - 1 refits with
// Tukey weights. False when singular.
template <int M>
bool FitPasses(int count, const double (*phi)[6], const double* h, const double* w0,
  double* a0, double* scale, double* robustScale)
{
  using Vector = Eigen::Matrix<double, M, 1>;
  double r[MaxSamples], w[MaxSamples];
  std::copy_n(w0, count, w);
  Vector coef = Vector::Zero();
  bool solved = false;
  for (int pass = 0; pass < RobustPasses + 1; ++pass)
  {
    Eigen::Matrix<double, M, M> A = Eigen::Matrix<double, M, M>::Zero();
    Vector b = Vector::Zero();
    int used = 0;
    for (int i = 0; i < count; ++i)
    {
      if (w[i] > 0.0)
      {
        ++used;
        const Eigen::Map<const Vector> f(phi[i]);
        A.template selfadjointView<Eigen::Upper>().rankUpdate(f, w[i]);
        b.noalias() += (w[i] * h[i]) * f;
      }
    }
    if (used <= M)
    {
      break; // too few samples left: keep the previous pass
    }
    const Eigen::LDLT<Eigen::Matrix<double, M, M>, Eigen::Upper> ldlt(A);
    const Vector d = ldlt.vectorD();
    if (ldlt.info() != Eigen::Success || !(d.minCoeff() > 1e-10 * d.maxCoeff()))
    {
      break;
    }
    coef = ldlt.solve(b);
    solved = true;
    if (pass == RobustPasses && !robustScale)
    {
      break; // the last pass's residuals are not asked for
    }
    for (int i = 0; i < count; ++i)
    {
      r[i] = h[i] - Eigen::Map<const Vector>(phi[i]).dot(coef);
    }
    const double passScale = RobustScale(r, w0, count);
    if (pass == 0)
    {
      *scale = passScale;
    }
    if (robustScale)
    {
      *robustScale = passScale;
    }
    TukeyWeights(r, w0, count, passScale, w);
  }
  *a0 = coef[0];
  return solved;
}

//------------------------------------------------------------------------------
// The F test of the plain weighted fits: does the quadric explain significantly more than
// the plane ((RSS_plane - RSS_quadric) / 3 over RSS_quadric / (n - 6) above FCritical)?
bool QuadricIsSignificant(int count, const double (*phi)[6], const double* h, const double* w0)
{
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  double hh = 0.0, n = 0.0;
  for (int i = 0; i < count; ++i)
  {
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> f(phi[i]);
    A.selfadjointView<Eigen::Upper>().rankUpdate(f, w0[i]);
    b.noalias() += (w0[i] * h[i]) * f;
    hh += w0[i] * h[i] * h[i];
    n += w0[i] > 0.0;
  }
  if (n <= 7)
  {
    return false;
  }
  const Eigen::Matrix3d A3 = A.topLeftCorner<3, 3>().selfadjointView<Eigen::Upper>();
  const Eigen::Matrix<double, 6, 6> A6 = A.selfadjointView<Eigen::Upper>();
  const Eigen::LDLT<Eigen::Matrix3d> plane(A3);
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> quadric(A6);
  const Eigen::Matrix<double, 6, 1> d = quadric.vectorD();
  if (quadric.info() != Eigen::Success || !(d.minCoeff() > 1e-10 * d.maxCoeff()))
  {
    return false;
  }
  // RSS = h'Wh - b'x for the least-squares solution x.
  const double rss3 = hh - b.head<3>().dot(plane.solve(b.head<3>()));
  const double rss6 = std::max(hh - b.dot(quadric.solve(b)), 1e-300);
  return (rss3 - rss6) / 3.0 > FCritical * rss6 / (n - 6.0);
}

//------------------------------------------------------------------------------
// Weighted least-squares height field h = a0 + a1 u + a2 v (+ a3 u^2 + a4 uv + a5 v^2 for the
// quadric; `order` is an Order) of the samples (weights w0, 0 = unused), in the frame (t1, t2, n)
// at the origin, refitted with Tukey weights. Returns false when singular; *a0 gets the height at
// the origin, *scale the residual scale of the plain (first) fit, *robustScale that of the last.
bool FitHeightField(const Local& L, const double* n, const double* w0, int order, double* a0,
  double* scale, double* robustScale)
{
  double t1[3], t2[3];
  Frame(n, t1, t2);
  double phi[MaxSamples][6], h[MaxSamples];
  for (int i = 0; i < L.Count; ++i)
  {
    const double u = vector3::Dot(L.X[i], t1), v = vector3::Dot(L.X[i], t2);
    const double row[6] = { 1.0, u, v, u * u, u * v, v * v };
    std::copy_n(row, 6, phi[i]);
    h[i] = vector3::Dot(L.X[i], n);
  }
  if (order == SIGNIFICANT)
  {
    order = QuadricIsSignificant(L.Count, phi, h, w0) ? QUADRIC : PLANE;
  }
  return order == QUADRIC ? FitPasses<6>(L.Count, phi, h, w0, a0, scale, robustScale)
                    : FitPasses<3>(L.Count, phi, h, w0, a0, scale, robustScale);
}

//------------------------------------------------------------------------------
// The plane of the samples i >= 1 with group[i] == g (PCA), refined by two Tukey passes
// on the distances when robust.
Plane FitGroupPlane(const Local& L, const std::uint8_t* group, int g, bool robust)
{
  Plane plane;
  double w0[MaxSamples], w[MaxSamples], r[MaxSamples];
  for (int i = 0; i < L.Count; ++i)
  {
    w0[i] = w[i] = (i > 0 && group[i] == g) ? 1.0 : 0.0;
    plane.Count += i > 0 && group[i] == g;
  }
  if (plane.Count < 3)
  {
    return plane;
  }
  for (int pass = 0; pass < (robust ? 3 : 1); ++pass)
  {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double sw = 0.0;
    for (int i = 0; i < L.Count; ++i)
    {
      c += w[i] * Eigen::Map<const Eigen::Vector3d>(L.X[i]);
      sw += w[i];
    }
    if (!(sw > 0.0))
    {
      break;
    }
    c /= sw;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int i = 0; i < L.Count; ++i)
    {
      const Eigen::Vector3d d = Eigen::Map<const Eigen::Vector3d>(L.X[i]) - c;
      cov.noalias() += w[i] * d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    const Eigen::Vector3d m = eig.eigenvectors().col(0);
    std::copy_n(c.data(), 3, plane.C);
    std::copy_n(m.data(), 3, plane.M);
    plane.Ok = true;
    for (int i = 0; i < L.Count; ++i)
    {
      r[i] = (Eigen::Map<const Eigen::Vector3d>(L.X[i]) - c).dot(m);
    }
    plane.Scale = RobustScale(r, w0, L.Count);
    TukeyWeights(r, w0, L.Count, plane.Scale, w);
  }
  return plane;
}

//------------------------------------------------------------------------------
// |(x - C) . M|: the distance of a sample to a plane.
double PlaneDistance(const Plane& plane, const double* x)
{
  double d[3];
  vector3::Sub(x, plane.C, d);
  return std::fabs(vector3::Dot(d, plane.M));
}

//------------------------------------------------------------------------------
// Splits the neighbours (samples i >= 1) in two groups on either side of a crease:
// seeded by the two most different normals, then three times reassigned to the nearer
// of the groups' planes. Returns false when a group becomes too small.
bool SplitNeighbors(const Local& L, const double* np, std::uint8_t* group, Plane* planes)
{
  int s1 = -1, s2 = -1;
  double lowest = 2.0;
  for (int i = 1; i < L.Count; ++i)
  {
    const double c = L.Normal[i] ? std::fabs(vector3::Dot(np, L.Normal[i])) : 2.0;
    if (c < lowest)
    {
      lowest = c;
      s1 = i;
    }
  }
  lowest = 2.0;
  for (int i = 1; i < L.Count && s1 > 0; ++i)
  {
    const double c = L.Normal[i] ? std::fabs(vector3::Dot(L.Normal[s1], L.Normal[i])) : 2.0;
    if (c < lowest)
    {
      lowest = c;
      s2 = i;
    }
  }
  if (s2 <= 0)
  {
    return false;
  }
  group[0] = 0;
  for (int i = 1; i < L.Count; ++i)
  {
    group[i] = L.Normal[i] && std::fabs(vector3::Dot(L.Normal[s1], L.Normal[i])) <
        std::fabs(vector3::Dot(L.Normal[s2], L.Normal[i]));
  }
  for (int round = 0; round < SplitRounds; ++round)
  {
    planes[0] = FitGroupPlane(L, group, 0, false);
    planes[1] = FitGroupPlane(L, group, 1, false);
    if (!planes[0].Ok || !planes[1].Ok)
    {
      return false;
    }
    for (int i = 1; i < L.Count; ++i)
    {
      group[i] = PlaneDistance(planes[1], L.X[i]) < PlaneDistance(planes[0], L.X[i]);
    }
  }
  planes[0] = FitGroupPlane(L, group, 0, true);
  planes[1] = FitGroupPlane(L, group, 1, true);
  return planes[0].Ok && planes[1].Ok;
}

//------------------------------------------------------------------------------
// Gaussian weights on the distance to p (r_k = 1): exp(-|x|^2), in [0.37, 1].
void DistanceWeights(const Local& L, double* w)
{
  for (int i = 0; i < L.Count; ++i)
  {
    w[i] = std::exp(-vector3::Dot(L.X[i], L.X[i]));
  }
}
//------------------------------------------------------------------------------
// p's usable neighbourhood at the positions xyz (normals: 3 per point, zero when none),
// relative to p in units of r_k. Returns false with fewer than MinSamples samples.
bool GatherLocal(const double* xyz, const double* normals, const Neighborhoods& nbrs,
  const std::uint8_t* excluded, Index p, Local& L)
{
  const double* x = xyz + 3 * static_cast<std::size_t>(p);
  L.Count = 1;
  L.R = 0.0;
  std::fill_n(L.X[0], 3, 0.0);
  L.Normal[0] = normals + 3 * static_cast<std::size_t>(p);
  for (std::int64_t j = nbrs.Offsets[p]; j < nbrs.Offsets[p + 1] && L.Count < MaxSamples; ++j)
  {
    const Index q = nbrs.Ids[j];
    if (q == p || (excluded && excluded[q]))
    {
      continue;
    }
    vector3::Sub(xyz + 3 * static_cast<std::size_t>(q), x, L.X[L.Count]);
    const double* nq = normals + 3 * static_cast<std::size_t>(q);
    L.Normal[L.Count] = vector3::Dot(nq, nq) > 0.0 ? nq : nullptr;
    L.R = std::max(L.R, std::sqrt(vector3::Dot(L.X[L.Count], L.X[L.Count])));
    ++L.Count;
  }
  if (L.Count < MinSamples || !(L.R > 0.0))
  {
    return false;
  }
  for (int i = 1; i < L.Count; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      L.X[i][c] /= L.R;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Crease candidates: the neighbours' normals (sign-free) spread at least as much as two
// equal groups cosCrease apart would (second eigenvalue of sum n n^T over its trace at
// least sin^2(angle / 2) / 2).
bool NormalsSpread(const Local& L, double cosCrease)
{
  Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
  for (int i = 0; i < L.Count; ++i)
  {
    if (L.Normal[i])
    {
      const Eigen::Map<const Eigen::Vector3d> nq(L.Normal[i]);
      T.noalias() += nq * nq.transpose();
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(T, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()[1] > 0.25 * (1.0 - cosCrease) * T.trace();
}

//------------------------------------------------------------------------------
// The one-sided move at a crease: a robust plane fit of p and the group of `planes` whose
// plane leaves p the smaller residual, in that plane's frame (p lies at the border of its
// side's samples, where a quadric would extrapolate). False when that fit's residual
// scale exceeds misfit.
bool OneSidedMove(const Local& L, const double* w0, const std::uint8_t* group,
  const Plane* planes, double misfit, double* move)
{
  const int g = PlaneDistance(planes[1], L.X[0]) < PlaneDistance(planes[0], L.X[0]) ? 1 : 0;
  const Plane& side = planes[g];
  double w1[MaxSamples];
  for (int i = 0; i < L.Count; ++i)
  {
    w1[i] = (i == 0 || group[i] == g) ? w0[i] : 0.0;
  }
  double a0 = 0.0, plain = 0.0, robust = 0.0;
  if (!FitHeightField(L, side.M, w1, PLANE, &a0, &plain, &robust))
  {
    a0 = vector3::Dot(side.C, side.M); // the group plane's height at p
    robust = side.Scale;
  }
  for (int c = 0; c < 3; ++c)
  {
    move[c] = a0 * side.M[c];
  }
  return robust <= misfit;
}

//------------------------------------------------------------------------------
// The move of p (sample 0) onto its local fit, in units of r_k: the plane or quadric
// height field in p's normal frame, or at a crease the fit of p's side only (*crease set).
// misfit: the largest residual scale a fit may leave in doubtful cases (near a crease
// that is not resolved, or a one-sided fit), in units of r_k. False: p stays.
bool LocalMove(
  const Local& L, const double* np, double cosCrease, double misfit, double* move, bool* crease)
{
  double w0[MaxSamples];
  DistanceWeights(L, w0);
  const int order = L.Count >= QuadricSamples ? SIGNIFICANT : PLANE;
  double a0 = 0.0, scale = 0.0;
  if (!FitHeightField(L, np, w0, order, &a0, &scale, nullptr))
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    move[c] = a0 * np[c];
  }
  // A crease candidate: the plain fit leaves residuals well above the noise and the
  // neighbours' normals spread.
  if (scale < CreaseNoise * misfit / MisfitFactor || !NormalsSpread(L, cosCrease))
  {
    return true;
  }
  std::uint8_t group[MaxSamples];
  Plane planes[2];
  if (SplitNeighbors(L, np, group, planes) &&
    std::min(planes[0].Count, planes[1].Count) >= MinGroupSize &&
    std::fabs(vector3::Dot(planes[0].M, planes[1].M)) <= cosCrease &&
    std::max(planes[0].Scale, planes[1].Scale) < CreaseScaleRatio * scale)
  {
    *crease = true;
    return OneSidedMove(L, w0, group, planes, misfit, move);
  }
  // Not resolved as a crease (three faces at a corner, two creases in one
  // neighbourhood...): the smooth fit only when it explains the neighbourhood.
  double robust = 0.0, unused = 0.0;
  FitHeightField(L, np, w0, order, &unused, &unused, &robust);
  return robust <= misfit;
}
} // namespace

//------------------------------------------------------------------------------
Denoising::Denoising(const double* xyz, Index n, const Neighborhoods& nbrs,
  const std::uint8_t* excluded, const DenoisingOptions& options)
  : Input(xyz)
  , N(n)
  , Nbrs(nbrs)
  , Excluded(excluded)
  , Options(options)
{
  this->Options.Strength =
    std::isfinite(options.Strength) ? std::clamp(options.Strength, 0.0, MaximumStrength) : 0.0;
  this->Options.Iterations = std::clamp(options.Iterations, 0, MaximumIterations);
  this->Options.CreaseAngle = std::isfinite(options.CreaseAngle)
    ? std::clamp(options.CreaseAngle, 0.0, 90.0)
    : DenoisingOptions().CreaseAngle;
  const std::size_t n3 = 3 * static_cast<std::size_t>(n);
  this->Current.assign(xyz, xyz + n3);
  this->Next.assign(xyz, xyz + n3);
  this->Normals.assign(n3, 0.0);
  this->Spacing.assign(static_cast<std::size_t>(n), 0.0);
  this->Crease.assign(static_cast<std::size_t>(n), 0);
  this->Roughness.assign(static_cast<std::size_t>(n), -1.0);
}

//------------------------------------------------------------------------------
void Denoising::EstimateNoise()
{
  std::vector<double> r;
  r.reserve(this->Roughness.size());
  for (const double v : this->Roughness)
  {
    if (v >= 0.0)
    {
      r.push_back(v);
    }
  }
  this->NoiseScale = 0.0;
  if (!r.empty())
  {
    std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
    this->NoiseScale = r[r.size() / 2];
  }
  if (this->Iteration == 0)
  {
    this->InputNoiseScale = this->NoiseScale;
  }
}

//------------------------------------------------------------------------------
void Denoising::ComputeNormals(Index begin, Index end)
{
  for (Index p = begin; p < end; ++p)
  {
    double* normal = this->Normals.data() + 3 * static_cast<std::size_t>(p);
    std::fill_n(normal, 3, 0.0);
    this->Roughness[p] = -1.0;
    if (this->Excluded && this->Excluded[p])
    {
      continue;
    }
    const double* x = this->Current.data() + 3 * static_cast<std::size_t>(p);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    double r2 = 0.0;
    int count = 1; // p itself, at the origin
    for (std::int64_t j = this->Nbrs.Offsets[p]; j < this->Nbrs.Offsets[p + 1]; ++j)
    {
      const Index q = this->Nbrs.Ids[j];
      if (q == p || (this->Excluded && this->Excluded[q]))
      {
        continue;
      }
      const double* y = this->Current.data() + 3 * static_cast<std::size_t>(q);
      const Eigen::Vector3d d(y[0] - x[0], y[1] - x[1], y[2] - x[2]);
      sum += d;
      outer.noalias() += d * d.transpose();
      r2 = std::max(r2, d.squaredNorm());
      ++count;
    }
    if (this->Iteration == 0 && count > 1)
    {
      this->Spacing[p] = std::sqrt(3.14159265358979323846 * r2 / (count - 1));
    }
    if (count < 3 || !(r2 > 0.0))
    {
      continue;
    }
    const Eigen::Vector3d mean = sum / count;
    const Eigen::Matrix3d cov = (outer / count - mean * mean.transpose()) / r2;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    if (eig.eigenvalues()[1] > 1e-12)
    {
      std::copy_n(eig.eigenvectors().col(0).data(), 3, normal);
      this->Roughness[p] = std::sqrt(std::max(0.0, eig.eigenvalues()[0]) * r2);
    }
  }
}

//------------------------------------------------------------------------------
void Denoising::FitPoints(Index begin, Index end)
{
  const double cosCrease = std::cos(this->Options.CreaseAngle * 3.14159265358979323846 / 180.0);
  Local L;
  for (Index p = begin; p < end; ++p)
  {
    const std::size_t i = 3 * static_cast<std::size_t>(p);
    const double* np = this->Normals.data() + i;
    this->Crease[p] = 0;
    std::copy_n(this->Current.data() + i, 3, this->Next.data() + i);
    if ((this->Excluded && this->Excluded[p]) || !(vector3::Dot(np, np) > 0.0) ||
      !GatherLocal(this->Current.data(), this->Normals.data(), this->Nbrs, this->Excluded, p, L))
    {
      continue;
    }
    double move[3];
    bool crease = false;
    const bool moved =
      LocalMove(L, np, cosCrease, MisfitFactor * this->NoiseScale / L.R, move, &crease);
    this->Crease[p] = crease;
    if (!moved)
    {
      continue;
    }
    // The total move from the input, capped at Strength x s(p).
    double d[3];
    for (int c = 0; c < 3; ++c)
    {
      d[c] = this->Current[i + c] + L.R * move[c] - this->Input[i + c];
    }
    const double length = std::sqrt(vector3::Dot(d, d));
    const double cap = this->Options.Strength * this->Spacing[p];
    const double f = length > cap ? cap / length : 1.0;
    if (!std::isfinite(length))
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      this->Next[i + c] = this->Input[i + c] + f * d[c];
    }
  }
}

//------------------------------------------------------------------------------
double Denoising::GetDisplacement(Index p) const
{
  const std::size_t i = 3 * static_cast<std::size_t>(p);
  double d[3];
  vector3::Sub(this->Current.data() + i, this->Input + i, d);
  return std::sqrt(vector3::Dot(d, d));
}

//------------------------------------------------------------------------------
Index Denoising::GetNumberOfCreasePoints() const
{
  Index count = 0;
  for (const std::uint8_t c : this->Crease)
  {
    count += c;
  }
  return count;
}

//------------------------------------------------------------------------------
void Denoising::FinishIteration()
{
  std::swap(this->Current, this->Next);
  ++this->Iteration;
}

//------------------------------------------------------------------------------
bool Denoising::Run(const Execution& execution, double p0, double p1)
{
  const int iterations = this->Options.Strength > 0.0 ? this->Options.Iterations : 0;
  for (int i = 0; i < iterations; ++i)
  {
    const double a = p0 + (p1 - p0) * i / iterations;
    const double b = p0 + (p1 - p0) * (i + 1) / iterations;
    const double m = 0.5 * (a + b);
    if (!execution.BatchedFor(this->N, a, m, [this](std::int64_t s, std::int64_t e) {
          this->ComputeNormals(static_cast<Index>(s), static_cast<Index>(e));
        }))
    {
      return false;
    }
    this->EstimateNoise();
    if (!execution.BatchedFor(this->N, m, b, [this](std::int64_t s, std::int64_t e) {
          this->FitPoints(static_cast<Index>(s), static_cast<Index>(e));
        }))
    {
      return false;
    }
    this->FinishIteration();
  }
  execution.Report(p1);
  return true;
}
} // namespace solt
