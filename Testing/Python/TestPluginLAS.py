"""pvpython test of the plugin's LAS reader and writer: a LAS 1.2 format 3 file (written by
Testing/Cli/las_bytes.py, UTM coordinates) opened by OpenDataFile (ReaderFactory), its
points and arrays checked, SOLT Surface + Blue Noise Resampler run on it and the result
saved by SaveData('x.las') (WriterFactory) and read back.

    pvpython TestPluginLAS.py PLUGIN.so DATA_DIR OUTPUT_DIR
"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import Delete, LoadPlugin, OpenDataFile, SaveData

plugin, data, scratch = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Cli"))
from las_bytes import las_bytes, read_las  # noqa: E402

os.makedirs(scratch, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402

n = 3000
utm = np.array([640000.0, 5100000.0, 0.0])
xy = np.random.default_rng(2).random((n, 2)) * 100.0
xyz = np.column_stack([xy, 50.0 + 0.2 * xy[:, 0]]) + utm
classes = np.random.default_rng(3).choice([2, 5, 6], n)
source = os.path.join(scratch, "in.las")
with open(source, "wb") as out:
    out.write(las_bytes(xyz, [0.001] * 3, utm, 3, 2, classes=classes,
                        intensity=np.arange(n) % 4000))

reader = OpenDataFile(source)
check(reader is not None and reader.GetXMLName() == "SOLTLASReader",
      "OpenDataFile picks the SOLT LAS reader for .las")
reader.UpdatePipeline()
cloud = servermanager.Fetch(reader)
check(cloud.GetNumberOfPoints() == n, "%d points read" % n)
pd = cloud.GetPointData()
for name in ("Intensity", "Classification", "ReturnNumber", "NumberOfReturns", "GpsTime"):
    check(pd.GetArray(name) is not None, "point array %s" % name)
origin = cloud.GetFieldData().GetArray("LASOrigin")
check(origin is not None and origin.GetTuple3(0) == tuple(utm), "LASOrigin = the offset")

solt = SOLTSurface(Input=reader)  # noqa: F821 (the plugin's proxies, LoadPlugin ns)
resampler = BlueNoiseResampler(Input=solt, Seed=1)  # noqa: F821
resampler.TargetNumberOfPoints = 800
resampler.UpdatePipeline()
target = os.path.join(scratch, "out.las")
if os.path.exists(target):
    os.remove(target)
SaveData(target, proxy=resampler)
check(os.path.isfile(target), "SaveData wrote out.las")
out = read_las(target)  # raises when the count disagrees with the size
check(out["count"] == 800 and out["format"] == 3, "800 points, the input's format 3")
check(np.array_equal(out["scale"], [0.001] * 3) and np.array_equal(out["offset"], utm),
      "the input's scale and offset")
local = out["xyz"] - utm
check(np.abs(local[:, 2] - (50.0 + 0.2 * local[:, 0])).max() <= 0.0015,
      "absolute UTM coordinates on the plane within 1.5 x the scale")
check(set(np.unique(out["classification"])) <= {2, 5, 6}, "the input's classes")
back = OpenDataFile(target)
back.UpdatePipeline()
check(servermanager.Fetch(back).GetNumberOfPoints() == 800, "out.las reads back")
for proxy in (back, resampler, solt, reader):
    Delete(proxy)

finish()
