"""pvpython test of the plugin's SOLT Remesh: the fandisk resampled to 5,000 blue-noise
points and remeshed (defaults, a closed genus-0 manifold on exactly those points, the
quality arrays and the counters in the field data).

    pvpython TestPluginRemesh.py PLUGIN.so DATA_DIR
"""
import os
import sys

from paraview.simple import LoadPlugin, PLYReader, servermanager

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

reader = PLYReader(FileNames=[os.path.join(data, "fandisk.ply")])
points = BlueNoiseResampler(Input=reader, TargetNumberOfPoints=5000, RelaxationIterations=5)
mesh = SOLTRemesh(Input=points)
for name, value in {"NumberOfNeighbors": 16, "MinimumMultiplicity": 2, "GapEdges": 2,
                    "MaximumHoleEdges": 12, "InsertUnusedPoints": 1}.items():
    got = mesh.GetPropertyValue(name)
    check(got == value, "default %s = %r (got %r)" % (name, value, got))
check(abs(mesh.GetPropertyValue("TriangleGuard") - 2.0) < 1e-12, "default TriangleGuard = 2")
mesh.UpdatePipeline()
out = servermanager.Fetch(mesh)
check(out.GetNumberOfPoints() == 5000, "the mesh is on the 5000 resampled points")
check(out.GetNumberOfPolys() == 2 * 5000 - 4,
      "closed genus 0: 2V - 4 triangles (got %d)" % out.GetNumberOfPolys())
fd = out.GetFieldData()
for name, value in {"Genus": 0, "BoundaryLoops": 0, "Components": 1, "NonManifoldEdges": 0,
                    "NonManifoldVertices": 0, "UnusedPoints": 0}.items():
    array = fd.GetArray(name)
    check(array is not None and array.GetTuple1(0) == value,
          "field data %s = %r" % (name, value))
for name in ("MinimumAngle", "Area"):
    array = out.GetCellData().GetArray(name)
    check(array is not None and array.GetNumberOfTuples() == out.GetNumberOfPolys(),
          "cell array %s, one value per triangle" % name)
finish()
