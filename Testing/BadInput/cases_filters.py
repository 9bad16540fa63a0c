# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases of the filters' promises on hostile clouds: far strays, garbage values
over many orders of magnitude (a binary file read with the wrong record length), huge
offsets; the output stays on the cloud and the run finishes in time proportional to it."""
import os

import numpy as np

from catalogue import Case
from inputs import expect_count, sphere, write_xyz


def _on_sphere(path, n, centre=0.0, tolerance=0.05):
    rows = expect_count(path, n)[:, :3] - centre
    r = np.linalg.norm(rows, axis=1)
    off = int((np.abs(r - 1.0) > tolerance).sum())
    assert off == 0, "%d of %d output points are off the unit sphere" % (off, n)


def _stray(exponent):
    def setup(w):
        xyz = np.vstack([sphere(3000), [[10.0 ** exponent, 0.0, 0.0]]])
        return [write_xyz(os.path.join(w, "in.xyz"), xyz), "out.xyz", "--target", 1000,
                "--volume", "off"]
    return setup


def _garbage(n, seed):
    def setup(w):
        rng = np.random.default_rng(seed)
        sign = np.where(rng.random((n, 3)) < 0.5, -1.0, 1.0)
        xyz = sign * 10.0 ** rng.uniform(-38.0, 38.0, (n, 3))
        xyz[rng.random(n) < 0.0005] = np.nan
        return [write_xyz(os.path.join(w, "in.xyz"), xyz), "out.xyz", "--target", 20000,
                "--volume", "off"]
    return setup


def _offset(offset):
    def setup(w):
        xyz = sphere(3000) + offset
        return [write_xyz(os.path.join(w, "in.xyz"), xyz), "out.xyz", "--target", 1000]
    return setup


def cases():
    out = []
    # The stray point is an outlier (its distance ratio is huge): removed without a
    # warning (it used to warn that it had no tangent plane).
    for e in (6, 13, 16, 30, 50, 100, 160, 300):
        out.append(Case("stray_point_at_1e%d" % e, _stray(e), expect="ok",
                        outputs=["out.xyz"], protect=["in.xyz"],
                        check=lambda w, err: _on_sphere(os.path.join(w, "out.xyz"), 1000)))
    # 100k points of garbage: finishes (the clean 100k cloud takes about a second).
    out.append(Case("garbage_over_76_orders_of_magnitude", _garbage(100000, 3),
                    expect="warning", outputs=["out.xyz"], timeout=120,
                    check=lambda w, err: expect_count(os.path.join(w, "out.xyz"), 20000)))
    for offset in (1e7, 1e9, 1e12):
        out.append(Case("offset_%g_resamples_like_the_origin" % offset, _offset(offset),
                        expect="ok", outputs=["out.xyz"],
                        check=lambda w, err, o=offset: _on_sphere(
                            os.path.join(w, "out.xyz"), 1000, centre=o, tolerance=0.05)))
    return out
