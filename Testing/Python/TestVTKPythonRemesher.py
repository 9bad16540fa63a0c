"""python3 test of vtkSOLTRemesher through the VTK-mode Python package `solt`.

    PYTHONPATH=<build>/lib/python3.11/site-packages python3 TestVTKPythonRemesher.py DATA_DIR
"""
import os
import sys

import solt
from vtkmodules.vtkIOPLY import vtkPLYReader

data = sys.argv[1]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

reader = vtkPLYReader()
reader.SetFileName(os.path.join(data, "fandisk.ply"))
resampler = solt.vtkBlueNoiseResampler()
resampler.SetInputConnection(reader.GetOutputPort())
resampler.SetTargetNumberOfPoints(5000)
resampler.SetRelaxationIterations(5)

remesher = solt.vtkSOLTRemesher()
check(remesher.GetNumberOfNeighbors() == 16 and remesher.GetMinimumMultiplicity() == 2 and
      remesher.GetMaximumHoleEdges() == 12 and remesher.GetInsertUnusedPoints(),
      "documented defaults")
remesher.SetInputConnection(resampler.GetOutputPort())
remesher.Update()
mesh = remesher.GetOutput()
check(mesh.GetNumberOfPoints() == 5000, "the mesh is on the resampled points")
check(mesh.GetNumberOfPolys() == 2 * 5000 - 4, "closed genus-0 triangle count 2V - 4 (got %d)"
      % mesh.GetNumberOfPolys())
check(remesher.GetGenus() == 0.0 and remesher.GetNumberOfBoundaryLoops() == 0 and
      remesher.GetNumberOfComponents() == 1, "fandisk: genus 0, closed, one piece")
check(remesher.GetNumberOfNonManifoldEdges() == 0 and
      remesher.GetNumberOfNonManifoldVertices() == 0, "manifold")
check(remesher.GetNumberOfUnusedPoints() == 0, "every point used")
fd = mesh.GetFieldData()
check(fd.GetArray("Genus").GetValue(0) == 0.0 and fd.GetArray("BoundaryLoops").GetValue(0) == 0,
      "field data counters")
angles = mesh.GetCellData().GetArray("MinimumAngle")
check(angles is not None and angles.GetNumberOfTuples() == mesh.GetNumberOfPolys() and
      angles.GetRange()[0] > 5.0, "MinimumAngle per triangle, no sliver")
check(mesh.GetCellData().GetArray("Area") is not None, "Area per triangle")
check(remesher.GetCandidateTime() > 0.0, "step timings are reported")

# The static topology counters, on the remesh and on the input mesh (fandisk is closed).
from vtkmodules.vtkCommonDataModel import vtkFieldData  # noqa: E402
counts = vtkFieldData()
check(solt.vtkSOLTRemesher.ComputeTopology(mesh, counts), "ComputeTopology from Python")
check(counts.GetArray("NonManifoldEdges").GetValue(0) == 0 and
      counts.GetArray("InconsistentEdges").GetValue(0) == 0 and
      counts.GetArray("Triangles").GetValue(0) == mesh.GetNumberOfPolys(),
      "the remesh's own counters: manifold, oriented, every triangle")
reader.Update()
input_counts = vtkFieldData()
solt.vtkSOLTRemesher.ComputeTopology(reader.GetOutput(), input_counts)
check(input_counts.GetArray("Genus").GetValue(0) == 0.0 and
      input_counts.GetArray("BoundaryLoops").GetValue(0) == 0, "fandisk.ply: genus 0, closed")

# The metrics of the remesh: its triangle quality and the relative-area histogram.
metrics = solt.vtkResamplingMetrics()
metrics.SetReferenceConnection(reader.GetOutputPort())
metrics.SetResultData(mesh)
metrics.SetComputeVolume(False)
metrics.SetCoverageSamples(5000)
metrics.Update()
table = metrics.GetOutputDataObject(0)
column = lambda name: table.GetColumnByName(name).GetValue(0)  # noqa: E731
check(column("ResultTriangles") == mesh.GetNumberOfPolys(), "the metrics see the triangles")
check(abs(column("MinimumAngle") - angles.GetRange()[0]) < 1e-3,
      "the metrics' minimum angle is the remesher's MinimumAngle minimum")
check(column("MinimumAngleAbove30Percent") <= column("MinimumAngleAbove20Percent") <= 100.0,
      "angle shares ordered")
areas = metrics.GetOutputDataObject(2)
total = sum(areas.GetColumnByName("Count").GetValue(b) for b in range(areas.GetNumberOfRows()))
check(areas.GetNumberOfRows() == 30 and total == mesh.GetNumberOfPolys(),
      "30 relative-area bins holding every triangle")
finish()
