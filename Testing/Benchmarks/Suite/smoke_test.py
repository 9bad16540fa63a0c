"""Smoke test of the peer benchmark suite (ctest `Benchmark.SuiteSmoke`, label
"benchmark"): runs `scripts/benchmark-suite.sh --quick` on the bundled kitten (5,210
points) at one ratio (0.5), ours and every peer, and checks what the full run's report
promises, so the suite breaks in CI when the benchmark does:

- report.json parses (strictly: no NaN/Infinity tokens) and has one finished ("ok") row
  per method, at the expected target;
- every row has a positive finite time, a peak memory, an output count within 5% of the
  target (the size-searching peers stop within 5%; the others hit it exactly) and finite
  metrics -- only the surface-only columns (point-to-surface, area, rho, volumes) may be
  null, and only because the reference is a cloud;
- every row carries the nearest-neighbour histogram;
- the PNGs exist, are PNG files and are not empty;
- report.md has the ratio table with a numeric time ratio for every peer.

    /usr/bin/python3 smoke_test.py REPO_ROOT BUILD_DIR OUT_DIR
"""
import json
import math
import os
import shutil
import subprocess
import sys

root, build, out = sys.argv[1:4]
METHODS = ["solt", "solt+relax", "open3d-poisson", "open3d-poisson-disk",
           "open3d-ball-pivoting", "open3d-voxel", "vtk-poisson-disk", "vtk-voxel-grid"]
SURFACE_ONLY = ("PointToSurface", "SurfaceChamfer", "SurfaceArea", "RelativeRadius", "Volume")
# Triangle quality of the result: NaN (or null) by contract when the result is a cloud.
TRIANGLES_ONLY = ("MinimumAngle", "MeanMinimumAngle", "MeanTriangleArea")
failures = []
# Debian 12's VTK 9.1 (python3-vtk9, VTK mode) segfaults inside
# vtkPoissonDiskSampler::RequestData on any cloud (ParaView's 9.2 does not): there the row
# must say the peer failed (reported, not dropped) instead of being a finished row.
vtk_version = subprocess.run(
    ["/usr/bin/python3", "-c",
     "from vtkmodules.vtkCommonCore import vtkVersion; print(vtkVersion.GetVTKVersion())"],
    capture_output=True, text=True).stdout.strip()
KNOWN_CRASHES = {"vtk-poisson-disk"} if vtk_version.startswith("9.1.") else set()


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what, flush=True)
    if not cond:
        failures.append(what)
    return cond


def reject_constant(name):
    raise ValueError("non-finite JSON constant %s" % name)


shutil.rmtree(out, ignore_errors=True)
kitten = os.path.join(root, "Testing", "Data", "kitten.ply")
command = ["bash", os.path.join(root, "scripts", "benchmark-suite.sh"), "--build", build,
           "--quick", "--poisson-depth", "6", "--cap", "120", "--datasets", kitten,
           "--out", out]
print(" ".join(command), flush=True)
done = subprocess.run(command)
check(done.returncode == 0, "benchmark-suite.sh exits 0 (got %d)" % done.returncode)

try:
    with open(os.path.join(out, "report.json")) as f:
        report = json.load(f, parse_constant=reject_constant)
except (OSError, ValueError) as e:
    check(False, "report.json parses: %s" % e)
    sys.exit(1)
rows = report.get("rows", [])
n_in = report["datasets"][0]["n_in"] if report.get("datasets") else 0
check(n_in == 5210, "one data set, the kitten's 5210 points (got %d)" % n_in)
target = int(round(0.5 * n_in))
for method in METHODS:
    mine = [r for r in rows if r.get("method") == method]
    if not check(len(mine) == 1, "%s: one row (got %d)" % (method, len(mine))):
        continue
    r = mine[0]
    if method in KNOWN_CRASHES:
        check(str(r.get("status", "")).startswith("failed"),
              "%s: reported as failed on VTK %s (got %r)" % (method, vtk_version, r.get("status")))
        continue
    if not check(r.get("status") == "ok", "%s: status ok (got %r)" % (method, r.get("status"))):
        continue
    check(r["target"] == target, "%s: target %d" % (method, target))
    check(abs(r["n_out"] - target) <= 0.05 * target,
          "%s: %d points, within 5%% of %d" % (method, r["n_out"], target))
    check(isinstance(r.get("total_s"), float) and math.isfinite(r["total_s"]) and r["total_s"] > 0,
          "%s: total time %r s" % (method, r.get("total_s")))
    check(isinstance(r.get("peak_bytes"), int) and r["peak_bytes"] > 0,
          "%s: peak memory %r bytes" % (method, r.get("peak_bytes")))
    metrics = r.get("metrics") or {}
    no_triangles = not metrics.get("ResultTriangles")
    bad = [k for k, v in metrics.items() if not (isinstance(v, (int, float)) and math.isfinite(v))
           and not (v is None and r["kind"] == "cloud" and k.startswith(SURFACE_ONLY))
           and not (no_triangles and k.startswith(TRIANGLES_ONLY))]
    check(len(metrics) >= 10 and not bad,
          "%s: %d finite metrics (bad: %s)" % (method, len(metrics), ", ".join(bad) or "none"))
    for key in ("ChamferDistance", "Hausdorff99Distance", "Coverage", "Uniformity"):
        check(metrics.get(key) is not None, "%s: %s = %r" % (method, key, metrics.get(key)))
    hist = r.get("histogram") or {}
    check(sum(hist.get("count", [])) > 0, "%s: nearest-neighbour histogram" % method)
for png in ("time_vs_size.png", "uniformity_vs_time.png", "nn_histogram_kitten.png"):
    path = os.path.join(out, png)
    ok = os.path.isfile(path) and os.path.getsize(path) > 1000
    if ok:
        with open(path, "rb") as f:
            ok = f.read(8) == b"\x89PNG\r\n\x1a\n"
    check(ok, "%s exists, is a PNG, > 1 kB" % png)
try:
    md = open(os.path.join(out, "report.md")).read()
except OSError:
    md = ""
check("### Ratios ours/peer (kitten)" in md, "report.md has the ratio table")
for peer in (m for m in METHODS[2:] if m not in KNOWN_CRASHES):
    line = [l for l in md.splitlines() if l.startswith("| %d | solt | %s |" % (target, peer))]
    cells = line[0].split("|")[4].strip() if line else ""
    try:
        ratio = float(cells)
    except ValueError:
        ratio = float("nan")
    check(math.isfinite(ratio) and ratio > 0, "ratio table: time solt/%s = %s" % (peer, cells))
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
