// SPDX-License-Identifier: BSD-3-Clause
// vtkResamplingMetrics on real MPI ranks (ctest runs it under mpirun -np 2 and 3): every
// rank holds a piece of a reference and of a result (Testing/Data kitten and fandisk;
// compact slabs, round-robin pieces, an empty last piece; ghost copies of other ranks'
// points marked vtkGhostType DUPLICATEPOINT), runs the filter with the world controller
// and a one-piece-of-N request, and compares every column of its three tables with those
// of one process on the union of the pieces (rank 0 alone, with a one-piece request: no
// collective call, or it would wait for the other ranks forever). The values must be
// bit-identical (NaN equal to NaN). Exit status 0 on every rank when every check passes.
//
// With arguments `reference.ply step` it measures instead (no checks): the metrics of a
// jittered step-th of the reference's points against the reference, on compact slabs and
// on round-robin pieces (volume off), against one process on rank 0, and prints the wall
// and the filter's MetricsTime of each.
#include "SOLTControllerCommunicator.h"
#include "Stopwatch.h"
#include "TestData.h"
#include "vtkResamplingMetrics.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

// A point set as plain arrays: coordinates and triangles (3 point ids each, maybe none).
struct Shape
{
  std::vector<double> Points;
  std::vector<vtkIdType> Triangles;
  vtkIdType Size() const { return static_cast<vtkIdType>(this->Points.size() / 3); }
};

Shape ShapeOf(vtkPolyData* data, bool triangles)
{
  Shape s;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double x[3];
    data->GetPoint(i, x);
    s.Points.insert(s.Points.end(), x, x + 3);
  }
  vtkCellArray* polys = data->GetPolys();
  vtkIdType n;
  const vtkIdType* ids;
  for (polys->InitTraversal(); triangles && polys->GetNextCell(n, ids);)
  {
    if (n == 3)
    {
      s.Triangles.insert(s.Triangles.end(), ids, ids + 3);
    }
  }
  return s;
}

// Every `step`-th point, moved by a deterministic jitter of `amount`.
Shape Jittered(const Shape& s, int step, double amount)
{
  Shape out;
  for (vtkIdType i = 0; i < s.Size(); i += step)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double u = std::sin(12.9898 * i + 78.233 * c) * 43758.5453;
      out.Points.push_back(s.Points[3 * i + c] + amount * (2.0 * (u - std::floor(u)) - 1.0));
    }
  }
  return out;
}

enum class Split
{
  Slabs,      // compact: slabs of x
  RoundRobin, // item i on rank i % size
  LastEmpty   // round-robin over all ranks but the last
};

std::function<int(vtkIdType, const double*)> Splitter(const Shape& s, int size, Split split)
{
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (vtkIdType i = 0; i < s.Size(); ++i)
  {
    lo = std::min(lo, s.Points[3 * i]);
    hi = std::max(hi, s.Points[3 * i]);
  }
  return [=](vtkIdType i, const double* x) {
    if (split == Split::Slabs)
    {
      const int r = static_cast<int>((x[0] - lo) / std::max(hi - lo, 1e-300) * size);
      return std::max(0, std::min(size - 1, r));
    }
    const int ranks = split == Split::LastEmpty && size > 1 ? size - 1 : size;
    return static_cast<int>(i % ranks);
  };
}

// Rank `rank`'s piece of s: its points, its triangles with ghost copies of the vertices it
// does not own, and (ghostCopies) ghost copies of a few of the next rank's points. ids:
// the global id of each of the piece's points.
vtkSmartPointer<vtkPolyData> PieceOf(const Shape& s, int size, int rank, Split split,
  bool ghostCopies, std::vector<vtkIdType>& ids, std::vector<char>& ghost)
{
  const auto owner = Splitter(s, size, split);
  std::map<vtkIdType, vtkIdType> local;
  ids.clear();
  ghost.clear();
  auto add = [&](vtkIdType g, bool isGhost) {
    auto it = local.find(g);
    if (it == local.end())
    {
      it = local.emplace(g, static_cast<vtkIdType>(ids.size())).first;
      ids.push_back(g);
      ghost.push_back(isGhost);
    }
    return it->second;
  };
  for (vtkIdType i = 0; i < s.Size(); ++i)
  {
    if (owner(i, &s.Points[3 * i]) == rank)
    {
      add(i, false);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (vtkIdType t = 0; 3 * t < static_cast<vtkIdType>(s.Triangles.size()); ++t)
  {
    const vtkIdType* v = &s.Triangles[3 * t];
    if (owner(t, &s.Points[3 * v[0]]) == rank)
    {
      const vtkIdType cell[3] = { add(v[0], true), add(v[1], true), add(v[2], true) };
      polys->InsertNextCell(3, cell);
    }
  }
  for (vtkIdType i = 0, copied = 0; ghostCopies && i < s.Size() && copied < 3; ++i)
  {
    if (owner(i, &s.Points[3 * i]) == (rank + 1) % size && (rank + 1) % size != rank)
    {
      add(i, true);
      ++copied;
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName(vtkDataSetAttributes::GhostArrayName());
  for (std::size_t j = 0; j < ids.size(); ++j)
  {
    points->InsertNextPoint(&s.Points[3 * ids[j]]);
    flags->InsertNextValue(ghost[j] ? vtkDataSetAttributes::DUPLICATEPOINT : 0);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetPointData()->AddArray(flags);
  return pd;
}

// The union of every rank's piece in rank order, as one process would get it appended:
// the owned points, then the triangles on them.
vtkSmartPointer<vtkPolyData> UnionOf(const Shape& s, int size, Split split)
{
  std::vector<vtkIdType> ids;
  std::vector<char> ghost;
  std::map<vtkIdType, vtkIdType> at;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::vector<vtkSmartPointer<vtkPolyData>> pieces;
  std::vector<std::vector<vtkIdType>> pieceIds;
  for (int r = 0; r < size; ++r)
  {
    pieces.push_back(PieceOf(s, size, r, split, false, ids, ghost));
    pieceIds.push_back(ids);
    for (std::size_t j = 0; j < ids.size(); ++j)
    {
      if (!ghost[j])
      {
        at[ids[j]] = points->InsertNextPoint(&s.Points[3 * ids[j]]);
      }
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int r = 0; r < size; ++r)
  {
    vtkCellArray* cells = pieces[r]->GetPolys();
    vtkIdType n;
    const vtkIdType* v;
    for (cells->InitTraversal(); cells->GetNextCell(n, v);)
    {
      const vtkIdType cell[3] = { at[pieceIds[r][v[0]]], at[pieceIds[r][v[1]]],
        at[pieceIds[r][v[2]]] };
      polys->InsertNextCell(3, cell);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

struct Tables
{
  vtkSmartPointer<vtkTable> Out[3];
};

Tables Run(vtkMultiProcessController* controller, vtkPolyData* reference, vtkPolyData* result,
  int piece, int pieces, bool volume = true, double* metricsTime = nullptr)
{
  vtkNew<vtkResamplingMetrics> f;
  f->SetController(controller);
  f->SetComputeVolume(volume);
  f->SetCoverageSamples(50000);
  f->SetReferenceData(reference);
  f->SetResultData(result);
  f->UpdatePiece(piece, pieces, 0);
  if (metricsTime)
  {
    *metricsTime = f->GetMetricsTime();
  }
  Tables t;
  for (int p = 0; p < 3; ++p)
  {
    t.Out[p] = vtkSmartPointer<vtkTable>::New();
    t.Out[p]->ShallowCopy(vtkTable::SafeDownCast(f->GetOutputDataObject(p)));
  }
  return t;
}

// Every value of every column, bit for bit.
void Compare(const Tables& one, const Tables& got, const std::string& what)
{
  for (int p = 0; p < 3; ++p)
  {
    vtkTable* a = one.Out[p];
    vtkTable* b = got.Out[p];
    Check(a->GetNumberOfColumns() == b->GetNumberOfColumns() &&
        a->GetNumberOfRows() == b->GetNumberOfRows(),
      what + ": table " + std::to_string(p) + " has the same shape");
    for (vtkIdType c = 0; c < a->GetNumberOfColumns(); ++c)
    {
      const char* name = a->GetColumnName(c);
      vtkDataArray* x = vtkDataArray::SafeDownCast(a->GetColumn(c));
      vtkDataArray* y = vtkDataArray::SafeDownCast(b->GetColumnByName(name));
      Check(x && y, what + ": column " + name);
      const vtkIdType rows = x && y ? std::min(x->GetNumberOfTuples(), y->GetNumberOfTuples()) : 0;
      for (vtkIdType row = 0; row < rows; ++row)
      {
        const double u = x->GetTuple1(row), v = y->GetTuple1(row);
        const bool same = std::memcmp(&u, &v, sizeof u) == 0 || (std::isnan(u) && std::isnan(v));
        char text[160];
        std::snprintf(text, sizeof text, ": %s[%lld] one process %.17g, distributed %.17g", name,
          static_cast<long long>(row), u, v);
        Check(same, what + text);
      }
    }
  }
}

void Case(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller,
  const std::string& name, const Shape& reference, const Shape& result, Split split)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  const std::string what = name + ", split " + std::to_string(static_cast<int>(split)) + ", " +
    std::to_string(size) + " ranks";
  std::vector<vtkIdType> ids;
  std::vector<char> ghost;
  auto ref = PieceOf(reference, size, me, split, true, ids, ghost);
  auto res = PieceOf(result, size, me, split, true, ids, ghost);
  const Tables got = Run(controller, ref, res, me, size);
  if (me != 0)
  {
    // Rank 0 holds the tables; the others the same columns without rows (views and Fetch
    // append every rank's rows).
    Check(got.Out[0]->GetNumberOfColumns() > 10 && got.Out[0]->GetNumberOfRows() == 0 &&
        got.Out[1]->GetNumberOfRows() == 0 && got.Out[2]->GetNumberOfRows() == 0,
      what + ": rank " + std::to_string(me) + " has the columns and no rows");
    return;
  }
  // Rank 0 alone, a one-piece request with the world controller: no collective call.
  const Tables one =
    Run(controller, UnionOf(reference, size, split), UnionOf(result, size, split), 0, 1);
  Check(one.Out[0]->GetNumberOfRows() == 1, what + ": one process has metrics");
  Compare(one, got, what);
  vtkDataArray* chamfer =
    vtkDataArray::SafeDownCast(got.Out[0]->GetColumnByName("ChamferDistance"));
  vtkDataArray* volume = vtkDataArray::SafeDownCast(got.Out[0]->GetColumnByName("VolumeError"));
  vtkDataArray* points = vtkDataArray::SafeDownCast(got.Out[0]->GetColumnByName("ResultPoints"));
  std::printf("%s: %g result points, Chamfer %.6g, volume error %.4g%%\n", what.c_str(),
    points ? points->GetTuple1(0) : -1.0, chamfer ? chamfer->GetTuple1(0) : -1.0,
    volume ? volume->GetTuple1(0) : -1.0);
  Check(points && points->GetTuple1(0) == static_cast<double>(result.Size()),
    what + ": the ghost copies are not counted");
}
// The measurement mode (see the file comment).
void Measure(SOLTControllerCommunicator& comm, vtkMultiProcessController* controller,
  const std::string& path, int step)
{
  const int size = comm.GetSize(), me = comm.GetRank();
  const Shape reference = ShapeOf(solt_test::ReadPLY(path), true);
  const Shape result = Jittered(reference, std::max(1, step), 1e-4);
  for (Split split : { Split::Slabs, Split::RoundRobin })
  {
    std::vector<vtkIdType> ids;
    std::vector<char> ghost;
    auto ref = PieceOf(reference, size, me, split, false, ids, ghost);
    auto res = PieceOf(result, size, me, split, false, ids, ghost);
    controller->Barrier();
    solt::Stopwatch clock;
    double metricsTime = 0.0;
    const Tables got = Run(controller, ref, res, me, size, false, &metricsTime);
    controller->Barrier();
    const double wall = clock.Seconds();
    if (me != 0)
    {
      continue;
    }
    auto wholeRef = UnionOf(reference, size, split);
    auto wholeRes = UnionOf(result, size, split);
    clock.Restart();
    double oneTime = 0.0;
    const Tables one = Run(controller, wholeRef, wholeRes, 0, 1, false, &oneTime);
    const double oneWall = clock.Seconds();
    const int before = Failures;
    Compare(one, got, "measure");
    std::printf("%s: %lld reference points, %lld triangles, %lld result points; split %s on %d "
                "ranks: %.3f s (MetricsTime %.3f s), one process %.3f s (%.3f s); %s\n",
      path.c_str(), static_cast<long long>(reference.Size()),
      static_cast<long long>(reference.Triangles.size() / 3), static_cast<long long>(result.Size()),
      split == Split::Slabs ? "slabs" : "round-robin", size, wall, metricsTime, oneWall, oneTime,
      Failures == before ? "every value bit-identical" : "VALUES DIFFER");
  }
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  {
    SOLTControllerCommunicator comm(controller);
    if (argc >= 3)
    {
      Measure(comm, controller, argv[1], std::atoi(argv[2]));
      controller->Finalize();
      return 0;
    }
    const Shape kitten = ShapeOf(solt_test::ReadPLY(solt_test::DataPath("kitten.ply")), false);
    const Shape fandisk = ShapeOf(solt_test::ReadPLY(solt_test::DataPath("fandisk.ply")), true);
    Check(kitten.Size() > 5000 && fandisk.Triangles.size() > 30000, "the test data is read");
    const Shape kittenResult = Jittered(kitten, 3, 0.2);
    const Shape fandiskCloud = Jittered(fandisk, 2, 0.002);
    for (Split split : { Split::Slabs, Split::RoundRobin, Split::LastEmpty })
    {
      Case(comm, controller, "kitten cloud", kitten, kittenResult, split);
      Case(comm, controller, "fandisk mesh", fandisk, fandiskCloud, split);
    }
    // Too few result points over all ranks (one, on the last rank): the one-process error
    // on rank 0 and empty tables on every rank, which all return (none waits).
    {
      const int me = comm.GetRank(), size = comm.GetSize();
      std::vector<vtkIdType> ids;
      std::vector<char> ghost;
      auto ref = PieceOf(kitten, size, me, Split::RoundRobin, false, ids, ghost);
      Shape lonely;
      if (me == size - 1)
      {
        lonely.Points = { 0.0, 0.0, 0.0 };
      }
      auto res = PieceOf(lonely, 1, 0, Split::RoundRobin, false, ids, ghost);
      const Tables none = Run(controller, ref, res, me, size);
      Check(none.Out[0]->GetNumberOfRows() == 0 && none.Out[1]->GetNumberOfRows() == 0,
        "one result point over all ranks: empty tables on rank " + std::to_string(me));
    }
    // The result as a mesh: its triangle quality from every rank's triangles.
    Case(comm, controller, "fandisk mesh result", fandiskCloud, fandisk, Split::RoundRobin);
    std::int64_t failures = Failures;
    comm.AllReduce(&failures, 1, solt::Reduction::Sum);
    Failures = static_cast<int>(failures);
  }
  controller->Finalize();
  return Failures == 0 ? 0 : 1;
}
