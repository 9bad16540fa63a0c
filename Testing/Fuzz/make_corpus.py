#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the seed corpus and dictionaries of SOLT's fuzz targets (Testing/Fuzz).

    make_corpus.py --seeds DIR [--work DIR] [--findings DIR] [--keep-work]

DIR/<target>/ gets small valid and slightly broken inputs (fixed seeds: the same files on
every run), DIR/<target>.dict the keywords of a reader's format for libFuzzer's -dict. --work DIR gets
an empty DIR/<target>/ per target (emptied unless --keep-work), where a run writes what it
finds; --findings DIR is created for the crash, leak and timeout inputs. Plain Python.
"""
import argparse
import base64
import math
import os
import random
import shutil
import struct

READERS = ["ply", "pcd", "xyz", "pts", "obj", "stl"]
TARGETS = ["fuzz_read_" + f for f in READERS] + ["fuzz_filters", "fuzz_core", "fuzz_read_las"]


# ---------------------------------------------------------------------------- clouds
def sphere(n, seed):
    rng = random.Random(seed)
    points = []
    for _ in range(n):
        z = rng.uniform(-1.0, 1.0)
        t = rng.uniform(0.0, 2.0 * math.pi)
        r = math.sqrt(1.0 - z * z)
        points.append((r * math.cos(t), r * math.sin(t), z))
    return points


def tetrahedron():
    points = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    return points, faces


def normal_of(p):
    length = math.sqrt(sum(c * c for c in p)) or 1.0
    return tuple(c / length for c in p)


def fmt(v):
    return repr(float(v))


# ---------------------------------------------------------------------------- PLY
def ply_header(fmt_name, n, props, faces=None, face_list="property list uchar int vertex_indices",
               extra=""):
    lines = ["ply", "format %s 1.0" % fmt_name, "comment SOLT fuzz seed", "element vertex %d" % n]
    lines += ["property %s %s" % (t, name) for t, name in props]
    if faces is not None:
        lines += ["element face %d" % faces, face_list]
    lines.append(extra + "end_header") if extra else lines.append("end_header")
    return ("\n".join(lines) + "\n").encode()


def ply_seeds():
    pts, faces = tetrahedron()
    cloud = sphere(40, 11)
    xyz = [("float", "x"), ("float", "y"), ("float", "z")]
    seeds = {}
    body = "".join("%s %s %s\n" % tuple(map(fmt, p)) for p in cloud)
    seeds["ascii_cloud"] = ply_header("ascii", len(cloud), xyz) + body.encode()
    rows = []
    for i, p in enumerate(cloud):
        n = normal_of(p)
        rows.append("%s %s %s %s %s %s %d %d %d\n" % (tuple(map(fmt, p + n)) + (i % 256, 7, 200)))
    props = xyz + [("float", "nx"), ("float", "ny"), ("float", "nz"),
                   ("uchar", "red"), ("uchar", "green"), ("uchar", "blue")]
    seeds["ascii_normals_colors"] = ply_header("ascii", len(cloud), props) + "".join(rows).encode()
    mesh = "".join("%s %s %s\n" % tuple(map(fmt, p)) for p in pts)
    mesh += "".join("3 %d %d %d\n" % f for f in faces)
    seeds["ascii_mesh"] = ply_header("ascii", 4, xyz, faces=4) + mesh.encode()
    for order, name in (("<", "binary_little_endian"), (">", "binary_big_endian")):
        data = b"".join(struct.pack(order + "3f", *p) for p in pts)
        data += b"".join(struct.pack(order + "B3i", 3, *f) for f in faces)
        seeds["binary_mesh_" + order.replace("<", "le").replace(">", "be")] = \
            ply_header(name, 4, xyz, faces=4) + data
    data = b"".join(struct.pack("<3d", *p) for p in cloud)
    seeds["binary_double_cloud"] = ply_header(
        "binary_little_endian", len(cloud), [("double", "x"), ("double", "y"), ("double", "z")]) + data
    data = b"".join(struct.pack("<3f", *p) for p in pts)
    data += b"".join(struct.pack("<B3H", 3, *f) for f in faces)
    seeds["binary_ushort_faces"] = ply_header(
        "binary_little_endian", 4, xyz, faces=4,
        face_list="property list uchar ushort vertex_indices") + data
    # Slightly broken.
    seeds["no_end_header"] = ply_header("ascii", 4, xyz).replace(b"end_header\n", b"")
    seeds["truncated_binary"] = (ply_header("binary_little_endian", 40, xyz) +
                                 b"".join(struct.pack("<3f", *p) for p in cloud[:10]))
    data = b"".join(struct.pack("<3f", *p) for p in pts) + struct.pack("<B3i", 3, 0, 1, 9)
    seeds["face_index_out_of_range"] = ply_header("binary_little_endian", 4, xyz, faces=1) + data
    data = b"".join(struct.pack("<3f", *p) for p in pts) + struct.pack("<B", 250) + b"\0" * 12
    seeds["face_list_too_long"] = ply_header("binary_little_endian", 4, xyz, faces=1) + data
    seeds["no_z"] = ply_header("ascii", 2, xyz[:2]) + b"0 0\n1 1\n"
    seeds["face_without_indices"] = ply_header(
        "ascii", 4, xyz, faces=1, face_list="property list uchar int other") + mesh.encode()[:60] + b"3 0 1 2\n"
    seeds["ascii_short_line"] = ply_header("ascii", 3, xyz) + b"0 0 0\n1 1\n2 2 2\n"
    seeds["ascii_not_number"] = ply_header("ascii", 2, xyz) + b"0 0 0\n1 x 1\n"
    seeds["ascii_missing_rows"] = ply_header("ascii", 5, xyz) + b"0 0 0\n1 1 1\n"
    seeds["no_format"] = b"ply\nelement vertex 1\nproperty float x\nproperty float y\n" \
                         b"property float z\nend_header\n0 0 0\n"
    seeds["property_first"] = b"ply\nformat ascii 1.0\nproperty float x\nend_header\n"
    seeds["negative_count"] = ply_header("ascii", -3, xyz)
    seeds["unknown_type"] = ply_header("ascii", 1, [("float", "x"), ("float", "y"), ("quad", "z")]) + b"0 0 0\n"
    seeds["not_ply"] = b"plx\nformat ascii 1.0\n"
    # Findings kept as regression inputs (docs/testing.md "Fuzzing").
    seeds["regression_ascii_nul"] = ply_header("ascii", 1, xyz).replace(b"comment SOLT fuzz seed\n", b"") + \
        b"0 0\0 0\n"
    seeds["regression_end_header_in_name"] = (
        b"ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
        b"property float y\nproperty float zend_header\n" + b"\0" * 12)
    seeds["regression_ascii_face_index"] = ply_header("ascii", 3, xyz, faces=1) + \
        b"0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"
    seeds["regression_empty_face_list"] = ply_header("binary_little_endian", 4, xyz, faces=1) + \
        b"".join(struct.pack("<3f", *p) for p in pts) + b"\0" * 4
    words = ["ply", "format", "ascii", "binary_little_endian", "binary_big_endian", "1.0",
             "comment", "obj_info", "element", "vertex", "face", "edge", "property", "list",
             "char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8",
             "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64", "x", "y", "z",
             "nx", "ny", "nz", "red", "green", "blue", "alpha", "vertex_indices",
             "vertex_index", "end_header", "\n"]
    return seeds, words


# ---------------------------------------------------------------------------- PCD
def pcd_header(fields, sizes, types, counts, width, height, points, data):
    return ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
            "FIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\nWIDTH %d\nHEIGHT %d\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n" % (
                " ".join(fields), " ".join(map(str, sizes)), " ".join(types),
                " ".join(map(str, counts)), width, height, points, data)).encode()


def pcd_seeds():
    cloud = sphere(30, 12)
    seeds = {}
    body = "".join("%s %s %s\n" % tuple(map(fmt, p)) for p in cloud)
    seeds["ascii_xyz"] = pcd_header("x y z".split(), [4] * 3, "FFF", [1] * 3, 30, 1, 30, "ascii") + body.encode()
    rows = []
    for i, p in enumerate(cloud):
        n = normal_of(p)
        rgb = struct.unpack("<f", struct.pack("<I", (i * 8) << 16 | 128 << 8 | 30))[0]
        rows.append("%s %s %s %s %s %s %d %r\n" % (tuple(map(fmt, p + n)) + (i, rgb)))
    fields = "x y z normal_x normal_y normal_z intensity rgb".split()
    seeds["ascii_normals_intensity_rgb"] = pcd_header(
        fields, [4] * 8, "FFFFFFFF", [1] * 8, 30, 1, 30, "ascii") + "".join(rows).encode()
    nan = float("nan")
    organised = [p if i % 5 else (nan, nan, nan) for i, p in enumerate(cloud)]
    data = b"".join(struct.pack("<3f4xI", *p, 0x00FF8000 | i) for i, p in enumerate(organised))
    seeds["binary_organised_padding_rgb"] = pcd_header(
        "x y z _ rgb".split(), [4, 4, 4, 1, 4], "FFFUU", [1, 1, 1, 4, 1], 6, 5, 30, "binary") + data
    data = b"".join(struct.pack("<3dH", *p, i) for i, p in enumerate(cloud))
    seeds["binary_double_label"] = pcd_header(
        "x y z label".split(), [8, 8, 8, 2], "FFFU", [1] * 4, 30, 1, 30, "binary") + data
    seeds["binary_compressed"] = pcd_header(
        "x y z".split(), [4] * 3, "FFF", [1] * 3, 30, 1, 30, "binary_compressed") + b"\0" * 16
    seeds["binary_short"] = pcd_header("x y z".split(), [4] * 3, "FFF", [1] * 3, 30, 1, 30, "binary") + \
        b"".join(struct.pack("<3f", *p) for p in cloud[:7])
    seeds["width_height_mismatch"] = pcd_header(
        "x y z".split(), [4] * 3, "FFF", [1] * 3, 7, 3, 30, "ascii") + body.encode()
    seeds["size_list_short"] = pcd_header("x y z".split(), [4] * 2, "FFF", [1] * 3, 30, 1, 30, "ascii") + body.encode()
    seeds["unknown_type_size"] = pcd_header("x y z".split(), [4, 4, 3], "FFF", [1] * 3, 30, 1, 30, "ascii") + body.encode()
    seeds["no_z_field"] = pcd_header("x y".split(), [4] * 2, "FF", [1] * 2, 1, 1, 1, "ascii") + b"0 0\n"
    seeds["ascii_bad_token"] = pcd_header("x y z".split(), [4] * 3, "FFF", [1] * 3, 2, 1, 2, "ascii") + b"0 0 0\n1 y 1\n"
    seeds["ascii_short_rows"] = pcd_header("x y z".split(), [4] * 3, "FFF", [1] * 3, 3, 1, 3, "ascii") + b"0 0 0\n1 1\n"
    seeds["huge_points"] = pcd_header("x y z".split(), [4] * 3, "FFF", [1] * 3, 2000000000, 1,
                                      2000000000, "binary") + b"\0" * 24
    words = ["VERSION", "0.7", "0.6", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT",
             "VIEWPOINT", "POINTS", "DATA", "ascii", "binary", "binary_compressed", "x", "y", "z",
             "normal_x", "normal_y", "normal_z", "intensity", "rgb", "rgba", "label", "_", "F",
             "U", "I", "1", "2", "4", "8", "nan", "inf", "\n", "# .PCD v0.7"]
    return seeds, words


# ---------------------------------------------------------------------------- XYZ, PTS
def xyz_seeds():
    cloud = sphere(30, 13)
    seeds = {}
    seeds["plain"] = "".join("%s %s %s\n" % tuple(map(fmt, p)) for p in cloud).encode()
    seeds["normals_tabs"] = "".join(
        "%s\t%s\t%s\t%s\t%s\t%s\n" % tuple(map(fmt, p + normal_of(p))) for p in cloud).encode()
    seeds["commas_semicolons"] = "".join(
        "%s,%s;%s\r\n" % tuple(map(fmt, p)) for p in cloud).encode()
    seeds["comments"] = ("# header comment\n" + "".join(
        "%s %s %s # row %d\n" % (tuple(map(fmt, p)) + (i,)) for i, p in enumerate(cloud))).encode()
    seeds["nan_inf_rows"] = b"0 0 0\nnan 1 1\n1 inf 1\n-inf 2 2\n1 1 1\nNaN 0 0\n2 2 2\n"
    seeds["nan_normals"] = b"0 0 0 nan 0 1\n1 0 0 0 inf 0\n0 1 0 0 0 1\n"
    seeds["huge_values"] = b"1e308 0 0\n-1e308 0 0\n0 1e-320 0\n1e7 1e7 1e7\n"
    seeds["mixed_columns"] = b"0 0 0\n1 1 1 0 0 1\n"
    seeds["four_columns"] = b"0 0 0 1\n1 1 1 1\n"
    seeds["not_number"] = b"0 0 0\n1 one 1\n"
    seeds["only_comments"] = b"# nothing\n\n   \n"
    seeds["hex_float"] = b"0x1p3 0 0\n1 1 1\n"
    seeds["regression_normal_beyond_float"] = b"0 0 0 0 1e39 0\n"  # a finding, kept
    words = ["#", ",", ";", "\t", "\r\n", "nan", "inf", "-inf", "1e308", "-0", "0x1p-1074", "e+", "."]
    return seeds, words


def pts_seeds():
    cloud = sphere(20, 14)
    seeds = {}
    seeds["count_xyz"] = ("%d\n" % len(cloud) + "".join(
        "%s %s %s\n" % tuple(map(fmt, p)) for p in cloud)).encode()
    seeds["intensity"] = ("%d\n" % len(cloud) + "".join(
        "%s %s %s %d\n" % (tuple(map(fmt, p)) + (-2048 + i,)) for i, p in enumerate(cloud))).encode()
    seeds["rgb"] = "".join("%s %s %s %d %d %d\n" % (tuple(map(fmt, p)) + (i, 255 - i, 7))
                           for i, p in enumerate(cloud)).encode()
    seeds["intensity_rgb_two_blocks"] = ("10\n" + "".join(
        "%s %s %s 5 %d %d %d\n" % (tuple(map(fmt, p)) + (i, i, i)) for i, p in enumerate(cloud[:10])) +
        "10\n" + "".join("%s %s %s 6 1 2 3\n" % tuple(map(fmt, p)) for p in cloud[10:])).encode()
    seeds["count_too_large"] = b"5\n0 0 0\n1 1 1\n"
    seeds["count_too_small"] = b"1\n0 0 0\n1 1 1\n"
    seeds["colour_out_of_range"] = b"0 0 0 300 0 0\n1 1 1 0 0 0\n"
    seeds["colour_not_integer"] = b"0 0 0 1.5 0 0\n"
    seeds["nan_rows"] = b"3\n0 0 0\nnan 0 0\n1 1 1\n"
    seeds["negative_count"] = b"-4\n0 0 0\n"
    words = ["\n", " ", "nan", "inf", "255", "256", "-1", "0.5", "2147483648", "9223372036854775808"]
    return seeds, words


# ---------------------------------------------------------------------------- OBJ, STL
def obj_seeds():
    pts, faces = tetrahedron()
    cloud = sphere(20, 15)
    seeds = {}
    seeds["vertices"] = ("# cloud\n" + "".join("v %s %s %s\n" % tuple(map(fmt, p)) for p in cloud)).encode()
    mesh = "".join("v %s %s %s\n" % tuple(map(fmt, p)) for p in pts)
    seeds["mesh"] = (mesh + "".join("f %d %d %d\n" % tuple(i + 1 for i in f) for f in faces)).encode()
    normals = "".join("vn %s %s %s\n" % tuple(map(fmt, normal_of(p))) for p in pts[1:])
    seeds["mesh_normals_texcoords"] = (
        mesh + normals + "vt 0 0\nvt 1 0\nvt 0 1\ng part\nusemtl none\ns 1\n" +
        "".join("f %d/1/1 %d/2/2 %d/3/3\n" % tuple(i + 1 for i in f) for f in faces)).encode()
    seeds["negative_indices"] = (mesh + "f -1 -2 -3\nf -4 -3 -2\n").encode()
    seeds["lines_points"] = (mesh + "l 1 2 3\np 4\n").encode()
    seeds["regression_index_out_of_range"] = (mesh + "f 1 2 9\n").encode()  # a finding, kept
    seeds["regression_zero_index"] = (mesh + "f 0 1 2\n").encode()  # a finding, kept
    seeds["two_coordinates"] = b"v 0 0\nv 1 1 1\n"
    seeds["garbage"] = b"v x y z\nf a b c\n"
    seeds["continuation"] = b"v 0 0 \\\n0\nv 1 1 1\nv 0 1 0\nf 1 2 \\\n3\n"
    words = ["v ", "vn ", "vt ", "f ", "l ", "p ", "g ", "o ", "s ", "usemtl ", "mtllib ", "#", "/",
             "//", "\\\n", "-1", "nan", "\n"]
    return seeds, words


def stl_seeds():
    pts, faces = tetrahedron()
    seeds = {}
    facets = "".join(
        "facet normal 0 0 0\n outer loop\n%s endloop\nendfacet\n" %
        "".join("  vertex %s %s %s\n" % tuple(map(fmt, pts[i])) for i in f) for f in faces)
    seeds["ascii"] = ("solid tetra\n" + facets + "endsolid tetra\n").encode()
    def binary(header, tris, count=None):
        data = header.ljust(80, b"\0")[:80] + struct.pack("<I", len(tris) if count is None else count)
        for f in tris:
            data += struct.pack("<3f", 0.0, 0.0, 0.0)
            data += b"".join(struct.pack("<3f", *pts[i]) for i in f) + b"\0\0"
        return data
    seeds["binary"] = binary(b"SOLT fuzz seed", faces)
    seeds["binary_header_solid"] = binary(b"solid but binary", faces)
    seeds["binary_truncated"] = binary(b"x", faces)[:-30]
    seeds["binary_count_too_large"] = binary(b"x", faces, count=1000)
    seeds["binary_nan_vertex"] = binary(b"x", faces)[:84 + 12] + struct.pack("<3f", float("nan"), 0, 0) + \
        binary(b"x", faces)[84 + 24:]
    seeds["ascii_truncated"] = ("solid t\n" + facets[:90]).encode()
    seeds["ascii_bad_vertex"] = b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0\nvertex 1 0 0\n" \
                                b"vertex 0 1 0\nendloop\nendfacet\nendsolid t\n"
    seeds["tiny"] = b"so"
    seeds["regression_ascii_memory"] = (b"solid t\nfacet normal 0 0 1\nouter loop\nve" + b"\x1c" * 10 +
                                        b"\rtex 0\nendloop\nendfacet\nendsolid t")  # a finding, kept
    words = ["solid", "endsolid", "facet", "normal", "outer", "loop", "vertex", "endloop",
             "endfacet", "\n", "nan"]
    return seeds, words


# ---------------------------------------------------------------------------- filters, core
def case(shape=1, count=400, noise=0, shape_seed=1, offset=0, scale=12, mode=0, k=16,
         radius=0, radius_factor=5, tangent=125, degeneracy=96, min_mult=1, orient=0,
         sampling=1, target=200, distance=80, relax=0, seed=0, factor=36, flags=0, angle=40,
         feature_size=10, density=80, band=8, feature_mult=2, coverage=500, bins=20,
         volume_resolution=0, volume_neighbours=13, metric_flags=0, body=b""):
    """The 40-byte header of FuzzInput.h, then the body (edits or raw points)."""
    header = struct.pack("<BHBIBB", shape, count - 1, noise, shape_seed, offset, scale)
    header += struct.pack("<BbBBBBbB", mode, k, radius, radius_factor, tangent, degeneracy,
                          min_mult, orient)
    header += struct.pack("<BHBBIBBBBBBB", sampling, target + 2, distance, relax, seed, factor,
                          flags, angle, feature_size, density, band, feature_mult)
    header += struct.pack("<HBBBB", coverage - 1, bins - 1, volume_resolution,
                          volume_neighbours, metric_flags)
    assert len(header) == 40
    return header + body


def edits(rng, n, count):
    return b"".join(struct.pack("<HBB", rng.randrange(n), rng.randrange(8), rng.randrange(256))
                    for _ in range(count))


def pipeline_seeds():
    rng = random.Random(16)
    seeds = {}
    seeds["defaults_plane"] = case()
    seeds["sphere_blue_noise_volume"] = case(shape=2, count=300, noise=20, metric_flags=1)
    seeds["cube_feature_aware"] = case(shape=3, count=600, sampling=1, flags=2, target=300)
    seeds["cube_plane_pairs"] = case(shape=3, count=500, flags=6, target=200, feature_mult=1)
    seeds["sphere_farthest"] = case(shape=2, count=500, sampling=3, target=150, factor=60)
    seeds["sphere_random_relaxed"] = case(shape=2, count=500, sampling=0, target=300, relax=2)
    seeds["plane_distance"] = case(shape=1, count=400, sampling=2, distance=100)
    seeds["sheets_radius_mode"] = case(shape=4, count=400, mode=1, radius=60, sampling=1)
    seeds["sphere_auto_radius"] = case(shape=2, count=400, mode=1, radius=0, radius_factor=4)
    seeds["line_collinear"] = case(shape=5, count=200)
    seeds["coincident"] = case(shape=6, count=50)
    seeds["sphere_offset_1e7"] = case(shape=2, count=300, offset=7, noise=5)
    seeds["sphere_tiny_scale"] = case(shape=2, count=300, scale=0)
    seeds["sphere_nan_inf_edits"] = case(shape=2, count=300, body=edits(rng, 300, 40))
    seeds["plane_out_of_range_params"] = case(k=-5, min_mult=-1, tangent=255, factor=0, target=-2,
                                              relax=3, flags=1, density=255, band=255)
    seeds["cube_k_too_large"] = case(shape=3, count=30, k=100, min_mult=4, volume_resolution=8)
    raw = b"".join(struct.pack("<3f", *(rng.uniform(-1, 1) for _ in range(3))) for _ in range(150))
    seeds["raw_random_points"] = case(shape=0, body=raw)
    specials = [float("nan"), float("inf"), -float("inf"), 3e38, -3e38, 1e-45, 0.0, 1.0]
    raw = b"".join(struct.pack("<3f", *(rng.choice(specials) for _ in range(3))) for _ in range(60))
    seeds["raw_special_values"] = case(shape=0, body=raw)
    seeds["three_points"] = case(shape=2, count=3)
    seeds["empty"] = b""
    # Findings kept as regression inputs (libFuzzer's crash files, base64).
    for name, text in REGRESSIONS.items():
        seeds["regression_" + name] = base64.b64decode(text)
    return seeds, []

# ---------------------------------------------------------------------------- LAS
# Record lengths of LAS point formats 0-10 (ASPRS LAS 1.4 R15).
LAS_LENGTHS = [20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67]


def las_file(fmt_id, minor, n, seed, extra=None):
    """A small valid LAS file: header of version 1.minor, an optional Extra Bytes VLR
    (list of (data type, name)), n records with random fields."""
    rng = random.Random(seed)
    header_size = {2: 227, 3: 235, 4: 375}[minor]
    extra = extra or []
    sizes = {1: 1, 2: 1, 3: 2, 4: 2, 5: 4, 6: 4, 7: 8, 8: 8, 9: 4, 10: 8}
    extra_bytes = sum(sizes[t] for t, _ in extra)
    vlr = b""
    if extra:
        payload = b""
        for t, name in extra:
            d = bytearray(192)
            d[2] = t
            d[4:4 + len(name)] = name.encode()
            payload += bytes(d)
        vlr = struct.pack("<H16sHH32s", 0, b"LASF_Spec", 4, len(payload), b"Extra Bytes") + payload
    length = LAS_LENGTHS[fmt_id] + extra_bytes
    offset = header_size + len(vlr)
    h = bytearray(header_size)
    h[0:4] = b"LASF"
    h[24], h[25] = 1, minor
    h[26:30] = b"SOLT"
    struct.pack_into("<HIIBHI", h, 94, header_size, offset, 1 if extra else 0, fmt_id, length,
                     n if fmt_id < 6 else 0)
    struct.pack_into("<3d3d", h, 131, 0.01, 0.01, 0.01, 1000.0, 2000.0, 0.0)
    struct.pack_into("<6d", h, 179, 1010.0, 990.0, 2010.0, 1990.0, 10.0, -10.0)
    if minor >= 4:
        struct.pack_into("<Q", h, 247, n)
    records = b"".join(bytes(rng.randrange(256) for _ in range(length)) for _ in range(n))
    return bytes(h) + vlr + records


# Inputs that once crashed fuzz_read_las: an EVLR of length 0 (memcpy of an empty payload
# from a null pointer).
LAS_REGRESSIONS = {
    "evlr_empty_payload": ("TEFTRgAAAAAAAAAAAAAAAAAAAAAAAAAAAQRTT0xUAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"
                           "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAHcBdwEAAAAAAAAGHgAAAAAAAAAAAAAAAAAAAAAAAAD6AAAAAAB7"
                           "FK5H4XqEP3sUrkfheoQ/exSuR+F6hD8AAAAAAAAAAABAj0AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"
                           "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAB3AXcBAAAAAAAABh4AAAAAAAAAAAAAAAAAAAAAAAAA"
                           "ANjY2NjY2NjYAAAAAAAAAAAAAAAAAAAAAAAJAEhlaWdodAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAD"
                           "AAAAAAAAAExBU0YAAAAAAAAAAAAAAAAAAAAAAAAAAAECU09MVAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"
                           "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAADjANkBAAABAAAAAyMAAgAAAAAAAAAAAAAAAAAAAAAA"
                           "AAAAAAAAexSuR+F6hD97FK5H4XqEP3sUrkfheoQ/AAAAAABAj0AAAAAAAECfQAAAAAAAAAAAAAAAAACQj0AAAAAA"
                           "APCOQAAAAAAAaJ9AAAAAAAAYn0AAAAAAAAAkQAAAAAAAACTAAABMQVNGX1NwZWMAAAAAAAAABADAAEV4dHJhIEJ5"
                           "dGVzAAAAAAAAAAAAAAAAAAAAAAAAAAAABAABBAEAKkZsYWcAAAAAAExBU0YAAAAAAAAAAAAAAAAAAAAAAAAAAAEC"
                           "U09MVAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAC4uLi4uLi4uLi4uLi4uLi4uLi4uLi4u"
                           "Li4uLi4uLi4uQAAAAAAAACTAxfDRZWTLHNvi5xKmZ3n9Ys2GhoZ3hoaGhoaGhoaGhoaGhoaGhoaGhoaGhoaGhoaG"
                           "hoaGhoaGhgAAAAAAAAAAAAAAARwAAwAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAIaGhoYAAAAAAAAAAAAAAMjIyMjI"
                           "yMjIyMjIyMjIAAAAAAAAhoaGhoaGhoaGhoaGhoaGhoaGhoaGhkxBU09mZnNldIaGhoaGhoaGhoaGhoaGhpIAAABA"
                           "n0AAAAAAAAAAAAAAXQAAFJCPQAAAhoaGhpevhg=="),
}


def las_seeds():
    seeds = {}
    for f in range(11):
        for minor in (2, 3, 4):
            if (f >= 6 and minor < 4) or (f in (4, 5) and minor < 3):
                continue
            seeds["format%d_1%d.las" % (f, minor)] = las_file(f, minor, 3, 100 * f + minor)
    seeds["extra_bytes.las"] = las_file(6, 4, 4, 7, [(3, "Amplitude"), (9, "Height"), (7, "Id")])
    seeds["legacy_extra.las"] = las_file(3, 2, 2, 8, [(1, "Flag")])
    seeds["empty_points.las"] = las_file(1, 2, 0, 9)
    good = las_file(6, 4, 2, 10)
    seeds["truncated.las"] = good[:-7]
    seeds["laz_bit.las"] = good[:104] + bytes([6 | 0x80]) + good[105:]
    for name, data in LAS_REGRESSIONS.items():
        seeds["regression_%s.las" % name] = base64.b64decode(data)
    words = ["LASF", "LASF_Spec", "LASF_Projection", "laszip encoded", "\x01\x04", "\x01\x02"]
    return seeds, words


# Inputs that once crashed fuzz_filters or fuzz_core: a far query cell cast to int
# (PointGrid::CellOf), the farthest-point candidate grid of a box with sides ~1e300, the
# metrics histogram of an infinite nearest-neighbour distance, a geometric normal of a
# triangle with 1e31 coordinates (NaN once converted to float before its scaling).
REGRESSIONS = {
    "geometric_normal_overflow": "AAAMARAAQ28AAAAAAAAAAADAf+axYf/msWH/5rFh/wAAgD8BAAAAAACAPwAKAAjzARMADQAAAvMBEwANAAAoClA"
                                 "IAvMBEwAAAAAIAvMBEwANAAAC8wETAA0AAAgC8wETAA0AAA==",
    "grid_cell_cast": "AisBAAEAAAAADAAQAAV9YAEAAcoAUAAAAAAAJAAoClAIAvMBEwANAbkAB/aRAAZ05AAA0YQAA3EFAASaqwACngsAA4EKAA"
                      "IO7QAHl3IABLmEAAYssgAH2AgBApYoAQCQKgAAv3gAB0+eAASi6wAHIVQABwbjAAcH8wAB6CgABwtJAAPPvQAAFswA"
                      "BfQFAQF0owABLxUBAXwEAAYXOgAAyU4ABHpbAAB6DQEDOzUAAonGAAYTzwAH7usABBMeAABl2gAExDQAAzo=",
    "farthest_grid_overflow": "BccAAAEAAAD///////////////////////////////////////////////////8ADAARAAV9YAEAAc"
                              "oAUAAAAAAAJAAoClAIAvMBEwANAQ==",
    "histogram_infinite_distance": "AY8BAAEAAAAADAD7AAX/YP8AAQABAAAAAAwA+wAF/2D/AAEAAFADAAB6enp6egAAUAMAAHp6"
                                   "enp6enp6hHp6enp6enp6enp6enp6enp6enp6enp6enp6enp6enp4enp6enp6enp6enp6evp6"
                                   "enp6egAAAAEoCv//AvMBEwANYA==",
}


GENERATORS = {
    "fuzz_read_ply": ply_seeds, "fuzz_read_pcd": pcd_seeds, "fuzz_read_xyz": xyz_seeds,
    "fuzz_read_pts": pts_seeds, "fuzz_read_obj": obj_seeds, "fuzz_read_stl": stl_seeds,
    "fuzz_filters": pipeline_seeds, "fuzz_core": pipeline_seeds, "fuzz_read_las": las_seeds,
}


def write_dict(path, words):
    with open(path, "w", encoding="ascii") as out:
        for w in words:
            escaped = "".join(c if 32 <= ord(c) < 127 and c not in '"\\' else "\\x%02x" % ord(c)
                              for c in w)
            out.write('"%s"\n' % escaped)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", required=True)
    parser.add_argument("--work")
    parser.add_argument("--findings")
    parser.add_argument("--keep-work", action="store_true")
    args = parser.parse_args()
    for target in TARGETS:
        seeds, words = GENERATORS[target]()
        folder = os.path.join(args.seeds, target)
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        for name, data in sorted(seeds.items()):
            with open(os.path.join(folder, name), "wb") as out:
                out.write(data)
        if words:
            write_dict(os.path.join(args.seeds, target + ".dict"), words)
        if args.work:
            work = os.path.join(args.work, target)
            if not args.keep_work:
                shutil.rmtree(work, ignore_errors=True)
            os.makedirs(work, exist_ok=True)
    if args.findings:
        os.makedirs(args.findings, exist_ok=True)
    print("seed corpus of %d targets in %s" % (len(TARGETS), args.seeds))


if __name__ == "__main__":
    main()
