// SPDX-License-Identifier: BSD-3-Clause
#include "ResampleOptions.h"

#include "MeshFiles.h"
#include "PointCloudFiles.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace solt_cli
{
namespace
{
//------------------------------------------------------------------------------
[[noreturn]] void Usage(const std::string& what)
{
  throw UsageError(what);
}

// Parses the whole of `s`; `outOfRange` tells a well-formed number beyond T's range.
template <typename T>
bool ParseNumber(std::string s, T& value, bool* outOfRange = nullptr)
{
  if (!s.empty() && s.front() == '+')
  {
    s.erase(0, 1);
  }
  if (s.empty())
  {
    return false;
  }
  const char* end = s.data() + s.size();
  const auto result = std::from_chars(s.data(), end, value);
  if (outOfRange)
  {
    *outOfRange = result.ec == std::errc::result_out_of_range && result.ptr == end;
  }
  return result.ec == std::errc() && result.ptr == end;
}

long long Integer(const std::string& option, const std::string& text, long long lo, long long hi)
{
  long long v = 0;
  bool outOfRange = false;
  if (!ParseNumber(text, v, &outOfRange) || v < lo || v > hi)
  {
    Usage(option + " needs an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
      ", got '" + text + "'" + (outOfRange ? " (out of range for a 64-bit integer)" : ""));
  }
  return v;
}

std::string Show(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

// lo/hi inclusive unless the matching *Open flag is set.
double Real(const std::string& option, const std::string& text, double lo, double hi,
  bool loOpen = false, const char* what = nullptr)
{
  double v = 0.0;
  bool outOfRange = false;
  const bool parsed = ParseNumber(text, v, &outOfRange) && std::isfinite(v);
  const bool inRange = parsed && (loOpen ? v > lo : v >= lo) && v <= hi;
  if (!inRange)
  {
    std::string range = what ? std::string(what)
                             : (loOpen ? "> " + Show(lo) : Show(lo)) + ".." + Show(hi);
    Usage(option + " needs a number " + range + ", got '" + text + "'" +
      (outOfRange ? ", which is out of range for a double" : ""));
  }
  return v;
}

// A size in bytes: a number with an optional K, M, G or T suffix (powers of 1024, a
// trailing B allowed: 2G, 512MB, 1.5g), from 1 MB to 1024 TB.
double MemorySize(const std::string& option, const std::string& text)
{
  std::string number = text;
  double unit = 1.0;
  if (!number.empty() && (number.back() == 'B' || number.back() == 'b'))
  {
    number.pop_back();
  }
  const std::string suffixes = "KMGT";
  const std::size_t at = number.empty() ? std::string::npos
                                        : suffixes.find(static_cast<char>(std::toupper(
                                            static_cast<unsigned char>(number.back()))));
  if (at != std::string::npos)
  {
    unit = std::pow(1024.0, static_cast<double>(at + 1));
    number.pop_back();
  }
  double v = 0.0;
  const double lo = 1048576.0, hi = 1024.0 * 1099511627776.0;
  if (!ParseNumber(number, v) || !std::isfinite(v) || !(v * unit >= lo) || !(v * unit <= hi))
  {
    Usage(option + " needs a size from 1M to 1024T (bytes, or with a K, M, G or T suffix: "
                   "2G, 512M), got '" + text + "'");
  }
  return v * unit;
}

// A list of point array names separated by commas (or semicolons), blanks around each
// name trimmed; an empty list or an empty name is an error. Returns the names.
std::vector<std::string> ArrayNames(const std::string& option, const std::string& text)
{
  std::vector<std::string> names;
  std::size_t begin = 0;
  while (begin <= text.size())
  {
    const std::size_t end = std::min(text.find_first_of(",;", begin), text.size());
    std::string name = text.substr(begin, end - begin);
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    if (name.empty())
    {
      Usage(option + " needs point array names separated by commas, got '" + text + "'" +
        (text.find_first_not_of(" \t,;") == std::string::npos ? "" : " (an empty name)"));
    }
    names.push_back(name);
    begin = end + 1;
  }
  return names;
}

std::string JoinNames(const std::vector<std::string>& names)
{
  std::string joined;
  for (const std::string& name : names)
  {
    joined += (joined.empty() ? "" : ",") + name;
  }
  return joined;
}

bool OnOff(const std::string& option, const std::string& text)
{
  if (text == "on" || text == "true" || text == "1" || text == "yes")
  {
    return true;
  }
  if (text == "off" || text == "false" || text == "0" || text == "no")
  {
    return false;
  }
  Usage(option + " needs on or off, got '" + text + "'");
}
}

//------------------------------------------------------------------------------
std::string ResampleHelpText()
{
  return R"(usage: solt-resample [options] INPUT OUTPUT

Reads a point cloud or a mesh, resamples a surface (vtkBlueNoiseResampler) and writes the
new cloud. The surface is the input's own triangles when it has some (a mesh), or the
SOLT surface of its points (vtkSOLTSurface: one Delaunay fan per point in its PCA
tangent plane) for a cloud; --surface-from chooses.

  INPUT    .ply .vtp .obj .stl .xyz .pts .pcd .las (by extension, any case)
           .xyz: x y z [nx ny nz] per line, separators space/tab/comma, '#' comments
           .pts: [count line] x y z [intensity] [r g b] per line
           .pcd: PCL format, DATA ascii, binary or binary_compressed
           .las: LAS 1.0-1.4, point formats 0-10, with its arrays (Classification,
           Intensity, ...); .laz (compressed) is refused: decompress it first
           .ply (ascii or binary, any property type) and .obj: double coordinates
           stay double; a face naming a vertex that does not exist is an error
           Numbers use '.' (decimal commas are refused); a UTF-8 byte-order mark is
           skipped. Points with NaN/Inf coordinates in .xyz/.pts/.pcd are dropped (a
           warning gives the count); in the other formats the filters skip them with
           a warning.
  OUTPUT   .ply (binary, with Normals and Colors), .vtp (every array),
           .xyz (x y z nx ny nz per line) or .las (LAS 1.4: a LAS input's point
           format, scale and offset, else automatic; the other arrays as extra
           bytes). .ply .xyz .las coordinates are absolute (a .las input's
           LASOrigin added back; .vtp keeps points and LASOrigin field data as
           the reader gives them). Coordinates keep the precision of the
           points: .ply x y z are double when the points are double precision (.xyz
           .pts .pcd .obj and ASCII or double .ply inputs, Float64 .vtp), float when
           they are float (binary float .ply, .stl, Float32 .vtp); .xyz writes 17
           significant digits for double points, 9 for float ones; .vtp keeps the type.

Surface:
  --surface-from input|solt  the surface that is resampled: input = the input's own
                       triangles (polygons and triangle strips, triangulated; the input
                       has triangles when one of them has a nonzero area), solt = the
                       SOLT surface of the input's points, its cells ignored (default:
                       input when the input has triangles, solt otherwise; input on a
                       file without triangles is an error; the SOLT options below need
                       solt)
  --densify N          with --surface-from solt on a mesh: add N blue-noise points of
                       its triangles to its vertices before the SOLT (long thin CAD
                       triangles leave gaps the SOLT of the vertices bridges off the
                       surface), 1..100000000 (default: none)
  --repair             a defective mesh (holes, flipped, duplicated or stray faces,
                       non-manifold edges, self-intersections) in, a clean one out: the
                       SOLT of its vertices (its faces ignored; implies --surface-from
                       solt) is resampled and remeshed into --mesh FILE (needed), which
                       is edge- and vertex-manifold and oriented; the input's defects
                       and the mesh's counters are reported (docs/remesh.md, "Repairing
                       a mesh")
  --max-hole-edges N   with --mesh: boundary loops of at most N edges of the mesh are
                       filled, 0..1000 (default 12, about 4 spacings across; 0: none);
                       an outer boundary (a disc's rim) stays open

Outputs (written to temporary files and renamed at the end: nothing is written on failure):
  --surface FILE       also write the surface that was resampled (.ply or .vtp): the
                       SOLT, or the input's triangles
  --mesh FILE          also write a triangle mesh of the resampled points (.ply .vtp
                       .stl .obj; vtkSOLTRemesher: manifold, consistently oriented,
                       outward when closed, every point used; docs/remesh.md)
  --metrics FILE.json  write the metrics (vtkResamplingMetrics against the input, or
                       --reference, and against the SOLT surface when one was built),
                       counts, parameters, timings as JSON
  --picture FILE.png   render the resampled cloud (needs an X display, e.g. xvfb-run)
  --color-by NAME      the picture's colours: Colors (the cloud's RGB), Elevation,
                       Classification, Intensity, Normals, any point array, or none
                       (default: Colors when the cloud has them, else Elevation for a
                       flat scene, none for an object)
  --quiet              print nothing on success (errors still go to stderr)

Resampling (vtkBlueNoiseResampler); --target, --ratio and --min-distance exclude each other:
  --mode random|blue-noise|farthest  sampling mode (default blue-noise; farthest:
                       farthest-point sampling of the surface, an exact count)
  --target N           number of output points, 1..100000000 (default: the input's count)
  --ratio R            target = round(R x input count), R > 0 (0.25 = down, 4 = up)
  --min-distance D     blue noise with no two points closer than D (data units, D > 0);
                       the count follows from D (not with --mode random)
  --refine N           spacing refinement iterations after the blue-noise elimination
                       (repulsion within the surface, then a repair of the closest
                       pairs), 0..100 (default 12; 0: the elimination's points;
                       blue-noise --target/--ratio only)
  --relax N            on-surface relaxation iterations, 0..1000 (default 0;
                       not with --min-distance)
  --seed S             seed of the random candidates, any int (default 0)
  --candidate-factor F candidates per output point for blue noise, 2..20 (default 4)
  --multiplicity-weights on|off  weigh SOLT triangles by Multiplicity/3 (default on;
                       a mesh's own triangles have no Multiplicity: weighed by area)
  --feature-aware on|off     samples on the sharp creases first, denser blue noise near
                       them (default off; blue-noise --target/--ratio only, no --relax)
  --feature-angle A    crease threshold in degrees, 1..179 (default 30)
  --feature-density F  spacing at the creases is 1/F of the plain one, 1..5 (default 2)
  --feature-band B     width of the denser band, in plain spacings, 0.5..50 (default 2)
  --feature-method triangles|planes  crease detection: the normals of the resampled
                       surface's triangles (a mesh input's own, or the SOLT fans') or
                       planes fitted to the point neighbourhoods (scans, thin sheets,
                       sub-spacing chamfers) (default triangles)
  --feature-min-multiplicity M  SOLT triangles proposed by fewer than M fans do not
                       count for the crease detection, 1..255 (default 2; no effect on a
                       mesh's own triangles, which have no Multiplicity)

Point arrays (vtkBlueNoiseResampler's attribute policy, docs/attributes.md): categorical
arrays take the values of one source point (the same point for all of them), continuous
ones are blended (integers rounded). Default: Classification, ReturnNumber,
NumberOfReturns, PointSourceId, UserData, ScannerChannel, ClassificationFlags,
ScanDirectionFlag, EdgeOfFlightLine, Class, id and label names and other integer arrays
categorical; Intensity, Colors, Color, RGB, RGBA, NIR, Red, Green, Blue, Infrared,
ScanAngleRank and floating-point arrays continuous.
  --categorical NAMES  comma-separated point array names forced categorical
  --continuous NAMES   comma-separated point array names forced continuous (a name in
                       both lists is an error; a name the input lacks is a warning)

SOLT surface (vtkSOLTSurface; with --surface-from solt, or a cloud input):
  --neighborhood knn|radius  how neighbourhoods are gathered (default knn)
  --neighbors K        k nearest neighbours, 3..64 (default 16; knn only)
  --radius R           neighbourhood radius (data units, >= 0; 0 = automatic);
                       implies --neighborhood radius
  --radius-factor F    automatic radius = F x mean spacing, 0.1..100 (default 2.5)
  --tangent-threshold T  keep neighbours with |n_p . n_q| >= T, 0..1 (default 0.5)
  --degeneracy-tolerance E  coincidence tolerance (fraction of h), 0..0.1 (default 1e-06)
  --min-multiplicity M keep triangles proposed by at least M fans, 1..3 (default 1)
  --orient-normals on|off    orient normals consistently (default on)
  --outliers on|off    points off the sampled surface (outlier score > threshold) get
                       no triangle (default on; off: scored and counted only)
  --outlier-threshold T  outlier score threshold, 0.1..100 (default 1; higher flags fewer)
  --triangle-guard G   drop fan triangles longer than G x the smallest local length of
                       their vertices, 0 (off) or 1..100 (default 3)
  --denoise on|off     move the points onto robust local fits before the fans, sharp
                       creases kept (default off)
  --denoise-strength S largest move per point, in local spacings, 0..10 (default 1)
  --denoise-iterations N  fit passes of the denoising, 1..10 (default 2)
  --sheet-separation on|off  keep the far side of thin walls out of the fans (default off)
  --adaptive-neighborhoods on|off  widen open fans to cover every sector (default off)
  --max-memory SIZE    bound the SOLT's memory (2G, 512M: K, M, G, T suffixes, 1M..1024T):
                       a cloud too large for it is triangulated in spatial tiles, one
                       after another, each with a halo of neighbours (the same surface
                       as without; docs/design/cli.md); default: no bound

Metrics (with --metrics):
  --reference FILE     the mesh the metrics measure against instead of the input (a
                       clean CAD part, the ground truth of a noisy scan): any INPUT
                       format, with triangles; read and checked like the input; no
                       output may be it (needs --metrics)
  --coverage-samples N uniform samples of the reference for Coverage, >= 1 (default 200000)
  --histogram-bins N   bins of the nearest-neighbour histogram, 1..100000 (default 50)
  --volume on|off      volume preservation error (default on; the costliest metric)
  --volume-resolution N  winding-number grid cells along the longest side, 8..512 (default 64)
  --volume-neighbors K k of the metrics' SOLT reconstructions, 3..64 (default 16)

Other:
  --threads T          worker threads, 1..1024 (default: all hardware threads; more than
                       the process may run on are capped, with a warning; switches
                       ParaView's sequential VTK to the STDThread backend). Results are
                       identical for any T.
  -h, --help           this text
  --version            the SOLT version

Per-stage timings (read, SOLT, resample, metrics, write) are printed on stdout and
stored in the JSON. Warnings go to stderr after a successful run.

Exit codes: 0 success; 1 runtime failure (unreadable or malformed input, a filter error,
an output that cannot be written); 2 usage error (unknown option, missing or invalid
value, conflicting options, unsupported extension). A failure prints exactly one line
on stderr. Ctrl-C (SIGINT) or SIGTERM aborts the running filter and exits 1,
writing nothing.
)";
}

//------------------------------------------------------------------------------
ResampleOptions ParseResampleOptions(int argc, char* argv[])
{
  ResampleOptions o;
  std::vector<std::string> positional;
  std::set<std::string> given;
  std::string neighborhood;

  using Handler = std::function<void(const std::string&, const std::string&)>;
  const std::map<std::string, Handler> valued = {
    { "--surface", [&](const std::string&, const std::string& v) { o.Surface = v; } },
    { "--mesh", [&](const std::string&, const std::string& v) { o.Mesh = v; } },
    { "--max-hole-edges",
      [&](const std::string& n, const std::string& v) {
        o.MaxHoleEdges = static_cast<int>(Integer(n, v, 0, 1000));
      } },
    { "--metrics", [&](const std::string&, const std::string& v) { o.Metrics = v; } },
    { "--picture", [&](const std::string&, const std::string& v) { o.Picture = v; } },
    { "--color-by",
      [&](const std::string& n, const std::string& v) {
        if (v.empty())
        {
          Usage(n + " needs an array name or none");
        }
        o.ColorBy = v;
      } },
    { "--reference", [&](const std::string&, const std::string& v) { o.Reference = v; } },
    { "--densify",
      [&](const std::string& n, const std::string& v) { o.Densify = Integer(n, v, 1, 100000000); } },
    { "--surface-from",
      [&](const std::string& n, const std::string& v) {
        if (v != "input" && v != "solt")
        {
          Usage(n + " needs input or solt, got '" + v + "'");
        }
        o.SurfaceFrom = v == "input" ? ResampleOptions::SurfaceSource::Input
                                     : ResampleOptions::SurfaceSource::Solt;
      } },
    { "--mode",
      [&](const std::string& n, const std::string& v) {
        if (v != "random" && v != "blue-noise" && v != "farthest")
        {
          Usage(n + " needs random, blue-noise or farthest, got '" + v + "'");
        }
        o.RandomMode = v == "random";
        o.FarthestMode = v == "farthest";
      } },
    { "--target",
      [&](const std::string& n, const std::string& v) { o.Target = Integer(n, v, 1, 100000000); } },
    { "--ratio",
      [&](const std::string& n, const std::string& v) {
        o.Ratio = Real(n, v, 0.0, 1e6, true, "> 0");
      } },
    { "--min-distance",
      [&](const std::string& n, const std::string& v) {
        o.MinDistance = Real(n, v, 0.0, 1e300, true, "> 0");
      } },
    { "--refine",
      [&](const std::string& n, const std::string& v) {
        o.Refine = static_cast<int>(Integer(n, v, 0, 100));
      } },
    { "--relax",
      [&](const std::string& n, const std::string& v) {
        o.Relax = static_cast<int>(Integer(n, v, 0, 1000));
      } },
    { "--seed",
      [&](const std::string& n, const std::string& v) {
        o.Seed = static_cast<int>(Integer(n, v, -2147483647LL - 1, 2147483647LL));
      } },
    { "--candidate-factor",
      [&](const std::string& n, const std::string& v) { o.CandidateFactor = Real(n, v, 2.0, 20.0); } },
    { "--multiplicity-weights",
      [&](const std::string& n, const std::string& v) { o.MultiplicityWeights = OnOff(n, v); } },
    { "--feature-aware",
      [&](const std::string& n, const std::string& v) { o.FeatureAware = OnOff(n, v); } },
    { "--feature-angle",
      [&](const std::string& n, const std::string& v) { o.FeatureAngle = Real(n, v, 1.0, 179.0); } },
    { "--feature-density",
      [&](const std::string& n, const std::string& v) { o.FeatureDensity = Real(n, v, 1.0, 5.0); } },
    { "--feature-band",
      [&](const std::string& n, const std::string& v) { o.FeatureBand = Real(n, v, 0.5, 50.0); } },
    { "--feature-method",
      [&](const std::string& n, const std::string& v) {
        if (v != "triangles" && v != "planes")
        {
          Usage(n + " needs triangles or planes, got '" + v + "'");
        }
        o.FeaturePlanes = v == "planes";
      } },
    { "--feature-min-multiplicity",
      [&](const std::string& n, const std::string& v) {
        o.FeatureMinMultiplicity = static_cast<int>(Integer(n, v, 1, 255));
      } },
    { "--categorical",
      [&](const std::string& n, const std::string& v) {
        o.CategoricalArrays = JoinNames(ArrayNames(n, v));
      } },
    { "--continuous",
      [&](const std::string& n, const std::string& v) {
        o.ContinuousArrays = JoinNames(ArrayNames(n, v));
      } },
    { "--volume", [&](const std::string& n, const std::string& v) { o.Volume = OnOff(n, v); } },
    { "--volume-resolution",
      [&](const std::string& n, const std::string& v) {
        o.VolumeResolution = static_cast<int>(Integer(n, v, 8, 512));
      } },
    { "--volume-neighbors",
      [&](const std::string& n, const std::string& v) {
        o.VolumeNeighbors = static_cast<int>(Integer(n, v, 3, 64));
      } },
    { "--neighborhood",
      [&](const std::string& n, const std::string& v) {
        if (v != "knn" && v != "radius")
        {
          Usage(n + " needs knn or radius, got '" + v + "'");
        }
        neighborhood = v;
      } },
    { "--neighbors",
      [&](const std::string& n, const std::string& v) {
        o.Neighbors = static_cast<int>(Integer(n, v, 3, 64));
      } },
    { "--radius",
      [&](const std::string& n, const std::string& v) {
        o.Radius = Real(n, v, 0.0, 1e300, false, ">= 0");
      } },
    { "--radius-factor",
      [&](const std::string& n, const std::string& v) { o.RadiusFactor = Real(n, v, 0.1, 100.0); } },
    { "--tangent-threshold",
      [&](const std::string& n, const std::string& v) { o.TangentThreshold = Real(n, v, 0.0, 1.0); } },
    { "--degeneracy-tolerance",
      [&](const std::string& n, const std::string& v) {
        o.DegeneracyTolerance = Real(n, v, 0.0, 0.1);
      } },
    { "--min-multiplicity",
      [&](const std::string& n, const std::string& v) {
        o.MinimumMultiplicity = static_cast<int>(Integer(n, v, 1, 3));
      } },
    { "--orient-normals",
      [&](const std::string& n, const std::string& v) { o.OrientNormals = OnOff(n, v); } },
    { "--outliers",
      [&](const std::string& n, const std::string& v) { o.RemoveOutliers = OnOff(n, v); } },
    { "--outlier-threshold",
      [&](const std::string& n, const std::string& v) {
        o.OutlierThreshold = Real(n, v, 0.1, 100.0);
      } },
    { "--triangle-guard",
      [&](const std::string& n, const std::string& v) {
        o.TriangleGuard = Real(n, v, 0.0, 100.0, false, "0 (off) or 1..100");
        if (o.TriangleGuard > 0.0 && o.TriangleGuard < 1.0)
        {
          Usage(n + " needs a number 0 (off) or 1..100, got '" + v + "'");
        }
      } },
    { "--denoise",
      [&](const std::string& n, const std::string& v) { o.Denoise = OnOff(n, v); } },
    { "--denoise-strength",
      [&](const std::string& n, const std::string& v) {
        o.DenoiseStrength = Real(n, v, 0.0, 10.0);
      } },
    { "--denoise-iterations",
      [&](const std::string& n, const std::string& v) {
        o.DenoiseIterations = static_cast<int>(Integer(n, v, 1, 10));
      } },
    { "--sheet-separation",
      [&](const std::string& n, const std::string& v) { o.SheetSeparation = OnOff(n, v); } },
    { "--adaptive-neighborhoods",
      [&](const std::string& n, const std::string& v) {
        o.AdaptiveNeighborhoods = OnOff(n, v);
      } },
    { "--coverage-samples",
      [&](const std::string& n, const std::string& v) {
        o.CoverageSamples = Integer(n, v, 1, 100000000);
      } },
    { "--histogram-bins",
      [&](const std::string& n, const std::string& v) {
        o.HistogramBins = static_cast<int>(Integer(n, v, 1, 100000));
      } },
    { "--max-memory",
      [&](const std::string& n, const std::string& v) { o.MaxMemory = MemorySize(n, v); } },
    { "--threads",
      [&](const std::string& n, const std::string& v) {
        o.Threads = static_cast<int>(Integer(n, v, 1, 1024));
      } },
  };

  bool optionsEnded = false;
  for (int a = 1; a < argc; ++a)
  {
    std::string arg = argv[a];
    if (optionsEnded || arg.size() < 2 || arg[0] != '-')
    {
      positional.push_back(arg);
      continue;
    }
    if (arg == "--")
    {
      optionsEnded = true;
      continue;
    }
    if (arg == "-h" || arg == "--help")
    {
      o.Help = true;
      continue;
    }
    if (arg == "--version")
    {
      o.Version = true;
      continue;
    }
    if (arg == "--quiet" || arg == "-q")
    {
      o.Quiet = true;
      continue;
    }
    if (arg == "--repair")
    {
      if (o.Repair)
      {
        Usage("option --repair is given twice");
      }
      o.Repair = true;
      continue;
    }
    std::string value;
    bool hasValue = false;
    const size_t eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos)
    {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      hasValue = true;
    }
    const auto handler = valued.find(arg);
    if (handler == valued.end())
    {
      Usage("unknown option '" + arg + "' (see solt-resample --help)");
    }
    if (!hasValue)
    {
      if (a + 1 >= argc)
      {
        Usage("option " + arg + " needs a value");
      }
      value = argv[++a];
    }
    if (!given.insert(arg).second)
    {
      Usage("option " + arg + " is given twice");
    }
    handler->second(arg, value);
  }
  if (o.Help || o.Version)
  {
    return o;
  }

  // Conflicts.
  auto has = [&](const char* name) { return given.count(name) > 0; };
  const int countOptions = has("--target") + has("--ratio") + has("--min-distance");
  if (countOptions > 1)
  {
    Usage("--target, --ratio and --min-distance exclude each other (give one)");
  }
  if (o.RandomMode && has("--min-distance"))
  {
    Usage("--min-distance needs --mode blue-noise (random sampling has no minimum distance)");
  }
  if (has("--min-distance") && has("--relax"))
  {
    Usage("--relax is not applied with --min-distance (it could break the distance guarantee)");
  }
  if (has("--refine") && (o.RandomMode || o.FarthestMode || has("--min-distance")))
  {
    Usage("--refine applies to blue-noise target counts (not to --mode random, --mode "
          "farthest or --min-distance, whose points keep their meaning)");
  }
  if (o.FarthestMode && has("--min-distance"))
  {
    Usage("--min-distance needs --mode blue-noise (farthest-point sampling takes a count)");
  }
  if (o.RandomMode && has("--candidate-factor"))
  {
    Usage("--candidate-factor applies to blue noise, not to --mode random");
  }
  if (!o.FeatureAware && (has("--feature-angle") || has("--feature-density") ||
                           has("--feature-band") || has("--feature-method") ||
                           has("--feature-min-multiplicity")))
  {
    Usage("--feature-angle, --feature-density, --feature-band, --feature-method and "
          "--feature-min-multiplicity need --feature-aware on");
  }
  if (!o.Denoise && (has("--denoise-strength") || has("--denoise-iterations")))
  {
    Usage("--denoise-strength and --denoise-iterations need --denoise on");
  }
  if (o.FeatureAware && (o.RandomMode || o.FarthestMode || has("--min-distance") || has("--relax")))
  {
    Usage("--feature-aware works with blue-noise target counts only (not with --mode random, "
          "--mode farthest, --min-distance or --relax)");
  }
  if (has("--categorical") && has("--continuous"))
  {
    const std::vector<std::string> categorical = ArrayNames("--categorical", o.CategoricalArrays);
    const std::vector<std::string> continuous = ArrayNames("--continuous", o.ContinuousArrays);
    std::vector<std::string> both;
    for (const std::string& name : categorical)
    {
      if (std::find(continuous.begin(), continuous.end(), name) != continuous.end())
      {
        both.push_back(name);
      }
    }
    if (!both.empty())
    {
      Usage("--categorical and --continuous both name " + JoinNames(both) +
        " (an array is one or the other)");
    }
  }
  if (!o.Volume && (has("--volume-resolution") || has("--volume-neighbors")))
  {
    Usage("--volume-resolution and --volume-neighbors need --volume on");
  }
  if (neighborhood == "knn" && (has("--radius") || has("--radius-factor")))
  {
    Usage("--radius and --radius-factor need --neighborhood radius, not knn");
  }
  o.RadiusNeighborhood = neighborhood == "radius" || has("--radius") || has("--radius-factor");
  for (const char* solt : { "--neighborhood", "--neighbors", "--radius", "--radius-factor",
         "--tangent-threshold", "--degeneracy-tolerance", "--min-multiplicity",
         "--orient-normals", "--outliers", "--outlier-threshold", "--triangle-guard",
         "--denoise", "--denoise-strength", "--denoise-iterations", "--sheet-separation",
         "--adaptive-neighborhoods", "--max-memory" })
  {
    if (has(solt))
    {
      o.SoltOptionsGiven += (o.SoltOptionsGiven.empty() ? "" : " ") + std::string(solt);
    }
  }
  if (o.SurfaceFrom == ResampleOptions::SurfaceSource::Input && !o.SoltOptionsGiven.empty())
  {
    Usage(o.SoltOptionsGiven + ": SOLT options need --surface-from solt (with input, the "
          "input's own triangles are resampled)");
  }
  if (o.Repair && o.SurfaceFrom == ResampleOptions::SurfaceSource::Input)
  {
    Usage("--repair builds the SOLT of the input's vertices: it excludes --surface-from input "
          "(whose faces are the defects)");
  }
  if (has("--max-hole-edges") && !has("--mesh"))
  {
    Usage("--max-hole-edges needs --mesh (it is a parameter of the mesh)");
  }
  if (o.Repair && !has("--mesh"))
  {
    Usage("--repair needs --mesh FILE (the repaired mesh)");
  }
  if (o.Repair)
  {
    o.SurfaceFrom = ResampleOptions::SurfaceSource::Solt;
  }
  if (has("--densify") && o.SurfaceFrom != ResampleOptions::SurfaceSource::Solt)
  {
    Usage("--densify needs --surface-from solt (it adds points to the vertices the SOLT is "
          "built from)");
  }
  if (has("--reference") && !has("--metrics"))
  {
    Usage("--reference needs --metrics (it is the mesh the metrics measure against)");
  }
  if (o.RadiusNeighborhood && has("--neighbors"))
  {
    Usage("--neighbors applies to knn neighbourhoods, not to radius ones");
  }

  // Files.
  if (positional.size() != 2)
  {
    Usage(positional.size() < 2 ? "INPUT and OUTPUT are required (see solt-resample --help)"
                                : "too many arguments: '" + positional[2] +
          "' (expected INPUT OUTPUT)");
  }
  o.Input = positional[0];
  o.Output = positional[1];
  for (const std::string* path : { &o.Input, &o.Reference, &o.Output, &o.Surface, &o.Mesh })
  {
    if (!FormatHint(Extension(*path)).empty())
    {
      Usage(*path + ": " + FormatHint(Extension(*path)));
    }
  }
  if (!IsInputFormat(Extension(o.Input)))
  {
    Usage("unsupported input extension in '" + o.Input +
      "' (readable: .ply .vtp .obj .stl .xyz .pts .pcd .las)");
  }
  if (!o.Reference.empty() && !IsInputFormat(Extension(o.Reference)))
  {
    Usage("unsupported --reference extension in '" + o.Reference +
      "' (readable: .ply .vtp .obj .stl .xyz .pts .pcd, with triangles)");
  }
  if (!IsCloudOutputFormat(Extension(o.Output)))
  {
    Usage("unsupported output extension in '" + o.Output + "' (writable: .ply .vtp .xyz .las)");
  }
  if (!o.Surface.empty() && !IsSurfaceOutputFormat(Extension(o.Surface)))
  {
    Usage("unsupported --surface extension in '" + o.Surface + "' (writable: .ply .vtp)");
  }
  if (!o.Mesh.empty() && !IsMeshOutputFormat(Extension(o.Mesh)))
  {
    Usage("unsupported --mesh extension in '" + o.Mesh + "' (writable: .ply .vtp .stl .obj)");
  }
  if (!o.Metrics.empty() && Extension(o.Metrics) != "json")
  {
    Usage("--metrics needs a .json file, got '" + o.Metrics + "'");
  }
  if (!o.ColorBy.empty() && o.Picture.empty())
  {
    Usage("--color-by needs --picture (it colours the picture)");
  }
  if (!o.Picture.empty() && Extension(o.Picture) != "png")
  {
    Usage("--picture needs a .png file, got '" + o.Picture + "'");
  }
  std::set<std::string> outputs;
  for (const std::string* path : { &o.Output, &o.Surface, &o.Mesh, &o.Metrics, &o.Picture })
  {
    if (!path->empty() && !outputs.insert(*path).second)
    {
      Usage("two outputs are the same file '" + *path + "'");
    }
  }
  if (outputs.count(o.Input))
  {
    Usage("an output would overwrite the input '" + o.Input + "'");
  }
  if (!o.Reference.empty() && outputs.count(o.Reference))
  {
    Usage("an output would overwrite the --reference file '" + o.Reference + "'");
  }
  return o;
}
}
