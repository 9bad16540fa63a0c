# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases of `--mesh` (vtkSOLTRemesher) on hostile clouds: far-apart pieces, a
flat square, garbage values over many orders of magnitude; the mesh file is always a
manifold, consistently oriented triangle mesh on the resampled points. And `--repair` on
hostile meshes: a soup of random triangles in a volume (an error: no surface), NaN
vertices, far-apart defective pieces, only degenerate faces (an error: nothing to
repair)."""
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
    points = len(xyz) if points is None else points  # --repair drops the unused points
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


def _write_ply_mesh(path, xyz, faces):
    with open(path, "w") as out:
        out.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\n"
                  "property double y\nproperty double z\nelement face %d\n"
                  "property list uchar int vertex_indices\nend_header\n" % (len(xyz), len(faces)))
        for p in xyz:
            out.write("%.17g %.17g %.17g\n" % tuple(p))
        for f in faces:
            out.write("3 %d %d %d\n" % tuple(f))
    return os.path.basename(path)


def _repair_args(name, target):
    return [name, "out.xyz", "--repair", "--target", target, "--mesh", "mesh.obj",
            "--volume", "off"]


def _triangle_soup(w):
    rng = np.random.default_rng(5)
    xyz = rng.uniform(-1.0, 1.0, (3000, 3))
    faces = rng.integers(0, len(xyz), (2000, 3))
    return _repair_args(_write_ply_mesh(os.path.join(w, "soup.ply"), xyz, faces), 1500)


def _nan_vertices(w):
    xyz = sphere(1500)
    faces = np.array([(i, (i + 1) % 1500, (i + 37) % 1500) for i in range(1500)])
    xyz[::50] = np.nan
    return _repair_args(_write_ply_mesh(os.path.join(w, "nan.ply"), xyz, faces), 800)


def _two_defective_spheres(w):
    xyz = np.vstack([sphere(2000), sphere(2000, offset=1e5)])
    faces = np.array([(i, (i + 1) % 4000, (i + 61) % 4000) for i in range(0, 4000, 2)])
    return _repair_args(_write_ply_mesh(os.path.join(w, "two.ply"), xyz, faces), 2000)


def _two_defective_spheres_check(w, err):
    boundary, components = _manifold(os.path.join(w, "mesh.obj"), None, closed=True)
    assert components == 2, "two far-apart spheres give %d components" % components


def _only_degenerate_faces(w):
    xyz = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [0, 1, 0.0]])
    faces = np.array([[0, 1, 2], [1, 2, 3], [4, 4, 0]])
    return _repair_args(_write_ply_mesh(os.path.join(w, "flat.ply"), xyz, faces), 100)


def cases():
    return [
        # Vertices filling a cube sample no surface: the SOLT says so (one error line).
        Case("repair_a_soup_of_random_triangles", _triangle_soup, code=1,
             outputs=["out.xyz", "mesh.obj"], names="has no triangles"),
        Case("repair_a_mesh_with_nan_vertices", _nan_vertices, expect="warning",
             outputs=["out.xyz", "mesh.obj"],
             check=lambda w, err: _manifold(os.path.join(w, "mesh.obj"), None, closed=True)),
        Case("repair_two_far_apart_defective_spheres", _two_defective_spheres, expect="ok",
             outputs=["out.xyz", "mesh.obj"], check=_two_defective_spheres_check),
        Case("repair_a_mesh_of_only_degenerate_faces", _only_degenerate_faces, code=1,
             outputs=["out.xyz", "mesh.obj"], names="nothing to repair"),
        Case("remesh_two_far_apart_spheres", _two_spheres, expect="ok",
             outputs=["out.xyz", "mesh.obj"], check=_two_spheres_check),
        Case("remesh_flat_square_is_one_open_sheet", _square, expect="ok",
             outputs=["out.xyz", "mesh.obj"], check=_square_check),
        Case("remesh_garbage_over_76_orders_of_magnitude", _garbage, expect="warning",
             outputs=["out.xyz", "mesh.obj"], timeout=120,
             check=lambda w, err: _manifold(os.path.join(w, "mesh.obj"), 5000, closed=False)),
    ]
