// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SOLTSurfaceParts.h
 * @brief (private) The steps vtkSOLTSurface's distributed run (one part per rank) and
 * its tiled run (one part per tile, one after another) share: the cloud-wide figures and
 * a part's points (vtkSOLTSurfaceDistributed.cxx, docs/design/distributed.md).
 */
#ifndef SOLTSurfaceParts_h
#define SOLTSurfaceParts_h

#include "Core/Communicator.h"
#include "Core/DistributedPoints.h"

#include "vtkSmartPointer.h"

#include <cstdint>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;
struct SOLTRecordLayout;

namespace SOLTPart
{
/// The stages that widen the halo.
struct StageReach
{
  bool Outliers;
  bool Adaptive;
  bool Denoise;
  int DenoiseIterations;
};

/// The outlier statistics' samples of one or several parts.
struct OutlierSampleSet
{
  std::vector<double> Spacings, Narrow, Wide;
};

/// The translation centre of the whole cloud, as one process chooses it. Collective.
bool WholeCloudCentre(
  solt::Communicator& comm, const solt::DistributedCloud& cloud, double center[3]);

/// A part's points (owned and ghosts, raw coordinates in global order) with its records
/// (without a layout: none).
vtkSmartPointer<vtkPolyData> PartOf(const solt::HaloCloud& halo, const SOLTRecordLayout& layout);
vtkSmartPointer<vtkPolyData> PartOf(const solt::HaloCloud& halo);

/// factor times the whole cloud's mean nearest-neighbour spacing, summed in global order
/// as one process sums it. Collective.
bool AutomaticRadius(vtkAlgorithm* self, solt::Communicator& comm,
  const solt::DistributedCloud& cloud, const double* center, double factor, double* radius);

/// Appends the outlier statistics' samples of the part's owned points.
void OutlierSamples(vtkAlgorithm* self, vtkPolyData* part, const solt::HaloCloud& halo,
  const solt::DistributedCloud& cloud, const double* center, int k, double radius,
  OutlierSampleSet& samples);

/// s_med and S_med of all ranks' samples. Collective.
bool OutlierMedians(solt::Communicator& comm, const OutlierSampleSet& samples, double* spacing,
  double* spread);

/// The k of a part's neighbourhoods.
int PartNeighbors(int requested, std::int64_t cloudSize);

/// The halo a part needs for its stages (k or radius neighbourhoods).
solt::HaloOptions PartHaloOptions(int k, double radius, const StageReach& reach);
} // namespace SOLTPart

#endif
