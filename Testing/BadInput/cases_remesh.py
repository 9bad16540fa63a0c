# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases of `--mesh` (vtkSOLTRemesher) on hostile clouds: far-apart pieces, a
flat square, garbage values over many orders of magnitude; the mesh file is always a
manifold, consistently oriented triangle mesh on the resampled points."""
import os

import numpy as np

from catalogue import Case
from inputs import sphere, write_xyz


def _obj(path):
    rows = [l.split() for l in open(path) if l.strip()]
    xyz = np.array([r[1:] for r in rows if r[0] == "v"], float)
    faces = np.array([r[1:] for r in rows if r[0] == "f"], int).reshape(-1, 3) - 1
    return xyz, faces


def _manifold(path, points, closed):
    """Unique directed edges (edge-manifold, consistently oriented), every edge with its
    twin when closed; returns the number of boundary edges and of components."""
    xyz, faces = _obj(path)
    assert len(xyz) == points, "the mesh has %d points, expected %d" % (len(xyz), points)
    directed = set()
    for a, b, c in faces:
        for e in ((a, b), (b, c), (c, a)):
            assert e not in directed, "directed edge %s used twice" % (e,)
            directed.add(e)
    boundary = sum(1 for a, b in directed if (b, a) not in directed)
    assert not closed or boundary == 0, "%d boundary edges on a closed shape" % boundary
    parent = list(range(points))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    for a, b in directed:
        parent[find(a)] = find(b)
    used = {v for f in faces for v in f}
    return boundary, len({find(v) for v in used})


def _two_spheres(w):
    xyz = np.vstack([sphere(3000), sphere(3000, offset=1e6)])
    return [write_xyz(os.path.join(w, "in.xyz"), xyz), "out.xyz", "--target", 2000,
            "--mesh", "mesh.obj", "--volume", "off"]


def _two_spheres_check(w, err):
    boundary, components = _manifold(os.path.join(w, "mesh.obj"), 2000, closed=True)
    assert components == 2, "two far-apart spheres give %d components" % components


def _square(w):
    g = np.linspace(-1.0, 1.0, 50)
    x, y = np.meshgrid(g, g)
    xyz = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    return [write_xyz(os.path.join(w, "in.xyz"), xyz), "out.xyz", "--target", 1500,
            "--mesh", "mesh.obj"]


def _square_check(w, err):
    boundary, components = _manifold(os.path.join(w, "mesh.obj"), 1500, closed=False)
    assert boundary > 0 and components == 1, "a flat square stays one open sheet"


def _garbage(w):
    rng = np.random.default_rng(11)
    n = 20000
    sign = np.where(rng.random((n, 3)) < 0.5, -1.0, 1.0)
    xyz = sign * 10.0 ** rng.uniform(-38.0, 38.0, (n, 3))
    return [write_xyz(os.path.join(w, "in.xyz"), xyz), "out.xyz", "--target", 5000,
            "--mesh", "mesh.obj", "--volume", "off"]


def cases():
    return [
        Case("remesh_two_far_apart_spheres", _two_spheres, expect="ok",
             outputs=["out.xyz", "mesh.obj"], check=_two_spheres_check),
        Case("remesh_flat_square_is_one_open_sheet", _square, expect="ok",
             outputs=["out.xyz", "mesh.obj"], check=_square_check),
        Case("remesh_garbage_over_76_orders_of_magnitude", _garbage, expect="warning",
             outputs=["out.xyz", "mesh.obj"], timeout=120,
             check=lambda w, err: _manifold(os.path.join(w, "mesh.obj"), 5000, closed=False)),
    ]
