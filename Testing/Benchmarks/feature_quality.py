"""Feature-aware blue noise away from the features (the figures of
Filters/Core/AdaptiveElimination.h): SOLT of a PLY file's vertices, then Blue Noise
Resampler with FeatureAware on at each target count; for the half of the output farthest
from the features (by its FeatureDistance), and for the free samples of the crease band
(FeatureDistance below SurfaceSpacing), the uniformity (1 - sigma / mu of the
nearest-neighbour distances, %) and the smallest over the mean nearest-neighbour distance.
VTK mode (python3 and the build's `solt` package):

    PYTHONPATH=build/vtk/lib/python3.11/site-packages VTK_SMP_BACKEND_IN_USE=STDThread \\
        /usr/bin/python3 Testing/Benchmarks/feature_quality.py MESH.ply TARGET [TARGET ...]

e.g. `... ../shared/data/meshes/fandisk.ply 6000 50000`. Prints one line per target: the
count, the resampler's seconds, and both uniformities and min / mean ratios.
"""
import sys
import time

import numpy as np
from scipy.spatial import cKDTree  # a dependency of python3-open3d, which both modes install
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOPLY import vtkPLYReader

import solt

reader = vtkPLYReader()
reader.SetFileName(sys.argv[1])
reader.Update()
cloud = vtkPolyData()
cloud.SetPoints(reader.GetOutput().GetPoints())
surface = solt.vtkSOLTSurface()
surface.SetInputData(cloud)
for target in map(int, sys.argv[2:]):
    resampler = solt.vtkBlueNoiseResampler()
    resampler.SetInputConnection(surface.GetOutputPort())
    resampler.SetSamplingModeToBlueNoiseCount()
    resampler.SetTargetNumberOfPoints(target)
    resampler.FeatureAwareOn()
    start = time.time()
    resampler.Update()
    seconds = time.time() - start
    out = resampler.GetOutput()
    points = vtk_to_numpy(out.GetPoints().GetData())
    distance = vtk_to_numpy(out.GetPointData().GetArray("FeatureDistance"))
    nearest = cKDTree(points).query(points, k=2)[0][:, 1]
    far = distance > np.median(distance)
    d = nearest[far]
    # The crease band: free samples closer to a feature than SurfaceSpacing, where the
    # spacing is FeatureSpacing whatever the band width (it is at least SurfaceSpacing).
    fixed = vtk_to_numpy(out.GetPointData().GetArray("IsFeatureSample")).astype(bool)
    spacing = out.GetFieldData().GetArray("SurfaceSpacing").GetTuple1(0)
    b = nearest[~fixed & (distance < spacing)]
    print(f"{len(points)} points, {seconds:.2f} s: far half uniformity {100 * (1 - d.std() / d.mean()):.2f}%, "
          f"min / mean nearest neighbour {d.min() / d.mean():.3f}; crease band ({len(b)} free samples) "
          f"uniformity {100 * (1 - b.std() / b.mean()):.2f}%, min / mean {b.min() / b.mean():.3f}")
