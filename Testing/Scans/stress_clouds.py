#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Stress clouds: a triangle mesh's points with the defects of real scans injected, written
as PLY with a JSON sidecar that says which points were injected, so that outlier detection
(recall, precision) and the surface error against the clean mesh can be measured.

    stress_clouds.py MESH.ply KIND OUT.ply [--seed S] [--double]
    stress_clouds.py MESH.ply all OUT_DIR [--seed S] [--double]   # OUT_DIR/<kind>.ply

The base of every kind is the mesh's vertices used by at least one triangle (a vertex no
triangle uses is not on the ground-truth surface: the Stanford bunny has 1,113 such, up to
0.77% of D away from the surface; the sidecar counts them in `unreferenced_dropped`).
Kinds (D = the bounding-box diagonal of those vertices, n = their count):
- `clean`: the vertices.
- `box2`, `box10`: the vertices + round(2% / 10% of n) points uniform in the bounding box
  enlarged by 10% (5% of each side's extent on both ends).
- `ghosts`: the vertices + round(3% of n) near-surface ghosts + round(1% of n) box
  outliers (as `box2`). A ghost cluster is the patch of the 10-40 vertices nearest to a
  random vertex, each moved along its vertex normal (area-weighted face normals) by one
  offset per cluster, uniform in 1%..5% of D with a random sign (the displaced copy of a
  patch that multipath or a misregistered pass leaves in a scan).
- `noise01`, `noise03`: every vertex moved by isotropic Gaussian noise, sigma = 0.1% /
  0.3% of D per coordinate (nothing injected).
- `density20`: n area-weighted samples of the triangles (uniform barycentric) thinned by
  a density that grows smoothly (exponentially) by 20x along the longest bounding-box
  axis: a sample at normalised position t in [0, 1] is kept with probability 20^(t - 1)
  (nothing injected).

Injected points are appended after the clean ones. The sidecar (OUT.json) holds `kind`,
`seed`, `mesh`, `diagonal`, `counts` (`clean`, `injected`, `total`), `outlier_ids` (ids
of the injected points in OUT.ply) and `outlier_distance_percent` (distance from each
injected point to the nearest clean vertex, % of D: a box point that happens to fall on
the surface is no outlier in any useful sense, so detection rates can be measured on the
points farther than a threshold), and the kind's parameters.

Deterministic for a seed: numpy's PCG64 seeded with (seed, kind index), nothing else
random. Needs numpy only (scipy's KD-tree is used when present, for speed).
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ply_io import read_ply, write_points_ply  # noqa: E402

KINDS = ["clean", "box2", "box10", "ghosts", "noise01", "noise03", "density20"]
BOX_MARGIN = 0.05           # of each side's extent, on both ends: the box is 1.1x as large
GHOST_SHARE, GHOST_BOX_SHARE = 0.03, 0.01
GHOST_CLUSTER = (10, 40)    # points per ghost cluster
GHOST_OFFSET = (0.01, 0.05)  # of D
DENSITY_RATIO = 20.0


def bounding_box(points):
    lo, hi = points.min(axis=0), points.max(axis=0)
    return lo, hi, float(np.linalg.norm(hi - lo))


def vertex_normals(points, triangles):
    """Area-weighted unit vertex normals (zero for vertices on no triangle)."""
    a, b, c = (points[triangles[:, i]] for i in range(3))
    face = np.cross(b - a, c - a)  # length = 2 x area: the area weighting
    normals = np.zeros_like(points)
    for i in range(3):
        np.add.at(normals, triangles[:, i], face)
    length = np.linalg.norm(normals, axis=1)
    return normals / np.where(length > 0, length, 1.0)[:, None]


def nearest_distance(queries, points):
    """Distance from each query to its nearest point (KD-tree, else chunked brute force)."""
    if len(queries) == 0:
        return np.zeros(0)
    try:
        from scipy.spatial import cKDTree
        return cKDTree(points).query(queries)[0]
    except ImportError:
        out = np.empty(len(queries))
        step = max(1, 2000000 // max(1, len(points)))
        for s in range(0, len(queries), step):
            q = queries[s:s + step]
            d2 = ((q[:, None, :] - points[None, :, :]) ** 2).sum(axis=2)
            out[s:s + step] = np.sqrt(d2.min(axis=1))
        return out


def box_points(rng, points, count):
    lo, hi, _ = bounding_box(points)
    margin = BOX_MARGIN * (hi - lo)
    return rng.uniform(lo - margin, hi + margin, size=(count, 3))


def ghost_points(rng, points, triangles, count):
    """Clusters of vertices displaced along their normals; returns (points, clusters)."""
    normals = vertex_normals(points, triangles)
    oriented = np.flatnonzero(np.any(normals != 0.0, axis=1))
    if len(oriented) == 0:
        raise ValueError("the mesh has no triangle of positive area")
    _, _, diagonal = bounding_box(points)
    out, clusters = [], []
    remaining = count
    while remaining > 0:
        size = min(remaining, int(rng.integers(GHOST_CLUSTER[0], GHOST_CLUSTER[1] + 1)),
                   len(points))
        centre = points[oriented[int(rng.integers(len(oriented)))]]
        d2 = ((points - centre) ** 2).sum(axis=1)
        patch = np.argpartition(d2, size - 1)[:size] if size < len(points) else np.arange(size)
        offset = rng.uniform(*GHOST_OFFSET) * diagonal * (1.0 if rng.random() < 0.5 else -1.0)
        out.append(points[patch] + offset * normals[patch])
        clusters.append({"size": int(size), "offset_percent": 100.0 * offset / diagonal})
        remaining -= size
    return (np.concatenate(out) if out else np.zeros((0, 3))), clusters


def density_samples(rng, points, triangles, count):
    """`count` area-weighted surface samples thinned by 20^(t - 1) along the longest axis."""
    a, b, c = (points[triangles[:, i]] for i in range(3))
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    if not np.any(area > 0):
        raise ValueError("the mesh has no triangle of positive area")
    cdf = np.cumsum(area) / area.sum()
    lo, hi, _ = bounding_box(points)
    axis = int(np.argmax(hi - lo))
    kept, total = [], 0
    while total < count:
        batch = max(4 * (count - total), 1024)
        tri = np.minimum(np.searchsorted(cdf, rng.random(batch), side="right"), len(cdf) - 1)
        u, v = rng.random(batch), rng.random(batch)
        flip = u + v > 1.0
        u[flip], v[flip] = 1.0 - u[flip], 1.0 - v[flip]
        p = a[tri] + u[:, None] * (b[tri] - a[tri]) + v[:, None] * (c[tri] - a[tri])
        t = (p[:, axis] - lo[axis]) / max(hi[axis] - lo[axis], 1e-300)
        keep = rng.random(batch) < DENSITY_RATIO ** (np.clip(t, 0.0, 1.0) - 1.0)
        kept.append(p[keep])
        total += int(keep.sum())
    return np.concatenate(kept)[:count], axis


def referenced_vertices(points, triangles):
    """(vertices used by a triangle, triangles renumbered, count dropped)."""
    if triangles is None:
        return points, None, 0
    used = np.zeros(len(points), dtype=bool)
    used[triangles.ravel()] = True
    renumber = np.cumsum(used) - 1
    return points[used], renumber[triangles], int(len(points) - used.sum())


def make_stress_cloud(points, triangles, kind, seed=0):
    """(cloud (N, 3) float64, info dict) for one kind; see the module docstring."""
    if kind not in KINDS:
        raise ValueError("unknown kind %r; known: %s" % (kind, ", ".join(KINDS)))
    points, triangles, dropped = referenced_vertices(
        np.asarray(points, dtype=np.float64), triangles)
    if len(points) == 0:
        raise ValueError("no vertex")
    rng = np.random.default_rng([int(seed) & 0xFFFFFFFF, KINDS.index(kind)])
    n = len(points)
    _, _, diagonal = bounding_box(points)
    info = {"kind": kind, "seed": int(seed), "diagonal": diagonal, "params": {},
            "unreferenced_dropped": dropped}
    clean, injected = points, np.zeros((0, 3))
    if kind in ("box2", "box10"):
        share = {"box2": 0.02, "box10": 0.10}[kind]
        injected = box_points(rng, points, int(round(share * n)))
        info["params"] = {"box_share": share, "box_margin": BOX_MARGIN}
    elif kind == "ghosts":
        if triangles is None:
            raise ValueError("ghosts need a mesh (vertex normals)")
        ghosts, clusters = ghost_points(rng, points, triangles, int(round(GHOST_SHARE * n)))
        box = box_points(rng, points, int(round(GHOST_BOX_SHARE * n)))
        injected = np.concatenate([ghosts, box])
        info["params"] = {"ghost_share": GHOST_SHARE, "box_share": GHOST_BOX_SHARE,
                          "box_margin": BOX_MARGIN, "ghost_points": len(ghosts),
                          "box_points": len(box), "clusters": clusters}
    elif kind in ("noise01", "noise03"):
        sigma = {"noise01": 0.001, "noise03": 0.003}[kind] * diagonal
        clean = points + rng.normal(0.0, sigma, size=points.shape)
        info["params"] = {"sigma": sigma, "sigma_percent": 100.0 * sigma / diagonal}
    elif kind == "density20":
        if triangles is None:
            raise ValueError("density20 needs a mesh (its triangles are sampled)")
        clean, axis = density_samples(rng, points, triangles, n)
        info["params"] = {"density_ratio": DENSITY_RATIO, "axis": "xyz"[axis]}
    cloud = np.concatenate([clean, injected]) if len(injected) else clean
    info["counts"] = {"clean": len(clean), "injected": len(injected), "total": len(cloud)}
    info["outlier_ids"] = list(range(len(clean), len(cloud)))
    info["outlier_distance_percent"] = [
        round(float(x), 5) for x in 100.0 * nearest_distance(injected, points) / diagonal]
    return cloud, info


def write_stress_cloud(mesh_path, kind, out_path, seed=0, double=False):
    """Generates one kind from a PLY mesh; writes OUT.ply and OUT.json; returns info."""
    points, triangles = read_ply(mesh_path)
    cloud, info = make_stress_cloud(points, triangles, kind, seed)
    info["mesh"] = os.path.abspath(mesh_path)
    info["coordinates"] = "double" if double else "float"
    write_points_ply(out_path, cloud, double)
    with open(os.path.splitext(out_path)[0] + ".json", "w") as f:
        json.dump(info, f, indent=1)
    return info


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("mesh", help="a triangle mesh (PLY)")
    p.add_argument("kind", help="one of %s, or all" % ", ".join(KINDS))
    p.add_argument("out", help="OUT.ply (OUT_DIR with `all`)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--double", action="store_true", help="double coordinates (default float)")
    a = p.parse_args(argv)
    if a.kind == "all":
        os.makedirs(a.out, exist_ok=True)
        jobs = [(k, os.path.join(a.out, k + ".ply")) for k in KINDS]
    else:
        jobs = [(a.kind, a.out)]
    for kind, path in jobs:
        try:
            info = write_stress_cloud(a.mesh, kind, path, a.seed, a.double)
        except ValueError as e:
            sys.exit("stress_clouds: %s" % e)
        print("%s: %s, %d points (%d injected)" % (path, kind, info["counts"]["total"],
                                                    info["counts"]["injected"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
