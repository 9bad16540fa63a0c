# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases of the surface a run resamples (--surface-from: a mesh's own triangles
or the SOLT of its points) and of the --reference mesh of the metrics: what counts as
triangles (zero-area faces, lines, strips, non-convex polygons), a clear error for a
surface or a reference that has none, and no output that may replace the reference."""
import json
import os

import numpy as np

from catalogue import Case
from inputs import (expect_count, icosphere, ply_bytes, sphere, vtp_text, write_bytes,
                    write_xyz)

SMALL = ["--target", "200"]
METRICS = ["--metrics", "m.json", "--coverage-samples", "2000", "--volume", "off"]


def _says(*words):
    def check(work, stderr):
        for w in words:
            if w not in stderr:
                raise AssertionError("stderr must say %r: %s" % (w, stderr))
    return check


def _json_says(key, value):
    def check(work, stderr):
        with open(os.path.join(work, "m.json")) as f:
            m = json.load(f)
        if m[key] != value:
            raise AssertionError("%s is %r, expected %r" % (key, m[key], value))
    return check


def _all(*checks):
    def check(work, stderr):
        for c in checks:
            c(work, stderr)
    return check


def _file(name, make):
    """setup helper: writes make() as `name` in the work folder, returns the name."""
    def write(w):
        data = make()
        write_bytes(os.path.join(w, name), data.encode() if isinstance(data, str) else data)
        return name
    return write


# ------------------------------------------------------------------------------- shapes
def _zero_area_faces():
    """Sphere points with faces that all repeat a corner: polygons, but no area."""
    p = sphere(300)
    return ply_bytes(p, "ascii", faces=[[i, i, i + 1] for i in range(0, 290, 3)])


def _polyline():
    return vtp_text(sphere(300), lines=[list(range(300))])


def _strip_grid(n=20):
    """An n x n grid on z = 0 as one triangle strip per row of quads."""
    g = np.stack(np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n)), -1).reshape(-1, 2)
    p = np.hstack([g, np.zeros((len(g), 1))])
    strips = [[i * n + j + k * n for j in range(n) for k in (0, 1)] for i in range(n - 1)]
    return p, strips


def _l_polygon():
    """One non-convex L-shaped hexagon on z = 0, its first corner at the notch: a fan from
    it would cover half of the missing square (1..2 x 1..2)."""
    p = np.array([[2, 1, 0], [1, 1, 0], [1, 2, 0], [0, 2, 0], [0, 0, 0], [2, 0, 0]], float)
    return vtp_text(p, polys=[list(range(6))])


def _outside_notch(work, stderr):
    rows = expect_count(os.path.join(work, "out.xyz"), 200)
    inside = (rows[:, 0] > 1 + 1e-9) & (rows[:, 1] > 1 + 1e-9)
    assert not inside.any(), "%d points in the L's notch: the polygon was fan-triangulated" % (
        int(inside.sum()))
    assert np.abs(rows[:, 2]).max() < 1e-9, "points off the polygon's plane"


def _strips_on_plane(work, stderr):
    rows = expect_count(os.path.join(work, "out.xyz"), 200)
    assert np.abs(rows[:, 2]).max() < 1e-9, "points off the strips' plane"
    with open(os.path.join(work, "m.json")) as f:
        m = json.load(f)
    assert m["surface_from"] == "input", "strips are triangles: the input's surface is used"
    assert m["surface"]["triangles"] == 2 * 19 * 19, "19 strips of 38 triangles each"


# ----------------------------------------------------------------------------- --surface-from
def _surface_cases():
    out = []
    cloud = _file("in.xyz", lambda: "".join("%.17g %.17g %.17g\n" % tuple(x) for x in sphere(400)))
    out.append(Case("surface_from_input_on_a_cloud",
                    lambda w: [cloud(w), "out.xyz", "--surface-from", "input"] + SMALL, code=1,
                    outputs=["out.xyz"], protect=["in.xyz"], names="in.xyz",
                    check=_says("no triangle")))
    lines = _file("in.vtp", _polyline)
    out.append(Case("densify_a_cloud",
                    lambda w: [cloud(w), "out.xyz", "--surface-from", "solt", "--densify",
                               "1000"] + SMALL, code=1, outputs=["out.xyz"],
                    protect=["in.xyz"], names="--densify", check=_says("no triangle")))
    out.append(Case("surface_from_input_on_lines_only",
                    lambda w: [lines(w), "out.xyz", "--surface-from", "input"] + SMALL, code=1,
                    outputs=["out.xyz"], protect=["in.vtp"], names="in.vtp"))
    zero = _file("in.ply", _zero_area_faces)
    out.append(Case("zero_area_faces_are_a_cloud",
                    lambda w: [zero(w), "out.xyz"] + SMALL + METRICS, expect="ok",
                    outputs=["out.xyz", "m.json"], check=_json_says("surface_from", "solt")))
    out.append(Case("surface_from_input_on_zero_area_faces",
                    lambda w: [zero(w), "out.xyz", "--surface-from", "input"] + SMALL, code=1,
                    outputs=["out.xyz"], protect=["in.ply"], names="in.ply"))
    p, strips = _strip_grid()
    strip = _file("in.vtp", lambda: vtp_text(p, strips=strips))
    out.append(Case("triangle_strips_are_triangulated",
                    lambda w: [strip(w), "out.xyz"] + SMALL + METRICS, expect="ok",
                    outputs=["out.xyz", "m.json"], check=_strips_on_plane))
    l_shape = _file("in.vtp", _l_polygon)
    out.append(Case("non_convex_polygon_is_triangulated",
                    lambda w: [l_shape(w), "out.xyz"] + SMALL, expect="ok",
                    outputs=["out.xyz"], check=_outside_notch))
    v, f = icosphere(2)
    ico = _file("in.ply", lambda: ply_bytes(v, "binary_little_endian", faces=f))
    out.append(Case("solt_option_on_a_mesh_warned",
                    lambda w: [ico(w), "out.xyz", "--radius-factor", "3"] + SMALL,
                    expect="warning", outputs=["out.xyz"], check=_says("no effect")))
    out.append(Case("solt_option_with_surface_from_input",
                    lambda w: [ico(w), "out.xyz", "--surface-from", "input", "--neighbors",
                               "8"] + SMALL, code=2, outputs=["out.xyz"], protect=["in.ply"],
                    names="--neighbors"))
    return out


# ------------------------------------------------------------------------------- --reference
def _reference_cases():
    out = []
    v, f = icosphere(2)
    mesh = _file("r.ply", lambda: ply_bytes(v, "binary_little_endian", faces=f))

    def run(reference, *extra):
        def setup(w):
            ref = reference(w) if callable(reference) else reference
            return [write_xyz(os.path.join(w, "in.xyz"), sphere(400)), "out.xyz"] + METRICS + \
                ["--reference", ref] + SMALL + list(extra)
        return setup

    def error(name, reference, names, code=1, protect=(), says=None, extra=()):
        out.append(Case("reference_" + name, run(reference, *extra), code=code,
                        outputs=["out.xyz", "m.json"], protect=["in.xyz"] + list(protect),
                        names=names, check=_says(*says) if says else None))

    error("missing", "nothere.ply", "nothere.ply", says=["--reference"])
    error("is_a_cloud", _file("r.xyz", lambda: "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"), "r.xyz",
          says=["no triangle"])
    error("lines_only", _file("r.vtp", _polyline), "r.vtp", says=["no triangle"])
    error("zero_area_faces", _file("r.ply", _zero_area_faces), "r.ply", says=["no triangle"])
    error("malformed_ply", _file("r.ply", lambda: b"ply\nformat ascii 1.0\nelement vertex 3\n"),
          "r.ply")

    def directory(w):
        os.mkdir(os.path.join(w, "rdir.ply"))
        return "rdir.ply"
    error("is_a_directory", directory, "rdir.ply")
    error("unknown_extension", "r.dat", "r.dat", code=2)

    # No output may be the reference, whatever the spelling.
    def output_symlink(w):
        mesh(w)
        os.symlink("r.ply", os.path.join(w, "o.ply"))
        return [write_xyz(os.path.join(w, "in.xyz"), sphere(400)), "o.ply"] + METRICS + \
            ["--reference", "r.ply"] + SMALL
    out.append(Case("output_is_reference_symlink", output_symlink, code=2, outputs=["m.json"],
                    protect=["in.xyz", "r.ply"], names="o.ply", check=_says("--reference")))
    error("is_surface_dot_slash", mesh, "./r.ply", code=2, protect=["r.ply"],
          extra=["--surface", "./r.ply"])

    def hardlink(w):
        mesh(w)
        os.link(os.path.join(w, "r.ply"), os.path.join(w, "m.json"))
        return [write_xyz(os.path.join(w, "in.xyz"), sphere(400)), "out.xyz", "--metrics",
                "m.json", "--reference", "r.ply"] + SMALL
    out.append(Case("metrics_is_reference_hardlink", hardlink, code=2, outputs=["out.xyz"],
                    protect=["in.xyz", "r.ply"], names="m.json"))
    out.append(Case("reference_without_metrics",
                    lambda w: [write_xyz(os.path.join(w, "in.xyz"), sphere(400)), "out.xyz",
                               "--reference", mesh(w)] + SMALL, code=2, outputs=["out.xyz"],
                    protect=["in.xyz", "r.ply"], names="--metrics"))
    # Strips count as triangles in a reference too.
    p, strips = _strip_grid()

    def strip_reference(w, stderr):
        with open(os.path.join(w, "m.json")) as fh:
            m = json.load(fh)
        assert m["reference"]["triangles"] == 2 * 19 * 19, "the strips' 722 triangles"
    out.append(Case("reference_of_triangle_strips",
                    run(_file("r.vtp", lambda: vtp_text(p, strips=strips))), expect="ok",
                    outputs=["out.xyz", "m.json"], check=strip_reference))
    return out


def cases():
    return _surface_cases() + _reference_cases()
