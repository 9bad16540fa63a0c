// SPDX-License-Identifier: BSD-3-Clause
// vtkBlueNoiseResampler's attribute policy on LAS-like point arrays: categorical tuples
// from one source vertex, continuous arrays really blended and in range, the overrides,
// field data carried through vtkSOLTSurface and the resampler, thread independence.
#include "AnalyticShapes.h"
#include "vtkBlueNoiseResampler.h"
#include "vtkSOLTSurface.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace
{
// The LAS attributes that must come from one source point, in the order checked.
const char* const Categorical[] = { "Classification", "ReturnNumber", "NumberOfReturns",
  "PointSourceId", "UserData", "ScannerChannel", "ClassificationFlags" };
const double ClassValues[] = { 1, 2, 3, 5, 6, 9 };

std::uint32_t Hash(std::uint32_t x)
{
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

double GpsTime(const double* x)
{
  return 4.0e8 + 10.0 * x[0] - 3.0 * x[1] + 7.0 * x[2]; // linear: blends exactly
}

template <typename ArrayT>
ArrayT* AddArray(vtkPolyData* pd, const char* name, int comps)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(pd->GetNumberOfPoints());
  pd->GetPointData()->AddArray(a);
  return a;
}

// The arrays a LAS reader gives (names and types), with values that vary from point to
// point (categorical ones independently, so values taken from different vertices would
// not form a vertex's tuple), plus a float `Height` and LAS field data.
void AddLASArrays(vtkPolyData* pd, bool normals)
{
  const vtkIdType n = pd->GetNumberOfPoints();
  auto cls = AddArray<vtkUnsignedCharArray>(pd, "Classification", 1);
  auto ret = AddArray<vtkUnsignedCharArray>(pd, "ReturnNumber", 1);
  auto num = AddArray<vtkUnsignedCharArray>(pd, "NumberOfReturns", 1);
  auto src = AddArray<vtkUnsignedShortArray>(pd, "PointSourceId", 1);
  auto user = AddArray<vtkUnsignedCharArray>(pd, "UserData", 1);
  auto chan = AddArray<vtkUnsignedCharArray>(pd, "ScannerChannel", 1);
  auto flags = AddArray<vtkUnsignedCharArray>(pd, "ClassificationFlags", 1);
  auto intensity = AddArray<vtkUnsignedShortArray>(pd, "Intensity", 1);
  auto colors = AddArray<vtkUnsignedShortArray>(pd, "Colors", 3);
  auto nir = AddArray<vtkUnsignedShortArray>(pd, "NIR", 1);
  auto gps = AddArray<vtkDoubleArray>(pd, "GpsTime", 1);
  auto angle = AddArray<vtkFloatArray>(pd, "ScanAngle", 1);
  auto height = AddArray<vtkFloatArray>(pd, "Height", 1);
  auto nrm = normals ? AddArray<vtkFloatArray>(pd, "Normals", 3) : nullptr;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    const std::uint32_t h = Hash(static_cast<std::uint32_t>(i) + 12345U);
    cls->SetValue(i, static_cast<unsigned char>(ClassValues[h % 6]));
    const int returns = 1 + static_cast<int>((h >> 4) % 5);
    num->SetValue(i, static_cast<unsigned char>(returns));
    ret->SetValue(i, static_cast<unsigned char>(1 + (h >> 8) % returns));
    src->SetValue(i, static_cast<unsigned short>(100 + (h >> 12) % 7));
    user->SetValue(i, static_cast<unsigned char>((h >> 16) % 200));
    chan->SetValue(i, static_cast<unsigned char>((h >> 20) % 4));
    flags->SetValue(i, static_cast<unsigned char>((h >> 24) % 16));
    intensity->SetValue(i, static_cast<unsigned short>(30000 + 20000 * x[0] + (h % 997)));
    for (int c = 0; c < 3; ++c)
    {
      colors->SetTypedComponent(i, c, static_cast<unsigned short>((h >> (3 * c)) % 65536));
    }
    nir->SetValue(i, static_cast<unsigned short>((h >> 5) % 4096));
    gps->SetValue(i, GpsTime(x));
    angle->SetValue(i, static_cast<float>(-20.0 + (h % 400) * 0.1));
    height->SetValue(i, static_cast<float>(x[2] + 0.01 * (h % 13)));
    if (nrm)
    {
      const double len = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      const float s = static_cast<float>((1.0 + 0.3 * (h % 3)) / len); // not unit
      nrm->SetTuple3(i, s * x[0], s * x[1], s * x[2]);
    }
  }
  if (nrm)
  {
    pd->GetPointData()->SetNormals(nrm);
  }
  vtkNew<vtkDoubleArray> origin;
  origin->SetName("LASOrigin");
  origin->SetNumberOfComponents(3);
  origin->InsertNextTuple3(500000.0, 4100000.0, 120.0);
  pd->GetFieldData()->AddArray(origin);
  vtkNew<vtkDoubleArray> scale;
  scale->SetName("LASScale");
  scale->SetNumberOfComponents(3);
  scale->InsertNextTuple3(0.01, 0.01, 0.001);
  pd->GetFieldData()->AddArray(scale);
  vtkNew<vtkDoubleArray> seed; // the resampler's own Seed must replace it
  seed->SetName("Seed");
  seed->InsertNextValue(-77.0);
  pd->GetFieldData()->AddArray(seed);
}

vtkSmartPointer<vtkPolyData> Cloud(const std::vector<double>& xyz)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    verts->InsertNextCell(1);
    verts->InsertCellPoint(pts->InsertNextPoint(&xyz[i]));
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(pts);
  cloud->SetVerts(verts);
  AddLASArrays(cloud, false);
  return cloud;
}

vtkSmartPointer<vtkPolyData> MeshOf(const solt_test::Mesh& mesh)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (std::size_t i = 0; i < mesh.Points.size(); i += 3)
  {
    pts->InsertNextPoint(&mesh.Points[i]);
  }
  vtkNew<vtkCellArray> polys;
  for (std::size_t t = 0; t < mesh.Triangles.size(); t += 3)
  {
    const vtkIdType ids[3] = { mesh.Triangles[t], mesh.Triangles[t + 1], mesh.Triangles[t + 2] };
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  AddLASArrays(pd, true);
  return pd;
}

vtkSmartPointer<vtkPolyData> SOLTOf(vtkPolyData* cloud)
{
  vtkNew<vtkSOLTSurface> solt;
  solt->SetInputData(cloud);
  solt->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(solt->GetOutput());
  return out;
}

// Keeps the text of the warnings and errors of a filter.
struct Messages
{
  std::vector<std::string> Warnings, Errors;
  vtkNew<vtkCallbackCommand> Command;
  explicit Messages(vtkObject* obj)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long event, void* data, void* call) {
      auto self = static_cast<Messages*>(data);
      (event == vtkCommand::WarningEvent ? self->Warnings : self->Errors)
        .emplace_back(call ? static_cast<const char*>(call) : "");
    });
    obj->AddObserver(vtkCommand::WarningEvent, this->Command);
    obj->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
};

struct Resampling
{
  vtkNew<vtkBlueNoiseResampler> Filter;
  Messages Log{ Filter };
  vtkSmartPointer<vtkPolyData> Output(vtkPolyData* surface, vtkIdType target)
  {
    this->Filter->SetInputData(surface);
    this->Filter->SetTargetNumberOfPoints(target);
    this->Filter->SetSeed(5);
    this->Filter->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(this->Filter->GetOutput());
    return out;
  }
};

std::array<vtkIdType, 3> SourceVertices(vtkPolyData* surface, vtkPolyData* out, vtkIdType i)
{
  const vtkIdType cell =
    static_cast<vtkIdType>(out->GetPointData()->GetArray("SourceTriangle")->GetTuple1(i));
  vtkIdType npts;
  const vtkIdType* ids;
  surface->GetCellPoints(cell, npts, ids);
  EXPECT_EQ(npts, 3);
  return { ids[0], ids[1], ids[2] };
}

// The vertex of the sample's triangle whose categorical tuple the sample carries (-1: none).
vtkIdType MatchingVertex(vtkPolyData* surface, vtkPolyData* out, vtkIdType i,
  const std::vector<std::string>& names)
{
  for (vtkIdType v : SourceVertices(surface, out, i))
  {
    bool same = true;
    for (const std::string& name : names)
    {
      vtkDataArray* a = surface->GetPointData()->GetArray(name.c_str());
      vtkDataArray* b = out->GetPointData()->GetArray(name.c_str());
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        same = same && a->GetComponent(v, c) == b->GetComponent(i, c);
      }
    }
    if (same)
    {
      return v;
    }
  }
  return -1;
}

// Every property of the default policy on one resampled output of `surface`.
void ExpectDefaultPolicy(vtkPolyData* surface, vtkPolyData* out)
{
  ASSERT_GT(out->GetNumberOfPoints(), 0);
  vtkPointData* in = surface->GetPointData();
  vtkPointData* pd = out->GetPointData();
  const std::vector<std::string> categorical(std::begin(Categorical), std::end(Categorical));
  for (const std::string& name : categorical)
  {
    ASSERT_NE(pd->GetArray(name.c_str()), nullptr) << name;
    EXPECT_EQ(pd->GetArray(name.c_str())->GetDataType(), in->GetArray(name.c_str())->GetDataType());
  }
  const std::set<double> classes(std::begin(ClassValues), std::end(ClassValues));
  vtkIdType blendedIntensity = 0, blendedColor = 0;
  const vtkIdType n = out->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    ASSERT_EQ(classes.count(pd->GetArray("Classification")->GetTuple1(i)), 1u) << i;
    ASSERT_GE(MatchingVertex(surface, out, i, categorical), 0)
      << "sample " << i << ": the categorical tuple is no vertex's";
    EXPECT_LE(
      pd->GetArray("ReturnNumber")->GetTuple1(i), pd->GetArray("NumberOfReturns")->GetTuple1(i));
    const auto v = SourceVertices(surface, out, i);
    for (const char* name : { "Intensity", "Colors", "NIR" })
    {
      vtkDataArray* a = in->GetArray(name);
      vtkDataArray* b = pd->GetArray(name);
      ASSERT_EQ(b->GetDataType(), VTK_UNSIGNED_SHORT);
      for (int c = 0; c < a->GetNumberOfComponents(); ++c)
      {
        const double x = b->GetComponent(i, c);
        double lo = a->GetComponent(v[0], c), hi = lo;
        bool isVertexValue = false;
        for (vtkIdType k : v)
        {
          lo = std::min(lo, a->GetComponent(k, c));
          hi = std::max(hi, a->GetComponent(k, c));
          isVertexValue = isVertexValue || x == a->GetComponent(k, c);
        }
        ASSERT_GE(x, lo) << name << " " << i;
        ASSERT_LE(x, hi) << name << " " << i;
        ASSERT_EQ(x, std::round(x));
        blendedIntensity += std::string(name) == "Intensity" && !isVertexValue;
        blendedColor += std::string(name) == "Colors" && !isVertexValue;
      }
    }
    double x[3], nn[3];
    out->GetPoint(i, x);
    EXPECT_NEAR(pd->GetArray("GpsTime")->GetTuple1(i), GpsTime(x), 1e-5) << i;
    pd->GetNormals()->GetTuple(i, nn);
    EXPECT_NEAR(std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]), 1.0, 1e-5) << i;
  }
  EXPECT_GT(blendedIntensity, n / 2) << "Intensity is blended, not taken from a vertex";
  EXPECT_GT(blendedColor, n) << "Colors are blended (3 components per sample)";
  // The policy is listed, and the input's field data reached the output.
  auto policy =
    vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("AttributePolicy"));
  ASSERT_NE(policy, nullptr);
  std::set<std::string> entries;
  for (vtkIdType k = 0; k < policy->GetNumberOfValues(); ++k)
  {
    entries.insert(policy->GetValue(k));
  }
  for (const char* e : { "Classification:categorical", "PointSourceId:categorical",
         "Intensity:continuous", "Colors:continuous", "GpsTime:continuous",
         "Height:continuous" })
  {
    EXPECT_EQ(entries.count(e), 1u) << e;
  }
  vtkDataArray* origin = out->GetFieldData()->GetArray("LASOrigin");
  ASSERT_NE(origin, nullptr);
  EXPECT_EQ(origin->GetComponent(0, 1), 4100000.0);
  ASSERT_NE(out->GetFieldData()->GetArray("LASScale"), nullptr);
  EXPECT_EQ(out->GetFieldData()->GetArray("Seed")->GetTuple1(0), 5.0) << "the filter's own Seed";
  ASSERT_NE(out->GetFieldData()->GetArray("MinimumDistance"), nullptr);
}
} // namespace

TEST(AttributeTransfer, LASArraysOnATriangleMesh)
{
  auto mesh = MeshOf(solt_test::GeodesicSphere(3)); // 258 vertices, 512 triangles
  Resampling r;
  auto out = r.Output(mesh, 3000);
  EXPECT_EQ(out->GetNumberOfPoints(), 3000);
  EXPECT_TRUE(r.Log.Errors.empty() && r.Log.Warnings.empty());
  ExpectDefaultPolicy(mesh, out);
}

TEST(AttributeTransfer, LASArraysThroughTheSOLT)
{
  auto cloud = Cloud(solt_test::FibonacciSphere(1500));
  auto surface = SOLTOf(cloud);
  ASSERT_GT(surface->GetNumberOfPolys(), 0);
  for (const char* name : Categorical)
  {
    EXPECT_NE(surface->GetPointData()->GetArray(name), nullptr) << "SOLT passes " << name;
  }
  ASSERT_NE(surface->GetFieldData()->GetArray("LASOrigin"), nullptr) << "SOLT passes field data";
  for (int relax : { 0, 3 })
  {
    Resampling r;
    r.Filter->SetRelaxationIterations(relax);
    auto out = r.Output(surface, 4000);
    EXPECT_EQ(out->GetNumberOfPoints(), 4000);
    EXPECT_TRUE(r.Log.Errors.empty());
    ExpectDefaultPolicy(surface, out);
  }
}

TEST(AttributeTransfer, FeatureAwareSamplesFollowThePolicy)
{
  auto cloud = Cloud(solt_test::CubeSurface(21));
  auto surface = SOLTOf(cloud);
  Resampling r;
  r.Filter->FeatureAwareOn();
  auto out = r.Output(surface, 3000);
  ASSERT_NE(out->GetPointData()->GetArray("IsFeatureSample"), nullptr);
  vtkIdType onFeatures = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    onFeatures += out->GetPointData()->GetArray("IsFeatureSample")->GetTuple1(i) != 0;
  }
  EXPECT_GT(onFeatures, 100);
  ExpectDefaultPolicy(surface, out); // feature samples sit on edges: ties in the weights
}

TEST(AttributeTransfer, OverridesFlipThePolicy)
{
  auto mesh = MeshOf(solt_test::GeodesicSphere(3));
  Resampling r;
  r.Filter->SetCategoricalArrays(" Intensity ; Height");
  r.Filter->SetContinuousArrays("UserData");
  auto out = r.Output(mesh, 3000);
  ASSERT_EQ(out->GetNumberOfPoints(), 3000);
  EXPECT_TRUE(r.Log.Errors.empty() && r.Log.Warnings.empty());
  // Intensity and Height now come from the same vertex as Classification and the rest.
  const std::vector<std::string> categorical = { "Classification", "ReturnNumber",
    "NumberOfReturns", "PointSourceId", "Intensity", "Height" };
  vtkIdType blendedUser = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    ASSERT_GE(MatchingVertex(mesh, out, i, categorical), 0) << i;
    const auto v = SourceVertices(mesh, out, i);
    const double u = out->GetPointData()->GetArray("UserData")->GetTuple1(i);
    bool isVertexValue = false;
    for (vtkIdType k : v)
    {
      isVertexValue =
        isVertexValue || u == mesh->GetPointData()->GetArray("UserData")->GetTuple1(k);
    }
    blendedUser += !isVertexValue;
  }
  EXPECT_GT(blendedUser, out->GetNumberOfPoints() / 2) << "UserData listed continuous";
}

TEST(AttributeTransfer, ANameInBothListsIsAnErrorWithAnEmptyOutput)
{
  auto mesh = MeshOf(solt_test::GeodesicSphere(2));
  Resampling r;
  r.Filter->SetCategoricalArrays("Classification,Intensity");
  r.Filter->SetContinuousArrays("Intensity");
  auto out = r.Output(mesh, 500);
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
  ASSERT_EQ(r.Log.Errors.size(), 1u);
  EXPECT_NE(r.Log.Errors[0].find("Intensity"), std::string::npos) << r.Log.Errors[0];
}

TEST(AttributeTransfer, AnUnknownNameWarnsAndNamesTheArraysThatExist)
{
  auto mesh = MeshOf(solt_test::GeodesicSphere(2));
  Resampling r;
  r.Filter->SetCategoricalArrays("Clasification");
  auto out = r.Output(mesh, 500);
  EXPECT_EQ(out->GetNumberOfPoints(), 500);
  EXPECT_TRUE(r.Log.Errors.empty());
  ASSERT_EQ(r.Log.Warnings.size(), 1u);
  const std::string& w = r.Log.Warnings[0];
  EXPECT_NE(w.find("Clasification"), std::string::npos) << w;
  EXPECT_NE(w.find("Classification"), std::string::npos) << w;
  EXPECT_NE(w.find("Intensity"), std::string::npos) << w;
}

TEST(AttributeTransfer, UnsignedCharColoursStayInRange)
{
  auto mesh = MeshOf(solt_test::GeodesicSphere(2));
  auto rgb = AddArray<vtkUnsignedCharArray>(mesh, "RGB", 3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    for (int c = 0; c < 3; ++c) // extremes side by side: a blend near 255 must not wrap
    {
      rgb->SetTypedComponent(i, c, (Hash(static_cast<std::uint32_t>(i * 3 + c)) & 1) ? 255 : 254);
    }
  }
  Resampling r;
  auto out = r.Output(mesh, 2000);
  vtkDataArray* b = out->GetPointData()->GetArray("RGB");
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(b->GetDataType(), VTK_UNSIGNED_CHAR);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_GE(b->GetComponent(i, c), 254.0);
    }
  }
}

TEST(AttributeTransfer, IdenticalForOneAndTwoThreads)
{
  auto surface = SOLTOf(Cloud(solt_test::FibonacciSphere(1500)));
  auto run = [&](int threads) {
    vtkSMPTools::Initialize(threads);
    Resampling r;
    r.Filter->SetRelaxationIterations(2);
    return r.Output(surface, 3000);
  };
  vtkSMPTools::SetBackend("STDThread");
  auto a = run(1), b = run(2);
  vtkSMPTools::Initialize(0);
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetPointData()->GetNumberOfArrays(), b->GetPointData()->GetNumberOfArrays());
  for (int k = 0; k < a->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = a->GetPointData()->GetArray(k);
    vtkDataArray* y = b->GetPointData()->GetArray(x->GetName());
    ASSERT_NE(y, nullptr) << x->GetName();
    for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
    {
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
      {
        ASSERT_EQ(x->GetComponent(i, c), y->GetComponent(i, c)) << x->GetName() << " " << i;
      }
    }
  }
}
