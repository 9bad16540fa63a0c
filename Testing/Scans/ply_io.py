# SPDX-License-Identifier: BSD-3-Clause
"""PLY reading and writing with numpy only (no VTK), for the stress clouds, the scan
benchmark and the scan tests, which must run under any python3 with numpy (Debian's
/usr/bin/python3 in both build modes).

read_ply(path) -> (points (n, 3) float64, triangles (m, 3) int64 or None): ascii,
binary_little_endian and binary_big_endian; every scalar property type; the `vertex`
element's x y z (other vertex properties are read and dropped); the `face` element's first
list property (polygons are fan-triangulated). Other elements are skipped when they
precede nothing we need, refused otherwise.

write_points_ply(path, points, double=False) and write_mesh_ply(path, points, triangles,
double=False): binary little-endian PLY, x y z (float32 or float64) and, for the mesh,
triangles.
"""
import numpy as np

_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2",
          "int16": "i2", "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4",
          "uint": "u4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
          "float64": "f8"}


def _header(f):
    if f.readline().strip() != b"ply":
        raise ValueError("not a PLY file")
    fmt, elements = None, []
    while True:
        line = f.readline()
        if not line:
            raise ValueError("PLY header without end_header")
        words = line.decode("ascii", "replace").split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format":
            fmt = words[1]
        elif words[0] == "element":
            elements.append({"name": words[1], "count": int(words[2]), "props": []})
        elif words[0] == "property":
            if words[1] == "list":
                elements[-1]["props"].append((words[4], "list", words[2], words[3]))
            else:
                elements[-1]["props"].append((words[2], words[1]))
        elif words[0] == "end_header":
            return fmt, elements


def _fan(polygons):
    tris = [(p[0], p[i], p[i + 1]) for p in polygons for i in range(1, len(p) - 1)]
    return np.array(tris, dtype=np.int64).reshape(-1, 3)


def _read_ascii(f, elements):
    tokens = f.read().split()
    pos, points, triangles = 0, None, None
    for e in elements:
        if e["name"] == "vertex":
            names = [p[0] for p in e["props"]]
            if any(p[1] == "list" for p in e["props"]):
                raise ValueError("list properties on vertices are not supported")
            k = len(names)
            block = np.array(tokens[pos:pos + k * e["count"]], dtype=np.float64).reshape(-1, k)
            pos += k * e["count"]
            points = block[:, [names.index(c) for c in ("x", "y", "z")]]
        elif e["name"] == "face":
            polygons = []
            for _ in range(e["count"]):
                row = []
                for p in e["props"]:
                    if p[1] == "list":
                        n = int(tokens[pos])
                        row.append([int(t) for t in tokens[pos + 1:pos + 1 + n]])
                        pos += 1 + n
                    else:
                        pos += 1
                polygons.append(row[0])
            triangles = _fan(polygons)
        else:
            raise ValueError("ascii PLY element %r is not supported" % e["name"])
    return points, triangles


def _read_binary(data, elements, order):
    pos, points, triangles = 0, None, None
    for e in elements:
        scalar = [p for p in e["props"] if p[1] != "list"]
        lists = [p for p in e["props"] if p[1] == "list"]
        if not lists:
            dtype = np.dtype([(p[0], order + _TYPES[p[1]]) for p in scalar])
            block = np.frombuffer(data, dtype=dtype, count=e["count"], offset=pos)
            pos += dtype.itemsize * e["count"]
            if e["name"] == "vertex":
                points = np.stack([block[c].astype(np.float64) for c in ("x", "y", "z")], axis=1)
            continue
        if e["name"] != "face" or len(e["props"]) != 1:
            raise ValueError("binary PLY element %r with lists is not supported" % e["name"])
        _, _, count_type, index_type = lists[0]
        ct, it = np.dtype(order + _TYPES[count_type]), np.dtype(order + _TYPES[index_type])
        # Fast path: every face a triangle (the usual case); else walk the records.
        first = int(np.frombuffer(data, dtype=ct, count=1, offset=pos)[0]) if e["count"] else 3
        record = np.dtype([("n", ct), ("v", it, (3,))])
        if first == 3 and len(data) - pos >= record.itemsize * e["count"]:
            block = np.frombuffer(data, dtype=record, count=e["count"], offset=pos)
            if np.all(block["n"] == 3):
                triangles = block["v"].astype(np.int64)
                pos += record.itemsize * e["count"]
                continue
        polygons = []
        for _ in range(e["count"]):
            n = int(np.frombuffer(data, dtype=ct, count=1, offset=pos)[0])
            pos += ct.itemsize
            polygons.append(np.frombuffer(data, dtype=it, count=n, offset=pos).tolist())
            pos += it.itemsize * n
        triangles = _fan(polygons)
    return points, triangles


def read_ply(path):
    """(points (n, 3) float64, triangles (m, 3) int64 or None)."""
    with open(path, "rb") as f:
        fmt, elements = _header(f)
        if fmt == "ascii":
            points, triangles = _read_ascii(f, elements)
        elif fmt in ("binary_little_endian", "binary_big_endian"):
            order = "<" if fmt == "binary_little_endian" else ">"
            points, triangles = _read_binary(f.read(), elements, order)
        else:
            raise ValueError("unknown PLY format %r" % fmt)
    if points is None:
        raise ValueError("%s has no vertex element" % path)
    if triangles is not None and len(triangles) == 0:
        triangles = None
    if triangles is not None and (triangles.min() < 0 or triangles.max() >= len(points)):
        raise ValueError("%s: a face names a vertex that does not exist" % path)
    return points, triangles


def write_points_ply(path, points, double=False):
    """Binary little-endian PLY of the points (x y z, float32 or float64), no faces."""
    points = np.ascontiguousarray(points, dtype="<f8" if double else "<f4")
    kind = "double" if double else "float"
    head = "ply\nformat binary_little_endian 1.0\nelement vertex %d\n" % len(points)
    head += "".join("property %s %s\n" % (kind, c) for c in "xyz") + "end_header\n"
    with open(path, "wb") as f:
        f.write(head.encode("ascii"))
        f.write(points.tobytes())


def write_mesh_ply(path, points, triangles, double=False):
    """Binary little-endian PLY of a triangle mesh (x y z, `vertex_indices` uchar/int)."""
    points = np.ascontiguousarray(points, dtype="<f8" if double else "<f4")
    kind = "double" if double else "float"
    head = "ply\nformat binary_little_endian 1.0\nelement vertex %d\n" % len(points)
    head += "".join("property %s %s\n" % (kind, c) for c in "xyz")
    head += "element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(triangles)
    faces = np.zeros(len(triangles), dtype=[("n", "u1"), ("v", "<i4", (3,))])
    faces["n"], faces["v"] = 3, triangles
    with open(path, "wb") as f:
        f.write(head.encode("ascii"))
        f.write(points.tobytes())
        f.write(faces.tobytes())
