// SPDX-License-Identifier: BSD-3-Clause
// solt-resample: resample a mesh's own surface, or a point cloud through its SOLT surface,
// from the command line.
//   solt-resample [options] INPUT OUTPUT        (solt-resample --help lists every option)
// Pipeline: read (PointCloudFiles.h) -> the input's triangles (MeshTriangles.h) or
// vtkSOLTSurface (--surface-from) -> vtkBlueNoiseResampler -> [vtkResamplingMetrics
// against the input or --reference, and against the SOLT] -> write. Every output is
// written under a temporary name and renamed once all of them are written, so a failed
// run leaves nothing behind (StagedOutputs.h), and no output may be the input or another
// output under another spelling (OutputPaths.h). Failures print one line on stderr; exit
// codes 0 (success), 1 (runtime failure), 2 (usage error).
#include "CloudColoring.h"
#include "CloudPicture.h"
#include "MeshFiles.h"
#include "MeshTriangles.h"
#include "OutputPaths.h"
#include "PointCloudFiles.h"
#include "ResampleOptions.h"
#include "VTKMessageCapture.h"

#include "vtkBlueNoiseResampler.h"
#include "vtkResamplingMetrics.h"
#include "vtkSOLTSurface.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <malloc.h>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <sched.h>
#include <thread>
#include <unistd.h>
#include <utility>
#include <vector>

#ifndef SOLT_RESAMPLE_VERSION
#define SOLT_RESAMPLE_VERSION "unknown"
#endif

namespace
{
using solt_cli::FileError;

/// A failure after parsing: exit code 1 with this one line.
class RuntimeFailure : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

//------------------------------------------------------------------------------
class Stopwatch
{
public:
  double Lap()
  {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - this->Start).count();
    this->Start = now;
    return s;
  }
  double Elapsed() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  }

private:
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};

//------------------------------------------------------------------------------
// The length of the well-formed UTF-8 sequence at s[i], 0 when there is none there (a
// stray continuation byte, a truncated sequence, an overlong form, a UTF-16 surrogate or
// a code point above U+10FFFF): names from files and file names need not be UTF-8.
size_t UTF8Length(const std::string& s, size_t i)
{
  const unsigned char lead = static_cast<unsigned char>(s[i]);
  if (lead < 0x80)
  {
    return 1;
  }
  const size_t length = (lead >> 5) == 0x6 ? 2
    : (lead >> 4) == 0xe                   ? 3
    : (lead >> 3) == 0x1e                  ? 4
                                           : 0;
  if (length == 0 || i + length > s.size())
  {
    return 0;
  }
  unsigned long code = lead & (0x7f >> length);
  for (size_t k = 1; k < length; ++k)
  {
    const unsigned char c = static_cast<unsigned char>(s[i + k]);
    if ((c >> 6) != 0x2)
    {
      return 0;
    }
    code = (code << 6) | (c & 0x3f);
  }
  static const unsigned long smallest[5] = { 0, 0, 0x80, 0x800, 0x10000 };
  if (code < smallest[length] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff))
  {
    return 0;
  }
  return length;
}

//------------------------------------------------------------------------------
// Minimal JSON emitter: objects and arrays in insertion order, finite numbers in their
// shortest round-trip form, NaN/Inf as null, strings as valid UTF-8 (a byte that is not
// part of a well-formed sequence becomes U+FFFD, written \ufffd).
class Json
{
public:
  static std::string String(const std::string& s)
  {
    std::string out = "\"";
    for (size_t i = 0; i < s.size();)
    {
      const size_t length = UTF8Length(s, i);
      if (length == 0)
      {
        out += "\\ufffd";
        ++i;
        continue;
      }
      if (length > 1)
      {
        out.append(s, i, length);
        i += length;
        continue;
      }
      const unsigned char c = static_cast<unsigned char>(s[i++]);
      switch (c)
      {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        case '\r': out += "\\r"; break;
        default:
          if (c < 0x20)
          {
            char buf[8];
            std::snprintf(buf, sizeof(buf), "\\u%04x", c);
            out += buf;
          }
          else
          {
            out += static_cast<char>(c);
          }
      }
    }
    return out + "\"";
  }
  static std::string Number(double v)
  {
    if (!std::isfinite(v))
    {
      return "null";
    }
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    // Prefer the shortest representation that reads back identically.
    for (int precision = 6; precision < 17; ++precision)
    {
      char shorter[32];
      std::snprintf(shorter, sizeof(shorter), "%.*g", precision, v);
      if (std::strtod(shorter, nullptr) == v)
      {
        return shorter;
      }
    }
    return buf;
  }
  static std::string Bool(bool b) { return b ? "true" : "false"; }

  /// An object built member by member; values are already-serialised JSON.
  class Object
  {
  public:
    Object& Add(const std::string& key, const std::string& json)
    {
      this->Members.emplace_back(key, json);
      return *this;
    }
    Object& Add(const std::string& key, double v) { return this->Add(key, Number(v)); }
    Object& AddString(const std::string& key, const std::string& s)
    {
      return this->Add(key, s.empty() ? std::string("null") : String(s));
    }
    std::string Str(int indent = 0) const
    {
      if (this->Members.empty())
      {
        return "{}";
      }
      const std::string pad(indent + 2, ' ');
      std::string out = "{\n";
      for (size_t m = 0; m < this->Members.size(); ++m)
      {
        out += pad + String(this->Members[m].first) + ": " + Indent(this->Members[m].second, indent + 2);
        out += m + 1 < this->Members.size() ? ",\n" : "\n";
      }
      return out + std::string(indent, ' ') + "}";
    }

  private:
    // Nested multi-line values are re-indented.
    static std::string Indent(const std::string& json, int indent)
    {
      std::string out;
      for (char c : json)
      {
        out += c;
        if (c == '\n')
        {
          out += std::string(indent, ' ');
        }
      }
      return out;
    }
    std::vector<std::pair<std::string, std::string>> Members;
  };
};

//------------------------------------------------------------------------------
std::string ArrayNames(vtkFieldData* data)
{
  std::string out = "[";
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = data->GetAbstractArray(a);
    out += (a ? ", " : "") + Json::String(array && array->GetName() ? array->GetName() : "");
  }
  return out + "]";
}

//------------------------------------------------------------------------------
// Every column of a one-row metrics table.
Json::Object MetricsObject(vtkTable* table)
{
  Json::Object o;
  for (vtkIdType c = 0; table && c < table->GetNumberOfColumns(); ++c)
  {
    const char* name = table->GetColumnName(c);
    o.Add(name ? name : "", table->GetValue(0, c).ToDouble());
  }
  return o;
}

std::string HistogramArray(vtkTable* table)
{
  if (!table || table->GetNumberOfRows() == 0)
  {
    return "[]";
  }
  std::string out = "[";
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    out += r ? ",\n  " : "\n  ";
    out += "{";
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      out += (c ? ", " : "") + Json::String(table->GetColumnName(c)) + ": " +
        Json::Number(table->GetValue(r, c).ToDouble());
    }
    out += "}";
  }
  return out + "\n]";
}

//------------------------------------------------------------------------------
double Metric(vtkTable* table, const char* column)
{
  if (!table || !table->GetColumnByName(column) || table->GetNumberOfRows() == 0)
  {
    return std::nan("");
  }
  return table->GetValueByName(0, column).ToDouble();
}

//------------------------------------------------------------------------------
// Messages can quote bytes of a corrupt file: keep valid UTF-8, show anything else
// (control characters, invalid sequences) as \xNN, so the one line stays one printable line.
std::string Printable(const std::string& s)
{
  std::string out;
  for (size_t i = 0; i < s.size();)
  {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const size_t length = UTF8Length(s, i);
    if (length > 0 && !(c < 0x20 || c == 0x7f))
    {
      out.append(s, i, length);
      i += length;
    }
    else
    {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      out += buf;
      ++i;
    }
  }
  return out;
}

//------------------------------------------------------------------------------
// Ctrl-C / SIGTERM: the running filter is aborted at its next progress report (the
// filters check AbortExecute between batches), the run fails and the staged outputs'
// temporary files are removed, so an interrupted run leaves nothing behind either.
volatile std::sig_atomic_t Interrupted = 0;

extern "C" void OnInterrupt(int)
{
  Interrupted = 1;
}

class AbortOnInterrupt : public vtkCommand
{
public:
  static AbortOnInterrupt* New() { return new AbortOnInterrupt; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    if (Interrupted)
    {
      if (auto* algorithm = vtkAlgorithm::SafeDownCast(caller))
      {
        algorithm->AbortExecuteOn();
      }
    }
  }
};

void CheckInterrupted()
{
  if (Interrupted)
  {
    throw std::runtime_error("interrupted; nothing was written");
  }
}

//------------------------------------------------------------------------------
// Fails the run with VTK's first error of a stage, if any.
void CheckStage(VTKMessageCapture* capture, const std::string& stage)
{
  CheckInterrupted();
  if (capture->HasErrors())
  {
    throw RuntimeFailure(stage + " failed: " + capture->GetErrors().front());
  }
}

std::string LastWarning(VTKMessageCapture* capture)
{
  return capture->GetWarnings().empty() ? std::string()
                                        : " (" + capture->GetWarnings().back() + ")";
}

//------------------------------------------------------------------------------
// Refuses a resampling whose memory need (vtkBlueNoiseResampler::EstimateMemory, the
// estimate the filter itself refuses a request with) exceeds 80% of the physical memory.
void CheckMemory(double points, int mode, double candidateFactor, const char* hint)
{
  const double needed = vtkBlueNoiseResampler::EstimateMemory(mode, points, candidateFactor);
  const double physical =
    static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  const double allowed = 0.8 * physical;
  if (physical > 0.0 && needed > allowed)
  {
    char msg[320];
    std::snprintf(msg, sizeof(msg),
      "resampling to %.4g points needs about %.1f GB of memory, more than the %.1f GB "
      "(80%% of this machine's %.1f GB) it may use; %s",
      points, needed / 1e9, allowed / 1e9, physical / 1e9, hint);
    throw RuntimeFailure(msg);
  }
}

// The metrics JSON's name of a vtkBlueNoiseResampler sampling mode.
const char* ModeName(int mode)
{
  switch (mode)
  {
    case vtkBlueNoiseResampler::RANDOM:
      return "random";
    case vtkBlueNoiseResampler::BLUE_NOISE_DISTANCE:
      return "blue-noise-distance";
    case vtkBlueNoiseResampler::FARTHEST_POINT:
      return "farthest";
    default:
      return "blue-noise";
  }
}

// The area vtkBlueNoiseResampler spreads its samples over: triangle areas weighted by
// Multiplicity / 3 (the resampler's default weighting of SOLT triangles).
double WeightedArea(vtkPolyData* surface, bool multiplicityWeights)
{
  vtkDataArray* multiplicity = surface->GetCellData()->GetArray("Multiplicity");
  double area = 0.0;
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = surface->GetPolys();
  polys->InitTraversal();
  for (vtkIdType c = 0; polys->GetNextCell(npts, ids); ++c)
  {
    if (npts != 3)
    {
      continue;
    }
    double a[3], b[3], d[3];
    surface->GetPoint(ids[0], a);
    surface->GetPoint(ids[1], b);
    surface->GetPoint(ids[2], d);
    double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    double v[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    double w[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
    const double t = 0.5 * std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const vtkIdType cell = surface->GetNumberOfVerts() + surface->GetNumberOfLines() + c;
    area += (multiplicityWeights && multiplicity) ? t * multiplicity->GetComponent(cell, 0) / 3.0 : t;
  }
  return area;
}

//------------------------------------------------------------------------------
// VTK aborts the process when its X render window finds no visual, no frame buffer
// configuration or no display (after an error message it sends to the capture): say so
// in one line instead of dying silently. The guarded calls (the display check, the
// rendering) come before any output is staged, so no temporary file is left either.
VTKMessageCapture* CaptureAtAbort = nullptr;
const char* StageAtAbort = "";

extern "C" void OnAbort(int)
{
  static const char prefix[] = "solt-resample: error: --picture: ";
  ssize_t ignored = ::write(2, prefix, sizeof(prefix) - 1);
  ignored = ::write(2, StageAtAbort, std::strlen(StageAtAbort));
  if (CaptureAtAbort && CaptureAtAbort->HasErrors())
  {
    const std::string& why = CaptureAtAbort->GetErrors().back();
    ignored = ::write(2, ": ", 2);
    ignored = ::write(2, why.data(), why.size());
  }
  ignored = ::write(2, "\n", 1);
  (void)ignored;
  ::_exit(1);
}

/// OnAbort handles SIGABRT while one exists.
class AbortGuard
{
public:
  AbortGuard(VTKMessageCapture* capture, const char* stage)
  {
    CaptureAtAbort = capture;
    StageAtAbort = stage;
    this->Previous = std::signal(SIGABRT, OnAbort);
  }
  ~AbortGuard() { std::signal(SIGABRT, this->Previous); }
  AbortGuard(const AbortGuard&) = delete;
  AbortGuard& operator=(const AbortGuard&) = delete;

private:
  void (*Previous)(int) = SIG_DFL;
};

//------------------------------------------------------------------------------
// Before any work: every output's folder exists and can be written, and a picture can be
// rendered (VTK aborts without a word when its X display cannot be opened); returns the
// picture's display connection (null without --picture).
std::unique_ptr<solt_cli::PictureDisplay> CheckBeforeWork(
  const solt_cli::ResampleOptions& o, VTKMessageCapture* capture)
{
  for (const std::string* path : { &o.Output, &o.Surface, &o.Mesh, &o.Metrics, &o.Picture })
  {
    if (!path->empty())
    {
      solt_cli::CheckWritable(*path);
    }
  }
  std::unique_ptr<solt_cli::PictureDisplay> display;
  if (!o.Picture.empty())
  {
    AbortGuard guard(capture, "the display check failed");
    display.reset(new solt_cli::PictureDisplay);
    if (!display->GetProblem().empty())
    {
      throw RuntimeFailure(display->GetProblem());
    }
    CheckStage(capture, "--picture: the OpenGL check");
  }
  return display;
}

//------------------------------------------------------------------------------
// --color-by names an array the input has, or one the resampler adds (vtkBlueNoiseResampler.h):
// checked before the long work (and again on the resampled cloud at picture time).
void CheckColorBy(const solt_cli::ResampleOptions& o, vtkPolyData* input)
{
  static const std::set<std::string> added = { "Normals", "SourceTriangle", "IsFeatureSample",
    "FeatureDistance" };
  if (!o.ColorBy.empty() && !added.count(o.ColorBy))
  {
    const std::string problem = solt_cli::ColorByProblem(input, o.ColorBy);
    if (!problem.empty())
    {
      throw solt_cli::UsageError(problem);
    }
  }
}

//------------------------------------------------------------------------------
// The SMP backend's threads: the request, or every hardware thread this process may run
// on (its CPU affinity, a container's share), never more: TBB cannot give more (it prints
// a warning and keeps its own count) and more would only oversubscribe the cores.
struct ThreadSetting
{
  int Used = 1;
  std::string Backend;
};

ThreadSetting ConfigureThreads(int requested, VTKMessageCapture* capture)
{
  int available = static_cast<int>(std::thread::hardware_concurrency());
  cpu_set_t cpus;
  if (::sched_getaffinity(0, sizeof(cpus), &cpus) == 0)
  {
    available = CPU_COUNT(&cpus);
  }
  available = std::max(available, 1);
  int threads = requested > 0 ? requested : available;
  if (threads > available)
  {
    capture->DisplayWarningText(("--threads " + std::to_string(requested) + ": this machine " +
      "gives the process " + std::to_string(available) + " hardware thread(s); using " +
      std::to_string(available)).c_str());
    threads = available;
  }
  // ParaView's VTK defaults to the Sequential backend; any request for more than one
  // thread switches it to STDThread (Debian's VTK 9.1 keeps its TBB default).
  if (threads > 1 && std::string(vtkSMPTools::GetBackend()) == "Sequential")
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  vtkSMPTools::Initialize(threads);
  ThreadSetting setting;
  setting.Backend = vtkSMPTools::GetBackend();
  setting.Used = std::min(vtkSMPTools::GetEstimatedNumberOfThreads(), threads);
  return setting;
}

//------------------------------------------------------------------------------
// Everything a run produced, for the writers, the metrics JSON and the summary.
struct Timings
{
  double Read = 0.0, Solt = 0.0, Resample = 0.0, Metrics = 0.0, Picture = 0.0, Write = 0.0,
         Remesh = 0.0;
};

struct RunResult
{
  solt_cli::InputCloud Input;
  vtkIdType InputPoints = 0;
  int Mode = vtkBlueNoiseResampler::BLUE_NOISE_COUNT;
  vtkIdType Target = 0;
  bool DistanceMode = false;
  ThreadSetting Threads;
  bool FromInput = false; ///< the input's own triangles are resampled (no SOLT)
  vtkSmartPointer<vtkPolyData> InputTriangles; ///< MeshTriangles(Input.Data) when used
  vtkSmartPointer<vtkPolyData> Reference;      ///< the --reference mesh, or null
  vtkSmartPointer<vtkSOLTSurface> Solt;        ///< null when FromInput
  vtkSmartPointer<vtkBlueNoiseResampler> Resampler;
  vtkPolyData* Surface = nullptr; ///< the resampled surface: the SOLT or InputTriangles
  vtkPolyData* Resampled = nullptr;
  vtkSmartPointer<vtkTable> MetricsInput, MetricsSurface, Histogram;
  vtkSmartPointer<vtkTable> AreaHistogram; ///< the --mesh triangles' relative areas
  vtkSmartPointer<vtkPolyData> Mesh; ///< with --mesh: the remesh of Resampled
  vtkSmartPointer<vtkFieldData> InputCounters, MeshCounters; ///< --repair's report
  Timings Time;
  std::unique_ptr<solt_cli::PictureDisplay> Display; ///< with --picture
};

//------------------------------------------------------------------------------
// The target count, and a memory check before any work (an impossible request would
// otherwise end in the kernel's OOM killer, not in an error message).
void ChooseTarget(const solt_cli::ResampleOptions& o, RunResult& r)
{
  const vtkIdType n = r.InputPoints;
  r.Target = n;
  if (o.Target > 0)
  {
    r.Target = static_cast<vtkIdType>(o.Target);
  }
  else if (o.Ratio > 0.0)
  {
    const double t = std::llround(o.Ratio * static_cast<double>(n));
    if (t > static_cast<double>(vtkBlueNoiseResampler::GetMaximumNumberOfPoints()))
    {
      throw RuntimeFailure("--ratio " + Json::Number(o.Ratio) + " x " + std::to_string(n) +
        " points asks for more than " +
        std::to_string(vtkBlueNoiseResampler::GetMaximumNumberOfPoints()) + " points");
    }
    r.Target = std::max<vtkIdType>(1, static_cast<vtkIdType>(t));
  }
  r.DistanceMode = o.MinDistance > 0.0;
  r.Mode = o.RandomMode ? vtkBlueNoiseResampler::RANDOM
    : o.FarthestMode    ? vtkBlueNoiseResampler::FARTHEST_POINT
    : r.DistanceMode    ? vtkBlueNoiseResampler::BLUE_NOISE_DISTANCE
                        : vtkBlueNoiseResampler::BLUE_NOISE_COUNT;
  if (!r.DistanceMode)
  {
    CheckMemory(
      static_cast<double>(r.Target), r.Mode, o.CandidateFactor, "lower --target or --ratio");
  }
}

//------------------------------------------------------------------------------
// A LAS input's points are relative to its LASOrigin field data: the --reference mesh
// (absolute coordinates) is moved by -LASOrigin into the same frame (new points, double).
void MoveToInputFrame(vtkPolyData* input, vtkPolyData* mesh)
{
  vtkDataArray* origin = input->GetFieldData()->GetArray("LASOrigin");
  if (!origin || origin->GetNumberOfComponents() != 3 || origin->GetNumberOfTuples() != 1 ||
    !mesh || !mesh->GetPoints())
  {
    return;
  }
  double o[3];
  origin->GetTuple(0, o);
  vtkNew<vtkPoints> moved;
  moved->SetDataTypeToDouble();
  moved->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    moved->SetPoint(i, p[0] - o[0], p[1] - o[1], p[2] - o[2]);
  }
  mesh->SetPoints(moved);
}

//------------------------------------------------------------------------------
// --surface-from: the input's own triangles (given, or by default when it has some) or
// the SOLT of its points; and the --reference mesh. Part of the read stage.
void ChooseSurface(const solt_cli::ResampleOptions& o, RunResult& r, VTKMessageCapture* capture)
{
  using Source = solt_cli::ResampleOptions::SurfaceSource;
  if (o.SurfaceFrom != Source::Solt || o.Densify > 0 || o.Repair)
  {
    r.InputTriangles = solt_cli::MeshTriangles(r.Input.Data);
    CheckStage(capture, "triangulating " + o.Input);
    if (o.Repair && !r.InputTriangles)
    {
      throw RuntimeFailure("--repair: " + o.Input +
        " has no triangle of nonzero area (a point cloud): nothing to repair; --mesh alone "
        "meshes its resampling");
    }
    if (o.Repair)
    {
      r.InputCounters = solt_cli::MeshCounters(r.InputTriangles);
    }
    if (!r.InputTriangles && o.SurfaceFrom == Source::Input)
    {
      throw RuntimeFailure("--surface-from input: " + o.Input +
        " has no triangle of nonzero area (a point cloud); leave the option out or use "
        "--surface-from solt to build its SOLT surface");
    }
    if (!r.InputTriangles && o.Densify > 0)
    {
      throw RuntimeFailure("--densify: " + o.Input +
        " has no triangle of nonzero area to sample (it densifies a mesh's vertices)");
    }
  }
  r.FromInput = r.InputTriangles != nullptr && o.SurfaceFrom != Source::Solt;
  if (r.FromInput && !o.Quiet)
  {
    std::cout << "solt-resample: " << o.Input << ": resampling its own "
              << r.InputTriangles->GetNumberOfPolys()
              << " triangles (--surface-from solt resamples the SOLT of its vertices)"
              << std::endl;
  }
  if (r.FromInput && !o.SoltOptionsGiven.empty())
  {
    capture->DisplayWarningText((o.SoltOptionsGiven + ": no effect, " + o.Input +
      "'s own triangles are resampled (--surface-from solt builds a SOLT of its vertices)")
                                  .c_str());
  }
  if (!o.Reference.empty())
  {
    r.Reference = solt_cli::ReadReferenceMesh(o.Reference, capture);
    CheckStage(capture, "reading --reference " + o.Reference);
    MoveToInputFrame(r.Input.Cloud, r.Reference);
  }
}

//------------------------------------------------------------------------------
void BuildSurface(const solt_cli::ResampleOptions& o, RunResult& r, vtkCommand* observer,
  VTKMessageCapture* capture)
{
  if (r.FromInput)
  {
    r.Surface = r.InputTriangles;
    return;
  }
  vtkSmartPointer<vtkPolyData> cloud = r.Input.Cloud;
  if (o.Densify > 0)
  {
    CheckMemory(static_cast<double>(o.Densify), vtkBlueNoiseResampler::BLUE_NOISE_COUNT, 4.0,
      "lower --densify");
    cloud = solt_cli::DensifiedCloud(r.Input.Cloud, r.InputTriangles,
      static_cast<vtkIdType>(o.Densify), o.Seed, observer, o.CategoricalArrays, o.ContinuousArrays);
    CheckStage(capture, "--densify");
    if (!cloud)
    {
      throw RuntimeFailure("--densify produced no points" + LastWarning(capture));
    }
  }
  r.Solt = vtkSmartPointer<vtkSOLTSurface>::New();
  vtkSOLTSurface* solt = r.Solt;
  solt->AddObserver(vtkCommand::ProgressEvent, observer);
  solt->SetInputData(cloud);
  solt->SetNeighborhoodMode(
    o.RadiusNeighborhood ? vtkSOLTSurface::RADIUS : vtkSOLTSurface::K_NEAREST);
  solt->SetNumberOfNeighbors(o.Neighbors);
  solt->SetRadius(o.Radius);
  solt->SetRadiusFactor(o.RadiusFactor);
  solt->SetTangentThreshold(o.TangentThreshold);
  solt->SetDegeneracyTolerance(o.DegeneracyTolerance);
  solt->SetMinimumMultiplicity(o.MinimumMultiplicity);
  solt->SetOrientNormals(o.OrientNormals);
  solt->SetRemoveOutliers(o.RemoveOutliers);
  solt->SetOutlierThreshold(o.OutlierThreshold);
  solt->SetTriangleGuard(o.TriangleGuard);
  solt->SetDenoise(o.Denoise);
  solt->SetDenoiseStrength(o.DenoiseStrength);
  solt->SetDenoiseIterations(o.DenoiseIterations);
  solt->SetSheetSeparation(o.SheetSeparation);
  solt->SetAdaptiveNeighborhoods(o.AdaptiveNeighborhoods);
  if (o.MaxMemory > 0.0)
  {
    const double n = static_cast<double>(cloud->GetNumberOfPoints());
    const int tiles = vtkSOLTSurface::PlanNumberOfTiles(n, o.MaxMemory);
    if (tiles == 0)
    {
      auto megabytes = [](double bytes, bool up) {
        const double mb = bytes / 1048576.0;
        std::ostringstream text;
        text << std::fixed << std::setprecision(1) << (up ? std::ceil(10.0 * mb) / 10.0 : mb)
             << " MB";
        return text.str();
      };
      throw RuntimeFailure("--max-memory: " + megabytes(o.MaxMemory, false) +
        " is too small for the SOLT of " + std::to_string(cloud->GetNumberOfPoints()) +
        " points even in tiles (it needs at least " +
        megabytes(vtkSOLTSurface::MinimumTiledMemory(n), true) + ")");
    }
    solt->SetNumberOfTiles(tiles);
    if (!o.Quiet && tiles > 1)
    {
      std::cout << "solt-resample: SOLT surface in " << tiles << " tiles (--max-memory)"
                << std::endl;
    }
  }
  solt->Update();
  CheckStage(capture, "SOLT surface");
  r.Surface = solt->GetOutput();
  if (r.Surface->GetNumberOfPolys() == 0)
  {
    throw RuntimeFailure("the SOLT surface of " + o.Input + " has no triangles" +
      LastWarning(capture));
  }
}

//------------------------------------------------------------------------------
void Resample(const solt_cli::ResampleOptions& o, RunResult& r, vtkCommand* observer,
  VTKMessageCapture* capture)
{
  if (r.DistanceMode)
  {
    // The count a minimum distance implies (hexagonal packing of the weighted area).
    const double implied = WeightedArea(r.Surface, o.MultiplicityWeights) /
      (0.5 * std::sqrt(3.0) * o.MinDistance * o.MinDistance);
    if (implied <= static_cast<double>(vtkBlueNoiseResampler::GetMaximumNumberOfPoints()))
    {
      CheckMemory(implied, r.Mode, o.CandidateFactor, "raise --min-distance");
    }
  }
  r.Resampler = vtkSmartPointer<vtkBlueNoiseResampler>::New();
  vtkBlueNoiseResampler* resampler = r.Resampler;
  resampler->AddObserver(vtkCommand::ProgressEvent, observer);
  if (r.Solt)
  {
    resampler->SetInputConnection(r.Solt->GetOutputPort());
  }
  else
  {
    resampler->SetInputData(r.Surface);
  }
  resampler->SetSamplingMode(r.Mode);
  resampler->SetTargetNumberOfPoints(r.Target);
  if (r.DistanceMode)
  {
    resampler->SetMinimumDistance(o.MinDistance);
  }
  resampler->SetRefinementIterations(o.Refine);
  resampler->SetRelaxationIterations(o.Relax);
  resampler->SetSeed(o.Seed);
  resampler->SetCandidateFactor(o.CandidateFactor);
  resampler->SetUseMultiplicityWeights(o.MultiplicityWeights);
  resampler->SetFeatureAware(o.FeatureAware);
  resampler->SetFeatureAngle(o.FeatureAngle);
  resampler->SetFeatureDensityFactor(o.FeatureDensity);
  resampler->SetFeatureBandWidth(o.FeatureBand);
  resampler->SetFeatureDetectionMethod(o.FeaturePlanes ? vtkBlueNoiseResampler::PLANE_PAIRS
                                                       : vtkBlueNoiseResampler::TRIANGLE_NORMALS);
  resampler->SetFeatureMinimumMultiplicity(o.FeatureMinMultiplicity);
  resampler->SetCategoricalArrays(o.CategoricalArrays.c_str());
  resampler->SetContinuousArrays(o.ContinuousArrays.c_str());
  resampler->Update();
  CheckStage(capture, "resampling");
  r.Resampled = resampler->GetOutput();
  if (r.Resampled->GetNumberOfPoints() == 0)
  {
    throw RuntimeFailure("resampling produced no points" + LastWarning(capture));
  }
}

//------------------------------------------------------------------------------
// Metrics: against --reference, or else the input (its triangles when it is a mesh: the
// ones resampled with FromInput), and against the resampled surface unless that is the
// reference already (the input's own triangles without --reference). With --mesh the
// result is the remesh (the resampled points and their triangles: the triangle quality and
// the relative-area histogram come with the point metrics).
void Measure(const solt_cli::ResampleOptions& o, RunResult& r, vtkCommand* observer,
  VTKMessageCapture* capture)
{
  auto measure = [&](vtkDataObject* reference, vtkSmartPointer<vtkTable>* hist,
                   vtkSmartPointer<vtkTable>* areas) {
    vtkNew<vtkResamplingMetrics> metrics;
    metrics->AddObserver(vtkCommand::ProgressEvent, observer);
    metrics->SetReferenceData(reference);
    metrics->SetResultData(r.Mesh ? r.Mesh.Get() : r.Resampled);
    metrics->SetCoverageSamples(o.CoverageSamples);
    metrics->SetNumberOfHistogramBins(o.HistogramBins);
    metrics->SetSeed(o.Seed);
    metrics->SetComputeVolume(o.Volume);
    metrics->SetVolumeResolution(o.VolumeResolution);
    metrics->SetVolumeNeighbors(o.VolumeNeighbors);
    metrics->Update();
    CheckStage(capture, "metrics");
    if (hist)
    {
      *hist = vtkTable::SafeDownCast(metrics->GetOutputDataObject(1));
    }
    if (areas)
    {
      *areas = vtkTable::SafeDownCast(metrics->GetOutputDataObject(2));
    }
    return vtkSmartPointer<vtkTable>(vtkTable::SafeDownCast(metrics->GetOutputDataObject(0)));
  };
  vtkDataObject* reference = r.Reference ? r.Reference.Get()
    : r.FromInput                         ? r.InputTriangles.Get()
                                          : r.Input.Data.Get();
  r.MetricsInput = measure(reference, &r.Histogram, &r.AreaHistogram);
  if (!r.FromInput || r.Reference)
  {
    r.MetricsSurface = measure(r.Surface, nullptr, nullptr);
  }
}

//------------------------------------------------------------------------------
// The "parameters" member of the metrics JSON: every option the run used.
std::string ParametersJson(const solt_cli::ResampleOptions& o, const RunResult& r)
{
  Json::Object soltParams;
  soltParams.AddString("neighborhood", o.RadiusNeighborhood ? "radius" : "knn")
    .Add("neighbors", o.Neighbors)
    .Add("radius", o.Radius)
    .Add("radius_factor", o.RadiusFactor)
    .Add("tangent_threshold", o.TangentThreshold)
    .Add("degeneracy_tolerance", o.DegeneracyTolerance)
    .Add("min_multiplicity", o.MinimumMultiplicity)
    .Add("orient_normals", Json::Bool(o.OrientNormals))
    .Add("densify", static_cast<double>(o.Densify))
    .Add("remove_outliers", Json::Bool(o.RemoveOutliers))
    .Add("outlier_threshold", o.OutlierThreshold)
    .Add("triangle_guard", o.TriangleGuard)
    .Add("denoise", Json::Bool(o.Denoise))
    .Add("denoise_strength", o.DenoiseStrength)
    .Add("denoise_iterations", o.DenoiseIterations)
    .Add("sheet_separation", Json::Bool(o.SheetSeparation))
    .Add("adaptive_neighborhoods", Json::Bool(o.AdaptiveNeighborhoods));
  Json::Object resamplerParams;
  resamplerParams
    .AddString("mode", ModeName(r.Mode))
    .Add("target",
      r.DistanceMode ? std::string("null") : Json::Number(static_cast<double>(r.Target)))
    .Add("ratio", o.Ratio > 0.0 ? Json::Number(o.Ratio) : std::string("null"))
    .Add("min_distance", r.DistanceMode ? Json::Number(o.MinDistance) : std::string("null"))
    .Add("refine", o.Refine)
    .Add("relax", o.Relax)
    .Add("seed", o.Seed)
    .Add("candidate_factor", o.CandidateFactor)
    .Add("multiplicity_weights", Json::Bool(o.MultiplicityWeights))
    .Add("feature_aware", Json::Bool(o.FeatureAware))
    .Add("feature_angle", o.FeatureAngle)
    .Add("feature_density_factor", o.FeatureDensity)
    .Add("feature_band_width", o.FeatureBand)
    .AddString("feature_method", o.FeaturePlanes ? "planes" : "triangles")
    .Add("feature_min_multiplicity", o.FeatureMinMultiplicity)
    .AddString("categorical_arrays", o.CategoricalArrays)
    .AddString("continuous_arrays", o.ContinuousArrays);
  Json::Object metricsParams;
  metricsParams.Add("coverage_samples", static_cast<double>(o.CoverageSamples))
    .Add("histogram_bins", o.HistogramBins)
    .Add("volume", Json::Bool(o.Volume))
    .Add("volume_resolution", o.VolumeResolution)
    .Add("volume_neighbors", o.VolumeNeighbors);
  Json::Object params;
  params.Add("solt", r.Solt ? soltParams.Str() : std::string("null"))
    .Add("resampler", resamplerParams.Str())
    .Add("metrics", metricsParams.Str())
    .Add("repair", Json::Bool(o.Repair))
    .Add("threads", r.Threads.Used)
    .AddString("smp_backend", r.Threads.Backend);
  return params.Str();
}

//------------------------------------------------------------------------------
// The "timings_seconds" member: per stage, and the filters' own stage timings.
std::string TimingsJson(const RunResult& r, double totalBeforeJson)
{
  Json::Object soltStages;
  if (r.Solt)
  {
    soltStages.Add("neighbors", r.Solt->GetNeighborsTime())
      .Add("denoise", r.Solt->GetDenoiseTime())
      .Add("tangent_plane", r.Solt->GetTangentPlaneTime())
      .Add("outliers", r.Solt->GetOutlierTime())
      .Add("fans", r.Solt->GetFanTime())
      .Add("merge", r.Solt->GetMergeTime())
      .Add("orientation", r.Solt->GetOrientationTime());
  }
  Json::Object resampleStages;
  resampleStages.Add("candidates", r.Resampler->GetCandidateTime())
    .Add("elimination", r.Resampler->GetEliminationTime())
    .Add("refinement", r.Resampler->GetRefinementTime())
    .Add("relaxation", r.Resampler->GetRelaxationTime())
    .Add("attributes", r.Resampler->GetAttributeTime());
  Json::Object timings;
  timings.Add("read", r.Time.Read)
    .Add("solt", r.Time.Solt)
    .Add("solt_stages", r.Solt ? soltStages.Str() : std::string("null"))
    .Add("resample", r.Time.Resample)
    .Add("resample_stages", resampleStages.Str())
    .Add("metrics", r.Time.Metrics)
    .Add("picture", r.Time.Picture)
    .Add("remesh", r.Time.Remesh)
    .Add("write", r.Time.Write)
    .Add("total_before_json", totalBeforeJson);
  return timings.Str();
}

//------------------------------------------------------------------------------
// One-tuple field-data arrays as a JSON object of numbers.
std::string FieldDataJson(vtkFieldData* fd)
{
  Json::Object o;
  for (int a = 0; fd && a < fd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = fd->GetArray(a);
    if (array && array->GetName() && array->GetNumberOfTuples() > 0)
    {
      o.Add(array->GetName(), array->GetComponent(0, 0));
    }
  }
  return o.Str();
}

// The resampled points --repair left out of the mesh (in no triangle).
vtkIdType DroppedPoints(const RunResult& r)
{
  vtkDataArray* a = r.Mesh ? r.Mesh->GetFieldData()->GetArray("DroppedPoints") : nullptr;
  return a && a->GetNumberOfTuples() > 0 ? static_cast<vtkIdType>(a->GetTuple1(0)) : 0;
}

// The "repair" member: the input's and the mesh's topology counters, or null.
std::string RepairJson(const RunResult& r)
{
  if (!r.InputCounters || !r.MeshCounters)
  {
    return "null";
  }
  Json::Object o;
  o.Add("input", FieldDataJson(r.InputCounters))
    .Add("mesh", FieldDataJson(r.MeshCounters))
    .Add("dropped_points", static_cast<double>(DroppedPoints(r)));
  return o.Str();
}

//------------------------------------------------------------------------------
// The --metrics file: input, outputs, parameters, metrics, timings, warnings.
std::string MetricsDocument(const solt_cli::ResampleOptions& o, const RunResult& r,
  VTKMessageCapture* capture, double totalBeforeJson)
{
  Json::Object inputJson;
  inputJson.AddString("path", o.Input)
    .AddString("format", r.Input.Format)
    .Add("points", static_cast<double>(r.InputPoints))
    .Add("cells", static_cast<double>(r.Input.Data->GetNumberOfCells()))
    .Add("skipped_non_finite", static_cast<double>(r.Input.SkippedNonFinite))
    .Add("point_arrays", ArrayNames(r.Input.Cloud->GetPointData()));
  Json::Object outputJson;
  outputJson.AddString("path", o.Output)
    .AddString("format", solt_cli::Extension(o.Output))
    .Add("points", static_cast<double>(r.Resampled->GetNumberOfPoints()))
    .Add("point_arrays", ArrayNames(r.Resampled->GetPointData()));
  Json::Object surfaceJson;
  surfaceJson.AddString("path", o.Surface)
    .AddString("from", r.FromInput ? "input" : "solt")
    .Add("points", static_cast<double>(r.Surface->GetNumberOfPoints()))
    .Add("triangles", static_cast<double>(r.Surface->GetNumberOfPolys()));
  if (r.Solt)
  {
    surfaceJson.Add("outliers", static_cast<double>(r.Solt->GetNumberOfOutliers()))
      .Add("rejected_triangles", static_cast<double>(r.Solt->GetNumberOfRejectedTriangles()));
  }
  std::string referenceJson = "null";
  if (r.Reference)
  {
    Json::Object reference;
    reference.AddString("path", o.Reference)
      .AddString("format", solt_cli::Extension(o.Reference))
      .Add("points", static_cast<double>(r.Reference->GetNumberOfPoints()))
      .Add("triangles", static_cast<double>(r.Reference->GetNumberOfPolys()));
    referenceJson = reference.Str();
  }
  if (r.Solt && o.RadiusNeighborhood)
  {
    surfaceJson.Add("effective_radius", r.Solt->GetEffectiveRadius());
  }
  Json::Object fieldData;
  vtkFieldData* fd = r.Resampled->GetFieldData();
  for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = fd->GetArray(a);
    if (array && array->GetName() && array->GetNumberOfTuples() > 0)
    {
      fieldData.Add(array->GetName(), array->GetComponent(0, 0));
    }
  }
  std::string warnings = "[";
  for (size_t i = 0; i < capture->GetWarnings().size(); ++i)
  {
    warnings += (i ? ", " : "") + Json::String(Printable(capture->GetWarnings()[i]));
  }
  Json::Object root;
  root.AddString("tool", "solt-resample")
    .AddString("version", SOLT_RESAMPLE_VERSION)
    .Add("input", inputJson.Str())
    .Add("output", outputJson.Str())
    .AddString("surface_from", r.FromInput ? "input" : "solt")
    .Add("surface", surfaceJson.Str())
    .Add("reference", referenceJson)
    .AddString("picture", o.Picture)
    .Add("parameters", ParametersJson(o, r))
    .Add("resampler_field_data", fieldData.Str())
    .Add("metrics", MetricsObject(r.MetricsInput).Str())
    .Add("metrics_vs_surface",
      r.MetricsSurface ? MetricsObject(r.MetricsSurface).Str() : std::string("null"))
    .Add("nearest_neighbor_histogram", HistogramArray(r.Histogram))
    .Add("triangle_area_histogram", HistogramArray(r.AreaHistogram))
    .Add("repair", RepairJson(r))
    .Add("timings_seconds", TimingsJson(r, totalBeforeJson))
    .Add("warnings", warnings + "]");
  return root.Str() + "\n";
}

//------------------------------------------------------------------------------
// Every output under a temporary name, then all renamed together (StagedOutputs.h).
void WriteOutputs(const solt_cli::ResampleOptions& o, RunResult& r, VTKMessageCapture* capture,
  const Stopwatch& total)
{
  Stopwatch lap;
  std::string png;
  if (!o.Picture.empty())
  {
    AbortGuard guard(capture, "rendering failed");
    const std::string problem = o.ColorBy.empty()
      ? std::string()
      : solt_cli::ColorByProblem(r.Resampled, o.ColorBy);
    if (!problem.empty())
    {
      throw solt_cli::UsageError(problem);
    }
    png = solt_cli::RenderCloudPicture(r.Resampled, r.Display.get(), o.ColorBy);
    CheckStage(capture, "picture " + o.Picture);
    if (png.empty())
    {
      throw RuntimeFailure(o.Picture + ": the picture could not be rendered");
    }
    r.Time.Picture = lap.Lap();
  }
  solt_cli::StagedOutputs staged;
  if (!o.Picture.empty())
  {
    staged.Write(o.Picture, png.data(), png.size());
  }
  solt_cli::WritePolyData(r.Resampled, o.Output, solt_cli::Extension(o.Output), staged, capture);
  if (!o.Surface.empty())
  {
    // The surface in the cloud's frame: a LAS input's points are relative to LASOrigin.
    vtkSmartPointer<vtkPolyData> surface = r.Surface;
    vtkAbstractArray* origin = r.Input.Cloud->GetFieldData()->GetAbstractArray("LASOrigin");
    if (origin && !r.Surface->GetFieldData()->GetAbstractArray("LASOrigin"))
    {
      surface = vtkSmartPointer<vtkPolyData>::New();
      surface->ShallowCopy(r.Surface);
      vtkNew<vtkFieldData> fields;
      fields->ShallowCopy(r.Surface->GetFieldData());
      fields->AddArray(origin);
      surface->SetFieldData(fields);
    }
    solt_cli::WritePolyData(surface, o.Surface, solt_cli::Extension(o.Surface), staged, capture);
  }
  if (r.Mesh)
  {
    solt_cli::WriteMesh(r.Mesh, o.Mesh, solt_cli::Extension(o.Mesh), staged, capture);
  }
  r.Time.Write = lap.Lap();
  if (!o.Metrics.empty())
  {
    const std::string json = MetricsDocument(o, r, capture, total.Elapsed());
    staged.Write(o.Metrics, json.data(), json.size());
  }
  CheckInterrupted();
  staged.Commit();
}

//------------------------------------------------------------------------------
void PrintSummary(const solt_cli::ResampleOptions& o, const RunResult& r,
  VTKMessageCapture* capture, double totalTime)
{
  // Each distinct warning once (the metrics' own reconstructions can repeat SOLT's).
  std::vector<std::pair<std::string, int>> distinct;
  for (const std::string& w : capture->GetWarnings())
  {
    auto seen = std::find_if(distinct.begin(), distinct.end(),
      [&w](const std::pair<std::string, int>& d) { return d.first == w; });
    if (seen == distinct.end())
    {
      distinct.emplace_back(w, 1);
    }
    else
    {
      ++seen->second;
    }
  }
  for (const auto& w : distinct)
  {
    std::cerr << "solt-resample: warning: " << Printable(w.first)
              << (w.second > 1 ? " (" + std::to_string(w.second) + " times)" : std::string())
              << "\n";
  }
  std::cout << "solt-resample: " << o.Input << ": " << r.InputPoints << " points"
            << (o.Densify > 0 ? " (+" + std::to_string(o.Densify) + " --densify)" : "") << " -> "
            << (r.FromInput ? "its own " : "SOLT ") << r.Surface->GetNumberOfPolys()
            << " triangles -> "
            << r.Resampled->GetNumberOfPoints() << " "
            << (o.RandomMode ? "random" : o.FarthestMode ? "farthest-point" : "blue-noise")
            << " points\n";
  if (r.MetricsInput)
  {
    std::cout << "  metrics vs " << (r.Reference ? "--reference" : "input") << ": uniformity "
              << Metric(r.MetricsInput, "Uniformity") << "%, Chamfer "
              << Metric(r.MetricsInput, "ChamferDistancePercent") << "%, Hausdorff "
              << Metric(r.MetricsInput, "HausdorffDistancePercent")
              << "% of the diagonal; relative radius "
              << Metric(r.MetricsSurface ? r.MetricsSurface : r.MetricsInput, "RelativeRadius")
              << (r.FromInput ? " on the input mesh\n" : " on the SOLT\n");
  }
  const Timings& t = r.Time;
  if (r.Mesh)
  {
    std::cout << "  mesh: " << solt_cli::MeshSummary(r.Mesh) << "\n";
  }
  if (r.InputCounters && r.MeshCounters)
  {
    std::cout << "  repair: input " << solt_cli::CountersSummary(r.InputCounters)
              << "\n  repair: mesh " << solt_cli::CountersSummary(r.MeshCounters) << "; "
              << DroppedPoints(r) << " resampled point(s) off the surface dropped\n";
  }
  std::printf("  timings (s): read %.3f, SOLT %.3f, resample %.3f, remesh %.3f, metrics %.3f, "
              "picture %.3f, write %.3f, total %.3f (%d thread(s), %s)\n",
    t.Read, t.Solt, t.Resample, t.Remesh, t.Metrics, t.Picture, t.Write, totalTime, r.Threads.Used,
    r.Threads.Backend.c_str());
  std::fflush(stdout);
  for (const std::string* path : { &o.Output, &o.Surface, &o.Mesh, &o.Metrics, &o.Picture })
  {
    if (!path->empty())
    {
      std::cout << "  wrote " << *path << "\n";
    }
  }
}

//------------------------------------------------------------------------------
int Run(const solt_cli::ResampleOptions& o, VTKMessageCapture* capture)
{
  Stopwatch total, lap;
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  // Past a file-size limit (ulimit -f) a write fails with EFBIG and the run cleans up;
  // the default action of SIGXFSZ would kill it and leave its temporary files behind.
  std::signal(SIGXFSZ, SIG_IGN);
  vtkNew<AbortOnInterrupt> abortOnInterrupt;
  RunResult r;
  r.Display = CheckBeforeWork(o, capture);
  r.Threads = ConfigureThreads(o.Threads, capture);
  lap.Lap();

  // Read.
  r.Input = solt_cli::ReadPointCloud(o.Input, capture);
  CheckStage(capture, "reading " + o.Input);
  r.InputPoints = r.Input.Cloud->GetNumberOfPoints();
  if (r.Input.SkippedNonFinite > 0)
  {
    capture->DisplayWarningText((o.Input + ": " + std::to_string(r.Input.SkippedNonFinite) +
      " points with NaN/Inf coordinates were dropped").c_str());
  }
  if (r.InputPoints < 3)
  {
    throw FileError(o.Input + ": " + std::to_string(r.InputPoints) +
      " valid point(s); SOLT needs at least 3");
  }
  CheckColorBy(o, r.Input.Cloud);
  ChooseSurface(o, r, capture);
  r.Time.Read = lap.Lap();

  ChooseTarget(o, r);
  BuildSurface(o, r, abortOnInterrupt, capture);
  r.Time.Solt = lap.Lap();
  Resample(o, r, abortOnInterrupt, capture);
  r.Time.Resample = lap.Lap();
  if (!o.Mesh.empty())
  {
    r.Mesh = solt_cli::RemeshCloud(r.Resampled, abortOnInterrupt, o.MaxHoleEdges, o.Repair);
    CheckStage(capture, "remeshing");
    if (o.Repair)
    {
      r.Mesh = solt_cli::DropUnusedPoints(r.Mesh);
      r.MeshCounters = solt_cli::MeshCounters(r.Mesh);
    }
    r.Time.Remesh = lap.Lap();
  }
  if (!o.Metrics.empty())
  {
    Measure(o, r, abortOnInterrupt, capture);
    r.Time.Metrics = lap.Lap();
  }
  WriteOutputs(o, r, capture, total);
  if (!o.Quiet)
  {
    PrintSummary(o, r, capture, total.Elapsed());
  }
  return 0;
}
}

//------------------------------------------------------------------------------
int main(int argc, char* argv[])
{
  // Buffers of 1 MiB or more are mapped and unmapped (freed memory goes back to the
  // system) for the whole run: glibc otherwise raises this threshold to the size of each
  // freed mapping (up to 32 MiB), and the later buffers below it stay resident after
  // their stage (at a million points most stage buffers are 8 to 25 MB;
  // docs/design/grids-and-memory.md).
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  VTKMessageCapture* capture = VTKMessageCapture::Install();
  solt_cli::ResampleOptions options;
  try
  {
    options = solt_cli::ParseResampleOptions(argc, argv);
    if (!options.Help && !options.Version)
    {
      // An output spelled as another path to the input or to another output.
      const std::vector<solt_cli::NamedPath> outputs = { { "OUTPUT", options.Output },
        { "--surface", options.Surface }, { "--mesh", options.Mesh },
        { "--metrics", options.Metrics },
        { "--picture", options.Picture } };
      solt_cli::CheckDistinctFiles({ "the input", options.Input }, outputs);
      if (!options.Reference.empty())
      {
        solt_cli::CheckDistinctFiles({ "the --reference file", options.Reference }, outputs);
      }
    }
  }
  catch (const solt_cli::UsageError& e)
  {
    std::cerr << "solt-resample: error: " << Printable(e.what()) << "\n";
    return 2;
  }
  if (options.Help)
  {
    std::cout << solt_cli::ResampleHelpText();
    return 0;
  }
  if (options.Version)
  {
    std::cout << "solt-resample " << SOLT_RESAMPLE_VERSION << "\n";
    return 0;
  }
  try
  {
    return Run(options, capture);
  }
  catch (const solt_cli::UsageError& e) // an option the input cannot satisfy (--color-by)
  {
    std::cerr << "solt-resample: error: " << Printable(e.what()) << "\n";
    return 2;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "solt-resample: error: out of memory\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "solt-resample: error: " << Printable(e.what()) << "\n";
  }
  return 1;
}
