"""python3 test of the VTK-mode Python package `solt` (Debian's python3-vtk9).

    PYTHONPATH=<build>/lib/python3.11/site-packages python3 TestVTKPythonSOLTSurface.py DATA_DIR
"""
import json
import os
import sys

import solt
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOPLY import vtkPLYReader

data = sys.argv[1]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

reader = vtkPLYReader()
reader.SetFileName(os.path.join(data, "fandisk.ply"))
reader.Update()
cloud = vtkPolyData()
cloud.SetPoints(reader.GetOutput().GetPoints())

f = solt.vtkSOLTSurface()
check(f.GetNumberOfNeighbors() == 16 and f.GetOrientNormals(), "documented defaults")
check(not f.GetSheetSeparation() and not f.GetAdaptiveNeighborhoods(), "documented defaults")
f.SetInputData(cloud)
f.Update()
out = f.GetOutput()
baseline = json.load(open(os.path.join(data, "Baseline", "SOLTSurfaceFandisk.json")))["metrics"]
check(out.GetNumberOfPoints() == 6475, "same points as the input")
ref = baseline["triangles"]
tol = max(ref["abs_tol"], ref["rel_tol"] * ref["value"])
check(abs(out.GetNumberOfCells() - ref["value"]) <= tol,
      "Python gives the C++ baseline's %d +- %g triangles (got %d)"
      % (ref["value"], tol, out.GetNumberOfCells()))
check(f.GetFanTime() >= 0.0 and f.GetNeighborsTime() > 0.0, "stage timings are reported")
f.SetNeighborhoodModeToRadius()
f.Update()
check(f.GetEffectiveRadius() > 0.0, "automatic radius %g" % f.GetEffectiveRadius())

b = solt.vtkBlueNoiseResampler()
b.SetInputConnection(f.GetOutputPort())
b.SetTargetNumberOfPoints(2000)
b.Update()
check(b.GetOutput().GetNumberOfPoints() == 2000, "vtkBlueNoiseResampler: exactly 2000 points")
check(b.GetCategoricalArrays() is None and b.GetContinuousArrays() is None,
      "no overrides by default")
b.SetCategoricalArrays("OutlierScore")
b.Update()
entries = b.GetOutput().GetFieldData().GetAbstractArray("AttributePolicy")
policy = set(entries.GetValue(i) for i in range(entries.GetNumberOfValues())) if entries else set()
expected = {"OutlierScore:categorical", "IsOutlier:categorical", "LocalLengthScale:continuous"}
check(expected <= policy,
      "SetCategoricalArrays from Python: %s" % sorted(policy))

m = solt.vtkResamplingMetrics()
m.SetReferenceData(reader.GetOutput())
m.SetResultData(f.GetOutput())
m.Update()
table = m.GetOutputDataObject(0)
check(table.GetColumnByName("ChamferDistance").GetValue(0) == 0.0,
      "vtkResamplingMetrics: the SOLT keeps the input points (Chamfer 0)")
check(m.GetOutputDataObject(1).GetNumberOfRows() == 50, "50-bin histogram")

finish()
