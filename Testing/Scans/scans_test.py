#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Scan tests (label "scans"): the stress-cloud generator, and solt-resample on stress
clouds of an analytic torus, measured against the exact torus (numpy only, no VTK Python,
so the same tests run in VTK and ParaView mode).

    scans_test.py --list                  # the case names (ctest registers one test each)
    scans_test.py TOOL WORK_DIR CASE      # run one case in WORK_DIR/CASE (fresh)

Shape: torus R = 1, r = 0.35 (D = 3.88), a 180 x 60 grid mesh (10,800 vertices, spacing
0.6-1.2% of D). Cases:
- `stress_clouds`: the generator's contract (counts, ids, the box, the ghosts' offsets,
  the noise sigma, the 20x density ramp, determinism, the PLY and JSON files).
- `box2`, `ghosts`: the kind's cloud (seed 1) through the CLI with its defaults at 4,000
  points: not empty (exactly the target), point-to-surface mean and max, and the share of
  points farther than 0.6% of D, within the per-kind BOUNDS below (the clean torus gives
  max 0.018% and mean 0.0093% on the build without outlier rejection); then with `--outliers off` (and the triangle guard off, where the CLI can
  turn it off) the mean must be at least 5x the defaults' and at least 0.05% of D.
  These need outlier rejection: they exit 77 (ctest: skipped) while the CLI's --help
  does not list `--outliers`.
"""
import json
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_help import has_option, help_text, off_value  # noqa: E402
from ply_io import read_ply, write_mesh_ply, write_points_ply  # noqa: E402
from stress_clouds import make_stress_cloud, write_stress_cloud  # noqa: E402

SKIP = 77
R, RT = 1.0, 0.35
TARGET = 4000
# With outlier rejection on, per kind: point-to-surface mean and max (% of D), and the
# share of output points farther than FAR (% of D) from the torus. Measured with the
# defaults: box2 mean 0.0149%, max 2.24%, 0.45% of the points farther than 0.6% of D;
# ghosts mean 0.0120%, max 2.01%, 0.20% farther (before the steep-bridged pieces and
# spike apexes of the outlier stage: box2 0.0246% / 2.43% / 1.1%, ghosts 0.0307% / 3.84%
# / 1.35%; see docs/design/solt-surface.md). The bounds are about 1.5x those figures:
# regressions fail; the goals (mean 0.005%, max 0.3%) are tracked by
# scripts/benchmark-scans.sh.
BOUNDS = {"box2": (0.022, 3.4, 0.007), "ghosts": (0.018, 3.0, 0.003)}
FAR = 0.6
OFF_FACTOR, OFF_MIN_MEAN = 5.0, 0.05   # --outliers off: mean >= 5x the defaults', >= 0.05% D


def torus_mesh(nu=180, nv=60):
    u = 2.0 * np.pi * np.arange(nu) / nu
    v = 2.0 * np.pi * np.arange(nv) / nv
    uu, vv = np.meshgrid(u, v, indexing="ij")
    p = np.stack([(R + RT * np.cos(vv)) * np.cos(uu), (R + RT * np.cos(vv)) * np.sin(uu),
                  RT * np.sin(vv)], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a, b = i * nv + j, ((i + 1) % nu) * nv + j
    c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
    t = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                        np.stack([a, c, d], -1).reshape(-1, 3)])
    return p, t


def torus_distance(p):
    return np.abs(np.sqrt((np.hypot(p[:, 0], p[:, 1]) - R) ** 2 + p[:, 2] ** 2) - RT)


def diagonal(p):
    return float(np.linalg.norm(p.max(axis=0) - p.min(axis=0)))


class Checks:
    def __init__(self):
        self.failures = []

    def __call__(self, cond, what):
        print(("ok   " if cond else "FAIL ") + what)
        if not cond:
            self.failures.append(what)


# --------------------------------------------------------------------------- generator
def case_stress_clouds(tool, work, check):
    p, t = torus_mesh()
    n, diag = len(p), diagonal(p)
    clouds = {k: make_stress_cloud(p, t, k, seed=1) for k in ("box2", "box10", "ghosts",
                                                              "noise03", "density20")}
    for kind, share in (("box2", 0.02), ("box10", 0.10), ("ghosts", 0.04)):
        cloud, info = clouds[kind]
        injected = int(round(share * n)) if kind != "ghosts" else \
            int(round(0.03 * n)) + int(round(0.01 * n))
        check(info["counts"] == {"clean": n, "injected": injected, "total": n + injected},
              "%s: counts %s" % (kind, info["counts"]))
        check(info["outlier_ids"] == list(range(n, n + injected)),
              "%s: outlier ids are the appended points" % kind)
        check(np.array_equal(cloud[:n], p), "%s: the clean points are the vertices" % kind)
    box = clouds["box10"][0][n:]
    lo, hi = p.min(axis=0), p.max(axis=0)
    margin = 0.05 * (hi - lo) + 1e-12
    inside = np.all((box >= lo - margin) & (box <= hi + margin), axis=1)
    outside_bbox = np.any((box < lo) | (box > hi), axis=1)
    check(inside.all() and outside_bbox.any(),
          "box10: every box point in the box enlarged by 10%, some beyond the bounding box")
    cloud, info = clouds["ghosts"]
    ghosts = cloud[n:n + int(round(0.03 * n))]
    offsets = 100.0 * torus_distance(ghosts) / diag
    check(offsets.min() >= 0.95 and offsets.max() <= 5.05,
          "ghosts: 1-5%% of D off the surface (got %.3f..%.3f)" % (offsets.min(), offsets.max()))
    sizes = [c["size"] for c in info["params"]["clusters"]]
    check(len(sizes) >= 5 and max(sizes) <= 40, "ghosts: clusters of at most 40 points (%d "
          "clusters)" % len(sizes))
    distances = np.array(info["outlier_distance_percent"])
    check(len(distances) == info["counts"]["injected"] and distances[:len(ghosts)].min() > 0.5,
          "ghosts: sidecar distances to the clean vertices, ghosts > 0.5% of D")
    noise = clouds["noise03"][0] - p
    sigma = noise.std() / diag * 100.0
    check(abs(sigma - 0.3) < 0.015 and clouds["noise03"][1]["counts"]["injected"] == 0,
          "noise03: sigma %.4f%% of D (0.3%%)" % sigma)
    check_density(check)
    check_files(work, p, t, check)


def check_density(check):
    """density20 on a flat 2 x 1 rectangle (121 x 61 vertices): the end slabs' densities
    differ by 20^0.9 = 14.8, and the density rises slab by slab."""
    nx, ny = 120, 60
    x, y = np.meshgrid(np.linspace(0.0, 2.0, nx + 1), np.linspace(0.0, 1.0, ny + 1), indexing="ij")
    p = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], axis=1)
    i, j = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    a, b = i * (ny + 1) + j, (i + 1) * (ny + 1) + j
    t = np.concatenate([np.stack([a, b, b + 1], -1).reshape(-1, 3),
                        np.stack([a, b + 1, a + 1], -1).reshape(-1, 3)])
    cloud, info = make_stress_cloud(p, t, "density20", seed=3)
    check(len(cloud) == len(p) and np.abs(cloud[:, 2]).max() == 0.0 and info["params"]["axis"]
          == "x", "density20: the vertex count, on the surface, ramp along x")
    slabs = np.histogram(cloud[:, 0] / 2.0, bins=10, range=(0.0, 1.0))[0]
    ratio = slabs[-1] / max(1, slabs[0])
    check(10.0 <= ratio <= 22.0 and np.all(np.diff(slabs) > 0),
          "density20: end-slab ratio %.1f (20^0.9 = 14.8), rising slab by slab %s"
          % (ratio, slabs.tolist()))


def check_files(work, p, t, check):
    mesh = os.path.join(work, "torus.ply")
    write_mesh_ply(mesh, p, t)
    rp, rt = read_ply(mesh)
    check(np.array_equal(rt, t) and np.allclose(rp, p, atol=1e-6), "PLY mesh round trip")
    out = [os.path.join(work, "box2-%d.ply" % i) for i in range(3)]
    for path, seed in zip(out, (5, 5, 6)):
        write_stress_cloud(mesh, "box2", path, seed=seed, double=True)
    same = [open(x, "rb").read() for x in out]
    check(same[0] == same[1] and same[0] != same[2], "same seed same bytes, another seed not")
    with open(out[0][:-4] + ".json") as f:
        info = json.load(f)
    cloud, _ = read_ply(out[0])
    check(info["kind"] == "box2" and info["seed"] == 5 and info["coordinates"] == "double"
          and info["counts"]["total"] == len(cloud), "sidecar: kind, seed, counts")


# --------------------------------------------------------------------------- the CLI
def resample(tool, cloud, work, name, extra, diag):
    out = os.path.join(work, name + ".ply")
    done = subprocess.run([tool, cloud, out, "--target", str(TARGET), "--quiet"] + extra,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        return None, done.stderr.strip()
    q, _ = read_ply(out)
    return q, 100.0 * torus_distance(q) / diag


def case_cli_kind(kind):
    def run(tool, work, check):
        text = help_text(tool)
        if not has_option(text, "--outliers"):
            print("SKIP: %s --help lists no --outliers (outlier rejection not built); this "
                  "case bites once it is" % os.path.basename(tool))
            return SKIP
        p, t = torus_mesh()
        diag = diagonal(p)
        cloud, _ = make_stress_cloud(p, t, kind, seed=1)
        path = os.path.join(work, kind + ".ply")
        write_points_ply(path, cloud)
        q, d = resample(tool, path, work, "defaults", [], diag)
        check(q is not None, "defaults: exit 0" + ("" if q is not None else " (%s)" % d))
        if q is None:
            return 1
        check(len(q) == TARGET, "defaults: %d points (asked %d)" % (len(q), TARGET))
        mean_bound, max_bound, far_bound = BOUNDS[kind]
        check(d.max() <= max_bound, "defaults: point-to-surface max %.4f%% <= %g%% of D"
              % (d.max(), max_bound))
        check(d.mean() <= mean_bound, "defaults: point-to-surface mean %.5f%% <= %g%% of D"
              % (d.mean(), mean_bound))
        far = float(np.mean(d > FAR))
        check(far <= far_bound, "defaults: share of points farther than %g%% of D %.4f <= %g"
              % (FAR, far, far_bound))
        guard = off_value(text, "--triangle-guard")
        extra = ["--outliers", "off"] + (["--triangle-guard", guard] if guard else [])
        q_off, d_off = resample(tool, path, work, "off", extra, diag)
        check(q_off is not None, "%s: exit 0" % " ".join(extra))
        if q_off is not None:
            check(d_off.mean() >= max(OFF_FACTOR * d.mean(), OFF_MIN_MEAN),
                  "%s: mean %.5f%% >= max(%gx defaults' %.5f%%, %g%%)" % (
                      " ".join(extra), d_off.mean(), OFF_FACTOR, d.mean(), OFF_MIN_MEAN))
        return 0
    return run


CASES = {"stress_clouds": case_stress_clouds, "box2": case_cli_kind("box2"),
         "ghosts": case_cli_kind("ghosts")}


def main(argv):
    if argv[:1] == ["--list"]:
        print(";".join(CASES))
        return 0
    if len(argv) != 3 or argv[2] not in CASES:
        sys.exit("usage: scans_test.py --list | TOOL WORK_DIR CASE (%s)" % ", ".join(CASES))
    tool, work_root, case = argv
    work = os.path.join(work_root, case)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    check = Checks()
    code = CASES[case](tool, work, check)
    if code == SKIP:
        return SKIP
    if check.failures or code:
        print("%d check(s) failed" % len(check.failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
