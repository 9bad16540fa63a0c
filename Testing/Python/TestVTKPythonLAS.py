"""python3 test of the LAS classes of the VTK-mode Python package `solt`.

    PYTHONPATH=<build>/lib/python3.11/site-packages python3 TestVTKPythonLAS.py OUTPUT_DIR

NumPy points with UTM-sized coordinates -> vtkSOLTLASWriter (bytes in memory, written by
the caller) -> vtkSOLTLASReader: the classes are exported by `import solt`, the output
string is `bytes`, coordinates and arrays come back.
"""
import os
import struct
import sys

import numpy as np
import solt
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

out_dir = sys.argv[1]
os.makedirs(out_dir, exist_ok=True)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

check(hasattr(solt, "vtkSOLTLASReader") and hasattr(solt, "vtkSOLTLASWriter"),
      "import solt exports vtkSOLTLASReader and vtkSOLTLASWriter")
rng = np.random.default_rng(4)
xyz = np.column_stack([6.4e5 + rng.uniform(0, 500, 1000), 5.1e6 + rng.uniform(0, 500, 1000),
                       rng.uniform(0, 50, 1000)])
cloud = vtkPolyData()
points = vtkPoints()
points.SetData(numpy_to_vtk(xyz, deep=True))
cloud.SetPoints(points)
classes = rng.integers(0, 20, 1000).astype(np.uint8)
array = numpy_to_vtk(classes, deep=True)
array.SetName("Classification")
cloud.GetPointData().AddArray(array)

writer = solt.vtkSOLTLASWriter()
writer.SetInputData(cloud)
writer.WriteToOutputStringOn()
writer.Write()
data = writer.GetOutputString()
check(isinstance(data, bytes) and data[:4] == b"LASF", "GetOutputString() is the LAS bytes")
check(struct.unpack_from("<Q", data, 247)[0] == 1000, "64-bit point count 1000")
check(writer.GetWrittenPointFormat() == 6, "automatic point format 6 without colours")
path = os.path.join(out_dir, "python-las.las")
with open(path, "wb") as f:
    f.write(data)

reader = solt.vtkSOLTLASReader()
reader.SetFileName(path)
reader.Update()
out = reader.GetOutput()
origin = vtk_to_numpy(out.GetFieldData().GetArray("LASOrigin"))[0]
read = vtk_to_numpy(out.GetPoints().GetData()) + origin
check(out.GetNumberOfPoints() == 1000, "1000 points read back")
check(np.abs(read - xyz).max() <= 0.5e-4 * 1.001, "coordinates within half the 0.1 mm scale")
check(np.array_equal(vtk_to_numpy(out.GetPointData().GetArray("Classification")), classes),
      "Classification read back")
finish()
