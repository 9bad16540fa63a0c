"""SOLT's peer benchmark suite: our pipeline and the peers available on Debian 12, on every
data set, in one run on one machine; writes report.json, report.md and PNG plots.

Run it through `scripts/benchmark-suite.sh` (which picks the build, the interpreter and
the plugin); directly:

    pvpython benchmark_suite.py --backend paraview --plugin PLUGIN.so [options]
    PYTHONPATH=build/vtk/lib/python3.11/site-packages /usr/bin/python3 benchmark_suite.py \
        --backend vtk [options]

Options: `--datasets a,b` (stems such as `bunny`, or PLY paths; default every
`meshes/*.ply` and `clouds/*.ply` of `--data`, default `$SOLT_SHARED_DATA` or
`../shared/data`), `--out DIR` (default `out/benchmark`), `--quick`, `--no-peers`,
`--peers LIST`, `--ratios` (default 0.25,0.5,2,4 of the input count), `--relaxation`
(default 20 iterations), `--cap` (seconds per worker, default 300), `--poisson-depth`
(default 9), `--coverage-samples` (default 200000), `--seed`, `--keep-outputs`, `--report-only` (rewrite report.md and
the plots from an existing report.json).
`--quick`: ratio 0.5 only, 5 relaxation iterations, Poisson depth 8, 20000 coverage
samples, cap 120 s (the smoke test adds `--datasets Testing/Data/kitten.ply`).

What is measured:
- Input: the points of each PLY, without its faces or normals (an unoriented cloud for
  everybody). Reference for the metrics: the mesh itself (its triangles; point-to-surface
  columns defined) for files with faces, the input cloud for clouds (point-to-surface
  columns undefined, null in JSON).
- Methods (worker families, one subprocess per family and data set, started as
  `INTERPRETER worker.py JOB.json`; see worker_protocol.py):
  ours `solt` / `solt+relax` (solt_worker.py: SOLT once, then blue noise at each target,
  without and with relaxation; stage `solt` shared by all rows); Open3D
  `open3d-poisson`, `open3d-poisson-disk`, `open3d-ball-pivoting`, `open3d-voxel`
  (open3d_peers.py, /usr/bin/python3); VTK `vtk-poisson-disk`, `vtk-voxel-grid`
  (vtk_peers.py, the suite's own interpreter). Exactly what each includes is in those
  files' docstrings and in report.md's notes.
- Time: wall clock of each stage; file reading and writing are excluded for everybody.
  A stage computed once per worker (SOLT, normals + orientation + reconstruction) is
  counted in full in every row that uses it (`shared_stages`). Threads: all cores
  (VTK_SMP_BACKEND_IN_USE=STDThread for our filters and VTK's, OpenMP for Open3D).
- Peak memory: VmHWM of the worker, reset before each row (worker_protocol.py).
- Time cap: a worker still running after `--cap` seconds is killed; its rows not
  finished by then are reported with status "exceeded cap (N s)", never dropped.
- Quality: every finished row's points are measured by our Resampling Metrics filter
  (this process, same reference, same coverage samples and seed), including the
  nearest-neighbour distance histogram (its second output).
- Outputs: `report.json` (every row: dataset, kind, n_in, method, params, target, ratio,
  n_out, status, stages, total_s, peak_bytes, metrics, histogram), `report.md` (a table
  per data set and the ratios ours/peer), `time_vs_size.png`, `uniformity_vs_time.png`,
  `nn_histogram_<dataset>.png` (report_writer.py).
"""
import argparse
import json
import math
import os
import platform
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from report_writer import write_report  # noqa: E402
from solt_backend import finite_or_none, make_backend  # noqa: E402

SYSTEM_PYTHON = "/usr/bin/python3"  # Debian's: python3-open3d is built for it
# family -> (worker script, interpreter kind, methods it emits)
FAMILIES = {
    "solt": ("solt_worker.py", "suite", ["solt", "solt+relax"]),
    "open3d-poisson": ("open3d_peers.py", "system", ["open3d-poisson", "open3d-poisson-disk"]),
    "open3d-ball-pivoting": ("open3d_peers.py", "system", ["open3d-ball-pivoting"]),
    "open3d-voxel": ("open3d_peers.py", "system", ["open3d-voxel"]),
    "vtk-poisson-disk": ("vtk_peers.py", "system", ["vtk-poisson-disk"]),
    "vtk-voxel-grid": ("vtk_peers.py", "system", ["vtk-voxel-grid"]),
}
PEERS = [f for f in FAMILIES if f != "solt"]


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--backend", choices=["paraview", "vtk"], required=True)
    p.add_argument("--plugin", help="SOLTPlugin.so (ParaView backend)")
    p.add_argument("--worker-python", help="interpreter for our worker and VTK's peers "
                   "(default: pvpython for the ParaView backend, this python for VTK)")
    p.add_argument("--data", default=os.environ.get("SOLT_SHARED_DATA") or
                   os.path.join(HERE, "..", "..", "..", "..", "shared", "data"))
    p.add_argument("--datasets", help="comma-separated stems or PLY paths")
    p.add_argument("--out", default="out/benchmark")
    p.add_argument("--quick", action="store_true")
    p.add_argument("--no-peers", action="store_true")
    p.add_argument("--peers", help="comma-separated subset of: " + ", ".join(PEERS))
    p.add_argument("--ratios", help="output/input count ratios, default 0.25,0.5,2,4")
    p.add_argument("--relaxation", type=int)
    p.add_argument("--cap", type=float, help="seconds per worker (default 300)")
    p.add_argument("--poisson-depth", type=int)
    p.add_argument("--coverage-samples", type=int)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--keep-outputs", action="store_true", help="keep every row's PLY")
    p.add_argument("--report-only", action="store_true",
                   help="rewrite report.md and the plots from --out's report.json, run nothing")
    a = p.parse_args(argv)
    quick = {"ratios": "0.5", "relaxation": 5, "cap": 120.0, "poisson_depth": 8,
             "coverage_samples": 20000}
    full = {"ratios": "0.25,0.5,2,4", "relaxation": 20, "cap": 300.0, "poisson_depth": 9,
            "coverage_samples": 200000}
    for key, value in (quick if a.quick else full).items():
        if getattr(a, key) is None:
            setattr(a, key, value)
    a.ratios = [float(r) for r in a.ratios.split(",")]
    if any(not (r > 0 and math.isfinite(r)) for r in a.ratios):
        p.error("--ratios must be positive numbers")
    if a.no_peers:
        a.peers = []
    elif a.peers is None:
        a.peers = list(PEERS)
    else:
        a.peers = [x for x in a.peers.split(",") if x]
        unknown = [x for x in a.peers if x not in PEERS]
        if unknown:
            p.error("unknown peer(s) %s; known: %s" % (", ".join(unknown), ", ".join(PEERS)))
    if a.backend == "paraview" and not a.plugin:
        p.error("--backend paraview needs --plugin PATH/SOLTPlugin.so")
    if a.worker_python is None:
        a.worker_python = shutil.which("pvpython") if a.backend == "paraview" else sys.executable
    return a


def ply_header(path):
    """(vertex count, face count) from a PLY header."""
    vertices = faces = 0
    with open(path, "rb") as f:
        for raw in f:
            line = raw.decode("ascii", "replace").split()
            if line[:2] == ["element", "vertex"]:
                vertices = int(line[2])
            elif line[:2] == ["element", "face"]:
                faces = int(line[2])
            elif line[:1] == ["end_header"]:
                break
    return vertices, faces


def find_datasets(args):
    if args.datasets:
        wanted = [x for x in args.datasets.split(",") if x]
    else:
        wanted = None
    files = []
    for sub in ("meshes", "clouds"):
        folder = os.path.join(args.data, sub)
        if os.path.isdir(folder):
            files += [os.path.join(folder, f) for f in sorted(os.listdir(folder))
                      if f.endswith(".ply")]
    by_stem = {os.path.splitext(os.path.basename(f))[0]: f for f in files}
    if wanted is None:
        chosen = files
    else:
        chosen = []
        for w in wanted:
            if os.path.isfile(w):
                chosen.append(os.path.abspath(w))
            elif w in by_stem:
                chosen.append(by_stem[w])
            else:
                sys.exit("benchmark_suite: no data set %r (not a file, not a stem in %s)"
                         % (w, args.data))
    datasets = []
    for path in chosen:
        n_in, faces = ply_header(path)
        if n_in < 3:
            print("benchmark_suite: skipping %s (%d points)" % (path, n_in), flush=True)
            continue
        datasets.append({"name": os.path.splitext(os.path.basename(path))[0], "path": path,
                         "n_in": n_in, "kind": "mesh" if faces > 0 else "cloud",
                         "faces": faces})
    if not datasets:
        sys.exit("benchmark_suite: no data set found (looked in %s)" % args.data)
    return sorted(datasets, key=lambda d: d["n_in"])


def run_worker(args, family, dataset, targets, work_dir):
    """Runs one worker under the cap; returns its rows (including cap/failed rows)."""
    script, interpreter, methods = FAMILIES[family]
    python = SYSTEM_PYTHON if interpreter == "system" else args.worker_python
    job = {"method": family, "input": dataset["path"], "out_dir": work_dir,
           "targets": targets, "relaxation": args.relaxation, "seed": args.seed,
           "depth": args.poisson_depth, "backend": args.backend, "plugin": args.plugin}
    job_path = os.path.join(work_dir, "job-%s.json" % family)
    with open(job_path, "w") as f:
        json.dump(job, f)
    env = dict(os.environ)
    env.setdefault("VTK_SMP_BACKEND_IN_USE", "STDThread")
    command = [python, os.path.join(HERE, script), job_path]
    status = None
    t0 = time.perf_counter()
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              timeout=args.cap, env=env, text=True)
        stdout, stderr = done.stdout, done.stderr
        if done.returncode != 0:
            lines = [l for l in stderr.strip().splitlines() if l.strip()]
            status = "failed: " + (lines[-1][:200] if lines else "exit %d" % done.returncode)
    except subprocess.TimeoutExpired as e:
        stdout = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        stderr = ""
        status = "exceeded cap (%g s)" % args.cap
    wall = time.perf_counter() - t0
    rows = [json.loads(l[4:]) for l in stdout.splitlines() if l.startswith("ROW ")]
    seen = {(r["method"], r["target"]) for r in rows}
    for target in targets:
        for method in methods:
            if method == "solt+relax" and args.relaxation <= 0:
                continue
            if (method, target) not in seen:
                rows.append({"method": method, "target": target,
                             "status": status or "failed: no row reported",
                             "stages": {}, "total_s": None, "peak_bytes": None,
                             "n_out": 0, "params": {},
                             "needs_normals": family in ("open3d-poisson",
                                                         "open3d-ball-pivoting")})
    for r in rows:
        r["family"] = family
    print("  %-22s %6.1f s  %s" % (family, wall, status or "ok"), flush=True)
    if status and stderr:
        sys.stderr.write(stderr[-2000:])
    return rows


def measure(backend, args, dataset, row):
    reference = dataset["path"]
    values, hist, seconds = backend.metrics(reference, row["output"], args.coverage_samples,
                                            50, args.seed)
    row["metrics"] = {k: finite_or_none(v) for k, v in values.items()}
    row["histogram"] = {k: [finite_or_none(x) for x in v] for k, v in hist.items()}
    row["metrics_s"] = seconds


def machine_info(args):
    info = {"host": platform.node(), "cores": os.cpu_count(), "python": sys.version.split()[0],
            "platform": platform.platform(), "backend": args.backend,
            "load_average_at_start": list(os.getloadavg()),
            "environment": {k: os.environ.get(k) for k in
                            ("VTK_SMP_BACKEND_IN_USE", "OMP_NUM_THREADS", "OMP_WAIT_POLICY")}}
    try:
        with open("/proc/cpuinfo") as f:
            info["cpu"] = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    try:
        from vtkmodules.vtkCommonCore import vtkVersion
        info["vtk"] = vtkVersion.GetVTKVersion()
    except ImportError:
        pass
    try:
        info["open3d"] = subprocess.run(
            [SYSTEM_PYTHON, "-c", "import open3d; print(open3d.__version__)"],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
            timeout=60).stdout.strip() or None
    except (OSError, subprocess.TimeoutExpired):
        info["open3d"] = None
    return info


def main(argv):
    # SIGTERM becomes SystemExit, on which subprocess.run kills the running worker.
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))
    args = parse_args(argv)
    if args.report_only:
        with open(os.path.join(args.out, "report.json")) as f:
            print("wrote " + ", ".join(write_report(json.load(f), args.out)), flush=True)
        return 0
    datasets = find_datasets(args)
    backend = make_backend(args.backend, args.plugin)
    os.makedirs(args.out, exist_ok=True)
    report = {"command": " ".join([os.path.basename(sys.argv[0])] + argv),
              "settings": {"ratios": args.ratios, "relaxation": args.relaxation,
                           "cap_s": args.cap, "poisson_depth": args.poisson_depth,
                           "coverage_samples": args.coverage_samples, "seed": args.seed,
                           "peers": args.peers, "quick": args.quick},
              "machine": machine_info(args), "datasets": [], "rows": []}
    started = time.perf_counter()
    for dataset in datasets:
        targets = sorted({max(2, int(round(r * dataset["n_in"]))) for r in args.ratios})
        print("== %s (%s, %d points): targets %s" % (dataset["name"], dataset["kind"],
                                                     dataset["n_in"], targets), flush=True)
        work_dir = tempfile.mkdtemp(prefix="solt-bench-%s-" % dataset["name"],
                                    dir=os.path.abspath(args.out))
        report["datasets"].append({k: dataset[k] for k in ("name", "path", "n_in", "kind",
                                                           "faces")})
        for family in ["solt"] + args.peers:
            for row in run_worker(args, family, dataset, targets, work_dir):
                row.update({"dataset": dataset["name"], "kind": dataset["kind"],
                            "n_in": dataset["n_in"],
                            "ratio": row["target"] / float(dataset["n_in"])})
                if row["status"] == "ok":
                    try:
                        measure(backend, args, dataset, row)
                    except Exception as e:  # a peer's unreadable output is its row's failure
                        row["status"] = "failed: metrics: %s" % e
                if not args.keep_outputs and row.get("output"):
                    if os.path.exists(row["output"]):
                        os.remove(row["output"])
                    row["output"] = None
                report["rows"].append(row)
        if not args.keep_outputs:
            shutil.rmtree(work_dir, ignore_errors=True)
        # Rewritten after every data set: a long run stopped midway keeps what it measured.
        report["wall_s"] = time.perf_counter() - started
        written = write_report(report, args.out)
    print("wrote " + ", ".join(written), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
