"""One run of the distributed pipeline, for TestDistributedPipeline.py: under
`mpirun -np N pvbatch`, each bundled cloud is read on rank 0, split into spatial pieces
(vertex cells, then D3) or left whole on rank 0 ("all on rank 0"), and goes through
SOLT Surface, Blue Noise Resampler (target count, minimum distance; feature-aware on
fandisk) and Resampling Metrics, all piece-aware. Rank 0 writes what the ranks made together: the SOLT (a .vtp),
every resampled cloud (a .vtp) and the metrics tables (one JSON file).

    pvbatch DistributedPipelineWorker.py PLUGIN.so DATA_DIR OUT_DIR
"""
import json
import os
import sys

from paraview import servermanager, simple
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

plugin, data, out = sys.argv[1:4]
simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
os.makedirs(out, exist_ok=True)
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
DISTRIBUTION_ARRAYS = ("___D3___GlobalNodeIds", "vtkGhostType", "vtkOriginalPointIds")


def write(proxy, path):
    """The proxy's output gathered on rank 0, written as binary VTP (doubles kept exactly)."""
    data_object = servermanager.Fetch(proxy)
    for array in DISTRIBUTION_ARRAYS:
        data_object.GetPointData().RemoveArray(array)
        data_object.GetCellData().RemoveArray(array)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(data_object)
    writer.SetDataModeToBinary()
    writer.Write()
    return data_object.GetNumberOfPoints()


def table_rows(proxy):
    """The rows of the proxy's metrics table as a view sees them: every rank's rows appended
    on rank 0 (vtkPVMergeTables, as the spreadsheet view gathers a table), as dicts."""
    reducer = servermanager.filters.ReductionFilter(Input=proxy)
    reducer.PostGatherHelperName = "vtkPVMergeTables"
    table = servermanager.Fetch(reducer)
    simple.Delete(reducer)
    return [{table.GetColumn(c).GetName(): table.GetColumn(c).GetValue(r)
             for c in range(table.GetNumberOfColumns())} for r in range(table.GetNumberOfRows())]


report = {"ranks": ranks}
for name in ("kitten", "fandisk"):
    reader = simple.PLYReader(FileNames=[os.path.join(data, name + ".ply")])
    reader.UpdatePipeline()
    bounds = reader.GetDataInformation().GetBounds()
    diagonal = sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)) ** 0.5
    vertices = simple.MaskPoints(Input=reader, OnRatio=1, MaximumNumberofPoints=2 ** 31 - 1,
                                 ProportionallyDistributeMaximumNumberOfPoints=0,
                                 GenerateVertices=1, SingleVertexPerCell=1)
    pieces = simple.D3(Input=vertices, BoundaryMode="Assign cells uniquely")
    for split, cloud in (("d3", pieces), ("rank0", reader)):
        key = "%s-%s" % (name, split)
        surface = simple.SOLTSurface(Input=cloud)
        surface.UpdatePipeline()
        write(surface, os.path.join(out, key + "-solt.vtp"))
        modes = [("count", {"SamplingMode": "Blue Noise (Target Count)",
                            "TargetNumberOfPoints": 3000})]
        if split == "d3":
            modes.append(("distance", {"SamplingMode": "Blue Noise (Minimum Distance)",
                                       "MinimumDistance": 0.012 * diagonal}))
        if split == "d3" and name == "fandisk":
            modes.append(("feature", {"SamplingMode": "Blue Noise (Target Count)",
                                      "TargetNumberOfPoints": 3000, "FeatureAware": 1}))
        for mode, settings in modes:
            resampler = simple.BlueNoiseResampler(Input=surface, Seed=7, **settings)
            resampler.UpdatePipeline()
            points = write(resampler, os.path.join(out, "%s-%s.vtp" % (key, mode)))
            metrics = simple.ResamplingMetrics(Reference=cloud, Result=resampler)
            metrics.UpdatePipeline()
            report["%s-%s" % (key, mode)] = {"points": points, "diagonal": diagonal,
                                             "spacing": settings.get("MinimumDistance"),
                                             "metrics": table_rows(metrics)}
            simple.Delete(metrics)
            simple.Delete(resampler)
        simple.Delete(surface)
    for proxy in (pieces, vertices, reader):
        simple.Delete(proxy)
with open(os.path.join(out, "report.json"), "w") as f:
    json.dump(report, f, indent=1)
print("worker: %d rank(s), report in %s" % (ranks, out), flush=True)
