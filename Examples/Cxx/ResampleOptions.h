// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   ResampleOptions.h
 * @brief  The command line of solt-resample: every parameter of vtkSOLTSurface and
 *         vtkBlueNoiseResampler, outputs, threads; strict parsing.
 *
 * ParseResampleOptions() accepts `--name value` and `--name=value`, and `--` to end the
 * options. Unknown options, missing or malformed values, values outside a parameter's
 * documented range (no silent clamping), conflicting options (`--target`, `--ratio`,
 * `--min-distance` are mutually exclusive; `--mode random` with `--min-distance`;
 * `--neighbors` with radius neighbourhoods; `--color-by` without `--picture`;
 * `--feature-*` without `--feature-aware on`, an array name both in `--categorical` and
 * in `--continuous`,
 * or feature-aware sampling with `--mode random`, `--min-distance` or `--relax`; SOLT
 * options with `--surface-from input`) and unsupported file extensions throw
 * UsageError, whose what() is the one line the tool prints before exiting with code 2.
 */
#ifndef ResampleOptions_h
#define ResampleOptions_h

#include <stdexcept>
#include <string>

namespace solt_cli
{
class UsageError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

struct ResampleOptions
{
  std::string Input, Output;           // positional
  std::string Surface, Metrics, Picture; // optional outputs ("" = none)
  std::string Mesh; // --mesh FILE: the remesh of the resampled points (vtkSOLTRemesher)
  std::string Reference;               // --reference FILE: the metrics' mesh ("" = the input)
  std::string ColorBy;                 // --color-by NAME: the picture's colours (CloudColoring.h)
  bool Quiet = false;
  bool Help = false;
  bool Version = false;

  /// --surface-from: which surface is resampled. Automatic (not given): the input's own
  /// triangles when it has any (MeshTriangles.h), else the SOLT of its points.
  enum class SurfaceSource
  {
    Automatic,
    Input,
    Solt
  };
  SurfaceSource SurfaceFrom = SurfaceSource::Automatic;
  /// The SOLT options given on the command line (they have no effect on the input path).
  std::string SoltOptionsGiven;
  long long Densify = 0; ///< --densify N: blue-noise points of a mesh added to its vertices
  /// --repair: a defective mesh in, the --mesh of its SOLT's resampling out (implies
  /// --surface-from solt, needs --mesh; the input's and the mesh's defects are reported).
  bool Repair = false;
  int MaxHoleEdges = 12; ///< --max-hole-edges N: the remesher's MaximumHoleEdges

  // vtkSOLTSurface
  bool RadiusNeighborhood = false; // --neighborhood knn|radius, or implied by --radius
  int Neighbors = 16;
  double Radius = 0.0; // 0 = automatic (RadiusFactor x mean spacing)
  double RadiusFactor = 2.5;
  double TangentThreshold = 0.5;
  double DegeneracyTolerance = 1e-6;
  int MinimumMultiplicity = 1;
  bool OrientNormals = true;
  bool RemoveOutliers = true;
  double OutlierThreshold = 1.0;
  double TriangleGuard = 3.0;
  bool Denoise = false;
  double DenoiseStrength = 1.0;
  int DenoiseIterations = 2;
  bool SheetSeparation = false;
  bool AdaptiveNeighborhoods = false;
  /// --max-memory SIZE: bytes the SOLT may hold (0: no bound); above it the SOLT runs
  /// in spatial tiles (vtkSOLTSurface's NumberOfTiles, planned by Core/TilePlan.h).
  double MaxMemory = 0.0;

  // vtkBlueNoiseResampler
  bool RandomMode = false;   // --mode random|blue-noise|farthest
  bool FarthestMode = false;
  long long Target = -1;     // --target N (-1: not given)
  double Ratio = 0.0;        // --ratio R (0: not given)
  double MinDistance = 0.0;  // --min-distance D (0: not given)
  int Refine = 12; // --refine N: vtkBlueNoiseResampler's RefinementIterations
  int Relax = 0;
  int Seed = 0;
  double CandidateFactor = 4.0;
  bool MultiplicityWeights = true;
  bool FeatureAware = false;
  double FeatureAngle = 30.0;
  double FeatureDensity = 2.0;
  double FeatureBand = 2.0;
  bool FeaturePlanes = false; // --feature-method planes
  int FeatureMinMultiplicity = 2;
  /// --categorical / --continuous NAMES: the attribute policy overrides, as
  /// vtkBlueNoiseResampler's CategoricalArrays / ContinuousArrays ("" = not given).
  std::string CategoricalArrays, ContinuousArrays;

  // vtkResamplingMetrics
  long long CoverageSamples = 200000;
  int HistogramBins = 50;
  bool Volume = true;
  int VolumeResolution = 64;
  int VolumeNeighbors = 16;

  int Threads = 0; // 0: not given (all hardware threads)
};

/// Parses argv; throws UsageError. With --help or --version, positionals are not required.
ResampleOptions ParseResampleOptions(int argc, char* argv[]);

/// The --help text (every option with its default, exit codes).
std::string ResampleHelpText();
}

#endif
