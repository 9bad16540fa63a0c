"""The piece-aware filters under `mpirun -np N pvbatch`, as a ParaView batch user runs
them: DistributedPipelineWorker.py on 1, 2 and 3 ranks (oversubscribed), on the bundled
kitten and fandisk, split by D3 or held whole by rank 0. Checks against the 1-rank run
(docs/design/distributed.md says what is guaranteed):
- SOLT Surface: the same oriented triangles and the same normals;
- Blue Noise Resampler, target count: the exact count, no point twice, the closest pair
  no closer than 0.95 of the 1-rank one, uniformity within 0.3 points, coverage within
  10%; minimum distance: no pair closer than the distance, the count within 5%,
  uniformity within 0.3 points, coverage within 20%; feature-aware (fandisk): the exact
  count, the 1-rank feature samples (positions within 1e-6 of the diagonal: float output),
  the closest pair no closer than 0.95 of the 1-rank one, uniformity within 1 point;
- Resampling Metrics over the ranks: one row in what a view gathers (every rank's rows
  appended), every value equal (relative 1e-9) to the metrics of the same gathered
  result computed by one process.

    pvpython TestDistributedPipeline.py PVBATCH MPIRUN PLUGIN.so SOURCE_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys

from paraview import servermanager, simple
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

pvbatch, mpirun, plugin, source, work = sys.argv[1:6]
here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(source, "Testing", "Data")
sys.path.insert(0, here)
from checks import check, finish  # noqa: E402

simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
shutil.rmtree(work, ignore_errors=True)
# pvpython initialises MPI as a singleton: its OpenMPI/PMIx variables must not reach the
# child mpirun, which would take itself for a nested job.
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "OPAL_"))}
runs = {}
for ranks in (1, 2, 3):
    out = os.path.join(work, "np%d" % ranks)
    command = [mpirun, "--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
               "-np", str(ranks), pvbatch, os.path.join(here, "DistributedPipelineWorker.py"),
               plugin, data, out]
    print(" ".join(command), flush=True)
    run = subprocess.run(command, capture_output=True, text=True, timeout=400, env=env)
    log = run.stdout + run.stderr
    errors = [line for line in log.splitlines() if "ERR|" in line or "Traceback" in line]
    check(run.returncode == 0 and not errors,
          "%d rank(s): the worker ran without error (exit %d) %s" % (ranks, run.returncode, errors[:3]))
    if run.returncode != 0 or errors:
        print(log[-4000:])
    report = os.path.join(out, "report.json")
    runs[ranks] = (out, json.load(open(report)) if os.path.isfile(report) else None)
    check(runs[ranks][1] is not None and runs[ranks][1]["ranks"] == ranks,
          "%d rank(s): the worker ran on %d rank(s)" % (ranks, ranks))


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def oriented_triangles(mesh):
    """Each triangle as its three corners' coordinates, rotated so the smallest comes first
    (the orientation is kept), and the normal at every point by its coordinates."""
    points = mesh.GetPoints()
    corner = (lambda i: tuple(points.GetPoint(i))) if points else None
    triangles = set()
    polys = mesh.GetPolys()
    ids = polys.GetConnectivityArray() if polys else None
    offsets = polys.GetOffsetsArray() if polys else None
    for c in range(polys.GetNumberOfCells() if polys else 0):
        start, end = int(offsets.GetValue(c)), int(offsets.GetValue(c + 1))
        t = [corner(int(ids.GetValue(k))) for k in range(start, end)]
        k = t.index(min(t))
        triangles.add(tuple(t[k:] + t[:k]))
    normals = {}
    array = mesh.GetPointData().GetNormals()
    for i in range(mesh.GetNumberOfPoints() if array else 0):
        normals[corner(i)] = tuple(array.GetTuple3(i))
    return triangles, normals


def duplicates_of(cloud):
    points = [tuple(cloud.GetPoint(i)) for i in range(cloud.GetNumberOfPoints())]
    return len(points) - len(set(points))


def one_process_metrics(reference_split, name, result_path):
    """Resampling Metrics of a gathered result, by this one process."""
    created = [simple.PLYReader(FileNames=[os.path.join(data, name + ".ply")])]
    if reference_split == "d3":  # the workers' D3 pieces hold the points as vertices
        created.append(simple.MaskPoints(
            Input=created[-1], OnRatio=1, MaximumNumberofPoints=2 ** 31 - 1,
            ProportionallyDistributeMaximumNumberOfPoints=0, GenerateVertices=1,
            SingleVertexPerCell=1))
    reference = created[-1]
    created.append(simple.XMLPolyDataReader(FileName=[result_path]))
    created.append(simple.ResamplingMetrics(Reference=reference, Result=created[-1]))
    table = servermanager.Fetch(created[-1])
    row = {table.GetColumn(c).GetName(): table.GetColumn(c).GetValue(0)
           for c in range(table.GetNumberOfColumns())} if table.GetNumberOfRows() else {}
    for proxy in reversed(created):
        simple.Delete(proxy)
    return row


def feature_samples(cloud):
    """The sorted positions of the samples placed on the creases (IsFeatureSample 1)."""
    flags = cloud.GetPointData().GetArray("IsFeatureSample")
    return sorted(tuple(cloud.GetPoint(i)) for i in range(cloud.GetNumberOfPoints())
                  if flags and flags.GetTuple1(i) > 0)


def same(a, b):
    if a != a and b != b:  # both NaN
        return True
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b)) + 1e-12


base_dir, base = runs[1]
for ranks in (2, 3):
    out, report = runs[ranks]
    if base is None or report is None:
        continue
    for name in ("kitten", "fandisk"):
        for split in ("d3", "rank0"):
            key = "%s-%s" % (name, split)
            what = "%d ranks, %s (%s)" % (ranks, name, "D3 pieces" if split == "d3" else "all on rank 0")
            one, many = (oriented_triangles(read(os.path.join(d, key + "-solt.vtp")))
                         for d in (base_dir, out))
            check(len(one[0]) > 5000 and many[0] == one[0],
                  "%s: SOLT Surface gives the 1-rank triangles (%d vs %d, %d in common)"
                  % (what, len(many[0]), len(one[0]), len(many[0] & one[0])))
            check(many[1] == one[1], "%s: the same normals at the same points" % what)
            modes = ("count", "distance") if split == "d3" else ("count",)
            if split == "d3" and name == "fandisk":
                modes += ("feature",)
            for mode in modes:
                label = "%s, %s mode" % (what, mode)
                entry, single = report.get(key + "-" + mode), base.get(key + "-" + mode)
                check(entry is not None and single is not None and entry["metrics"]
                      and single["metrics"], "%s: points and metrics written" % label)
                if not (entry and single and entry["metrics"] and single["metrics"]):
                    continue
                got, ref = entry["metrics"][0], single["metrics"][0]
                check(len(entry["metrics"]) == 1,
                      "%s: one metrics row over all ranks (%d)" % (label, len(entry["metrics"])))
                result_path = os.path.join(out, "%s-%s.vtp" % (key, mode))
                duplicates = duplicates_of(read(result_path))
                check(duplicates == 0, "%s: no point twice (%d)" % (label, duplicates))
                n, n1 = entry["points"], single["points"]
                if mode == "feature":
                    check(n == 3000, "%s: the exact global count (%d)" % (label, n))
                    mine, theirs = (feature_samples(read(os.path.join(d, "%s-%s.vtp" % (key, mode))))
                                    for d in (out, base_dir))
                    # The output points are floats (as the input's): one process's doubles
                    # and the ranks' (equal to 1e-16) may round to neighbouring floats.
                    apart = max((min(max(abs(u - v) for u, v in zip(a, b)) for b in theirs)
                                 for a in mine), default=float("inf"))
                    check(len(theirs) > 100 and len(mine) == len(theirs) and
                          apart <= 1e-6 * entry["diagonal"],
                          "%s: the 1-rank feature samples (%d, 1 rank %d; farthest %.3g from its twin)"
                          % (label, len(mine), len(theirs), apart))
                    check(got["MinNearestNeighbor"] >= 0.95 * ref["MinNearestNeighbor"],
                          "%s: closest pair %.6g, 1 rank %.6g" % (
                              label, got["MinNearestNeighbor"], ref["MinNearestNeighbor"]))
                elif mode == "count":
                    check(n == 3000, "%s: the exact global count (%d)" % (label, n))
                    check(got["MinNearestNeighbor"] >= 0.95 * ref["MinNearestNeighbor"],
                          "%s: closest pair %.6g, 1 rank %.6g" % (
                              label, got["MinNearestNeighbor"], ref["MinNearestNeighbor"]))
                else:
                    check(got["MinNearestNeighbor"] >= entry["spacing"] * (1 - 1e-12),
                          "%s: closest pair %.6g, not below the distance %.6g" % (
                              label, got["MinNearestNeighbor"], entry["spacing"]))
                    check(abs(n - n1) <= n1 / 20, "%s: %d points, 1 rank %d" % (label, n, n1))
                # Feature-aware: the free samples' density follows the feature distance,
                # and the ranks' elimination differs from one process's (documented).
                check(got["Uniformity"] >= ref["Uniformity"] - (1.0 if mode == "feature" else 0.3),
                      "%s: uniformity %.2f%%, 1 rank %.2f%%" % (label, got["Uniformity"], ref["Uniformity"]))
                # Coverage (the largest distance from the reference to the result) is one
                # far point: one process's own, in minimum-distance mode on fandisk, moves
                # 15% with the seed (seeds 1-8: 0.0200-0.0230), hence 20% there.
                bound = 1.1 if mode == "count" else 1.2
                check(got["Coverage"] <= bound * ref["Coverage"],
                      "%s: coverage %.6g, 1 rank %.6g (bound %.0f%% above)" % (
                          label, got["Coverage"], ref["Coverage"], 100 * (bound - 1)))
                local = one_process_metrics(split, name, result_path)
                differ = sorted(k for k in got if k not in local or not same(got[k], local[k]))
                check(local and not differ, "%s: Resampling Metrics over the ranks equal one "
                      "process's on the same points%s" % (
                          label, "" if not differ else " (differ: %s)" % ", ".join(
                              "%s %r vs %r" % (k, got[k], local.get(k)) for k in differ[:4])))
finish()
