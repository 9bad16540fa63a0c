"""Both feature detection methods on PLY files' vertices (the figures of the README's
"Feature-aware resampling" and Filters/Core/PlanePairScores.h): SOLT of the cloud, then
Feature Distance Field with DetectionMethod TRIANGLE_NORMALS and PLANE_PAIRS, distance off.
VTK mode (python3 and the build's `solt` package):

    PYTHONPATH=build/vtk/lib/python3.11/site-packages VTK_SMP_BACKEND_IN_USE=STDThread \\
        /usr/bin/python3 Testing/Benchmarks/feature_methods.py FILE.ply [FILE.ply ...]

Prints one line per file and method: points, feature points, polylines, the detection's
seconds (the SOLT excluded).
"""
import os
import sys
import time

from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOPLY import vtkPLYReader

import solt

for path in sys.argv[1:]:
    reader = vtkPLYReader()
    reader.SetFileName(path)
    reader.Update()
    cloud = vtkPolyData()
    cloud.SetPoints(reader.GetOutput().GetPoints())
    surface = solt.vtkSOLTSurface()
    surface.SetInputData(cloud)
    surface.Update()
    for method, name in ((0, "triangle normals"), (1, "plane pairs")):
        features = solt.vtkFeatureDistanceField()
        features.SetInputData(surface.GetOutput())
        features.SetDetectionMethod(method)
        features.ComputeDistanceOff()
        start = time.perf_counter()
        features.Update()
        seconds = time.perf_counter() - start
        print("%s: %d points, %s: %d feature points, %d polylines, %.2f s" % (
            os.path.basename(path), cloud.GetNumberOfPoints(), name,
            features.GetNumberOfFeaturePoints(), features.GetNumberOfPolylines(), seconds))
