// SPDX-License-Identifier: BSD-3-Clause
// Feature-aware vtkBlueNoiseResampler on real MPI ranks (ctest runs it under mpirun -np 2
// and 3): every rank holds a piece of Testing/Data's fandisk mesh (compact slabs of x,
// scattered triangles t mod N, an empty last piece), or of the distributed SOLT of its
// vertices, and rank 0 compares the union of the ranks' samples with a one-process run:
// the exact count, no point twice, the closest pair within 5%, uniformity within 0.3
// points, the share of samples within the feature band within 10%, and the feature
// samples' count. Bad input: no triangles on any rank, a Multiplicity array on one rank
// only. With an argument, the threads per rank (the printed checksums must not depend on
// it). vtkFeatureDistanceField on the same pieces: every point's FeatureScore, IsFeature
// and (within DistanceBand) FeatureDistance, and the polylines, as one process. Exit status 0 on every rank when every check passes.
#include "TestData.h"
#include "SOLTControllerCommunicator.h"
#include "Stopwatch.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkFeatureDistanceField.h"
#include "vtkResamplingMetrics.h"
#include "vtkSOLTSurface.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace
{
int Failures = 0;

void Check(bool ok, const std::string& what)
{
  if (!ok && ++Failures <= 30)
  {
    std::fprintf(stderr, "FAILED: %s\n", what.c_str());
  }
}

// The triangles of `mesh` that keep(t) selects, with the points they use, their global
// ids (points and cells: the ids in `mesh`) and, when given, a Multiplicity array.
vtkSmartPointer<vtkPolyData> Piece(vtkPolyData* mesh, const std::function<bool(vtkIdType)>& keep)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdTypeArray> pointIds, cellIds;
  std::map<vtkIdType, vtkIdType> id;
  vtkDataArray* multiplicity = mesh->GetCellData()->GetArray("Multiplicity");
  vtkSmartPointer<vtkDataArray> mult;
  if (multiplicity)
  {
    mult.TakeReference(multiplicity->NewInstance());
    mult->SetName("Multiplicity");
  }
  for (vtkIdType t = 0; t < mesh->GetNumberOfCells(); ++t)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    mesh->GetCellPoints(t, npts, pts);
    if (npts != 3 || !keep(t))
    {
      continue;
    }
    vtkIdType v[3];
    for (int k = 0; k < 3; ++k)
    {
      auto it = id.find(pts[k]);
      if (it == id.end())
      {
        it = id.emplace(pts[k], points->InsertNextPoint(mesh->GetPoint(pts[k]))).first;
        pointIds->InsertNextValue(pts[k]);
      }
      v[k] = it->second;
    }
    polys->InsertNextCell(3, v);
    cellIds->InsertNextValue(t);
    if (mult)
    {
      mult->InsertNextTuple1(multiplicity->GetTuple1(t));
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetPointData()->SetGlobalIds(pointIds);
  pd->GetCellData()->SetGlobalIds(cellIds);
  if (mult)
  {
    pd->GetCellData()->AddArray(mult);
  }
  return pd;
}

struct Figures
{
  std::vector<std::array<double, 3>> Points;
  std::vector<double> Distance; // FeatureDistance of each sample
  std::vector<std::array<double, 3>> Fixed; // the feature samples, sorted
  std::int64_t FeatureSamples = 0;
  double Band = 0.0; // FeatureBandWidth (2) x SurfaceSpacing
  double Smallest = 0.0, Uniformity = 0.0, Seconds = 0.0;
  bool Duplicates = false;

  double BandShare() const
  {
    const auto in = std::count_if(
      this->Distance.begin(), this->Distance.end(), [this](double d) { return d <= this->Band; });
    return this->Distance.empty() ? 0.0 : static_cast<double>(in) / this->Distance.size();
  }
};

double SmallestPair(std::vector<std::array<double, 3>> s)
{
  std::sort(s.begin(), s.end());
  double best = HUGE_VAL;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    for (std::size_t j = i + 1; j < s.size() && s[j][0] - s[i][0] < best; ++j)
    {
      const double dx = s[j][0] - s[i][0], dy = s[j][1] - s[i][1], dz = s[j][2] - s[i][2];
      best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  }
  return best;
}

solt::Bytes Pack(vtkPolyData* out, double seconds)
{
  solt::Bytes mine;
  vtkDataArray* spacing = out->GetFieldData()->GetArray("SurfaceSpacing");
  vtkDataArray* distance = out->GetPointData()->GetArray("FeatureDistance");
  vtkDataArray* fixed = out->GetPointData()->GetArray("IsFeatureSample");
  solt::AppendBytes(mine, spacing ? spacing->GetTuple1(0) : 0.0);
  solt::AppendBytes(mine, seconds);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[4];
    out->GetPoint(i, x);
    x[3] = distance ? distance->GetTuple1(i) : HUGE_VAL;
    solt::AppendBytes(mine, x, 4);
    solt::AppendBytes(mine, static_cast<std::uint8_t>(fixed ? fixed->GetTuple1(i) : 0));
  }
  return mine;
}

Figures Unpack(const std::vector<solt::Bytes>& all)
{
  Figures f;
  for (const solt::Bytes& b : all)
  {
    solt::ByteReader reader(b);
    f.Band = std::max(f.Band, 2.0 * reader.Read<double>());
    f.Seconds = std::max(f.Seconds, reader.Read<double>());
    while (!reader.AtEnd() && reader.Ok())
    {
      double x[4];
      reader.Read(x, 4);
      f.Points.push_back({ x[0], x[1], x[2] });
      f.Distance.push_back(x[3]);
      if (reader.Read<std::uint8_t>())
      {
        ++f.FeatureSamples;
        f.Fixed.push_back({ x[0], x[1], x[2] });
      }
    }
  }
  std::sort(f.Fixed.begin(), f.Fixed.end());
  return f;
}

// The largest distance from a feature sample of `a` to the nearest of `b` (both sorted;
// HUGE_VAL when the counts differ).
double FixedDeviation(const Figures& a, const Figures& b)
{
  if (a.Fixed.size() != b.Fixed.size())
  {
    return HUGE_VAL;
  }
  double worst = 0.0;
  for (const auto& x : a.Fixed)
  {
    double best = HUGE_VAL;
    for (const auto& y : b.Fixed)
    {
      best = std::min(best,
        std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
          (x[2] - y[2]) * (x[2] - y[2])));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

vtkSmartPointer<vtkPolyData> Run(vtkMultiProcessController* controller, vtkPolyData* input,
  vtkIdType target, int piece, int pieces, double* seconds)
{
  vtkNew<vtkBlueNoiseResampler> f;
  f->SetController(controller);
  f->SetTargetNumberOfPoints(target);
  f->SetFeatureAware(true);
  f->SetInputData(input);
  solt::Stopwatch clock;
  f->UpdatePiece(piece, pieces, 0);
  *seconds = clock.Seconds();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}

void Measure(vtkPolyData* reference, Figures& f)
{
  std::vector<std::array<double, 3>> sorted(f.Points);
  std::sort(sorted.begin(), sorted.end());
  f.Duplicates = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
  f.Smallest = SmallestPair(f.Points);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& x : f.Points)
  {
    points->InsertNextPoint(x.data());
  }
  pd->SetPoints(points);
  vtkNew<vtkResamplingMetrics> metrics;
  metrics->SetComputeVolume(false);
  metrics->SetCoverageSamples(20000);
  metrics->SetReferenceData(reference);
  metrics->SetResultData(pd);
  metrics->Update();
  vtkTable* t = vtkTable::SafeDownCast(metrics->GetOutputDataObject(0));
  f.Uniformity = t->GetColumnByName("Uniformity")->GetVariantValue(0).ToDouble();
}

void CompareOne(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller,
  vtkPolyData* whole, vtkPolyData* piece, const std::string& split, vtkIdType target)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  const std::string what = split + ", " + std::to_string(size) + " ranks";
  double seconds = 0.0;
  vtkSmartPointer<vtkPolyData> out = Run(controller, piece, target, me, size, &seconds);
  std::vector<solt::Bytes> all;
  comm.AllGather(Pack(out, seconds), all);
  if (me != 0)
  {
    return;
  }
  Figures got = Unpack(all);
  vtkSmartPointer<vtkPolyData> ref = Run(nullptr, whole, target, 0, 1, &seconds);
  Figures single = Unpack({ Pack(ref, seconds) });
  Measure(whole, got);
  Measure(whole, single);
  std::vector<std::array<double, 3>> sorted(got.Points);
  std::sort(sorted.begin(), sorted.end());
  double checksum = 0.0;
  for (std::size_t i = 0; i < sorted.size(); ++i)
  {
    checksum += (1.0 + 1e-3 * static_cast<double>(i % 1000)) * (sorted[i][0] + 2.0 * sorted[i][1] + 3.0 * sorted[i][2]);
  }
  std::printf("%s: checksum %.17g\n", what.c_str(), checksum);
  std::printf("%s: %zu points (one process %zu), feature samples %lld (%lld), smallest pair "
              "%.5g (%.5g), uniformity %.2f (%.2f), feature-band share %.4f (%.4f), %.2f s "
              "(%.2f s)\n",
    what.c_str(), got.Points.size(), single.Points.size(),
    static_cast<long long>(got.FeatureSamples), static_cast<long long>(single.FeatureSamples),
    got.Smallest, single.Smallest, got.Uniformity, single.Uniformity, got.BandShare(),
    single.BandShare(), got.Seconds, single.Seconds);
  Check(static_cast<vtkIdType>(got.Points.size()) == target, what + ": the exact global count");
  Check(!got.Duplicates, what + ": no point twice");
  Check(single.FeatureSamples > 0, what + ": one process finds features");
  const double deviation = FixedDeviation(got, single);
  std::printf("%s: feature samples at most %.3g from one process's\n", what.c_str(), deviation);
  Check(deviation <= 1e-9 * whole->GetLength(), what + ": the feature samples of one process");
  Check(got.Smallest >= 0.95 * single.Smallest, what + ": closest pair within 5%");
  Check(got.Uniformity >= single.Uniformity - 0.3, what + ": uniformity within 0.3 points");
  Check(std::fabs(got.BandShare() - single.BandShare()) <= 0.1 * single.BandShare(),
    what + ": feature-band share within 10%");
}


// vtkFeatureDistanceField on this rank's piece: per point (global id) its IsFeature,
// FeatureScore and FeatureDistance; the polylines as global ids.
struct FieldFigures
{
  std::map<std::int64_t, std::array<double, 3>> Points; // id -> (feature, score, distance)
  std::vector<std::vector<std::int64_t>> Lines;
  bool Conflicts = false; // one id with two different values on two ranks
};

solt::Bytes PackField(vtkMultiProcessController* controller, vtkPolyData* input, int piece,
  int pieces, double band, int method)
{
  vtkNew<vtkFeatureDistanceField> f;
  f->SetController(controller);
  f->SetDistanceBand(band);
  f->SetDetectionMethod(method);
  f->SetInputData(input);
  f->UpdatePiece(piece, pieces, 0);
  vtkPolyData* out = f->GetOutput(0);
  vtkPolyData* lines = f->GetOutput(1);
  vtkDataArray* ids = out->GetPointData()->GetGlobalIds();
  vtkDataArray* feature = out->GetPointData()->GetArray("IsFeature");
  vtkDataArray* score = out->GetPointData()->GetArray("FeatureScore");
  vtkDataArray* distance = out->GetPointData()->GetArray("FeatureDistance");
  solt::Bytes mine;
  const std::int64_t n = ids && feature && score && distance ? out->GetNumberOfPoints() : 0;
  solt::AppendBytes(mine, n);
  for (std::int64_t i = 0; i < n; ++i)
  {
    const double v[4] = { ids->GetTuple1(i), feature->GetTuple1(i), score->GetTuple1(i),
      distance->GetTuple1(i) };
    solt::AppendBytes(mine, v, 4);
  }
  // Port 1's lines: on the input's points (one process) or their own with GlobalIds.
  vtkDataArray* lineIds = lines->GetPointData()->GetGlobalIds();
  vtkDataArray* map = lineIds ? lineIds : ids;
  vtkCellArray* cells = lines->GetLines();
  cells->InitTraversal();
  vtkIdType npts;
  const vtkIdType* pts;
  while (map && cells->GetNextCell(npts, pts))
  {
    solt::AppendBytes(mine, static_cast<std::int64_t>(npts));
    for (vtkIdType k = 0; k < npts; ++k)
    {
      solt::AppendBytes(mine, static_cast<std::int64_t>(map->GetTuple1(pts[k])));
    }
  }
  return mine;
}

FieldFigures UnpackField(const std::vector<solt::Bytes>& all)
{
  FieldFigures f;
  for (const solt::Bytes& b : all)
  {
    solt::ByteReader reader(b);
    const auto n = reader.Read<std::int64_t>();
    for (std::int64_t i = 0; i < n; ++i)
    {
      double v[4];
      reader.Read(v, 4);
      // Beyond DistanceBand each rank's FeatureDistance is its own upper bound: the
      // smaller one is kept; IsFeature and FeatureScore must agree exactly.
      const std::array<double, 3> value{ v[1], v[2], v[3] };
      const auto at = f.Points.emplace(static_cast<std::int64_t>(v[0]), value);
      std::array<double, 3>& kept = at.first->second;
      f.Conflicts = f.Conflicts || kept[0] != value[0] || kept[1] != value[1];
      kept[2] = std::min(kept[2], value[2]);
    }
    while (!reader.AtEnd() && reader.Ok())
    {
      std::vector<std::int64_t> line(static_cast<std::size_t>(reader.Read<std::int64_t>()));
      reader.Read(line.data(), line.size());
      f.Lines.push_back(line);
    }
  }
  std::sort(f.Lines.begin(), f.Lines.end());
  return f;
}

void CompareField(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller,
  vtkPolyData* whole, vtkPolyData* piece, const std::string& split,
  int method = vtkFeatureDistanceField::TRIANGLE_NORMALS)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  const std::string what = "feature distance field, " + split + ", " + std::to_string(size) + " ranks";
  const double band = 0.1 * whole->GetLength();
  std::vector<solt::Bytes> all;
  comm.AllGather(PackField(controller, piece, me, size, band, method), all);
  if (me != 0)
  {
    return;
  }
  const FieldFigures got = UnpackField(all);
  const FieldFigures one = UnpackField({ PackField(nullptr, whole, 0, 1, band, method) });
  std::int64_t features = 0, scores = 0, inBand = 0, beyond = 0, far = 0, below = 0;
  double worst = 0.0, scoreGap = 0.0;
  for (const auto& entry : one.Points)
  {
    const auto at = got.Points.find(entry.first);
    if (at == got.Points.end())
    {
      continue; // a point no triangle uses is in no piece
    }
    const std::array<double, 3>& a = entry.second;
    const std::array<double, 3>& b = at->second;
    features += a[0] != b[0] ? 1 : 0;
    scores += a[1] != b[1] ? 1 : 0;
    scoreGap = std::max(scoreGap, std::fabs(a[1] - b[1]));
    if (a[2] >= 0.0 && a[2] <= band)
    {
      ++inBand;
      worst = std::max(worst, std::fabs(a[2] - b[2]));
    }
    else
    {
      ++beyond;
      far += b[2] != a[2] ? 1 : 0;
      below += b[2] < a[2] - 1e-9 * band && a[2] >= 0.0 ? 1 : 0;
    }
  }
  std::printf("%s: %zu points (one process %zu), IsFeature differs at %lld, FeatureScore at "
              "%lld (by up to %.3g deg), %zu polylines (%zu), same polylines: %s; FeatureDistance within the band "
              "(%lld points) largest difference %.3g; beyond it (%lld points) %lld differ, %lld "
              "below one process's\n",
    what.c_str(), got.Points.size(), one.Points.size(), static_cast<long long>(features),
    static_cast<long long>(scores), scoreGap, got.Lines.size(), one.Lines.size(),
    got.Lines == one.Lines ? "yes" : "no", static_cast<long long>(inBand), worst,
    static_cast<long long>(beyond), static_cast<long long>(far), static_cast<long long>(below));
  Check(!got.Conflicts, what + ": a point shared by two pieces gets the same IsFeature and score");
  Check(got.Points.size() == one.Points.size(), what + ": every point in some piece");
  // Plane-pair scores read each point's 20 nearest neighbours, whose ties the ids break:
  // a few scores may differ (measured: 2 of 6,475 on 3 ranks), never IsFeature.
  const bool planePairs = method == vtkFeatureDistanceField::PLANE_PAIRS;
  Check(features == 0, what + ": IsFeature of one process");
  Check(planePairs ? scores <= static_cast<std::int64_t>(one.Points.size() / 1000) : scores == 0,
    what + ": FeatureScore of one process (plane pairs: but at 0.1% of the points)");
  Check(!one.Lines.empty() && got.Lines == one.Lines, what + ": the polylines of one process");
  Check(worst <= 1e-9 * whole->GetLength(), what + ": FeatureDistance of one process in the band");
  Check(below == 0, what + ": FeatureDistance beyond the band is an upper bound");
}

vtkSmartPointer<vtkPolyData> CloudPiece(vtkPoints* all, int size, int rank)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = rank; i < all->GetNumberOfPoints(); i += size)
  {
    points->InsertNextPoint(all->GetPoint(i));
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

vtkSmartPointer<vtkPolyData> Surface(
  vtkMultiProcessController* controller, vtkPolyData* cloud, int piece, int pieces)
{
  vtkNew<vtkSOLTSurface> solt;
  solt->SetController(controller);
  solt->SetInputData(cloud);
  solt->UpdatePiece(piece, pieces, 0);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(solt->GetOutput());
  return out;
}

void BadInput(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller,
  vtkPolyData* mesh)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  // No triangles on any rank: an error on rank 0, an empty output everywhere, no hang.
  double seconds = 0.0;
  auto none = Piece(mesh, [](vtkIdType) { return false; });
  auto out = Run(controller, none, 1000, me, size, &seconds);
  Check(out->GetNumberOfPoints() == 0, "all pieces empty: empty output");
  {
    vtkNew<vtkFeatureDistanceField> field;
    field->SetController(controller);
    field->SetInputData(none);
    field->UpdatePiece(me, size, 0);
    Check(field->GetOutput(0)->GetNumberOfPoints() == 0 &&
        field->GetOutput(1)->GetNumberOfCells() == 0,
      "feature distance field, all pieces empty: empty outputs");
  }
  // A Multiplicity array on rank 0's piece only (mismatched arrays): the exact count.
  auto piece = Piece(mesh, [&](vtkIdType t) { return t % size == me; });
  if (me == 0)
  {
    vtkNew<vtkUnsignedCharArray> m;
    m->SetName("Multiplicity");
    m->SetNumberOfTuples(piece->GetNumberOfCells());
    m->FillValue(3);
    piece->GetCellData()->AddArray(m);
  }
  out = Run(controller, piece, 2000, me, size, &seconds);
  std::int64_t n = out->GetNumberOfPoints();
  comm.AllReduce(&n, 1, solt::Reduction::Sum);
  Check(n == 2000, "Multiplicity on one rank only: the exact count");
}

void Checks(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  vtkSmartPointer<vtkPolyData> mesh = solt_test::ReadPLY(solt_test::DataPath("fandisk.ply"));
  Check(mesh && mesh->GetNumberOfCells() > 0, "read fandisk");
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    return;
  }
  // The whole mesh with its own ids as global ids (one process's order).
  // Double points, as the pieces' (the outputs follow the input's precision).
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  whole->ShallowCopy(mesh);
  vtkNew<vtkPoints> exact;
  exact->SetDataTypeToDouble();
  exact->DeepCopy(mesh->GetPoints());
  whole->SetPoints(exact);
  vtkNew<vtkIdTypeArray> identity, cellIdentity;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    identity->InsertNextValue(i);
  }
  for (vtkIdType i = 0; i < mesh->GetNumberOfCells(); ++i)
  {
    cellIdentity->InsertNextValue(i);
  }
  whole->GetPointData()->SetGlobalIds(identity);
  whole->GetCellData()->SetGlobalIds(cellIdentity);
  double bounds[6];
  mesh->GetBounds(bounds);
  const vtkIdType nt = mesh->GetNumberOfCells();
  auto slab = [&](vtkIdType t, int pieces) {
    double c[3] = { 0.0, 0.0, 0.0 }, x[3];
    vtkIdType npts;
    const vtkIdType* pts;
    mesh->GetCellPoints(t, npts, pts);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      mesh->GetPoint(pts[k], x);
      c[0] += x[0] / npts;
    }
    const double f = (c[0] - bounds[0]) / (bounds[1] - bounds[0]);
    return std::min(pieces - 1, static_cast<int>(f * pieces));
  };
  CompareField(comm, controller, whole,
    Piece(mesh, [&](vtkIdType t) { return slab(t, size) == me; }), "fandisk mesh, slabs of x");
  CompareField(comm, controller, whole, Piece(mesh, [&](vtkIdType t) { return t % size == me; }),
    "fandisk mesh, scattered triangles");
  CompareField(comm, controller, whole,
    Piece(mesh, [&](vtkIdType t) { return slab(t, size) == me; }),
    "fandisk mesh, slabs of x, plane pairs", vtkFeatureDistanceField::PLANE_PAIRS);
  CompareOne(comm, controller, whole, Piece(mesh, [&](vtkIdType t) { return slab(t, size) == me; }),
    "fandisk mesh, slabs of x", 3000);
  CompareOne(comm, controller, whole, Piece(mesh, [&](vtkIdType t) { return t % size == me; }),
    "fandisk mesh, scattered triangles", 3000);
  CompareOne(comm, controller, whole,
    Piece(mesh, [&](vtkIdType t) { return size > 1 && me < size - 1 && slab(t, size - 1) == me; }),
    "fandisk mesh, empty last piece", 3000);
  (void)nt;
  // The distributed SOLT of its vertices, split round-robin.
  auto piece = Surface(controller, CloudPiece(mesh->GetPoints(), size, me), me, size);
  auto one = me == 0 ? Surface(nullptr, CloudPiece(mesh->GetPoints(), 1, 0), 0, 1) : piece;
  CompareOne(comm, controller, one, piece, "distributed SOLT of fandisk's vertices", 3000);
  BadInput(comm, controller, mesh);
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  {
    SOLTControllerCommunicator comm(controller);
    if (argc >= 2)
    {
      vtkSMPTools::Initialize(std::atoi(argv[1])); // threads per rank
    }
    Checks(comm, controller);
    std::int64_t failures = Failures;
    comm.AllReduce(&failures, 1, solt::Reduction::Sum);
    Failures = static_cast<int>(failures);
  }
  controller->Finalize();
  return Failures == 0 ? 0 : 1;
}
