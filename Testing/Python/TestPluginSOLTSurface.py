"""pvpython test of the SOLT ParaView plugin: load it by path, run PLY reader -> SOLT
Surface on the bundled fandisk, check numbers and every documented property.

    pvpython TestPluginSOLTSurface.py PLUGIN.so DATA_DIR
"""
import json
import os
import sys

from paraview.simple import LoadPlugin, PLYReader, servermanager

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())  # SOLTSurface, BlueNoiseResampler, ResamplingMetrics

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

reader = PLYReader(FileNames=[os.path.join(data, "fandisk.ply")])
solt = SOLTSurface(Input=reader)
expected = {"NeighborhoodMode": "K Nearest", "NumberOfNeighbors": 16, "Radius": 0.0,
            "RadiusFactor": 2.5, "TangentThreshold": 0.5, "DegeneracyTolerance": 1e-6,
            "MinimumMultiplicity": 1, "OrientNormals": 1, "SheetSeparation": 0,
            "AdaptiveNeighborhoods": 0}
for name, value in expected.items():
    got = solt.GetPropertyValue(name)
    check(got == value, "default %s = %r (got %r)" % (name, value, got))

solt.UpdatePipeline()
out = servermanager.Fetch(solt)
check(out.GetNumberOfPoints() == 6475, "same points as the input")
baseline = json.load(open(os.path.join(data, "Baseline", "SOLTSurfaceFandisk.json")))["metrics"]
tris = out.GetNumberOfCells()
ref = baseline["triangles"]
tol = max(ref["abs_tol"], ref["rel_tol"] * ref["value"])
check(abs(tris - ref["value"]) <= tol,
      "plugin gives the C++ baseline's %d +- %g triangles (got %d)" % (ref["value"], tol, tris))
check(out.GetCellData().GetArray("Multiplicity") is not None, "Multiplicity cell array")
check(out.GetPointData().GetArray("LocalLengthScale") is not None, "LocalLengthScale point array")
check(out.GetPointData().GetArray("Normals") is not None, "Normals point array")

solt.MinimumMultiplicity = 2
solt.UpdatePipeline()
consistent = servermanager.Fetch(solt).GetNumberOfCells()
check(0 < consistent < tris, "MinimumMultiplicity 2 keeps fewer triangles (%d < %d)" % (consistent, tris))

solt.MinimumMultiplicity = 1
solt.NeighborhoodMode = "Radius"
solt.UpdatePipeline()
radius = servermanager.Fetch(solt).GetNumberOfCells()
check(radius > 6475, "radius mode triangulates (%d triangles)" % radius)

# Blue Noise Resampler on the SOLT, measured by Resampling Metrics against the mesh.
solt.MinimumMultiplicity = 1
solt.NeighborhoodMode = "K Nearest"
resampler = BlueNoiseResampler(Input=solt, SamplingMode="Blue Noise (Target Count)",
                               TargetNumberOfPoints=3000, RelaxationIterations=2, Seed=3)
resampler.UpdatePipeline()
cloud = servermanager.Fetch(resampler)
check(cloud.GetNumberOfPoints() == 3000, "Blue Noise Resampler gives exactly 3000 points")
check(cloud.GetPointData().GetArray("SourceTriangle") is not None, "SourceTriangle array")
quality = ResamplingMetrics(Reference=reader, Result=resampler)
quality.UpdatePipeline()
qt = servermanager.Fetch(quality)
check(qt.GetColumnByName("PointToSurfaceMeanPercent").GetValue(0) < 0.1,
      "resampled points lie on the fandisk (%.4f%% of the diagonal)"
      % qt.GetColumnByName("PointToSurfaceMeanPercent").GetValue(0))
check(qt.GetColumnByName("Uniformity").GetValue(0) > 85.0,
      "blue-noise uniformity %.1f%%" % qt.GetColumnByName("Uniformity").GetValue(0))

# Resampling Metrics: the fandisk mesh against its own vertices, then against the SOLT's.
metrics = ResamplingMetrics(Reference=reader, Result=reader)
metrics.UpdatePipeline()
table = servermanager.Fetch(metrics)
value = lambda t, name: t.GetColumnByName(name).GetValue(0)
check(value(table, "ChamferDistance") == 0.0, "Resampling Metrics: a cloud against itself has Chamfer 0")
check(abs(value(table, "PointToSurfaceMax")) < 1e-6, "its vertices lie on the mesh")
check(0.0 < value(table, "Uniformity") < 100.0, "uniformity %.1f%%" % value(table, "Uniformity"))
check(value(table, "CoveragePercent") < 5.0, "coverage %.2f%% of the diagonal" % value(table, "CoveragePercent"))

finish()
