# SPDX-License-Identifier: BSD-3-Clause
"""Shared makers of the bad-input catalogue: valid clouds to start from (numpy only)."""
import os
import struct
import sys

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


# ----------------------------------------------------------------------------- readers
# Makers of every input format (meshes, property types, byte orders) and readers of the
# outputs (.ply binary, .vtp zlib-compressed binary, .xyz), numpy only.
PLY_TYPES = {"char": "i1", "uchar": "u1", "short": "i2", "ushort": "u2", "int": "i4",
             "uint": "u4", "float": "f4", "double": "f8"}


# The CLI suite's icosphere (same vertices and faces), one maker for both suites.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Cli"))
from cli_test import icosphere  # noqa: E402


def mesh_area(v, f):
    t = v[f]
    return 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1).sum()


def ply_bytes(xyz, fmt="ascii", vtype="float", faces=None, ftype="int", ctype="uchar",
              extra_header="", vertex_count=None, face_count=None, text_format="%.17g"):
    """A PLY file as bytes: x y z of `vtype`, optional faces (list ctype ftype)."""
    n = len(xyz) if vertex_count is None else vertex_count
    head = "ply\nformat %s 1.0\n%selement vertex %d\n" % (fmt, extra_header, n)
    head += "".join("property %s %s\n" % (vtype, c) for c in "xyz")
    if faces is not None:
        head += "element face %d\nproperty list %s %s vertex_indices\n" % (
            len(faces) if face_count is None else face_count, ctype, ftype)
    head += "end_header\n"
    if fmt == "ascii":
        body = "".join(" ".join(text_format % c for c in p) + "\n" for p in xyz)
        body += "".join("%d %s\n" % (len(f), " ".join(str(i) for i in f))
                        for f in (faces if faces is not None else []))
        return head.encode() + body.encode()
    order = "<" if fmt == "binary_little_endian" else ">"
    body = np.asarray(xyz).astype(order + PLY_TYPES[vtype]).tobytes()
    for f in faces if faces is not None else []:
        body += np.array([len(f)], order + PLY_TYPES[ctype]).tobytes()
        body += np.array(f).astype(order + PLY_TYPES[ftype]).tobytes()
    return head.encode() + body


def vtp_text(xyz, polys=None, lines=None, points_type="Float64", number_of_points=None,
             offsets=None, strips=None):
    """An ASCII VTK XML PolyData file; polys/lines/strips as lists of id lists."""
    def cells(tag, cs):
        if cs is None:
            return ""
        conn = " ".join(str(i) for c in cs for i in c)
        offs = " ".join(str(o) for o in (offsets if offsets is not None
                                         else np.cumsum([len(c) for c in cs])))
        return ('<%s><DataArray type="Int64" Name="connectivity" format="ascii">%s</DataArray>'
                '<DataArray type="Int64" Name="offsets" format="ascii">%s</DataArray></%s>\n'
                % (tag, conn, offs, tag))
    return ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" '
            'byte_order="LittleEndian">\n<PolyData>\n<Piece NumberOfPoints="%d" '
            'NumberOfVerts="0" NumberOfLines="%d" NumberOfStrips="%d" NumberOfPolys="%d">\n'
            '<Points>\n<DataArray type="%s" NumberOfComponents="3" format="ascii">%s'
            '</DataArray>\n</Points>\n%s%s%s</Piece>\n</PolyData>\n</VTKFile>\n' % (
                len(xyz) if number_of_points is None else number_of_points,
                len(lines or []), len(strips or []), len(polys or []), points_type,
                " ".join("%.17g" % c for c in np.ravel(xyz)), cells("Lines", lines),
                cells("Strips", strips), cells("Polys", polys)))


def obj_text(xyz, faces=(), relative=False):
    """Wavefront OBJ; `relative`: each face as soon as its vertices are defined, with
    negative indices counting back from the last vertex defined so far."""
    if not relative:
        return "".join("v %.17g %.17g %.17g\n" % tuple(p) for p in xyz) + "".join(
            "f %s\n" % " ".join(str(i + 1) for i in f) for f in faces)
    out, defined = [], 0
    for f in sorted(faces, key=max):
        while defined <= max(f):
            out.append("v %.17g %.17g %.17g\n" % tuple(xyz[defined]))
            defined += 1
        out.append("f %s\n" % " ".join(str(i - defined) for i in f))
    out += ["v %.17g %.17g %.17g\n" % tuple(p) for p in xyz[defined:]]
    return "".join(out)


def stl_bytes(v, f, binary=True, count=None):
    tris = v[f]
    normals = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    if binary:
        out = b"binary STL of the bad-input catalogue".ljust(80, b" ")
        out += struct.pack("<I", len(f) if count is None else count)
        for nrm, tri in zip(normals, tris):
            out += struct.pack("<12fH", *nrm, *tri.ravel(), 0)
        return out
    text = "solid sphere\n"
    for nrm, tri in zip(normals, tris):
        text += " facet normal %.9g %.9g %.9g\n  outer loop\n" % tuple(nrm)
        text += "".join("   vertex %.9g %.9g %.9g\n" % tuple(p) for p in tri)
        text += "  endloop\n endfacet\n"
    return (text + "endsolid sphere\n").encode()


def pcd_bytes(xyz, data="ascii", size=4, points=None, width=None, height=1, fields=None,
              text_format="%.17g"):
    """A PCD v0.7 file of x y z (TYPE F, SIZE `size`)."""
    n = len(xyz)
    points = n if points is None else points
    width = points if width is None else width
    head = ("# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE {s} {s} {s}\nTYPE F F F\n"
            "COUNT 1 1 1\nWIDTH {w}\nHEIGHT {h}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {p}\n"
            "DATA {d}\n").format(s=size, w=width, h=height, p=points, d=data)
    if data == "ascii":
        return head.encode() + "".join(
            " ".join(text_format % c for c in p) + "\n" for p in xyz).encode()
    body = np.asarray(xyz).astype("<f%d" % size).tobytes()
    if data == "binary_compressed":
        body = struct.pack("<II", len(body), len(body)) + body  # stored, not LZF-packed
    return head.encode() + body


def write_bytes(path, data):
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    return os.path.basename(path)


def read_ply_points(path):
    """x y z of a binary little-endian PLY (solt-resample's writer), as float64."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    n = int(next(l for l in header if l.startswith("element vertex")).split()[2])
    props = [l.split() for l in header if l.startswith("property")]
    dtype = []
    for p in props:
        if p[1] == "list":
            break
        dtype.append((p[2], "<" + PLY_TYPES[p[1]]))
    rows = np.frombuffer(data[end:end + n * np.dtype(dtype).itemsize], dtype=dtype)
    return np.stack([rows["x"], rows["y"], rows["z"]], axis=1).astype(float), header


def read_vtp_points(path):
    """The Points of a .vtp written by vtkXMLPolyDataWriter in binary mode (zlib or raw)."""
    import base64
    import re
    import zlib
    text = open(path).read()
    head = re.search(r"<VTKFile[^>]*>", text).group(0)
    header_type = "<u8" if 'header_type="UInt64"' in head else "<u4"
    word = np.dtype(header_type).itemsize
    compressed = "compressor=" in head
    m = re.search(r"<Points>\s*<DataArray([^>]*)>\s*([^<]*)", text)
    attrs, payload = m.group(1), "".join(m.group(2).split())
    dtype = "<f8" if 'type="Float64"' in attrs else "<f4"
    if not compressed:
        raw = base64.b64decode(payload)
        return np.frombuffer(raw[word:], dtype).reshape(-1, 3).astype(float)
    first = np.frombuffer(base64.b64decode(payload[:4 * ((3 * word + 2) // 3 + 1)])[:word],
                          header_type)[0]
    header_bytes = word * (3 + int(first))
    header_chars = 4 * ((header_bytes + 2) // 3)
    header = np.frombuffer(base64.b64decode(payload[:header_chars])[:header_bytes], header_type)
    blocks = base64.b64decode(payload[header_chars:])
    raw, at = b"", 0
    for size in header[3:]:
        raw += zlib.decompress(blocks[at:at + int(size)])
        at += int(size)
    return np.frombuffer(raw, dtype).reshape(-1, 3).astype(float)


def lzf_compress(data, references=True):
    """liblzf's format: literal runs (control byte n < 32, n + 1 bytes) and, when
    `references`, back references to earlier output found by a greedy 3-byte match."""
    out, literal, last, i = bytearray(), bytearray(), {}, 0

    def flush():
        for k in range(0, len(literal), 32):
            chunk = literal[k:k + 32]
            out.append(len(chunk) - 1)
            out.extend(chunk)
        literal.clear()
    while i < len(data):
        key = bytes(data[i:i + 3])
        j = last.get(key) if references and len(key) == 3 else None
        last[key] = i
        if j is None or i - j > 8192:
            literal.append(data[i])
            i += 1
            continue
        length = 3
        while i + length < len(data) and length < 264 and data[j + length] == data[i + length]:
            length += 1
        flush()
        back, code = i - j - 1, length - 2
        if code < 7:
            out.append((code << 5) | (back >> 8))
        else:
            out += bytes([(7 << 5) | (back >> 8), code - 7])
        out.append(back & 0xff)
        i += length
    flush()
    return bytes(out)


def pcd_compressed_bytes(xyz, size=4, padding=0, lzf=lzf_compress, sizes=None):
    """DATA binary_compressed as PCL writes it: FIELDS x y z [_ (padding bytes)], the
    padding not stored, each field of every point in turn, LZF-compressed."""
    n = len(xyz)
    fields, sizes_line, types, counts = "x y z", "%d %d %d" % (size, size, size), "F F F", "1 1 1"
    if padding:
        fields, sizes_line, types, counts = (fields + " _", sizes_line + " 1", types + " U",
                                             counts + " %d" % padding)
    head = ("VERSION 0.7\nFIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\nWIDTH %d\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary_compressed\n"
            % (fields, sizes_line, types, counts, n, n))
    raw = np.ascontiguousarray(np.asarray(xyz).astype("<f%d" % size).T).tobytes()
    packed = lzf(raw)
    declared = (len(packed), len(raw)) if sizes is None else sizes
    return head.encode() + struct.pack("<II", *declared) + packed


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
