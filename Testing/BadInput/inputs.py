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


def write_vtp(path, xyz):
    """An ASCII VTK XML PolyData of the points only."""
    coords = " ".join("%.9g" % x for x in np.asarray(xyz).ravel())
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" '
                'byte_order="LittleEndian">\n<PolyData>\n<Piece NumberOfPoints="%d" '
                'NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="0">\n'
                '<Points>\n<DataArray type="Float32" NumberOfComponents="3" format="ascii">'
                '%s</DataArray>\n</Points>\n</Piece>\n</PolyData>\n</VTKFile>\n'
                % (len(xyz), coords))
    return os.path.basename(path)


def write_pcd_ascii(path, xyz, extra=b"intensity"):
    """An ASCII PCD of x y z and one more float field named `extra` (bytes: any name)."""
    n = len(xyz)
    header = (b"# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z " + extra +
              b"\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH %d\nHEIGHT 1\n"
              b"VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA ascii\n" % (n, n))
    with open(path, "wb") as f:
        f.write(header)
        for i, p in enumerate(xyz):
            f.write(b"%.9g %.9g %.9g %d\n" % (p[0], p[1], p[2], i))
    return os.path.basename(path)
