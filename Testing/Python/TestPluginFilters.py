"""pvpython test of the SOLT plugin as a ParaView user meets it: the menu category, every
filter and Sampling Mode, the readers users load (PLY, VTP, OBJ, STL, CSV through Table To
Points), multiblock inputs, progress events and abort.

    pvpython TestPluginFilters.py PLUGIN.so DATA_DIR OUTPUT_DIR
"""
import math
import os
import sys

from paraview import servermanager
from paraview.simple import (CSVReader, Delete, GroupDatasets, LoadPlugin, MergeBlocks,
                             OpenDataFile, PLYReader, TableToPoints)

plugin, data, scratch = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(scratch, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def fetch(proxy):
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


# --- The menu: every SOLT filter under "Point Cloud Resampling". ---------------------
pxm = servermanager.ProxyManager()
for name in ("SOLTSurface", "BlueNoiseResampler", "ResamplingMetrics"):
    definition = pxm.GetPrototypeProxy("filters", name)
    hints = definition.GetHints() if definition else None
    menu = hints.FindNestedElementByName("ShowInMenu") if hints else None
    check(menu is not None and menu.GetAttribute("category") == "Point Cloud Resampling",
          "%s is in the Point Cloud Resampling menu" % name)
    if definition:
        doc = definition.GetDocumentation()
        check(bool(doc.GetShortHelp()) and bool(doc.GetLongHelp()), "%s has documentation" % name)
        it = definition.NewPropertyIterator()
        it.Begin()
        undocumented = []
        while not it.IsAtEnd():
            prop = it.GetProperty()
            if not prop.GetInformationOnly() and not (prop.GetDocumentation()
                                                      and prop.GetDocumentation().GetDescription()):
                undocumented.append(it.GetKey())
            it.Next()
        check(not undocumented, "%s: every property documented %s" % (name, undocumented or ""))

# --- Readers: PLY, VTP, OBJ, STL, CSV -> Table To Points, all into SOLT Surface. ---------
fandisk = PLYReader(FileNames=[os.path.join(data, "fandisk.ply")])
mesh = fetch(fandisk)
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

files = {}
for ext, writer in (("vtp", vtkXMLPolyDataWriter()), ("obj", vtkOBJWriter()),
                    ("stl", vtkSTLWriter())):
    files[ext] = os.path.join(scratch, "fandisk." + ext)
    writer.SetInputData(mesh)
    writer.SetFileName(files[ext])
    if ext == "vtp":
        # Inline binary: Debian 12's expat (2.5.0-1+deb12u5, with expat 2.6's reparse deferral
        # backported) makes VTK's XML readers fail on appended raw data.
        writer.SetDataModeToBinary()
    check(writer.Write() == 1, "wrote %s" % files[ext])
files["csv"] = os.path.join(scratch, "fandisk.csv")
with open(files["csv"], "w") as out:
    out.write("x,y,z\n")
    for i in range(mesh.GetNumberOfPoints()):
        out.write("%.9g,%.9g,%.9g\n" % mesh.GetPoint(i))

sources = {"ply": fandisk}
for ext in ("vtp", "obj", "stl"):
    sources[ext] = OpenDataFile(files[ext])
csv = CSVReader(FileName=[files["csv"]])
sources["csv"] = TableToPoints(Input=csv, XColumn="x", YColumn="y", ZColumn="z")
for ext, source in sources.items():
    check(source is not None, "ParaView opens the %s file" % ext)
    if source is None:
        continue
    solt = SOLTSurface(Input=source)
    out = fetch(solt)
    # STL stores each triangle's corners separately: ParaView's STL reader merges them.
    check(out.GetNumberOfPoints() == 6475, "%s -> SOLT Surface keeps the 6475 fandisk points (got %d)"
          % (ext, out.GetNumberOfPoints()))
    check(out.GetNumberOfCells() > 12000, "%s -> SOLT Surface triangulates (%d triangles)"
          % (ext, out.GetNumberOfCells()))
    Delete(solt)

# --- Blue Noise Resampler: every Sampling Mode. ----------------------------------------
solt = SOLTSurface(Input=fandisk)
soltData = fetch(solt)
resampler = BlueNoiseResampler(Input=solt, Seed=7)
check(resampler.SamplingMode == "Blue Noise (Target Count)", "default Sampling Mode is Target Count")
domain = resampler.GetProperty("SamplingMode").Available
check(domain == ["Random", "Blue Noise (Target Count)", "Blue Noise (Minimum Distance)",
                 "Farthest Point"],
      "Sampling Mode choices %s" % domain)
diag = math.sqrt(sum((mesh.GetBounds()[2 * i + 1] - mesh.GetBounds()[2 * i]) ** 2 for i in range(3)))
for mode in domain:
    resampler.SamplingMode = mode
    resampler.TargetNumberOfPoints = 2000
    resampler.MinimumDistance = 0.02 * diag
    out = fetch(resampler)
    n = out.GetNumberOfPoints()
    if mode == "Blue Noise (Minimum Distance)":
        check(200 < n < 20000, "%s: %d points at spacing %.3g" % (mode, n, 0.02 * diag))
    else:
        check(n == 2000, "%s: exactly 2000 points (got %d)" % (mode, n))
    normals = out.GetPointData().GetArray("Normals")
    check(normals is not None and normals.GetNumberOfTuples() == n, "%s: Normals on every point" % mode)
    check(out.GetPointData().GetArray("SourceTriangle") is not None, "%s: SourceTriangle array" % mode)
resampler.SamplingMode = "Blue Noise (Target Count)"


# --- Attribute policy: the defaults, then both overrides (advanced string properties). ---
def policy_of(proxy):
    entries = fetch(proxy).GetFieldData().GetAbstractArray("AttributePolicy")
    if not entries:
        return set()
    return set(entries.GetValue(i) for i in range(entries.GetNumberOfValues()))


policy = policy_of(resampler)
check({"IsOutlier:categorical", "OutlierScore:continuous"} <= policy,
      "default policy: integer IsOutlier categorical, float OutlierScore continuous %s" % policy)
resampler.CategoricalArrays = "OutlierScore"
resampler.ContinuousArrays = "IsOutlier"
policy = policy_of(resampler)
check({"IsOutlier:continuous", "OutlierScore:categorical"} <= policy,
      "Categorical Arrays / Continuous Arrays flip the policy %s" % policy)
resampler.CategoricalArrays = ""
resampler.ContinuousArrays = ""

# --- Resampling Metrics: a one-row table a user can read by column name. ----------------
metrics = ResamplingMetrics(Reference=fandisk, Result=resampler)
table = fetch(metrics)
check(table.IsA("vtkTable") and table.GetNumberOfRows() == 1, "metrics: a one-row table")
for column in ("ChamferDistance", "ChamferDistancePercent", "HausdorffDistance",
               "Hausdorff99Distance", "PointToSurfaceMean", "Coverage", "Uniformity",
               "RelativeRadius", "CompressionRatio", "ReferencePoints", "ResultPoints"):
    array = table.GetColumnByName(column)
    check(array is not None and math.isfinite(array.GetValue(0)),
          "metrics column %s = %s" % (column, array.GetValue(0) if array else None))
check(table.GetColumnByName("ResultPoints").GetValue(0) == 2000, "ResultPoints is the resampled count")
metrics.UpdatePipeline()
histogram = servermanager.Fetch(metrics, idx=1)
check(histogram.GetNumberOfRows() == 50 and histogram.GetColumnByName("Count") is not None,
      "second output: 50-bin histogram with a Count column")

# --- Multiblock: every block processed, same structure out. -----------------------------
kitten = PLYReader(FileNames=[os.path.join(data, "kitten.ply")])
group = GroupDatasets(Input=[kitten, fandisk])
gsolt = SOLTSurface(Input=group)
blocks = fetch(gsolt)
check(blocks.IsA("vtkMultiBlockDataSet") and blocks.GetNumberOfBlocks() == 2,
      "SOLT Surface on a 2-block input gives 2 blocks")
if blocks.GetNumberOfBlocks() == 2:
    check([blocks.GetBlock(i).GetNumberOfPoints() for i in range(2)] == [5210, 6475],
          "each block keeps its own points")
    check(min(blocks.GetBlock(i).GetNumberOfCells() for i in range(2)) > 5000,
          "each block is triangulated")
gres = BlueNoiseResampler(Input=gsolt, TargetNumberOfPoints=800, Seed=1)
blocks = fetch(gres)
check(blocks.IsA("vtkMultiBlockDataSet")
      and [blocks.GetBlock(i).GetNumberOfPoints() for i in range(blocks.GetNumberOfBlocks())] == [800, 800],
      "Blue Noise Resampler resamples each block to 800 points")
# Resampling Metrics compares two point sets, not block pairs: the GUI does not offer it on
# multiblock inputs (its input domain refuses composite data); merge the blocks first.
ref_domain = pxm.GetPrototypeProxy("filters", "ResamplingMetrics").GetProperty("Reference") \
    .GetDomain("input_type")
check(not ref_domain.IsInDomain(group.SMProxy, 0), "Resampling Metrics refuses a multiblock Reference")
check(ref_domain.IsInDomain(kitten.SMProxy, 0), "Resampling Metrics accepts a point cloud Reference")
merged = ResamplingMetrics(Reference=MergeBlocks(Input=group), Result=MergeBlocks(Input=gres))
t = fetch(merged)
check(t.GetNumberOfRows() == 1 and t.GetColumnByName("ResultPoints").GetValue(0) == 1600,
      "after Merge Blocks: metrics of all 1600 points against both clouds")


# --- Progress and abort, observed on the VTK algorithms behind the proxies. -------------
def progress_of(proxy, change):
    algorithm = proxy.GetClientSideObject()
    values = []
    tag = algorithm.AddObserver("ProgressEvent", lambda o, e: values.append(o.GetProgress()))
    change()
    proxy.UpdatePipeline()
    algorithm.RemoveObserver(tag)
    return values


for proxy, change in ((solt, lambda: setattr(solt, "NumberOfNeighbors", 12)),
                      (resampler, lambda: setattr(resampler, "Seed", 8)),
                      (metrics, lambda: setattr(metrics, "Seed", 3))):
    values = progress_of(proxy, change)
    name = proxy.GetXMLLabel()
    check(len(values) >= 3, "%s: %d progress events" % (name, len(values)))
    check(all(0.0 <= v <= 1.0 for v in values) and all(a <= b for a, b in zip(values, values[1:])),
          "%s: progress non-decreasing within [0, 1]" % name)
    check(bool(values) and values[-1] == 1.0 and len(set(values)) >= 3,
          "%s: progress moves and ends at 1" % name)

# Abort: the first progress event asks the SOLT to stop; it must stop early with an empty
# triangle set rather than finish the job (or crash).
algorithm = solt.GetClientSideObject()
seen = []


def abort(o, e):
    seen.append(o.GetProgress())
    if o.GetProgress() > 0.0:
        o.SetAbortExecute(1)


tag = algorithm.AddObserver("ProgressEvent", abort)
solt.NumberOfNeighbors = 14
solt.UpdatePipeline()
algorithm.RemoveObserver(tag)
aborted = algorithm.GetOutputDataObject(0).GetNumberOfCells()
algorithm.SetAbortExecute(0)
full = progress_of(solt, lambda: setattr(solt, "NumberOfNeighbors", 15))
check(aborted < soltData.GetNumberOfCells() and len(seen) < len(full),
      "abort honoured: %d triangles after %d of %d progress events"
      % (aborted, len(seen), len(full)))
solt.NumberOfNeighbors = 16
check(fetch(solt).GetNumberOfCells() == soltData.GetNumberOfCells(), "runs again after an abort")

finish()
