# SPDX-License-Identifier: BSD-3-Clause
"""Shared makers of the bad-input catalogue: valid clouds to start from (numpy only)."""
import os
import struct

import numpy as np


def sphere(n=600, radius=1.0, offset=0.0):
    i = np.arange(n) + 0.5
    phi = np.arccos(1.0 - 2.0 * i / n)
    theta = np.pi * (1.0 + 5.0 ** 0.5) * i
    p = np.stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)], axis=1)
    return radius * p + offset


def write_xyz(path, xyz):
    np.savetxt(path, xyz, fmt="%.17g")
    return os.path.basename(path)


def write_ply(path, xyz, binary=True, dtype="float"):
    """A vertex-only PLY (float or double properties)."""
    n = len(xyz)
    header = "ply\nformat %s 1.0\nelement vertex %d\nproperty %s x\nproperty %s y\n" \
             "property %s z\nend_header\n" % (
                 "binary_little_endian" if binary else "ascii", n, dtype, dtype, dtype)
    with open(path, "wb") as f:
        f.write(header.encode())
        if binary:
            f.write(np.asarray(xyz, "<f4" if dtype == "float" else "<f8").tobytes())
        else:
            for p in xyz:
                f.write(("%.17g %.17g %.17g\n" % tuple(p)).encode())
    return os.path.basename(path)


def read_xyz(path):
    return np.loadtxt(path, ndmin=2)


def expect_count(path, n):
    rows = read_xyz(path)
    assert len(rows) == n, "%s holds %d points, expected %d" % (path, len(rows), n)
    return rows
