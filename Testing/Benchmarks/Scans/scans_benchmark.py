# SPDX-License-Identifier: BSD-3-Clause
"""SOLT on scan-like clouds: every stress kind of Testing/Scans/stress_clouds.py made from a
ground-truth mesh, resampled by the CLI and by peers, measured against the clean mesh;
plus, on the real scans, the share of SOLT area a triangle guard would reject.

Run it through `scripts/benchmark-scans.sh` (which picks the build and the interpreter);
directly (VTK mode):

    PYTHONPATH=build/vtk/lib/python3.11/site-packages /usr/bin/python3 scans_benchmark.py \
        --backend vtk --cli build/vtk/Examples/Cxx/solt-resample [options]

Options: `--full` (bunny, fandisk, dragon_100k instead of bunny), `--datasets a,b` (mesh
stems or PLY paths), `--kinds a,b`, `--target` (default 20000), `--cap` (seconds per
Open3D run, default 240), `--no-peers`, `--no-real-scans`, `--coverage-samples` (default
100000), `--seed` (default 1), `--out` (default out/benchmark-scans), `--keep-outputs`,
`--report-only` (rewrite report.md from report.json), `--docs FILE` (also write the docs
page generated from the report, e.g. docs/scans-benchmark.md).

Rows per data set and kind (every row starts from the same stress cloud, unoriented):
- `solt`: the CLI with its defaults (`--target T --seed S --surface s.vtp`);
- `solt-outliers-off`: the same with `--outliers off`, only when the CLI's --help lists
  `--outliers` (the row is reported as not applicable otherwise);
- `solt-denoise-on`: the defaults with `--denoise on`, only when the CLI lists `--denoise`;
- `vtk-sor+solt`: vtkStatisticalOutlierRemoval (SampleSize 25, StandardDeviationFactor
  1.0) upstream of the CLI with its defaults;
- `open3d`: Open3D's remove_statistical_outlier(20, 2.0) + normals + orientation +
  Poisson depth 9 + sample_points_poisson_disk(T) (open3d_scan_peer.py), under the cap.
The report's command line is $SOLT_SCANS_COMMAND when set (the script sets it).
Time: wall-clock seconds without reading and writing (the CLI's own SOLT + resample
timings; the VTK filter's Update(); Open3D's stages). Quality: our vtkResamplingMetrics
with the clean mesh (the vertices used by its triangles) on port 0 (reference) and the
row's points on port 1 (result): point-to-surface mean and max, Hausdorff, coverage (all
% of the clean mesh's diagonal), uniformity; no volume. Plus the 99.9th percentile of the
point-to-surface distances (vtkStaticCellLocator, numpy): the bunny's max is set by a few
triangles over the holes of its base, which SOLT closes and the clean mesh leaves open. Outlier detection, where a row
tells which input points it rejects (the SOLT surface's `IsOutlier` point array, the
points a peer's outlier removal dropped): recall over the injected points farther than
0.5% of the diagonal from every clean vertex, precision over every flagged point (any
injected point counts as correct), and the share of the clean points flagged.

Real scans (Testing/Data kitten and ../shared/data/clouds: building, autzen_trim,
table_scene_lms400): the CLI with its defaults and, when the CLI lists any of them, with
`--outliers off`, `--denoise off`, `--triangle-guard <off>` ("before"); the share of the
SOLT surface's area in triangles whose longest edge exceeds 3 x the smallest positive
LocalLengthScale of their vertices (what a triangle guard at 3 would reject).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, os.path.join(HERE, "..", "Suite"))
sys.path.insert(0, os.path.join(ROOT, "Testing", "Scans"))
from benchmark_suite import machine_info  # noqa: E402
from cli_help import help_text, off_value  # noqa: E402
from ply_io import read_ply, write_mesh_ply, write_points_ply  # noqa: E402
from scans_report import write_docs, write_report  # noqa: E402
from solt_backend import finite_or_none, make_backend  # noqa: E402
from stress_clouds import KINDS, referenced_vertices, write_stress_cloud  # noqa: E402

SYSTEM_PYTHON = "/usr/bin/python3"  # Debian's: python3-open3d is built for it
METHODS = ["solt", "solt-outliers-off", "solt-denoise-on", "vtk-sor+solt", "open3d"]
OWN_METHODS = 3  # the CLI's rows, run with --no-peers too
METRICS = {"PointToSurfaceMeanPercent": "p2s_mean", "PointToSurfaceMaxPercent": "p2s_max",
           "HausdorffDistancePercent": "hausdorff", "CoveragePercent": "coverage",
           "Uniformity": "uniformity"}
DETECTABLE_PERCENT = 0.5
GUARD_FACTOR = 3.0
REAL_SCANS = ["kitten", "building", "autzen_trim", "table_scene_lms400"]
# Options that turn a newer stage off, for the "before" rows; the value is read from --help.
NEW_STAGES = ["--outliers", "--denoise", "--triangle-guard"]


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--backend", choices=["paraview", "vtk"], required=True)
    p.add_argument("--plugin", help="SOLTPlugin.so (ParaView backend)")
    p.add_argument("--cli", help="solt-resample")
    p.add_argument("--data", default=os.environ.get("SOLT_SHARED_DATA") or
                   os.path.join(ROOT, "..", "shared", "data"))
    p.add_argument("--full", action="store_true")
    p.add_argument("--datasets")
    p.add_argument("--kinds")
    p.add_argument("--target", type=int, default=20000)
    p.add_argument("--cap", type=float, default=240.0)
    p.add_argument("--no-peers", action="store_true")
    p.add_argument("--no-real-scans", action="store_true")
    p.add_argument("--coverage-samples", type=int, default=100000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default="out/benchmark-scans")
    p.add_argument("--keep-outputs", action="store_true")
    p.add_argument("--report-only", action="store_true")
    p.add_argument("--docs", help="also write the docs page generated from the report")
    a = p.parse_args(argv)
    a.kinds = [k for k in (a.kinds or ",".join(KINDS)).split(",") if k]
    unknown = [k for k in a.kinds if k not in KINDS]
    if unknown:
        p.error("unknown kind(s) %s; known: %s" % (", ".join(unknown), ", ".join(KINDS)))
    a.datasets = [d for d in (a.datasets or ("bunny,fandisk,dragon_100k" if a.full else
                                             "bunny")).split(",") if d]
    if not a.report_only and not (a.cli and os.access(a.cli, os.X_OK)):
        p.error("--cli must name the solt-resample executable")
    if a.backend == "paraview" and not a.plugin and not a.report_only:
        p.error("--backend paraview needs --plugin PATH/SOLTPlugin.so")
    a.worker_python = sys.executable
    return a


# ----------------------------------------------------------------------------- the CLI
def stages_from_stdout(stdout):
    """{"solt": s, "resample": s, ...} from the CLI's `timings (s):` line."""
    m = re.search(r"timings \(s\):([^(\n]*)", stdout)
    if not m:
        return {}
    return {k.lower(): float(v) for k, v in re.findall(r"([A-Za-z]+) ([0-9.eE+-]+)", m.group(1))}


def run_cli(args, cloud, out, extra, surface=None):
    """Runs the CLI; returns (status, {solt, resample} seconds, wall seconds)."""
    command = [args.cli, cloud, out, "--target", str(args.target), "--seed", str(args.seed)]
    command += (["--surface", surface] if surface else []) + list(extra)
    t0 = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        lines = done.stderr.strip().splitlines()
        return "failed: " + (lines[-1][:200] if lines else "exit %d" % done.returncode), {}, wall
    timings = stages_from_stdout(done.stdout)
    return "ok", {k: timings[k] for k in ("solt", "resample") if k in timings}, wall


# ----------------------------------------------------------------------------- surfaces
def read_surface(path):
    """(points, triangles, {point array name: numpy array}) of a .vtp."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    points = vtk_to_numpy(poly.GetPoints().GetData()).astype(float) if poly.GetPoints() else None
    polys = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()) if poly.GetNumberOfPolys() else []
    triangles = polys.reshape(-1, 3) if len(polys) else None
    data = poly.GetPointData()
    arrays = {}
    for i in range(data.GetNumberOfArrays()):
        try:
            arrays[data.GetArrayName(i)] = vtk_to_numpy(data.GetArray(i))
        except (AttributeError, TypeError, ValueError):  # bit or string arrays: not needed
            pass
    return points, triangles, arrays


def guard_share(points, triangles, length_scale, factor=GUARD_FACTOR):
    """Share (%) of the area, and count, of triangles whose longest edge exceeds factor x
    the smallest positive LocalLengthScale of their vertices."""
    import numpy as np
    if triangles is None or length_scale is None:
        return {"triangles": 0, "area_percent": None, "count": 0}
    a, b, c = (points[triangles[:, i]] for i in range(3))
    longest = np.sqrt(np.max([((b - a) ** 2).sum(1), ((c - b) ** 2).sum(1),
                              ((a - c) ** 2).sum(1)], axis=0))
    h = np.where(length_scale > 0, length_scale, np.inf)[triangles].min(axis=1)
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    long_ = longest > factor * h
    total = float(area.sum())
    return {"triangles": int(len(triangles)), "count": int(long_.sum()),
            "area_percent": 100.0 * float(area[long_].sum()) / total if total > 0 else None}


def detection(flagged, info):
    """Recall/precision of a set of flagged input ids against the sidecar's injected ids."""
    injected = set(info["outlier_ids"])
    far = {i for i, d in zip(info["outlier_ids"], info["outlier_distance_percent"])
           if d > DETECTABLE_PERCENT}
    flagged = set(int(i) for i in flagged)
    clean_flagged = len(flagged - injected)
    return {"flagged": len(flagged), "injected": len(injected), "detectable": len(far),
            "recall": 100.0 * len(flagged & far) / len(far) if far else None,
            "precision": (100.0 * len(flagged & injected) / len(flagged)
                          if flagged and injected else None),
            "clean_flagged_percent": 100.0 * clean_flagged / max(1, info["counts"]["clean"])}


def surface_flags(surface, n_input):
    """Input ids flagged by the SOLT surface's IsOutlier, or None when it has none."""
    import numpy as np
    if not surface or not os.path.exists(surface):
        return None
    points, _, arrays = read_surface(surface)
    flags = arrays.get("IsOutlier")
    if flags is None or points is None or len(points) != n_input:
        return None
    return np.flatnonzero(np.asarray(flags).reshape(len(points), -1)[:, 0] != 0)


# ----------------------------------------------------------------------------- peers
def vtk_sor(cloud, out, double=False):
    """vtkStatisticalOutlierRemoval (25, 1.0) of the PLY cloud; writes the kept points.
    Returns (seconds, removed input ids)."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersPoints import vtkStatisticalOutlierRemoval
    points, _ = read_ply(cloud)
    poly = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(points, deep=True))
    poly.SetPoints(vtk_points)
    ids = numpy_to_vtk(np.arange(len(points), dtype=np.int64), deep=True)
    ids.SetName("InputId")
    poly.GetPointData().AddArray(ids)
    sor = vtkStatisticalOutlierRemoval()
    sor.SetInputData(poly)
    sor.SetSampleSize(25)
    sor.SetStandardDeviationFactor(1.0)
    t0 = time.perf_counter()
    sor.Update()
    seconds = time.perf_counter() - t0
    kept = vtk_to_numpy(sor.GetOutput().GetPointData().GetArray("InputId"))
    write_points_ply(out, points[kept], double)
    return seconds, np.setdiff1d(np.arange(len(points)), kept)


def run_open3d(args, cloud, out, work):
    """Open3D's pipeline under the cap. Returns (status, stages, removed ids)."""
    import numpy as np
    job = {"input": cloud, "output": out, "inliers": out + ".inliers.json",
           "target": args.target, "nb_neighbors": 20, "std_ratio": 2.0, "knn": 16, "depth": 9,
           "density_quantile": 0.01}
    job_path = os.path.join(work, "open3d-job.json")
    with open(job_path, "w") as f:
        json.dump(job, f)
    env = dict(os.environ, OMP_WAIT_POLICY=os.environ.get("OMP_WAIT_POLICY", "passive"))
    try:
        done = subprocess.run([SYSTEM_PYTHON, os.path.join(HERE, "open3d_scan_peer.py"),
                               job_path], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, timeout=args.cap, env=env)
    except subprocess.TimeoutExpired:
        return "exceeded cap (%g s)" % args.cap, {}, None
    rows = [json.loads(l[4:]) for l in done.stdout.splitlines() if l.startswith("ROW ")]
    if done.returncode != 0 or not rows:
        lines = done.stderr.strip().splitlines()
        return "failed: " + (lines[-1][:200] if lines else "exit %d" % done.returncode), {}, None
    with open(job["inliers"]) as f:
        kept = np.array(json.load(f), dtype=np.int64)
    n = read_ply(cloud)[0].shape[0]
    return rows[0]["status"], rows[0]["stages"], np.setdiff1d(np.arange(n), kept)


# ----------------------------------------------------------------------------- rows
def p2s_percentile(reference, output, q=99.9):
    """The q-th percentile of the distances from the output's points to the reference
    mesh, % of the mesh's bounding-box diagonal."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import reference as vtk_ref, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkStaticCellLocator
    mesh_points, triangles = read_ply(reference)
    mesh_points = np.ascontiguousarray(mesh_points, dtype=np.float64)
    diagonal = float(np.linalg.norm(mesh_points.max(axis=0) - mesh_points.min(axis=0)))
    points = vtkPoints()
    points.SetData(numpy_to_vtk(mesh_points, deep=True))
    cells = vtkCellArray()
    cells.SetData(3, numpy_to_vtkIdTypeArray(
        np.ascontiguousarray(triangles, dtype=np.int64).ravel(), deep=True))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    locator = vtkStaticCellLocator()
    locator.SetDataSet(mesh)
    locator.BuildLocator()
    closest, cell, sub, d2 = [0.0, 0.0, 0.0], vtk_ref(0), vtk_ref(0), vtk_ref(0.0)
    distances = []
    for x in np.asarray(read_ply(output)[0], dtype=np.float64):
        locator.FindClosestPoint(x, closest, cell, sub, d2)
        distances.append(d2.get())
    if not distances or not diagonal > 0:
        return None
    return 100.0 * float(np.sqrt(np.percentile(distances, q))) / diagonal


def measure(backend, args, reference, output):
    values, _, seconds = backend.metrics(reference, output, args.coverage_samples, 50,
                                         args.seed, volume=False)
    metrics = {key: finite_or_none(values.get(column)) for column, key in METRICS.items()}
    metrics["n_out"] = int(values.get("ResultPoints", 0))
    metrics["p2s_p999"] = p2s_percentile(reference, output)
    return metrics, seconds


def method_row(args, backend, method, cloud, info, reference, work, options):
    """One row: runs `method` on the stress cloud and measures it."""
    out = os.path.join(work, "%s-%s.ply" % (info["kind"], method))
    surface = os.path.join(work, "%s-%s.vtp" % (info["kind"], method))
    row = {"method": method, "status": "ok", "stages": {}, "detection": None, "options": []}
    removed = None
    if method == "solt-outliers-off" and not options.get("--outliers"):
        row["status"] = "not applicable: the CLI has no --outliers"
        return row
    if method == "solt-denoise-on" and not options.get("--denoise"):
        row["status"] = "not applicable: the CLI has no --denoise"
        return row
    if method in ("solt", "solt-outliers-off", "solt-denoise-on"):
        row["options"] = {"solt": [], "solt-outliers-off": ["--outliers", options["--outliers"]],
                          "solt-denoise-on": ["--denoise", "on"]}[method]
        row["status"], row["stages"], _ = run_cli(args, cloud, out, row["options"], surface)
        removed = surface_flags(surface, info["counts"]["total"]) if row["status"] == "ok" else None
    elif method == "vtk-sor+solt":
        filtered = os.path.join(work, "%s-sor-input.ply" % info["kind"])
        seconds, removed = vtk_sor(cloud, filtered)
        row["status"], stages, _ = run_cli(args, filtered, out, [])
        row["stages"] = dict({"outlier_removal": seconds}, **stages)
    elif method == "open3d":
        row["status"], row["stages"], removed = run_open3d(args, cloud, out, work)
    if removed is not None:
        row["detection"] = detection(removed, info)
    row["total_s"] = sum(row["stages"].values()) if row["status"] == "ok" else None
    if row["status"] == "ok":
        try:
            row["metrics"], row["metrics_s"] = measure(backend, args, reference, out)
        except Exception as e:  # an unreadable output is the row's failure
            row["status"] = "failed: metrics: %s" % e
    if not args.keep_outputs:
        for path in (out, surface):
            if os.path.exists(path):
                os.remove(path)
    return row


def find_mesh(args, name):
    if os.path.isfile(name):
        return os.path.abspath(name)
    path = os.path.join(args.data, "meshes", name + ".ply")
    if not os.path.isfile(path):
        sys.exit("scans_benchmark: no mesh %r (not a file, not in %s/meshes)" % (name, args.data))
    return path


def run_dataset(args, backend, options, name, report):
    mesh = find_mesh(args, name)
    stem = os.path.splitext(os.path.basename(mesh))[0]
    work = os.path.join(os.path.abspath(args.out), "work", stem)
    os.makedirs(work, exist_ok=True)
    points, triangles, _ = referenced_vertices(*read_ply(mesh))
    reference = os.path.join(work, "reference.ply")
    write_mesh_ply(reference, points, triangles, double=True)
    report["datasets"].append({"name": stem, "path": mesh, "vertices": len(points),
                               "triangles": len(triangles)})
    methods = METHODS if not args.no_peers else METHODS[:OWN_METHODS]
    for kind in args.kinds:
        cloud = os.path.join(work, kind + ".ply")
        info = write_stress_cloud(mesh, kind, cloud, args.seed)
        print("== %s %s: %d points (%d injected)" % (stem, kind, info["counts"]["total"],
                                                    info["counts"]["injected"]), flush=True)
        for method in methods:
            row = method_row(args, backend, method, cloud, info, reference, work, options)
            row.update({"dataset": stem, "kind": kind, "n_in": info["counts"]["total"],
                        "injected": info["counts"]["injected"]})
            m = row.get("metrics") or {}
            print("  %-18s %-10s %s" % (method, row["status"][:10], " ".join(
                "%s %s" % (k, "-" if m.get(k) is None else "%.4g" % m[k])
                for k in ("p2s_mean", "p2s_max", "p2s_p999", "hausdorff", "coverage",
                          "uniformity"))),
                flush=True)
            report["rows"].append(row)
        if not args.keep_outputs:
            os.remove(cloud)
    if not args.keep_outputs:
        shutil.rmtree(work, ignore_errors=True)


def run_real_scans(args, options, report):
    """Triangle-guard share on the real scans, defaults and (when listed) "before"."""
    before = []
    for option in NEW_STAGES:
        if options.get(option):
            before += [option, options[option]]
    configs = [("defaults", [])] + ([("before", before)] if before else [])
    work = os.path.join(os.path.abspath(args.out), "work", "scans")
    os.makedirs(work, exist_ok=True)
    for name in REAL_SCANS:
        path = (os.path.join(ROOT, "Testing", "Data", "kitten.ply") if name == "kitten"
                else os.path.join(args.data, "clouds", name + ".ply"))
        if not os.path.isfile(path):
            report["scans"].append({"scan": name, "status": "missing: %s" % path})
            continue
        for label, extra in configs:
            out, surface = os.path.join(work, name + ".ply"), os.path.join(work, name + ".vtp")
            status, stages, _ = run_cli(args, path, out, extra, surface)
            row = {"scan": name, "config": label, "options": extra, "status": status,
                   "stages": stages}
            if status == "ok":
                points, triangles, arrays = read_surface(surface)
                row["points"] = int(len(points))
                row["guard"] = guard_share(points, triangles, arrays.get("LocalLengthScale"))
                flags = arrays.get("IsOutlier")
                row["outliers_flagged"] = None if flags is None else int((flags != 0).sum())
            for p in (out, surface):
                if os.path.exists(p):
                    os.remove(p)
            g = row.get("guard") or {}
            print("== scan %-20s %-8s %s: %s%% of the area in %s triangles > %g h" % (
                name, label, status, "-" if g.get("area_percent") is None else
                "%.3f" % g["area_percent"], g.get("count", "-"), GUARD_FACTOR), flush=True)
            report["scans"].append(row)
    shutil.rmtree(work, ignore_errors=True)


def main(argv):
    args = parse_args(argv)
    json_path = os.path.join(args.out, "report.json")
    if args.report_only:
        with open(json_path) as f:
            report = json.load(f)
    else:
        text = help_text(args.cli)
        options = {o: off_value(text, o) for o in NEW_STAGES}
        backend = make_backend(args.backend, args.plugin)
        os.makedirs(args.out, exist_ok=True)
        command = os.environ.get("SOLT_SCANS_COMMAND") or " ".join(["scans_benchmark.py"] + argv)
        report = {"command": command,
                  "settings": {"target": args.target, "seed": args.seed, "cap_s": args.cap,
                               "coverage_samples": args.coverage_samples, "kinds": args.kinds,
                               "detectable_percent": DETECTABLE_PERCENT,
                               "guard_factor": GUARD_FACTOR, "peers": not args.no_peers},
                  "cli_options": options, "machine": machine_info(args), "datasets": [],
                  "rows": [], "scans": []}
        started = time.perf_counter()
        for name in args.datasets:
            run_dataset(args, backend, options, name, report)
            report["wall_s"] = time.perf_counter() - started
            write_report(report, args.out)  # a run stopped midway keeps what it measured
        if not args.no_real_scans:
            run_real_scans(args, options, report)
        report["wall_s"] = time.perf_counter() - started
    written = write_report(report, args.out)
    if args.docs:
        written.append(write_docs(report, args.docs))
    print("wrote " + ", ".join(written), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
