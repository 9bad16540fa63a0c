"""Writes the benchmark suite's report: report.json (every row), report.md (a table per
data set, the ratios ours/peer, notes on what each method includes) and PNG plots with
matplotlib's Agg backend (no display needed):

- time_vs_size.png: total time versus input points, log-log, one panel per ratio;
- uniformity_vs_time.png: Uniformity (100 x (1 - sigma/mu) of nearest-neighbour
  distances) versus total time (log), every finished row;
- nn_histogram_<dataset>.png: the nearest-neighbour distance histograms (the metrics
  filter's second output, as densities) of every method at one target per data set
  (the target of the ratio closest to 1).
"""
import json
import math
import os

OURS = ("solt", "solt+relax")
NOTES = {
    "solt": "SOLT (k = 16) + blue noise at the exact target count, no relaxation; the SOLT "
            "stage is counted in every row. No normals needed.",
    "solt+relax": "as `solt`, plus on-surface relaxation (iterations in params).",
    "open3d-poisson": "normal estimation (kNN 16) + orientation "
                      "(orient_normals_consistent_tangent_plane 16) + Poisson reconstruction "
                      "+ 1% density trim, measured through sample_points_uniformly(target) of "
                      "its mesh. **Includes normal estimation and orientation.**",
    "open3d-poisson-disk": "the same normals + orientation + Poisson mesh, then "
                           "sample_points_poisson_disk(target). **Includes normal estimation "
                           "and orientation.**",
    "open3d-ball-pivoting": "normals + orientation + ball pivoting (radii 3 and 6 x mean "
                            "neighbour distance), measured through "
                            "sample_points_uniformly(target) of its mesh. **Includes normal "
                            "estimation and orientation.**",
    "open3d-voxel": "voxel_down_sample; the voxel size is searched for the target count "
                    "(within 5%), every trial timed. Downsampling only.",
    "vtk-poisson-disk": "vtkPoissonDiskSampler (subset of the input points); radius searched "
                        "for the target count (within 5%), every trial timed. Downsampling only.",
    "vtk-voxel-grid": "vtkVoxelGrid (leaf size style); leaf size searched for the target count "
                      "(within 5%), every trial timed. Downsampling only.",
}
# (column in the metrics table, header, lower is better)
QUALITY = [("ChamferDistancePercent", "Chamfer %D", True),
           ("SurfaceChamferDistancePercent", "surface Chamfer %D", True),
           ("Hausdorff99DistancePercent", "Hausdorff99 %D", True),
           ("PointToSurfaceMeanPercent", "P2S mean %D", True),
           ("CoveragePercent", "coverage %D", True),
           ("Uniformity", "uniformity %", False),
           ("RelativeRadius", "rho", False)]


def _fmt(value, digits=3):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    if isinstance(value, int):
        return str(value)
    if value != 0 and (abs(value) >= 1e4 or abs(value) < 1e-3):
        return "%.2e" % value
    return ("%." + str(digits) + "g") % value


def _stages(row):
    top = [(k, v) for k, v in row.get("stages", {}).items() if "." not in k]
    return " + ".join("%s %s" % (k, _fmt(v)) for k, v in top) or "-"


def _above_base(row):
    peak, base = row.get("peak_bytes"), row.get("base_bytes")
    if peak is None or base is None:
        return None
    return max(peak - base, 1)


def _ok(row):
    return row.get("status") == "ok"


def _ratio(a, b):
    if a is None or b is None or b == 0:
        return None
    return a / b


def _markdown(report):
    s = report["settings"]
    m = report["machine"]
    out = ["# SOLT peer benchmark", "",
           "Command: `%s`" % report["command"], "",
           "Machine: %s, %s cores, %s; VTK %s (%s backend), Open3D %s, Python %s; load "
           "average at start %s. Total wall time %.0f s." % (
               m.get("cpu", "?"), m.get("cores"), m.get("platform"), m.get("vtk"),
               m.get("backend"), m.get("open3d"), m.get("python"),
               " ".join("%.2f" % x for x in m.get("load_average_at_start", [])),
               report.get("wall_s", 0.0)), "",
           "Environment: " + ", ".join("%s=%s" % (k, v if v is not None else "(unset)")
                                       for k, v in m.get("environment", {}).items()) + ".", "",
           "Settings: ratios %s of the input count, relaxation %d iterations, cap %g s per "
           "worker (one worker per method family and data set), Poisson depth %d, %d coverage "
           "samples, seed %d." % (", ".join("%g" % r for r in s["ratios"]), s["relaxation"],
                                  s["cap_s"], s["poisson_depth"], s["coverage_samples"],
                                  s["seed"]), "",
           "Times are wall-clock seconds without file reading/writing; a stage computed once "
           "per worker (SOLT; normals + orientation + reconstruction) is counted in full in "
           "every row using it. Peak memory: the worker's peak resident set (VmHWM, reset "
           "before each row), interpreter and input included; in parentheses the worker's "
           "resident set before reading the input (interpreter and libraries). Quality: our Resampling "
           "Metrics filter on every row against the same reference (the mesh's triangles for "
           "meshes, the input cloud for clouds); distances in % of the reference "
           "bounding-box diagonal D.", ""]
    out += ["## Methods", ""]
    methods = sorted({r["method"] for r in report["rows"]}, key=lambda x: (x not in OURS, x))
    for method in methods:
        out.append("- `%s`: %s" % (method, NOTES.get(method, "")))
    out.append("")
    for d in report["datasets"]:
        rows = [r for r in report["rows"] if r["dataset"] == d["name"]]
        out += ["## %s (%s, %d points)" % (d["name"], d["kind"], d["n_in"]), "",
                "| method | target | n_out | status | total s | stages (s) | peak MB (base) | " +
                " | ".join(h for _, h, _ in QUALITY) + " |",
                "|---|---:|---:|---|---:|---|---:|" + "---:|" * len(QUALITY)]
        for r in sorted(rows, key=lambda r: (r["target"], r["method"] not in OURS, r["method"])):
            metrics = r.get("metrics", {})
            peak = r.get("peak_bytes")
            out.append("| %s | %d | %s | %s | %s | %s | %s | %s |" % (
                r["method"], r["target"], r["n_out"] if _ok(r) else "-", r["status"],
                _fmt(r.get("total_s")) if _ok(r) else "-", _stages(r) if _ok(r) else "-",
                "%s (%s)" % (_fmt(peak / 1e6), _fmt(r.get("base_bytes", 0) / 1e6)) if peak else "-",
                " | ".join(_fmt(metrics.get(c)) for c, _, _ in QUALITY)))
        out += ["", "### Ratios ours/peer (%s)" % d["name"], "",
                "Time and memory: < 1 means ours is faster / smaller; memory is the peak "
                "above the worker's resident set before reading the input (the interpreter and "
                "its libraries: the base in parentheses above). Quality: for Chamfer, "
                "Hausdorff99, P2S and coverage < 1 means ours is closer; for uniformity and "
                "rho > 1 means ours is more uniform.", "",
                "| target | ours | peer | time | memory above base | " +
                " | ".join(h for _, h, _ in QUALITY) + " |",
                "|---:|---|---|---:|---:|" + "---:|" * len(QUALITY)]
        paired = 0
        for peer in sorted((r for r in rows if r["method"] not in OURS),
                           key=lambda r: (r["target"], r["method"])):
            for ours in (r for r in rows if r["method"] in OURS and r["target"] == peer["target"]):
                if not (_ok(peer) and _ok(ours)):
                    cells = ["-"] * (2 + len(QUALITY))
                    cells[0] = "peer " + peer["status"] if not _ok(peer) else "ours " + ours["status"]
                else:
                    pm, om = peer.get("metrics", {}), ours.get("metrics", {})
                    cells = [_fmt(_ratio(ours["total_s"], peer["total_s"])),
                             _fmt(_ratio(_above_base(ours), _above_base(peer)))]
                    cells += [_fmt(_ratio(om.get(c), pm.get(c))) for c, _, _ in QUALITY]
                paired += 1
                out.append("| %d | %s | %s | %s |" % (peer["target"], ours["method"],
                                                     peer["method"], " | ".join(cells)))
        if paired == 0:
            out.append("| - | - | - | no peer rows |" + " - |" * (1 + len(QUALITY)))
        out.append("")
    return "\n".join(out) + "\n"


def _style(method, methods):
    import matplotlib
    cmap = matplotlib.colormaps["tab10"]
    i = methods.index(method)
    marker = "o" if method in OURS else "^svD<>ph*"[i % 9]
    return {"color": cmap(i % 10), "marker": marker,
            "linewidth": 2.2 if method in OURS else 1.2}


def _plots(report, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = [r for r in report["rows"] if _ok(r)]
    methods = sorted({r["method"] for r in report["rows"]}, key=lambda x: (x not in OURS, x))
    written = []
    ratios = report["settings"]["ratios"]

    fig, axes = plt.subplots(1, len(ratios), figsize=(5 * len(ratios), 4.2), squeeze=False)
    for ax, ratio in zip(axes[0], ratios):
        for method in methods:
            pts = sorted((r["n_in"], r["total_s"]) for r in rows if r["method"] == method
                         and abs(r["ratio"] - ratio) < 1e-3 * ratio + 1.0 / r["n_in"]
                         and r["total_s"] and r["total_s"] > 0)
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], label=method,
                        **_style(method, methods))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("input points")
        ax.set_ylabel("total time (s)")
        ax.set_title("output = %g x input" % ratio)
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(out_dir, "time_vs_size.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)

    fig, ax = plt.subplots(figsize=(7, 5))
    for method in methods:
        pts = [(r["total_s"], r["metrics"].get("Uniformity")) for r in rows
               if r["method"] == method and r.get("metrics") and r["total_s"]
               and r["metrics"].get("Uniformity") is not None]
        if pts:
            st = _style(method, methods)
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], label=method,
                       color=st["color"], marker=st["marker"])
    ax.set_xscale("log")
    ax.set_xlabel("total time (s)")
    ax.set_ylabel("uniformity (%)")
    ax.set_title("uniformity versus time (every data set and target)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(out_dir, "uniformity_vs_time.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)

    for d in report["datasets"]:
        drows = [r for r in rows if r["dataset"] == d["name"] and r.get("histogram")]
        if not drows:
            continue
        ratio = min(ratios, key=lambda x: abs(math.log(x)))
        target = max(2, int(round(ratio * d["n_in"])))
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for r in drows:
            if r["target"] != target:
                continue
            h = r["histogram"]
            lower, upper, counts = h.get("lower", []), h.get("upper", []), h.get("count", [])
            total = sum(c or 0 for c in counts)
            if not counts or total == 0:
                continue
            widths = [max((u or 0) - (l or 0), 1e-300) for l, u in zip(lower, upper)]
            density = [(c or 0) / (total * w) for c, w in zip(counts, widths)]
            st = _style(r["method"], methods)
            ax.step(lower + [upper[-1]], density + [density[-1]], where="post",
                    label=r["method"], color=st["color"], linewidth=st["linewidth"])
        ax.set_xlabel("nearest-neighbour distance (data units)")
        ax.set_ylabel("density")
        ax.set_title("%s: nearest-neighbour distances at %d points" % (d["name"], target))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        path = os.path.join(out_dir, "nn_histogram_%s.png" % d["name"])
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def write_report(report, out_dir):
    """Writes report.json, report.md and the plots; returns the paths written."""
    os.makedirs(out_dir, exist_ok=True)
    json_path = os.path.join(out_dir, "report.json")
    with open(json_path, "w") as f:
        json.dump(report, f, indent=1, allow_nan=False)
    md_path = os.path.join(out_dir, "report.md")
    with open(md_path, "w") as f:
        f.write(_markdown(report))
    return [json_path, md_path] + _plots(report, out_dir)
