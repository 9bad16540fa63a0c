# SPDX-License-Identifier: BSD-3-Clause
"""The scan benchmark's report: report.json (every row), report.md (the tables), and the
docs page docs/scans-benchmark.md, which is the same tables under a fixed introduction and
is only ever written from a report.json:

    /usr/bin/python3 scans_report.py REPORT.json [DOCS.md]   # default docs/scans-benchmark.md
"""
import json
import math
import os
import sys

NOTES = {
    "solt": "solt-resample with its defaults (`--target T --seed S`), SOLT + blue noise.",
    "solt-outliers-off": "the same with `--outliers off` (only when the CLI has it).",
    "solt-denoise-on": "the defaults with `--denoise on` (only when the CLI has it).",
    "vtk-sor+solt": "vtkStatisticalOutlierRemoval (SampleSize 25, StandardDeviationFactor "
                    "1.0) upstream of solt-resample with its defaults; its time is counted.",
    "open3d": "Open3D 0.16.1: remove_statistical_outlier(20, 2.0) + estimate_normals (kNN 16) "
              "+ orient_normals_consistent_tangent_plane(16) + Poisson depth 9 (1% density "
              "trim) + sample_points_poisson_disk(T). **Includes normal estimation and "
              "orientation.**",
}
COLUMNS = [("p2s_mean", "P2S mean %D"), ("p2s_max", "P2S max %D"),
           ("p2s_p999", "P2S 99.9% %D"), ("hausdorff", "Hausdorff %D"),
           ("coverage", "coverage %D"),
           ("uniformity", "uniformity %")]


def _fmt(value, digits=3):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    if isinstance(value, int):
        return str(value)
    if value != 0 and (abs(value) >= 1e4 or abs(value) < 1e-3):
        return "%.2e" % value
    return ("%." + str(digits) + "g") % value


def _dataset_table(report, name):
    rows = [r for r in report["rows"] if r["dataset"] == name
            and not r["status"].startswith("not applicable")]
    out = ["| kind | method | status | n_out | time s | " +
           " | ".join(h for _, h in COLUMNS) + " | recall % | precision % | clean flagged % |",
           "|---|---|---|---:|---:|" + "---:|" * (len(COLUMNS) + 3)]
    for r in rows:
        m = r.get("metrics") or {}
        d = r.get("detection") or {}
        ok = r["status"] == "ok"
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["kind"], r["method"], r["status"], _fmt(m.get("n_out")) if ok else "-",
            _fmt(r.get("total_s")) if ok else "-",
            " | ".join(_fmt(m.get(k)) for k, _ in COLUMNS),
            _fmt(d.get("recall")), _fmt(d.get("precision")),
            _fmt(d.get("clean_flagged_percent"))))
    return out


def _scans_table(report):
    out = ["| scan | run | options | status | points | triangles | SOLT s | triangles > "
           "%g h | their area %% | flagged outliers |" % report["settings"]["guard_factor"],
           "|---|---|---|---|---:|---:|---:|---:|---:|---:|"]
    for r in report.get("scans", []):
        g = r.get("guard") or {}
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scan"], r.get("config", "-"), " ".join(r.get("options", [])) or "-",
            r["status"], _fmt(r.get("points")), _fmt(g.get("triangles")),
            _fmt((r.get("stages") or {}).get("solt")), _fmt(g.get("count")),
            _fmt(g.get("area_percent")), _fmt(r.get("outliers_flagged"))))
    return out


def markdown_body(report, level=2):
    """The report's tables (headings at `level`)."""
    s, m = report["settings"], report["machine"]
    h = "#" * level
    options = report.get("cli_options", {})
    out = ["Command: `%s`" % report["command"], "",
           "Machine: %s, %s cores, %s; VTK %s (%s backend), Open3D %s; load average at start "
           "%s. Total wall time %.0f s." % (
               m.get("cpu", "?"), m.get("cores"), m.get("platform"), m.get("vtk"),
               m.get("backend"), m.get("open3d"),
               " ".join("%.2f" % x for x in m.get("load_average_at_start", [])),
               report.get("wall_s", 0.0)), "",
           "Settings: %d output points, seed %d, %d coverage samples, Open3D cap %g s; "
           "detection recall over the injected points farther than %g%% of D from every "
           "clean vertex. CLI options for the newer stages: %s." % (
               s["target"], s["seed"], s["coverage_samples"], s["cap_s"],
               s["detectable_percent"],
               ", ".join("`%s` %s" % (k, "(off: `%s`)" % v if v else "absent or not "
                                      "switchable off") for k, v in options.items())), "",
           "Distances in % of the clean mesh's bounding-box diagonal D, measured by "
           "vtkResamplingMetrics against the clean mesh (reference, port 0) from the row's "
           "points (result, port 1); the 99.9th percentile of the point-to-surface distances "
           "from a cell locator (on the bunny the max is set by a few triangles over the "
           "holes of its base, which SOLT closes and the clean mesh leaves open: "
           "docs/design/solt-surface.md). Times: wall-clock seconds without file reading and "
           "writing. Recall/precision are blank where a row does not say which input points "
           "it rejects (the SOLT surface has no `IsOutlier` array yet) or nothing was "
           "injected.", "", h + " Methods", ""]
    methods = [x for x in NOTES if any(r["method"] == x for r in report["rows"])]
    out += ["- `%s`: %s" % (x, NOTES[x]) for x in methods] + [""]
    skipped = sorted({"`%s` (%s)" % (r["method"], r["status"]) for r in report["rows"]
                      if r["status"].startswith("not applicable")})
    if skipped:
        out += ["Rows not run: %s." % ", ".join(skipped), ""]
    for d in report["datasets"]:
        out += ["%s %s (%d vertices, %d triangles)" % (h, d["name"], d["vertices"],
                                                       d["triangles"]), ""]
        out += _dataset_table(report, d["name"]) + [""]
    if report.get("scans"):
        out += [h + " Real scans: what a triangle guard would reject", "",
                "Share of the SOLT surface's area in triangles whose longest edge exceeds "
                "%g x the smallest positive LocalLengthScale h of their vertices; `before` "
                "turns the newer stages off where the CLI has them." %
                report["settings"]["guard_factor"], ""]
        out += _scans_table(report) + [""]
    return out


def write_report(report, out_dir):
    """Writes report.json and report.md; returns their paths."""
    os.makedirs(out_dir, exist_ok=True)
    json_path = os.path.join(out_dir, "report.json")
    with open(json_path, "w") as f:
        json.dump(report, f, indent=1, allow_nan=False)
    md_path = os.path.join(out_dir, "report.md")
    with open(md_path, "w") as f:
        f.write("\n".join(["# SOLT scan benchmark", ""] + markdown_body(report)) + "\n")
    return [json_path, md_path]


DOCS_INTRO = """# Scan benchmark

<!-- Generated by Testing/Benchmarks/Scans/scans_report.py from the report.json of
scripts/benchmark-scans.sh; do not edit by hand: re-run the benchmark with --docs. -->

SOLT on scan-like clouds: each ground-truth mesh's vertices with the defects of real
scans injected (Testing/Scans/stress_clouds.py: `clean`; `box2`/`box10`, 2% / 10% extra
points uniform in the bounding box enlarged by 10%; `ghosts`, 3% near-surface clusters
1-5% of D off the surface plus 1% box points; `noise01`/`noise03`, Gaussian noise of
sigma 0.1% / 0.3% of D; `density20`, area-weighted samples whose density varies 20x along
the longest axis), resampled by our CLI and by peers, measured against the clean mesh.
Then the real scans: how much SOLT area lies in the long triangles a triangle guard
would reject.

```sh
bash scripts/benchmark-scans.sh                 # bunny, every kind, the real scans
bash scripts/benchmark-scans.sh --full --docs docs/scans-benchmark.md   # + fandisk, dragon_100k
```
"""


def write_docs(report, path):
    with open(path, "w") as f:
        f.write(DOCS_INTRO + "\n## Figures\n\n" + "\n".join(markdown_body(report, 3)) + "\n")
    return path


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        data = json.load(f)
    print(write_docs(data, sys.argv[2] if len(sys.argv) > 2 else "docs/scans-benchmark.md"))
