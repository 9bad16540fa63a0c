# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases of every filter parameter the CLI exposes, out of range or malformed
(a usage error naming the option, nothing read or written), and of degenerate clouds
(too few points, collinear, coplanar, duplicates): a clear error, or a warning and a
valid output."""
import os

import numpy as np

from catalogue import Case
from inputs import expect_count, sphere, write_xyz

# (option, bad values) for every numeric option: below, above, not a number, NaN.
OUT_OF_RANGE = [
    ("--neighbors", ["2", "65", "x", "1.5"]),
    ("--radius", ["-1", "nan", "inf"]),
    ("--radius-factor", ["0.05", "101", "nan"]),
    ("--tangent-threshold", ["-0.1", "1.5", "nan"]),
    ("--degeneracy-tolerance", ["-1", "0.2"]),
    ("--min-multiplicity", ["0", "4"]),
    ("--candidate-factor", ["21", "nan"]),
    ("--relax", ["-1", "2.5"]),
    ("--feature-angle", ["0", "180", "nan"]),
    ("--feature-density", ["0.5", "6"]),
    ("--feature-band", ["0.1", "51"]),
    ("--feature-min-multiplicity", ["256"]),
    ("--coverage-samples", ["0", "-5"]),
    ("--histogram-bins", ["0", "100001"]),
    ("--volume-resolution", ["7", "513"]),
    ("--volume-neighbors", ["2", "65"]),
    ("--threads", ["0", "abc"]),
    ("--ratio", ["-0.5", "inf"]),
    ("--min-distance", ["-1", "nan"]),
    ("--orient-normals", ["maybe"]),
    ("--outliers", ["maybe", "2"]),
    ("--outlier-threshold", ["0.05", "101", "nan"]),
    ("--triangle-guard", ["-1", "0.5", "101", "nan"]),
    ("--sheet-separation", ["maybe"]),
    ("--adaptive-neighborhoods", ["2"]),
    ("--multiplicity-weights", ["2"]),
    ("--volume", ["sometimes", "2"]),
    ("--neighborhood", ["ball"]),
    ("--feature-method", ["normals"]),
    ("--surface-from", ["mesh", "INPUT", ""]),
    ("--densify", ["0", "-3", "1e5", "100000001"]),
    ("--denoise", ["maybe"]),
    ("--denoise-strength", ["-0.5", "11", "nan", "inf"]),
    ("--denoise-iterations", ["0", "11", "1.5"]),
    ("--max-hole-edges", ["-1", "1001", "1.5", "x"]),
]
# Options that need another option.
NEEDS = {"--feature-angle": ["--feature-aware", "on"], "--feature-density": ["--feature-aware", "on"],
         "--feature-band": ["--feature-aware", "on"],
         "--feature-min-multiplicity": ["--feature-aware", "on"],
         "--densify": ["--surface-from", "solt"],
         "--denoise-strength": ["--denoise", "on"], "--denoise-iterations": ["--denoise", "on"],
         "--coverage-samples": ["--metrics", "m.json"], "--histogram-bins": ["--metrics", "m.json"],
         "--volume-resolution": ["--metrics", "m.json"], "--volume-neighbors": ["--metrics", "m.json"],
         "--max-hole-edges": ["--mesh", "m.obj"]}


def _name(option, value):
    v = value.replace("-", "m").replace(".", "p")
    return "parameter_%s_%s" % (option.strip("-").replace("-", "_"), v)


def _bad(option, value):
    def setup(w):
        return [write_xyz(os.path.join(w, "in.xyz"), sphere(400)), "out.xyz", option, value] + \
            NEEDS.get(option, [])
    return setup


def _cloud(xyz, *extra):
    def setup(w):
        return [write_xyz(os.path.join(w, "in.xyz"), np.asarray(xyz, float)), "out.xyz"] + \
            [str(e) for e in extra]
    return setup


def cases():
    out = []
    for option, values in OUT_OF_RANGE:
        for value in values:
            out.append(Case(_name(option, value), _bad(option, value), code=2,
                            outputs=["out.xyz", "m.json"], protect=["in.xyz"], names=option))
    # Attribute policy lists: empty, separators only, an empty name, a name in both.
    for label, args in (("categorical_empty", ["--categorical", ""]),
                        ("continuous_separators_only", ["--continuous", " ,; "]),
                        ("categorical_empty_name", ["--categorical", "Classification,,Intensity"]),
                        ("array_in_both_lists", ["--categorical", "Intensity",
                                                 "--continuous", "GpsTime;Intensity"])):
        out.append(Case("parameter_" + label, _cloud(sphere(400), *args), code=2,
                        outputs=["out.xyz"], protect=["in.xyz"],
                        names="Intensity" if label == "array_in_both_lists" else args[0]))
    # A name the cloud does not have: a warning naming it and the arrays it has.

    def names_the_arrays(w, err):
        assert "NoSuchArray" in err and "Normals" in err, "the warning names the arrays"
        expect_count(os.path.join(w, "out.xyz"), 300)
    out.append(Case("parameter_categorical_unknown_array",
                    _cloud(sphere(400), "--target", 300, "--categorical", "NoSuchArray"),
                    expect="warning", outputs=["out.xyz"], check=names_the_arrays))
    # Too few points: the CLI needs three.
    for n in (1, 2):
        out.append(Case("cloud_of_%d_points" % n, _cloud(sphere(n)), code=1,
                        outputs=["out.xyz"], protect=["in.xyz"], names="in.xyz"))
    # Degenerate geometry: no surface, a clear error.
    line = np.stack([np.linspace(0, 1, 200), np.zeros(200), np.zeros(200)], 1)
    out.append(Case("collinear_cloud", _cloud(line), code=1, outputs=["out.xyz"],
                    protect=["in.xyz"]))
    out.append(Case("coincident_cloud", _cloud(np.ones((300, 3))), code=1,
                    outputs=["out.xyz"], protect=["in.xyz"]))
    # A flat square: a valid surface, the output on the plane.
    g = np.stack(np.meshgrid(np.linspace(0, 1, 30), np.linspace(0, 1, 30)), -1).reshape(-1, 2)
    plane = np.hstack([g, np.zeros((len(g), 1))])

    def flat(w, err):
        rows = expect_count(os.path.join(w, "out.xyz"), 500)
        assert np.abs(rows[:, 2]).max() < 1e-9, "points off the plane"
    out.append(Case("coplanar_grid", _cloud(plane, "--target", 500), expect="ok",
                    outputs=["out.xyz"], check=flat))
    # Every point twice: the same surface, the exact count.
    twice = np.vstack([sphere(500), sphere(500)])
    out.append(Case("every_point_duplicated", _cloud(twice, "--target", 300), expect="ok",
                    outputs=["out.xyz"],
                    check=lambda w, err: expect_count(os.path.join(w, "out.xyz"), 300)))
    # Targets far above and below the input.
    for target in (1, 3, 100000):
        out.append(Case("target_%d_of_400" % target, _cloud(sphere(400), "--target", target),
                        expect="ok", outputs=["out.xyz"],
                        check=lambda w, err, t=target: expect_count(os.path.join(w, "out.xyz"), t)))
    # A minimum distance larger than the object: a warning and very few points.
    out.append(Case("min_distance_beyond_the_object", _cloud(sphere(400), "--min-distance", 50),
                    expect="warning", outputs=["out.xyz"]))
    return out
