# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases from the fuzzers' findings (Testing/Fuzz): each input that once crashed,
exhausted memory or broke a promise, as a case of its own."""
import os

import numpy as np

from catalogue import Case
from inputs import read_xyz, sphere, write_bytes


def _stl_with(byte):
    def setup(w):
        text = b"solid t\nfacet normal 0 0 1\nouter loop\nve" + byte * 10 + \
            b"\rtex 0\nendloop\nendfacet\nendsolid t"
        return [write_bytes(os.path.join(w, "in.stl"), text), "out.xyz"]
    return setup


def _huge_normals(w):
    p = sphere(400)
    rows = "".join("%.17g %.17g %.17g 1e39 0 %s\n" % (x, y, z, "-1e39" if i % 2 else "0")
                   for i, (x, y, z) in enumerate(p))
    return [write_bytes(os.path.join(w, "in.xyz"), rows), "out.xyz", "--target", 200]


def _finite_normals(w, err):
    rows = read_xyz(os.path.join(w, "out.xyz"))
    assert len(rows) == 200 and np.isfinite(rows).all(), "non-finite output"


def cases():
    out = []
    for name, byte in (("control_byte", b"\x1c"), ("vertical_tab", b"\x0b"),
                       ("form_feed", b"\x0c"), ("nul", b"\x00")):
        out.append(Case("stl_ascii_with_%s" % name, _stl_with(byte), code=1,
                        outputs=["out.xyz"], protect=["in.stl"], names="in.stl"))
    out.append(Case("xyz_normals_beyond_float", _huge_normals, expect="ok",
                    outputs=["out.xyz"], check=_finite_normals))
    return out
