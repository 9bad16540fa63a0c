#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""CLI tests of solt-resample: every reader, every writer, the main options, every error path.

    cli_test.py --list                      # the case names (ctest registers one test each)
    cli_test.py TOOL WORK_DIR CASE          # run one case in WORK_DIR/CASE (fresh)

Input files are generated here (numpy only, no VTK Python): a sphere cloud, an icosphere
mesh, written as PLY, VTP, OBJ, STL (ASCII and binary), XYZ, PTS and PCD (ASCII and
binary). One case, attribute_policy_on_vtp_arrays, writes and reads .vtp point arrays
through VTK's Python modules (vtkmodules: python3-vtk9, or ParaView's), imported
there. Success cases check exit code 0, an empty stderr and the requested point count
read back from the output. Error cases check the exit code, exactly one line on stderr
and that the output directory holds no output (nor any temporary file) afterwards.
"""
import json
import os
import struct
import subprocess
import sys

import numpy as np

from las_bytes import las_bytes, read_las

N = 800       # points of the generated clouds
TARGET = 300  # the count most cases ask for


# --------------------------------------------------------------------------- shapes
def sphere_cloud(n=N, radius=1.0):
    """Fibonacci sphere: deterministic, near uniform; normals are the positions."""
    i = np.arange(n) + 0.5
    phi = np.arccos(1.0 - 2.0 * i / n)
    theta = np.pi * (1.0 + 5.0 ** 0.5) * i
    p = np.stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)], axis=1)
    return radius * p, p.copy()


def icosphere(levels=3):
    t = (1.0 + 5.0 ** 0.5) / 2.0
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
         (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    verts = [np.array(x, float) / np.linalg.norm(x) for x in v]
    for _ in range(levels):
        mid = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                m = verts[a] + verts[b]
                verts.append(m / np.linalg.norm(m))
                mid[key] = len(verts) - 1
            return mid[key]
        nf = []
        for a, b, c in f:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return np.array(verts), np.array(f)


# --------------------------------------------------------------------------- writers
def write_ply(path, p, n=None, faces=None, binary=True):
    props = ["x", "y", "z"] + (["nx", "ny", "nz"] if n is not None else [])
    head = ["ply", "format %s 1.0" % ("binary_little_endian" if binary else "ascii"),
            "element vertex %d" % len(p)] + ["property float %s" % q for q in props]
    if faces is not None:
        head += ["element face %d" % len(faces), "property list uchar int vertex_indices"]
    head.append("end_header")
    data = p if n is None else np.hstack([p, n])
    with open(path, "wb") as out:
        out.write(("\n".join(head) + "\n").encode())
        if binary:
            out.write(data.astype("<f4").tobytes())
            for tri in faces if faces is not None else []:
                out.write(struct.pack("<Biii", 3, *tri))
        else:
            for row in data:
                out.write((" ".join("%.7g" % x for x in row) + "\n").encode())
            for tri in faces if faces is not None else []:
                out.write(("3 %d %d %d\n" % tuple(tri)).encode())


def write_vtp(path, p):
    coords = " ".join("%.7g" % x for x in p.ravel())
    with open(path, "w") as out:
        out.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" '
                  'byte_order="LittleEndian">\n<PolyData>\n'
                  '<Piece NumberOfPoints="%d" NumberOfVerts="0" NumberOfLines="0" '
                  'NumberOfStrips="0" NumberOfPolys="0">\n<Points>\n'
                  '<DataArray type="Float32" NumberOfComponents="3" format="ascii">%s'
                  '</DataArray>\n</Points>\n</Piece>\n</PolyData>\n</VTKFile>\n' % (len(p), coords))


def write_vtp_arrays(path, p, arrays):
    """A VTP cloud with point arrays: `arrays` maps a name to (VTK type name, values)."""
    def data_array(name, kind, values):
        values = np.asarray(values)
        comps = 1 if values.ndim == 1 else values.shape[1]
        text = " ".join(("%d" % x) if kind.startswith(("UInt", "Int")) else ("%.9g" % x)
                        for x in values.ravel())
        return ('<DataArray type="%s" Name="%s" NumberOfComponents="%d" format="ascii">%s'
                '</DataArray>\n' % (kind, name, comps, text))
    point_data = "".join(data_array(k, kind, v) for k, (kind, v) in arrays.items())
    with open(path, "w") as out:
        out.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" '
                  'byte_order="LittleEndian">\n<PolyData>\n<Piece NumberOfPoints="%d">\n'
                  '<PointData>\n%s</PointData>\n<Points>\n%s</Points>\n</Piece>\n'
                  '</PolyData>\n</VTKFile>\n' % (len(p), point_data,
                                                   data_array("Points", "Float32", p)))


def read_png_rgb(path):
    """A PNG as an (h, w, 3) uint8 array, top row first: VTK's vtkPNGReader when the vtk
    module is there, else a zlib decoder of 8-bit RGB(A) non-interlaced PNGs."""
    try:
        from vtkmodules.vtkIOImage import vtkPNGReader
        from vtkmodules.util.numpy_support import vtk_to_numpy
    except ImportError:
        return decode_png_rgb(path)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(h, w, -1)[::-1, :, :3].astype(np.uint8)  # VTK's rows go up


def decode_png_rgb(path):
    import zlib
    data = open(path, "rb").read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % path)
    pos, idat, head = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        head = body if kind == b"IHDR" else head
        idat += body if kind == b"IDAT" else b""
        pos += 12 + length
    width, height, depth, color = struct.unpack(">IIBB", head[:10])
    check(depth == 8 and color in (2, 6), "expected an 8-bit RGB(A) PNG")
    bpp, stride = (3 if color == 2 else 4), width * (3 if color == 2 else 4)
    raw, rows, up = zlib.decompress(idat), [], [0] * stride
    for y in range(height):
        f, line = raw[y * (stride + 1)], raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)]
        out = [0] * stride
        for x in range(stride):
            a = out[x - bpp] if x >= bpp else 0
            b, c = up[x], (up[x - bpp] if x >= bpp else 0)
            if f == 0:
                pred = 0
            elif f == 1:
                pred = a
            elif f == 2:
                pred = b
            elif f == 3:
                pred = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            out[x] = (line[x] + pred) & 255
        rows.append(out)
        up = out
    return np.array(rows, np.uint8).reshape(height, width, bpp)[:, :, :3]


def object_pixels(rgb):
    """The pixels that are not the white background, and their bounding box's fractions."""
    mask = np.any(rgb < 250, axis=2)
    ys, xs = np.nonzero(mask)
    check(len(xs) > 0, "the picture is empty")
    return rgb[mask].astype(float) / 255.0, ((xs.max() - xs.min() + 1) / rgb.shape[1],
                                             (ys.max() - ys.min() + 1) / rgb.shape[0])


def hue_saturation(pixels):
    hi, lo = pixels.max(axis=1), pixels.min(axis=1)
    chroma = hi - lo
    safe = np.where(chroma > 0, chroma, 1.0)
    r, g, b = pixels[:, 0], pixels[:, 1], pixels[:, 2]
    hue = np.where(hi == r, ((g - b) / safe) % 6, np.where(hi == g, (b - r) / safe + 2,
                                                           (r - g) / safe + 4)) * 60.0
    return hue, np.where(hi > 0, chroma / np.where(hi > 0, hi, 1.0), 0.0)


def write_obj(path, p, faces=None):
    with open(path, "w") as out:
        out.write("# icosphere\n")
        for v in p:
            out.write("v %.7g %.7g %.7g\n" % tuple(v))
        for tri in faces if faces is not None else []:
            out.write("f %d %d %d\n" % tuple(t + 1 for t in tri))


def write_stl(path, p, faces, binary):
    tris = p[faces]
    normals = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    if binary:
        with open(path, "wb") as out:
            out.write(b"binary STL from cli_test.py".ljust(80, b" "))
            out.write(struct.pack("<I", len(faces)))
            for nrm, tri in zip(normals, tris):
                out.write(struct.pack("<12fH", *nrm, *tri.ravel(), 0))
    else:
        with open(path, "w") as out:
            out.write("solid icosphere\n")
            for nrm, tri in zip(normals, tris):
                out.write(" facet normal %.7g %.7g %.7g\n  outer loop\n" % tuple(nrm))
                for v in tri:
                    out.write("   vertex %.7g %.7g %.7g\n" % tuple(v))
                out.write("  endloop\n endfacet\n")
            out.write("endsolid icosphere\n")


def write_text(path, text):
    with open(path, "w") as out:
        out.write(text)


def pcd_header(fields, sizes, types, counts, n, data, width=None, height=1):
    width = n if width is None else width
    return ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
            "FIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\nWIDTH %d\nHEIGHT %d\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n" % (
                " ".join(fields), " ".join(map(str, sizes)), " ".join(types),
                " ".join(map(str, counts)), width, height, n, data))


def packed_rgb(r, g, b):
    return struct.unpack("<f", struct.pack("<I", (r << 16) | (g << 8) | b))[0]


# --------------------------------------------------------------------------- checks
class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


class Runner:
    def __init__(self, tool, work):
        self.tool, self.work = tool, work

    def path(self, name):
        return os.path.join(self.work, name)

    def run(self, *args):
        proc = subprocess.run([self.tool] + [str(a) for a in args], cwd=self.work,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              timeout=120)
        print("$ solt-resample " + " ".join(str(a) for a in args))
        print("exit %d\nstdout:\n%sstderr:\n%s" % (proc.returncode, proc.stdout, proc.stderr))
        return proc

    def ok(self, *args):
        proc = self.run(*args)
        check(proc.returncode == 0, "expected exit 0, got %d" % proc.returncode)
        check("error" not in proc.stderr, "unexpected error output")
        return proc

    def fails(self, code, *args, inputs=()):
        """Runs a failing command: exit `code`, one stderr line, nothing new in the folder."""
        before = set(os.listdir(self.work))
        proc = self.run(*args)
        check(proc.returncode == code, "expected exit %d, got %d" % (code, proc.returncode))
        lines = proc.stderr.splitlines()
        check(len(lines) == 1, "expected exactly one line on stderr, got %d" % len(lines))
        check(lines[0].startswith("solt-resample: error: "), "the line must say it is an error")
        after = set(os.listdir(self.work))
        check(after <= before, "files were created on failure: %s" % sorted(after - before))
        return lines[0]

    def xyz_rows(self, name, columns=6):
        rows = [l.split() for l in open(self.path(name)) if l.strip()]
        check(all(len(r) == columns for r in rows), "XYZ output rows must have %d columns" % columns)
        return np.array(rows, float)

    def expect_count(self, name, count):
        rows = self.xyz_rows(name)
        check(len(rows) == count, "expected %d output points, got %d" % (count, len(rows)))
        check(np.all(np.isfinite(rows)), "non-finite output values")
        n = np.linalg.norm(rows[:, 3:6], axis=1)
        check(np.all(np.abs(n - 1.0) < 1e-3), "output normals must be unit vectors")
        return rows

    def vtp_arrays(self, name):
        text = open(self.path(name), "rb").read()
        head = text[:text.find(b"<AppendedData")] if b"<AppendedData" in text else text
        return head.decode(errors="replace")


# --------------------------------------------------------------------------- cases
CASES = {}


def case(fn):
    CASES[fn.__name__] = fn
    return fn


def on_sphere(rows, tolerance=0.05):
    r = np.linalg.norm(rows[:, :3], axis=1)
    check(np.all(np.abs(r - 1.0) < tolerance), "output points must lie near the unit sphere "
          "(max deviation %.3g)" % np.max(np.abs(r - 1.0)))


# Readers ---------------------------------------------------------------------
@case
def read_ply_binary(t):
    p, n = sphere_cloud()
    write_ply(t.path("in.ply"), p, n)
    t.ok("in.ply", "out.xyz", "--target", TARGET)
    on_sphere(t.expect_count("out.xyz", TARGET))


@case
def read_ply_ascii_uppercase_extension(t):
    p, _ = sphere_cloud()
    write_ply(t.path("in.PLY"), p, binary=False)
    t.ok("in.PLY", "out.xyz", "--target", TARGET)
    t.expect_count("out.xyz", TARGET)


@case
def read_vtp(t):
    p, _ = sphere_cloud()
    write_vtp(t.path("in.vtp"), p)
    t.ok("in.vtp", "out.xyz", "--target", TARGET)
    on_sphere(t.expect_count("out.xyz", TARGET))


@case
def read_obj_mesh(t):
    v, f = icosphere(3)
    write_obj(t.path("in.obj"), v, f)
    t.ok("in.obj", "out.xyz", "--target", TARGET)
    on_sphere(t.expect_count("out.xyz", TARGET))


@case
def read_stl_ascii(t):
    v, f = icosphere(3)
    write_stl(t.path("in.stl"), v, f, binary=False)
    t.ok("in.stl", "out.xyz", "--target", TARGET, "--surface", "mesh.vtp")
    on_sphere(t.expect_count("out.xyz", TARGET))
    # The resampled surface is the STL's triangles, its corners merged into the vertices.
    check('NumberOfPoints="%d"' % len(v) in t.vtp_arrays("mesh.vtp"),
          "STL corners must be merged into %d vertices" % len(v))
    check('NumberOfPolys="%d"' % len(f) in t.vtp_arrays("mesh.vtp"),
          "the surface written is the STL's %d triangles" % len(f))


@case
def read_stl_binary(t):
    v, f = icosphere(3)
    write_stl(t.path("in.stl"), v, f, binary=True)
    t.ok("in.stl", "out.xyz", "--target", TARGET)
    on_sphere(t.expect_count("out.xyz", TARGET))


@case
def read_xyz_plain(t):
    p, _ = sphere_cloud()
    write_text(t.path("in.xyz"), "".join("%.9g %.9g %.9g\n" % tuple(x) for x in p))
    t.ok("in.xyz", "out.xyz", "--target", TARGET)
    on_sphere(t.expect_count("out.xyz", TARGET))


@case
def read_xyz_normals_commas_comments_nan(t):
    p, n = sphere_cloud()
    rows = ["# exported cloud: x, y, z, nx, ny, nz\n"]
    rows += ["%.9g,%.9g,%.9g,\t%.6g,%.6g,%.6g  # point %d\r\n" % (tuple(a) + tuple(b) + (i,))
             for i, (a, b) in enumerate(zip(p, n))]
    rows.insert(10, "nan, 0, 0, 0, 0, 1\n")
    rows.insert(20, "0, inf, 0, 0, 0, 1\n")
    write_text(t.path("in.xyz"), "".join(rows))
    proc = t.ok("in.xyz", "out.xyz", "--target", TARGET, "--metrics", "m.json",
                "--coverage-samples", 1000, "--volume", "off")
    check("2 points with NaN/Inf coordinates were dropped" in proc.stderr,
          "the dropped rows must be reported in a warning")
    on_sphere(t.expect_count("out.xyz", TARGET))
    m = json.load(open(t.path("m.json")))
    check(m["input"]["points"] == N and m["input"]["skipped_non_finite"] == 2,
          "expected %d points read and 2 skipped" % N)
    check("Normals" in m["input"]["point_arrays"], "6-column XYZ must give Normals")


@case
def read_pts_count_intensity_rgb(t):
    p, _ = sphere_cloud()
    half = N // 2
    rows = ["%d\n" % half]
    for i, x in enumerate(p):
        if i == half:
            rows.append("%d\n" % (N - half))  # a second scan block
        rows.append("%.6f %.6f %.6f %d %d %d %d\n" % (x[0], x[1], x[2], i % 2048 - 1024,
                                                       i % 256, 255 - i % 256, 128))
    write_text(t.path("in.pts"), "".join(rows))
    t.ok("in.pts", "out.vtp", "--target", TARGET)
    head = t.vtp_arrays("out.vtp")
    check('NumberOfPoints="%d"' % TARGET in head, "expected %d points in the VTP" % TARGET)
    for array in ("Intensity", "Colors"):
        check('Name="%s"' % array in head, "the PTS %s must reach the output" % array)


@case
def read_pts_no_count(t):
    p, _ = sphere_cloud()
    write_text(t.path("in.pts"), "".join("%.6f %.6f %.6f\n" % tuple(x) for x in p))
    t.ok("in.pts", "out.xyz", "--target", TARGET)
    t.expect_count("out.xyz", TARGET)


@case
def read_pcd_ascii(t):
    p, n = sphere_cloud()
    rows = [pcd_header(["x", "y", "z", "normal_x", "normal_y", "normal_z", "intensity", "rgb"],
                       [4] * 8, ["F"] * 8, [1] * 8, N, "ascii")]
    for i, (a, b) in enumerate(zip(p, n)):
        rows.append("%.7g %.7g %.7g %.6g %.6g %.6g %d %.9g\n" % (
            tuple(a) + tuple(b) + (i, packed_rgb(i % 256, 20, 200))))
    write_text(t.path("in.pcd"), "".join(rows))
    t.ok("in.pcd", "out.vtp", "--target", TARGET)
    head = t.vtp_arrays("out.vtp")
    check('NumberOfPoints="%d"' % TARGET in head, "expected %d points" % TARGET)
    for array in ("Intensity", "Colors", "Normals"):
        check('Name="%s"' % array in head, "the PCD %s must reach the output" % array)


@case
def read_pcd_binary_organised_with_nan(t):
    p, _ = sphere_cloud()
    # An organised 40 x 21 cloud: the last 40 points are missing returns (NaN), and a
    # padding field `_` sits between xyz and rgb, as PCL writes PointXYZRGB.
    width, height = 40, 21
    total = width * height
    rows = []
    for i in range(total):
        x = p[i] if i < N else (float("nan"),) * 3
        rows.append(struct.pack("<3f4xf", *x, packed_rgb(200, i % 256, 10)))
    header = pcd_header(["x", "y", "z", "_", "rgb"], [4, 4, 4, 1, 4], ["F", "F", "F", "U", "F"],
                        [1, 1, 1, 4, 1], total, "binary", width=width, height=height)
    with open(t.path("in.pcd"), "wb") as out:
        out.write(header.encode() + b"".join(rows))
    proc = t.ok("in.pcd", "out.xyz", "--target", TARGET)
    check("%d points with NaN/Inf coordinates were dropped" % (total - N) in proc.stderr,
          "the NaN points must be reported")
    on_sphere(t.expect_count("out.xyz", TARGET))


# Writers and options -----------------------------------------------------------
def sphere_ply(t, name="in.ply"):
    p, n = sphere_cloud()
    write_ply(t.path(name), p, n)
    return name


@case
def write_ply_and_surface(t):
    t.ok(sphere_ply(t), "out.ply", "--target", TARGET, "--surface", "solt.ply")
    head = open(t.path("out.ply"), "rb").read(400).decode(errors="replace")
    check("format binary_little_endian" in head, "PLY output must be binary little endian")
    check("element vertex %d" % TARGET in head, "expected %d vertices" % TARGET)
    check("property float nx" in head, "PLY output must carry the normals")
    surface = open(t.path("solt.ply"), "rb").read(400).decode(errors="replace")
    check("element vertex %d" % N in surface, "the SOLT has the input's points")
    check("element face" in surface, "the SOLT surface must have triangles")


@case
def write_ply_colors(t):
    p, _ = sphere_cloud()
    write_text(t.path("in.pts"), "".join("%.6f %.6f %.6f 10 200 30\n" % tuple(x) for x in p))
    t.ok("in.pts", "out.ply", "--target", TARGET)
    head = open(t.path("out.ply"), "rb").read(600).decode(errors="replace")
    for prop in ("property uchar red", "property uchar green", "property uchar blue"):
        check(prop in head, "the PTS colours must reach the PLY output (%s)" % prop)
    # A PTS cloud is double precision: binary vertex rows of 3 doubles (x y z), 3 floats
    # (normals) and 3 uchars; every point keeps the single input colour.
    check("property double x" in head, "double-precision points are written as double")
    body = open(t.path("out.ply"), "rb").read()
    body = body[body.index(b"end_header\n") + len(b"end_header\n"):]
    rows = np.frombuffer(body[: TARGET * 39],
                         dtype=np.dtype([("p", "<f8", 3), ("n", "<f4", 3), ("c", "u1", 3)]))
    check(np.all(rows["c"] == [10, 200, 30]),
          "every output colour must be the input's (10, 200, 30)")


@case
def write_vtp_and_surface(t):
    t.ok(sphere_ply(t), "out.vtp", "--target", TARGET, "--surface", "solt.vtp")
    head = t.vtp_arrays("out.vtp")
    check('NumberOfPoints="%d"' % TARGET in head, "expected %d points" % TARGET)
    for array in ("Normals", "SourceTriangle"):
        check('Name="%s"' % array in head, "the VTP output must have %s" % array)
    surface = t.vtp_arrays("solt.vtp")
    check('NumberOfPoints="%d"' % N in surface, "the SOLT has the input's points")
    check('Name="Multiplicity"' in surface, "the SOLT keeps its Multiplicity array")


def closed_oriented(faces, points):
    """Checks a triangle list is a closed, consistently and outward oriented manifold mesh
    on all `points` vertices, of genus 0."""
    directed = {}
    for a, b, c in faces:
        for e in ((a, b), (b, c), (c, a)):
            check(e not in directed, "directed edge %s used twice" % (e,))
            directed[e] = True
    check(all((b, a) in directed for a, b in directed), "every edge must have its twin (closed)")
    check(len({v for f in faces for v in f}) == points, "every point must be a vertex")
    edges = len(directed) // 2
    check(points - edges + len(faces) == 2, "Euler characteristic 2 (a sphere)")


def signed_volume(xyz, faces):
    a, b, c = xyz[faces[:, 0]], xyz[faces[:, 1]], xyz[faces[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


@case
def write_mesh_obj_stl_ply(t):
    proc = t.ok(sphere_ply(t), "out.xyz", "--target", TARGET, "--relax", 5, "--mesh", "mesh.obj")
    check("mesh: " in proc.stdout and "genus 0" in proc.stdout, "the summary reports the mesh")
    rows = [l.split() for l in open(t.path("mesh.obj")) if l.strip()]
    xyz = np.array([r[1:] for r in rows if r[0] == "v"], float)
    faces = np.array([r[1:] for r in rows if r[0] == "f"], int) - 1
    check(len(xyz) == TARGET, "the OBJ mesh has the resampled points")
    closed_oriented([tuple(f) for f in faces], TARGET)
    check(signed_volume(xyz, faces) > 0.0, "the mesh is oriented outward")
    t.ok(sphere_ply(t), "out.xyz", "--target", TARGET, "--relax", 5, "--mesh", "mesh.stl")
    data = open(t.path("mesh.stl"), "rb").read()
    count = struct.unpack("<I", data[80:84])[0]
    check(count == len(faces), "the STL has the OBJ's %d triangles" % len(faces))
    check(len(data) == 84 + 50 * count, "binary STL size")
    t.ok(sphere_ply(t), "out.xyz", "--target", TARGET, "--relax", 5, "--mesh", "mesh.ply")
    head = open(t.path("mesh.ply"), "rb").read(400).decode(errors="replace")
    check("element vertex %d" % TARGET in head and "element face %d" % count in head,
          "the PLY mesh has the points and the triangles")
    t.fails(2, "in.ply", "out.xyz", "--mesh", "mesh.xyz")     # not a mesh format
    t.fails(2, "in.ply", "out.ply", "--mesh", "out.ply")      # the same file as the output


def mesh_topology(faces, points):
    """Counters of a triangle list on `points` vertices, computed here independently of
    the tool: non-manifold edges (more than two triangles, or a direction used twice),
    non-manifold vertices (an umbrella that is not one fan), boundary edges, components,
    unused points and the Euler characteristic V - E + F of the used vertices."""
    directed, undirected = {}, {}
    for t, (a, b, c) in enumerate(faces):
        for e in ((a, b), (b, c), (c, a)):
            directed[e] = directed.get(e, 0) + 1
            undirected.setdefault((min(e), max(e)), []).append(t)
    bad_edges = {e for e, ts in undirected.items() if len(ts) > 2 or
                 directed.get(e, 0) > 1 or directed.get((e[1], e[0]), 0) > 1}
    around = {}
    for t, f in enumerate(faces):
        for v in f:
            around.setdefault(v, []).append(t)
    bad_vertices = 0
    for v, ts in around.items():
        # The fans of v: its triangles joined through the edges at v they share.
        parent = {t: t for t in ts}

        def find(x):
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x
        for t in ts:
            for w in faces[t]:
                if w != v:
                    for u in undirected[(min(v, w), max(v, w))]:
                        parent[find(u)] = find(t)
        bad_vertices += len({find(t) for t in ts}) > 1 or any(
            (min(v, w), max(v, w)) in bad_edges for t in ts for w in faces[t] if w != v)
    parent = list(range(points))

    def root(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x
    for a, b, c in faces:
        parent[root(a)] = root(b)
        parent[root(b)] = root(c)
    used = {v for f in faces for v in f}
    return {"non_manifold_edges": len(bad_edges), "non_manifold_vertices": bad_vertices,
            "boundary_edges": sum(1 for ts in undirected.values() if len(ts) == 1),
            "components": len({root(v) for v in used}), "unused": points - len(used),
            "euler": len(used) - len(undirected) + len(faces)}


def defective_sphere(levels=3, cap=0.97):
    """An icosphere made defective the ways real meshes are: a hole (a cap of vertices and
    their faces removed), every 7th face flipped, every 11th duplicated, a non-manifold fin
    (a third triangle on an edge, its apex off the sphere) and a self-intersecting face
    (three far-apart vertices joined through the inside)."""
    v, f = icosphere(levels)
    keep = v[:, 2] < cap                                    # the cap above z = cap goes
    new_id = np.cumsum(keep) - 1
    f = [tuple(new_id[list(t)]) for t in f if keep[list(t)].all()]
    v = v[keep]
    f = [(a, c, b) if i % 7 == 0 else (a, b, c) for i, (a, b, c) in enumerate(f)]
    f += [f[i] for i in range(0, len(f), 11)]
    a, b = f[100][0], f[100][1]
    v = np.vstack([v, 1.25 * (v[a] + v[b]) / 2.0])          # the fin's apex
    f.append((a, b, len(v) - 1))
    far = [int(np.argmax(v[:-1, k])) for k in range(3)]
    f.append(tuple(far))                                    # through the inside
    return v, np.array(f)


@case
def repair_a_defective_mesh(t):
    v, f = defective_sphere()
    write_ply(t.path("bad.ply"), v, None, f)
    before = mesh_topology([tuple(x) for x in f], len(v))
    print("input: %s" % before)
    check(before["non_manifold_edges"] > 0 and before["boundary_edges"] > 0,
          "the test mesh is defective (non-manifold edges and a hole)")
    proc = t.ok("bad.ply", "out.xyz", "--repair", "--target", 1500, "--mesh", "fixed.obj",
                "--metrics", "m.json", "--coverage-samples", 5000, "--volume", "off")
    check("repair: input" in proc.stdout and "repair: mesh" in proc.stdout,
          "the summary reports the input's defects and the mesh's counters")
    rows = [l.split() for l in open(t.path("fixed.obj")) if l.strip()]
    xyz = np.array([r[1:] for r in rows if r[0] == "v"], float)
    faces = [tuple(int(x) - 1 for x in r[1:]) for r in rows if r[0] == "f"]
    after = mesh_topology(faces, len(xyz))
    print("repaired: %s" % after)
    dropped = json.load(open(t.path("m.json")))["repair"]["dropped_points"]
    check(len(xyz) + dropped == 1500 and dropped <= 3,
          "the mesh is on the 1500 resampled points but the %d off the surface" % dropped)
    check(after["non_manifold_edges"] == 0 and after["non_manifold_vertices"] == 0,
          "no non-manifold edge or vertex")
    check(after["boundary_edges"] == 0, "closed: the hole is filled")
    check(after["components"] == 1 and after["euler"] == 2, "one component of genus 0")
    check(after["unused"] == 0, "every resampled point is a vertex")
    check(signed_volume(xyz, np.array(faces)) > 0.0, "oriented outward")
    # The face through the inside leaves nothing (faces are ignored); the fin's apex is a
    # vertex like any other, which the SOLT joins to the sphere: a small tent there.
    off = np.abs(np.linalg.norm(xyz, axis=1) - 1.0) > 0.05
    near_fin = np.linalg.norm(xyz - v[-1], axis=1) < 0.3
    check(np.all(near_fin[off]) and off.sum() <= 10,
          "only a few points near the fin's apex are off the sphere (%d)" % off.sum())
    m = json.load(open(t.path("m.json")))
    rep = m["repair"]
    check(m["parameters"]["repair"] is True and m["surface_from"] == "solt",
          "--repair resamples the SOLT of the vertices")
    check(rep["input"]["NonManifoldEdges"] + rep["input"]["InconsistentEdges"] ==
          before["non_manifold_edges"], "the tool's count of the input's bad edges (more than "
          "two triangles, or one direction twice) is this test's (%s + %s vs %d)"
          % (rep["input"]["NonManifoldEdges"], rep["input"]["InconsistentEdges"],
             before["non_manifold_edges"]))
    check(rep["input"]["InconsistentEdges"] > 0, "the flipped faces are counted")
    seen, duplicates = set(), 0
    for tri in f:
        duplicates += tuple(sorted(tri)) in seen
        seen.add(tuple(sorted(tri)))
    check(duplicates > 0 and rep["input"]["DuplicateTriangles"] == duplicates,
          "the %d duplicated faces are counted" % duplicates)
    check(rep["input"]["BoundaryLoops"] >= 1, "the hole is counted")
    for key in ("NonManifoldEdges", "InconsistentEdges", "NonManifoldVertices", "BoundaryLoops",
                "UnusedPoints", "DuplicateTriangles", "DegenerateTriangles"):
        check(rep["mesh"][key] == 0, "the repaired mesh has no %s" % key)
    check(rep["mesh"]["Genus"] == 0 and rep["mesh"]["Components"] == 1, "genus 0, 1 component")
    quality = m["metrics"]
    check(quality["ResultTriangles"] == len(faces), "the metrics measured the mesh's triangles")
    check(quality["MinimumAngleAbove30Percent"] <= quality["MinimumAngleAbove20Percent"],
          "a share above 30 degrees is part of the share above 20")
    check(quality["MinimumAngle"] > 0 and quality["MinimumAngleAbove20Percent"] > 95,
          "the repaired mesh's triangles are well shaped (%.1f%% above 20 degrees)"
          % quality["MinimumAngleAbove20Percent"])
    hist = m["triangle_area_histogram"]
    check(len(hist) == 30 and sum(b["Count"] for b in hist) == len(faces),
          "30 relative-area bins holding every triangle")
    check(sum(b["Count"] for b in hist if 0.5 <= b["BinLower"] < 1.5) > 0.9 * len(faces),
          "blue-noise triangles: 90% within half the mean area of it")


@case
def repair_errors(t):
    v, f = defective_sphere()
    write_ply(t.path("bad.ply"), v, None, f)
    check("--mesh" in t.fails(2, "bad.ply", "out.xyz", "--repair"), "--repair needs --mesh")
    check("--surface-from input" in t.fails(2, "bad.ply", "out.xyz", "--repair", "--mesh",
                                            "m.ply", "--surface-from", "input"),
          "--repair excludes --surface-from input")
    t.fails(2, "bad.ply", "out.xyz", "--repair", "--repair", "--mesh", "m.ply")
    sphere_ply(t, "cloud.ply")                        # a point cloud: nothing to repair
    check("nothing to repair" in t.fails(1, "cloud.ply", "out.xyz", "--repair", "--mesh",
                                         "m.ply"), "a cloud has no faces to repair")
    flat = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0.0]])
    write_ply(t.path("flat.ply"), flat, None, np.array([[0, 1, 2], [1, 2, 3]]))
    t.fails(1, "flat.ply", "out.xyz", "--repair", "--mesh", "m.ply")  # only zero-area faces
    # Without --mesh no repair is reported; with it but without --repair, none either.
    proc = t.ok("bad.ply", "out.xyz", "--target", 300, "--mesh", "m.ply", "--metrics", "m.json",
                "--coverage-samples", 2000, "--volume", "off")
    check("repair:" not in proc.stdout and json.load(open(t.path("m.json")))["repair"] is None,
          "no repair report without --repair")
    for bad in ("-1", "1001", "x"):
        t.fails(2, "bad.ply", "out.xyz", "--mesh", "m.ply", "--max-hole-edges", bad)
    check("--mesh" in t.fails(2, "bad.ply", "out.xyz", "--max-hole-edges", 20),
          "--max-hole-edges needs --mesh")


@case
def repair_a_large_hole_with_max_hole_edges(t):
    """A hole wider than 12 mesh edges stays open by default (it could be a true boundary)
    and is filled with --max-hole-edges."""
    v, f = defective_sphere(cap=0.85)
    write_ply(t.path("bad.ply"), v, None, f)
    loops = []
    for extra in ([], ["--max-hole-edges", 100]):
        t.ok("bad.ply", "out.xyz", "--repair", "--target", 1500, "--mesh", "fixed.ply",
             "--metrics", "m.json", "--coverage-samples", 2000, "--volume", "off", *extra)
        mesh = json.load(open(t.path("m.json")))["repair"]["mesh"]
        check(mesh["NonManifoldEdges"] == 0 and mesh["NonManifoldVertices"] == 0 and
              mesh["InconsistentEdges"] == 0, "manifold and oriented either way")
        loops.append(mesh["BoundaryLoops"])
    check(loops == [1, 0], "the hole stays open by default and is filled with "
          "--max-hole-edges 100 (boundary loops %s)" % loops)


def write_las_like_vtp(path, mesh=False):
    """The sphere cloud (or the icosphere mesh) with the point arrays of a LAS file (names
    and types of a LAS reader), values varying from point to point, and LAS field data."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    p, faces = icosphere(3) if mesh else (sphere_cloud()[0], None)
    N = len(p)
    rng = np.random.default_rng(7)
    returns = rng.integers(1, 6, N)
    arrays = {
        "Classification": rng.choice([2, 3, 5, 6, 9], N).astype(np.uint8),
        "NumberOfReturns": returns.astype(np.uint8),
        "ReturnNumber": (1 + rng.integers(0, 5, N) % returns).astype(np.uint8),
        "PointSourceId": rng.integers(100, 107, N).astype(np.uint16),
        "Intensity": (30000 + 20000 * p[:, 0] + rng.integers(0, 997, N)).astype(np.uint16),
        "Colors": rng.integers(0, 65536, (N, 3)).astype(np.uint16),
        "GpsTime": 4.0e8 + 10.0 * p[:, 0],
    }
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(p), deep=1))
    cloud = vtkPolyData()
    cloud.SetPoints(pts)
    if faces is not None:
        polys = vtkCellArray()
        polys.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(faces) + 1, 3), deep=1),
                      numpy_to_vtkIdTypeArray(faces.astype(np.int64).ravel(), deep=1))
        cloud.SetPolys(polys)
    for name, values in arrays.items():
        a = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
        a.SetName(name)
        cloud.GetPointData().AddArray(a)
    origin = numpy_to_vtk(np.array([[500000.0, 4100000.0, 120.0]]), deep=1)
    origin.SetName("LASOrigin")
    cloud.GetFieldData().AddArray(origin)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(cloud)
    writer.SetDataModeToBinary()
    check(writer.Write() == 1, "cannot write %s" % path)


def read_vtp_arrays(path):
    """(points' triangles or None, {point array name: numpy}, {field array name: values})."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    pd = reader.GetOutput()
    pda, fd = pd.GetPointData(), pd.GetFieldData()
    arrays = {pda.GetArrayName(k): vtk_to_numpy(pda.GetArray(k))
              for k in range(pda.GetNumberOfArrays()) if pda.GetArray(k)}
    fields = {}
    for k in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(k)
        fields[a.GetName()] = vtk_to_numpy(a) if fd.GetArray(k) else \
            [a.GetValue(i) for i in range(a.GetNumberOfValues())]
    tris = None
    if pd.GetNumberOfPolys() > 0:
        tris = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return tris, arrays, fields


@case
def attribute_policy_on_vtp_arrays(t):
    write_las_like_vtp(t.path("in.vtp"))
    t.ok("in.vtp", "out.vtp", "--target", 1500, "--surface", "solt.vtp")
    tris, src, _ = read_vtp_arrays(t.path("solt.vtp"))
    _, out, fields = read_vtp_arrays(t.path("out.vtp"))
    check(tris is not None, "the SOLT surface has triangles")
    categorical = ["Classification", "ReturnNumber", "NumberOfReturns", "PointSourceId"]
    for name in categorical + ["Intensity", "Colors", "GpsTime"]:
        check(name in out, "the output keeps the point array %s" % name)
        check(out[name].dtype == src[name].dtype, "%s keeps its type" % name)
    vertices = tris[out["SourceTriangle"]]  # (samples, 3) input point ids
    source = np.stack([src[name][vertices] for name in categorical], -1)  # (s, 3, arrays)
    sample = np.stack([out[name] for name in categorical], -1)[:, None, :]
    check(np.all(np.any(np.all(source == sample, -1), 1)),
          "each sample's categorical tuple is the tuple of one vertex of its triangle")
    check(set(np.unique(out["Classification"])) <= {2, 3, 5, 6, 9}, "no blended class")
    intensity = src["Intensity"][vertices].astype(float)
    value = out["Intensity"].astype(float)[:, None]
    check(np.all((intensity.min(1, keepdims=True) <= value) &
                 (value <= intensity.max(1, keepdims=True))), "Intensity within its triangle")
    blended = np.mean(~np.any(intensity == value, 1))
    check(blended > 0.5,
          "Intensity is blended (%.0f%% of samples not a vertex value)" % (100 * blended))
    check("LASOrigin" in fields and
          np.array_equal(fields["LASOrigin"].ravel(), [500000.0, 4100000.0, 120.0]),
          "the input's field data (LASOrigin) reaches the output")
    check("Intensity:continuous" in fields.get("AttributePolicy", []), "the policy is listed")
    # The overrides flip the policy: Intensity from one vertex, Classification blended.
    t.ok("in.vtp", "flip.vtp", "--target", 1500, "--categorical", "Intensity",
         "--continuous", "Classification", "--metrics", "m.json", "--volume", "off",
         "--coverage-samples", 1000)
    resampler = json.load(open(t.path("m.json")))["parameters"]["resampler"]
    check(resampler["categorical_arrays"] == "Intensity" and
          resampler["continuous_arrays"] == "Classification", "JSON records the overrides")
    _, flip, fields = read_vtp_arrays(t.path("flip.vtp"))
    vertices = tris[flip["SourceTriangle"]]
    check(np.all(np.any(src["Intensity"][vertices] == flip["Intensity"][:, None], 1)),
          "--categorical Intensity: every value is a vertex's")
    check("Intensity:categorical" in fields["AttributePolicy"] and
          "Classification:continuous" in fields["AttributePolicy"],
          "the policy lists the overrides")
    # A name the input lacks: a warning naming it, the output still written.
    proc = t.ok("in.vtp", "warn.vtp", "--target", 300, "--categorical", "Clasification")
    check("Clasification" in proc.stderr and "Classification" in proc.stderr,
          "the warning names the unknown array and the arrays that exist")
    check(os.path.exists(t.path("warn.vtp")), "the output is written despite the warning")


@case
def attribute_policy_with_densify(t):
    # --densify samples the mesh before the SOLT: the overrides apply there too, so a
    # categorical Intensity holds input values only at the end.
    write_las_like_vtp(t.path("mesh.vtp"), mesh=True)
    t.ok("mesh.vtp", "out.vtp", "--target", 800, "--surface-from", "solt", "--densify", 2000,
         "--categorical", "Intensity")
    _, src, _ = read_vtp_arrays(t.path("mesh.vtp"))
    _, out, fields = read_vtp_arrays(t.path("out.vtp"))
    check("Intensity:categorical" in fields["AttributePolicy"], "the policy lists Intensity")
    check(np.all(np.isin(out["Intensity"], src["Intensity"])),
          "--categorical Intensity through --densify: every value is an input value")
    check(np.all(np.isin(out["Classification"], src["Classification"])), "no blended class")


@case
def metrics_json(t):
    t.ok(sphere_ply(t), "out.xyz", "--target", TARGET, "--metrics", "m.json",
         "--coverage-samples", 2000, "--histogram-bins", 10)
    m = json.load(open(t.path("m.json")))
    check(m["output"]["points"] == TARGET, "JSON output count")
    check(m["parameters"]["resampler"]["target"] == TARGET, "JSON parameters")
    for key in ("ChamferDistance", "HausdorffDistance", "Uniformity", "ResultPoints",
                "VolumeError", "RelativeRadius", "Coverage"):
        check(key in m["metrics"] and key in m["metrics_vs_surface"], "metric %s missing" % key)
    check(m["metrics"]["ResultPoints"] == TARGET, "the metrics measured the written cloud")
    check(m["metrics_vs_surface"]["PointToSurfaceMax"] is not None and
          m["metrics_vs_surface"]["PointToSurfaceMax"] < 1e-6,
          "resampled points lie on the SOLT surface")
    check(len(m["nearest_neighbor_histogram"]) == 10, "10 histogram bins")
    for stage in ("read", "solt", "resample", "metrics", "write"):
        check(m["timings_seconds"][stage] >= 0, "timing %s missing" % stage)


@case
def refine_default_and_off(t):
    """The count mode's spacing refinement is on by default (--refine 12): a more uniform
    cloud than the elimination's (--refine 0), the same exact count, on the surface."""
    name = sphere_ply(t)
    t.ok(name, "plain.xyz", "--target", 1500, "--refine", 0, "--metrics", "plain.json",
         "--volume", "off", "--coverage-samples", 2000)
    t.ok(name, "refined.xyz", "--target", 1500, "--metrics", "refined.json", "--volume", "off",
         "--coverage-samples", 2000)
    plain, refined = json.load(open(t.path("plain.json"))), json.load(open(t.path("refined.json")))
    check(refined["parameters"]["resampler"]["refine"] == 12 and
          plain["parameters"]["resampler"]["refine"] == 0, "the JSON records --refine")
    check(refined["output"]["points"] == plain["output"]["points"], "the count stays exact")
    pu, ru = plain["metrics_vs_surface"]["Uniformity"], refined["metrics_vs_surface"]["Uniformity"]
    check(ru > pu + 3.0, "uniformity %g%% refined, %g%% without" % (ru, pu))
    check(refined["metrics_vs_surface"]["PointToSurfaceMax"] < 1e-6, "refined points on the SOLT")
    check(refined["timings_seconds"]["resample_stages"]["refinement"] > 0, "the stage is timed")


@case
def ratio_up_and_down(t):
    name = sphere_ply(t)
    t.ok(name, "down.xyz", "--ratio", "0.25")
    t.expect_count("down.xyz", N // 4)
    t.ok(name, "up.xyz", "--ratio", "2.5", "--quiet")
    t.expect_count("up.xyz", int(round(2.5 * N)))


@case
def default_target_is_input_count(t):
    t.ok(sphere_ply(t), "out.xyz", "--quiet")
    t.expect_count("out.xyz", N)


@case
def random_mode(t):
    t.ok(sphere_ply(t), "out.xyz", "--mode", "random", "--target", 123, "--seed", 7)
    on_sphere(t.expect_count("out.xyz", 123))


@case
def min_distance_mode(t):
    d = 0.12
    t.ok(sphere_ply(t), "out.xyz", "--min-distance", d)
    rows = t.xyz_rows("out.xyz")
    check(len(rows) > 50, "a minimum distance of %g leaves more than 50 points" % d)
    p = rows[:, :3]
    dist = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2)
    np.fill_diagonal(dist, np.inf)
    # XYZ output has 9 significant digits: allow a rounding tolerance.
    check(dist.min() >= d * (1 - 1e-6), "points closer than %g: %g" % (d, dist.min()))


@case
def feature_aware_on_fandisk(t):
    fandisk = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data", "fandisk.ply")
    t.ok(fandisk, "out.vtp", "--target", 2000, "--feature-aware", "on", "--feature-angle", 35,
         "--feature-density", 2.5, "--feature-band", 3, "--metrics", "m.json", "--volume", "off",
         "--coverage-samples", 1000)
    m = json.load(open(t.path("m.json")))
    check(m["surface_from"] == "input", "the mesh's own triangles are resampled by default")
    check(m["output"]["points"] == 2000, "feature-aware blue noise keeps the exact target")
    for array in ("IsFeatureSample", "FeatureDistance"):
        check(array in m["output"]["point_arrays"], "feature-aware output has %s" % array)
    check(m["parameters"]["resampler"]["feature_aware"] is True, "JSON records the mode")
    check(m["metrics"]["VolumeError"] is None, "--volume off leaves the volume columns null")
    check(m["parameters"]["resampler"]["feature_method"] == "triangles", "JSON records the method")
    t.ok(fandisk, "planes.vtp", "--target", 2000, "--feature-aware", "on", "--feature-method",
         "planes", "--metrics", "p.json", "--volume", "off", "--coverage-samples", 1000)
    p = json.load(open(t.path("p.json")))
    check(p["output"]["points"] == 2000, "plane-pair feature-aware blue noise keeps the target")
    check(p["parameters"]["resampler"]["feature_method"] == "planes", "JSON records planes")


# Mesh inputs: --surface-from, --reference ------------------------------------------------
BLADE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data", "blade.ply")
QUICK_METRICS = ("--coverage-samples", 20000, "--volume", "off")


@case
def mesh_input_resamples_its_own_surface(t):
    """A mesh is resampled on its own triangles: on them to float precision, and with a
    better coverage than the SOLT of its vertices (the blade: long thin CAD triangles)."""
    t.ok(BLADE, "own.xyz", "--target", 2000, "--metrics", "own.json", *QUICK_METRICS)
    own = json.load(open(t.path("own.json")))
    check(own["surface_from"] == "input" and own["surface"]["from"] == "input",
          "the JSON says the input's surface was resampled")
    check(own["metrics_vs_surface"] is None, "no second measure against the same mesh")
    check(own["parameters"]["solt"] is None, "no SOLT parameters without a SOLT")
    check(own["surface"]["triangles"] == own["input"]["cells"],
          "the resampled surface is the input's %d triangles" % own["input"]["cells"])
    diagonal = own["metrics"]["Diagonal"]
    check(own["metrics"]["PointToSurfaceMax"] < 1e-6 * diagonal,
          "output points lie on the input mesh (max distance %g, diagonal %g)"
          % (own["metrics"]["PointToSurfaceMax"], diagonal))
    t.expect_count("own.xyz", 2000)
    t.ok(BLADE, "solt.xyz", "--target", 2000, "--metrics", "solt.json", "--surface-from",
         "solt", *QUICK_METRICS)
    solt = json.load(open(t.path("solt.json")))
    check(solt["surface_from"] == "solt" and solt["metrics_vs_surface"] is not None,
          "--surface-from solt measures against the input and the SOLT")
    check(own["metrics"]["PointToSurfaceMean"] < solt["metrics"]["PointToSurfaceMean"],
          "the SOLT of the vertices leaves the mesh, the input's own triangles do not")
    check(own["metrics"]["Coverage"] < solt["metrics"]["Coverage"],
          "the input's own surface covers the mesh better (coverage %g vs %g for the SOLT)"
          % (own["metrics"]["Coverage"], solt["metrics"]["Coverage"]))


@case
def mesh_input_on_its_faces(t):
    """Icosphere PLY: the default reports the input's triangles in one info line; every
    output point lies on a face (inside the unit sphere, outside the faces' planes' nearest
    approach to the centre)."""
    v, f = icosphere(2)
    write_ply(t.path("ico.ply"), v, faces=f)
    proc = t.ok("ico.ply", "out.xyz", "--target", TARGET)
    info = [l for l in proc.stdout.splitlines() if "resampling its own" in l]
    check(len(info) == 1 and "%d triangles" % len(f) in info[0],
          "one info line names the input's %d triangles" % len(f))
    p = t.expect_count("out.xyz", TARGET)[:, :3]
    r = np.linalg.norm(p, axis=1)
    normals = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    planes = np.abs(np.sum(normals * v[f[:, 0]], axis=1)) / np.linalg.norm(normals, axis=1)
    check(r.max() <= 1.0 + 1e-6 and r.min() >= planes.min() - 1e-6,
          "points on the faces: radii %g..%g" % (r.min(), r.max()))
    quiet = t.ok("ico.ply", "q.xyz", "--target", TARGET, "--quiet")
    check(quiet.stdout == "", "--quiet prints nothing, not even the info line")
    # SOLT options have no effect on the input's triangles: a warning says so.
    warned = t.ok("ico.ply", "w.xyz", "--target", TARGET, "--neighbors", 12)
    check("--neighbors: no effect" in warned.stderr, "the ignored SOLT option is warned about")
    t.ok("ico.ply", "s.xyz", "--target", TARGET, "--neighbors", 12, "--surface-from", "solt")


@case
def densify_mesh_vertices_for_the_solt(t):
    """--densify N: the SOLT of the blade's vertices plus N blue-noise points of its
    triangles stays closer to the mesh than the SOLT of its vertices alone."""
    args = ("--target", 2000, "--surface-from", "solt") + QUICK_METRICS
    t.ok(BLADE, "plain.xyz", "--metrics", "plain.json", *args)
    t.ok(BLADE, "dense.xyz", "--metrics", "dense.json", "--densify", 30000, *args)
    plain, dense = json.load(open(t.path("plain.json"))), json.load(open(t.path("dense.json")))
    check(dense["parameters"]["solt"]["densify"] == 30000, "the JSON records --densify")
    check(dense["surface"]["points"] == plain["surface"]["points"] + 30000,
          "the SOLT is built on the vertices and the 30000 added points")
    check(dense["metrics"]["PointToSurfaceMean"] < 0.5 * plain["metrics"]["PointToSurfaceMean"],
          "densified: point-to-surface mean %g, vertices only %g"
          % (dense["metrics"]["PointToSurfaceMean"], plain["metrics"]["PointToSurfaceMean"]))
    t.expect_count("dense.xyz", 2000)
    t.fails(2, BLADE, "out.xyz", "--densify", 1000)  # not without --surface-from solt
    t.fails(2, BLADE, "out.xyz", "--densify", 0, "--surface-from", "solt")


@case
def surface_from_errors(t):
    p, _ = sphere_cloud()
    write_text(t.path("in.xyz"), "".join("%.9g %.9g %.9g\n" % tuple(x) for x in p))
    line = t.fails(1, "in.xyz", "out.xyz", "--surface-from", "input")
    check("no triangle" in line and "in.xyz" in line, "the error says the cloud has no triangles")
    t.fails(2, "in.xyz", "out.xyz", "--surface-from", "mesh")
    t.fails(2, "in.xyz", "out.xyz", "--surface-from", "input", "--neighbors", 8)
    t.ok("in.xyz", "out.xyz", "--surface-from", "solt", "--target", TARGET)
    line = t.fails(1, "in.xyz", "out.xyz", "--surface-from", "solt", "--densify", 100)
    check("--densify" in line, "densifying a cloud is an error naming the option")


@case
def reference_mesh_for_the_metrics(t):
    """--reference: the metrics measure the cloud against that mesh instead of the input."""
    p, n = sphere_cloud()
    write_ply(t.path("cloud.ply"), p, n)
    v, f = icosphere(3)
    write_obj(t.path("ico.obj"), v, f)
    write_text(t.path("points.xyz"), "".join("%.9g %.9g %.9g\n" % tuple(x) for x in v))
    t.fails(1, "cloud.ply", "out.xyz", "--metrics", "m.json", "--reference", "missing.obj")
    line = t.fails(1, "cloud.ply", "out.xyz", "--metrics", "m.json", "--reference", "points.xyz")
    check("points.xyz" in line and "no triangle" in line, "a cloud cannot be the reference")
    t.fails(2, "cloud.ply", "out.xyz", "--reference", "ico.obj")  # without --metrics
    t.fails(2, "cloud.ply", "out.xyz", "--metrics", "m.json", "--reference", "ico.dat")
    t.fails(2, "cloud.ply", "out.xyz", "--metrics", "m.json", "--reference", "out.xyz")
    t.ok("cloud.ply", "plain.xyz", "--target", TARGET, "--metrics", "plain.json", *QUICK_METRICS)
    t.ok("cloud.ply", "out.xyz", "--target", TARGET, "--metrics", "m.json", "--reference",
         "ico.obj", *QUICK_METRICS)
    plain, m = json.load(open(t.path("plain.json"))), json.load(open(t.path("m.json")))
    check(m["reference"]["path"] == "ico.obj" and m["reference"]["triangles"] == len(f),
          "the JSON records the reference and its %d triangles" % len(f))
    check(plain["reference"] is None, "no reference: null")
    check(m["metrics"]["ReferencePoints"] == len(v) and plain["metrics"]["ReferencePoints"] == N,
          "the metrics' reference is the mesh's %d vertices, not the cloud's %d" % (len(v), N))
    check(plain["metrics"]["PointToSurfaceMean"] is None and
          0 < m["metrics"]["PointToSurfaceMean"] < 0.01,
          "point-to-surface distances exist against the mesh only")
    check(m["metrics_vs_surface"] == plain["metrics_vs_surface"],
          "the SOLT measure does not depend on --reference")


@case
def solt_options_and_relaxation(t):
    t.ok(sphere_ply(t), "out.xyz", "--target", TARGET, "--neighborhood", "radius",
         "--radius-factor", "3", "--tangent-threshold", "0.3", "--min-multiplicity", 2,
         "--orient-normals", "off", "--degeneracy-tolerance", "1e-5", "--relax", 3,
         "--candidate-factor", 6, "--multiplicity-weights", "off",
         "--sheet-separation", "on", "--adaptive-neighborhoods", "on")
    on_sphere(t.expect_count("out.xyz", TARGET))


@case
def outliers_and_triangle_guard(t):
    """--outliers off keeps the flagged points (counted in the JSON), --triangle-guard 0
    turns the guard off; out-of-range guards are refused."""
    p = sphere_cloud()[0]
    rng = np.random.default_rng(5)
    box = rng.uniform(-1.6, 1.6, (40, 3))
    box = box[np.abs(np.linalg.norm(box, axis=1) - 1.0) > 0.6]  # 5 spacings
    write_ply(t.path("noisy.ply"), np.vstack([p, box]))
    t.ok("noisy.ply", "on.xyz", "--target", TARGET, "--metrics", "on.json")
    on = json.load(open(t.path("on.json")))
    check(on["surface"]["outliers"] >= len(box), "every box point is flagged")
    check(on["parameters"]["solt"]["remove_outliers"] is True, "JSON records --outliers")
    check(on["parameters"]["solt"]["triangle_guard"] == 3.0, "JSON records the default guard")
    check("outliers" in on["timings_seconds"]["solt_stages"], "outlier stage timed")
    on_sphere(t.expect_count("on.xyz", TARGET))
    t.ok("noisy.ply", "off.xyz", "--target", TARGET, "--metrics", "off.json",
         "--outliers", "off", "--triangle-guard", 0)
    off = json.load(open(t.path("off.json")))
    check(off["surface"]["outliers"] == on["surface"]["outliers"], "still scored when off")
    check(off["surface"]["rejected_triangles"] == 0, "guard 0 rejects nothing")
    r = np.linalg.norm(t.expect_count("off.xyz", TARGET)[:, :3], axis=1)
    check(np.max(np.abs(r - 1.0)) > 0.05, "without rejection, points land off the sphere")
    for bad in ("0.5", "-1", "101", "nan"):
        t.fails(2, "noisy.ply", "out.xyz", "--triangle-guard", bad)
    t.fails(2, "noisy.ply", "out.xyz", "--outliers", "maybe")


def denoise_moves_noisy_points_onto_the_surface(t):
    """--denoise on: the SOLT surface has the moved points and DenoiseDisplacement, the
    resampled points lie closer to the true sphere than without it; the JSON records the
    options and the stage's time; the output does not depend on the thread count."""
    rng = np.random.default_rng(4)
    clean, _ = sphere_cloud(1500)
    name = "noisy.xyz"
    np.savetxt(t.path(name), clean + rng.normal(0.0, 0.01, clean.shape))
    t.ok(name, "plain.xyz", "--target", 800, "--threads", 1)
    t.ok(name, "den.xyz", "--target", 800, "--denoise", "on", "--denoise-strength", 2,
         "--denoise-iterations", 2, "--surface", "den.vtp", "--metrics", "m.json",
         "--volume", "off", "--coverage-samples", 1000, "--threads", 1)
    t.ok(name, "den2.xyz", "--target", 800, "--denoise", "on", "--denoise-strength", 2,
         "--denoise-iterations", 2, "--threads", 2)
    check(open(t.path("den.xyz")).read() == open(t.path("den2.xyz")).read(),
          "denoised output must not depend on the thread count")
    plain = np.abs(np.linalg.norm(t.xyz_rows("plain.xyz")[:, :3], axis=1) - 1).mean()
    den = np.abs(np.linalg.norm(t.xyz_rows("den.xyz")[:, :3], axis=1) - 1).mean()
    # Measured 0.0059 -> 0.0036.
    check(den < 0.75 * plain, "denoising must bring the points closer to the sphere: "
          "%g -> %g" % (plain, den))
    m = json.load(open(t.path("m.json")))
    check(m["parameters"]["solt"]["denoise"] is True, "JSON records --denoise")
    check(m["parameters"]["solt"]["denoise_strength"] == 2, "JSON records the strength")
    check(m["timings_seconds"]["solt_stages"]["denoise"] > 0, "JSON times the denoising")
    check("DenoiseDisplacement" in t.vtp_arrays("den.vtp"),
          "the SOLT surface carries DenoiseDisplacement")
    t.fails(2, name, "out.xyz", "--denoise-strength", 1)
    t.fails(2, name, "out.xyz", "--denoise", "on", "--denoise-strength", -1)
    t.fails(2, name, "out.xyz", "--denoise", "on", "--denoise-iterations", 0)


@case
def farthest_point_mode(t):
    """--mode farthest: an exact count on the surface, recorded in the JSON, deterministic."""
    name = sphere_ply(t)
    t.ok(name, "fps.xyz", "--target", TARGET, "--mode", "farthest", "--metrics", "fps.json")
    on_sphere(t.expect_count("fps.xyz", TARGET))
    p = json.load(open(t.path("fps.json")))
    check(p["parameters"]["resampler"]["mode"] == "farthest", "JSON records mode farthest")
    t.ok(name, "fps2.xyz", "--target", TARGET, "--mode", "farthest", "--threads", 1)
    check(open(t.path("fps.xyz")).read() == open(t.path("fps2.xyz")).read(),
          "farthest-point output must not depend on the thread count")
    t.fails(2, name, "out.xyz", "--mode", "farthest", "--min-distance", "0.1")
    t.fails(2, name, "out.xyz", "--mode", "farthest", "--feature-aware", "on")


@case
def threads_give_identical_output(t):
    name = sphere_ply(t)
    t.ok(name, "one.xyz", "--target", TARGET, "--threads", 1, "--relax", 2)
    t.ok(name, "two.xyz", "--target", TARGET, "--threads", 2, "--relax", 2)
    check(open(t.path("one.xyz")).read() == open(t.path("two.xyz")).read(),
          "1 and 2 threads must give identical output")


@case
def help_lists_every_option(t):
    proc = t.ok("--help")
    for option in ("--surface", "--metrics", "--picture", "--quiet", "--mode", "--target",
                   "--surface-from", "--reference", "--densify",
                   "--ratio", "--min-distance", "--refine", "--relax", "--seed",
                   "--feature-min-multiplicity",
                   "--candidate-factor", "--multiplicity-weights", "--neighborhood",
                   "--neighbors", "--radius", "--radius-factor", "--tangent-threshold",
                   "--degeneracy-tolerance", "--min-multiplicity", "--orient-normals",
                   "--outliers", "--outlier-threshold", "--triangle-guard",
                   "--denoise", "--denoise-strength", "--denoise-iterations",
                   "--sheet-separation", "--adaptive-neighborhoods", "--max-memory",
                   "--coverage-samples", "--histogram-bins", "--volume", "--volume-resolution",
                   "--volume-neighbors", "--feature-aware", "--feature-angle",
                   "--feature-density", "--feature-band", "--feature-method", "--threads",
                   "--categorical", "--continuous", "Exit codes"):
        check(option in proc.stdout, "--help does not mention %s" % option)
    check("(default" in proc.stdout, "--help states defaults")


# Tiled SOLT (--max-memory) -------------------------------------------------------------
KITTEN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data", "kitten.ply")


def read_ply_surface(path):
    """Vertex coordinates and normals, and the triangles, of a binary little-endian PLY."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    types = {"double": "<f8", "float": "<f4", "uchar": "u1", "int": "<i4", "uint": "<u4"}
    fields, counts, element = [], {}, None
    for line in data[:end].decode().splitlines():
        words = line.split()
        if words[:1] == ["element"]:
            element = words[1]
            counts[element] = int(words[2])
        elif words[:1] == ["property"] and element == "vertex":
            fields.append((words[2], types[words[1]]))
        elif words[:1] == ["property"] and element == "face":
            check(words[1:4] == ["list", "uchar", "int"], "face lists of uchar counts, int ids")
    rows = np.frombuffer(data, np.dtype(fields), counts["vertex"], end)
    at = end + rows.nbytes
    faces = np.frombuffer(data, np.dtype([("n", "u1"), ("v", "<i4", 3)]), counts.get("face", 0), at)
    check(np.all(faces["n"] == 3), "the surface has triangles only")
    xyz = np.column_stack([rows["x"], rows["y"], rows["z"]])
    normals = np.column_stack([rows["nx"], rows["ny"], rows["nz"]])
    return xyz, normals, faces["v"].astype(np.int64)


def canonical_triangles(faces):
    """Each triangle rotated to start at its lowest id (the winding kept), then sorted."""
    f = np.asarray(faces)
    shift = np.argmin(f, axis=1)
    rolled = np.stack([np.roll(row, -s) for row, s in zip(f, shift)]) if len(f) else f
    return rolled[np.lexsort(rolled.T[::-1])]


def tiles_of(proc):
    words = [l.split() for l in proc.stdout.splitlines() if "tiles (--max-memory)" in l]
    check(len(words) == 1, "the run reports its tiles")
    return int(words[0][words[0].index("tiles") - 1])


@case
def max_memory_tiles_give_the_in_memory_surface(t):
    # kitten (5,210 points): 1.05 MB leaves room for tiles of about 180 points (TilePlan.h).
    t.ok(KITTEN, "whole.xyz", "--target", 1000, "--surface", "whole.ply", "--threads", 2)
    for threads in (1, 2):
        proc = t.ok(KITTEN, "tiled%d.xyz" % threads, "--target", 1000, "--max-memory", "1.05M",
                    "--surface", "tiled%d.ply" % threads, "--threads", threads)
        check(tiles_of(proc) >= 3, "a bound this small cuts the kitten into 3 tiles or more")
    xyz, normals, faces = read_ply_surface(t.path("whole.ply"))
    check(len(faces) > 9000, "the in-memory SOLT has the kitten's triangles")
    for threads in (1, 2):
        txyz, tnormals, tfaces = read_ply_surface(t.path("tiled%d.ply" % threads))
        check(np.array_equal(xyz, txyz), "the tiled surface has the input's points, in order")
        flipped = int(np.sum(np.einsum("ij,ij->i", normals, tnormals) < 0.0))
        check(flipped == 0, "%d normals of the tiled run point the other way" % flipped)
        check(np.array_equal(normals, tnormals), "the tiled normals are the in-memory ones")
        a, b = canonical_triangles(faces), canonical_triangles(tfaces)
        check(a.shape == b.shape, "%d triangles tiled, %d in memory" % (len(b), len(a)))
        check(np.array_equal(a, b), "the tiled triangles (wound alike) are the in-memory ones")
        check(open(t.path("whole.xyz")).read() == open(t.path("tiled%d.xyz" % threads)).read(),
              "the resampling of the same surface is the same")


@case
def max_memory_errors(t):
    name = sphere_ply(t)
    for bad in ("0", "-1", "2X", "abc", "1e400", "nan", "512", "2000T", ""):
        line = t.fails(2, name, "out.xyz", "--max-memory", bad)
        check("--max-memory" in line, "the message names the option")
    p, n = sphere_cloud(8000)
    write_ply(t.path("big.ply"), p, n)
    line = t.fails(1, "big.ply", "out.xyz", "--max-memory", "1M")
    check("too small" in line and "MB" in line, "a bound below one tile says what it needs")
    proc = t.ok(name, "out.xyz", "--target", TARGET, "--max-memory", "2G")
    check("tiles" not in proc.stdout, "a cloud that fits runs in one piece")
    t.expect_count("out.xyz", TARGET)


# Error paths --------------------------------------------------------------------
@case
def error_missing_file(t):
    t.fails(1, "nothere.ply", "out.xyz")


@case
def error_unreadable_file(t):
    if os.geteuid() == 0:
        print("SKIP: running as root, chmod 000 does not stop reading")
        return
    name = sphere_ply(t)
    os.chmod(t.path(name), 0)
    try:
        t.fails(1, name, "out.xyz")
    finally:
        os.chmod(t.path(name), 0o644)


@case
def error_empty_files(t):
    for ext in ("ply", "xyz", "pcd", "stl", "obj", "vtp", "pts"):
        write_text(t.path("empty." + ext), "")
        t.fails(1, "empty." + ext, "out.xyz")


@case
def error_comments_only_xyz(t):
    write_text(t.path("in.xyz"), "# nothing here\n\n# still nothing\n")
    t.fails(1, "in.xyz", "out.xyz")


@case
def error_all_nan_xyz(t):
    write_text(t.path("in.xyz"), "nan nan nan\n" * 10)
    t.fails(1, "in.xyz", "out.xyz")


@case
def error_truncated_pcd_binary(t):
    p, _ = sphere_cloud()
    header = pcd_header(["x", "y", "z"], [4, 4, 4], ["F"] * 3, [1, 1, 1], N, "binary")
    data = p.astype("<f4").tobytes()
    with open(t.path("in.pcd"), "wb") as out:
        out.write(header.encode() + data[: len(data) // 2 + 5])
    line = t.fails(1, "in.pcd", "out.xyz")
    check("truncated" in line, "the message must say the file is truncated")


@case
def error_truncated_pcd_ascii(t):
    p, _ = sphere_cloud()
    header = pcd_header(["x", "y", "z"], [4, 4, 4], ["F"] * 3, [1, 1, 1], N, "ascii")
    write_text(t.path("in.pcd"), header + "".join("%g %g %g\n" % tuple(x) for x in p[:100]))
    t.fails(1, "in.pcd", "out.xyz")


@case
def error_pcd_compressed_and_bad_headers(t):
    header = pcd_header(["x", "y", "z"], [4, 4, 4], ["F"] * 3, [1, 1, 1], 3, "binary_compressed")
    with open(t.path("c.pcd"), "wb") as out:
        out.write(header.encode() + b"\0" * 64)
    line = t.fails(1, "c.pcd", "out.xyz")
    check("binary_compressed" in line, "the message must name binary_compressed")
    write_text(t.path("noxyz.pcd"), pcd_header(["a", "b"], [4, 4], ["F", "F"], [1, 1], 1, "ascii")
               + "1 2\n")
    t.fails(1, "noxyz.pcd", "out.xyz")
    write_text(t.path("lists.pcd"), pcd_header(["x", "y", "z"], [4, 4], ["F"] * 3, [1, 1, 1], 1,
                                               "ascii") + "1 2 3\n")
    t.fails(1, "lists.pcd", "out.xyz")
    write_text(t.path("garbage.pcd"), "this is not a pcd file\n")
    t.fails(1, "garbage.pcd", "out.xyz")


@case
def error_malformed_xyz(t):
    write_text(t.path("word.xyz"), "0 0 0\n1 0 0\n0 1 abc\n1 1 0\n")
    line = t.fails(1, "word.xyz", "out.xyz")
    check(":3:" in line and "'abc'" in line, "the message must give the line and the token")
    write_text(t.path("columns.xyz"), "0 0 0\n1 0 0 5\n")
    t.fails(1, "columns.xyz", "out.xyz")
    write_text(t.path("four.xyz"), "0 0 0 1\n1 0 0 1\n")
    t.fails(1, "four.xyz", "out.xyz")


@case
def error_malformed_pts(t):
    p, _ = sphere_cloud()
    write_text(t.path("short.pts"), "%d\n" % N + "".join("%g %g %g\n" % tuple(x) for x in p[:500]))
    line = t.fails(1, "short.pts", "out.xyz")
    check("declares %d" % N in line, "the message must give the declared count")
    write_text(t.path("long.pts"), "10\n" + "".join("%g %g %g\n" % tuple(x) for x in p[:20]))
    t.fails(1, "long.pts", "out.xyz")
    write_text(t.path("rgb.pts"), "0 0 0 1 2 300\n1 0 0 1 2 3\n")
    t.fails(1, "rgb.pts", "out.xyz")


@case
def error_malformed_ply_stl_vtp(t):
    write_text(t.path("bad.ply"), "not a ply file\n")
    t.fails(1, "bad.ply", "out.xyz")
    write_text(t.path("bad.vtp"), "<VTKFile type='Image'>\n")
    t.fails(1, "bad.vtp", "out.xyz")
    write_text(t.path("bad.stl"), "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n")
    t.fails(1, "bad.stl", "out.xyz")
    # vtkPLYReader crashes on a header without end_header and only warns on short data;
    # vtkSTLReader silently reads a short binary STL: the tool checks both itself.
    write_text(t.path("header.ply"), "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n")
    t.fails(1, "header.ply", "out.xyz")
    p, n = sphere_cloud()
    write_ply(t.path("full.ply"), p, n)
    data = open(t.path("full.ply"), "rb").read()
    with open(t.path("short.ply"), "wb") as out:
        out.write(data[: len(data) - 100])
    line = t.fails(1, "short.ply", "out.xyz")
    check("truncated" in line, "the message must say the PLY is truncated")
    # Found by mutating valid files: each of these crashed or aborted inside vtkPLYReader.
    v, f = icosphere(2)
    write_ply(t.path("mesh.ply"), v, None, f, binary=True)
    data = bytearray(open(t.path("mesh.ply"), "rb").read())
    body = data.index(b"end_header\n") + len(b"end_header\n") + 12 * len(v)
    corrupt = bytearray(data)
    corrupt[body + 1: body + 5] = struct.pack("<i", 10 ** 6)  # a face index out of range
    open(t.path("index.ply"), "wb").write(corrupt)
    check("refers to vertex" in t.fails(1, "index.ply", "out.xyz"), "bad index reported")
    corrupt = bytearray(data)
    corrupt[body] = 250  # a list length that runs past the end of the file
    open(t.path("count.ply"), "wb").write(corrupt)
    t.fails(1, "count.ply", "out.xyz")
    open(t.path("noindices.ply"), "wb").write(bytes(data).replace(b"vertex_indices", b"vertex_indicex"))
    t.fails(1, "noindices.ply", "out.xyz")
    write_ply(t.path("ascii.ply"), v, None, f, binary=False)
    text = open(t.path("ascii.ply")).read()
    write_text(t.path("ascii-short.ply"), text[: len(text) - 40])  # ends inside the faces
    check("truncated" in t.fails(1, "ascii-short.ply", "out.xyz"), "truncation reported")
    write_text(t.path("ascii-word.ply"), text.replace("\n3 ", "\n3 x", 1))
    t.fails(1, "ascii-word.ply", "out.xyz")
    write_stl(t.path("full.stl"), v, f, binary=True)
    data = open(t.path("full.stl"), "rb").read()
    with open(t.path("short.stl"), "wb") as out:
        out.write(data[: len(data) - 75])
    t.fails(1, "short.stl", "out.xyz")


@case
def error_degenerate_cloud(t):
    # Collinear points: no tangent plane, no triangle, nothing to resample (a filter error).
    write_text(t.path("line.xyz"), "".join("%d 0 0\n" % i for i in range(50)))
    t.fails(1, "line.xyz", "out.xyz")
    write_text(t.path("two.xyz"), "0 0 0\n1 0 0\n")
    t.fails(1, "two.xyz", "out.xyz")


@case
def error_unknown_extensions(t):
    name = sphere_ply(t)
    write_text(t.path("in.foo"), "0 0 0\n")
    t.fails(2, "in.foo", "out.xyz")
    t.fails(2, name, "out.obj")
    t.fails(2, name, "out")
    t.fails(2, name, "out.xyz", "--surface", "solt.xyz")
    t.fails(2, name, "out.xyz", "--metrics", "m.txt")


@case
def error_unknown_option(t):
    line = t.fails(2, sphere_ply(t), "out.xyz", "--frobnicate", "3")
    check("--frobnicate" in line, "the message must name the option")


@case
def error_missing_option_value(t):
    line = t.fails(2, sphere_ply(t), "out.xyz", "--target")
    check("--target" in line, "the message must name the option")


@case
def error_impossible_values(t):
    name = sphere_ply(t)
    for args in (("--target", "-5"), ("--target", "0"), ("--target", "12x"),
                 ("--ratio", "0"), ("--ratio", "-1"), ("--ratio", "nan"),
                 ("--min-distance", "0"), ("--threads", "0"), ("--neighbors", "2"),
                 ("--neighbors", "65"), ("--relax", "-1"), ("--refine", "-1"),
                 ("--refine", "101"), ("--tangent-threshold", "1.5"),
                 ("--mode", "poisson"), ("--exact-count", "on"), ("--radius", "-1"),
                 ("--feature-aware", "on", "--feature-min-multiplicity", "0"),
                 ("--categorical", ""), ("--continuous", " , "), ("--categorical", "a,,b")):
        t.fails(2, name, "out.xyz", *args)


@case
def error_conflicting_options(t):
    name = sphere_ply(t)
    t.fails(2, name, "out.xyz", "--target", 100, "--min-distance", 0.1)
    t.fails(2, name, "out.xyz", "--target", 100, "--ratio", 2)
    t.fails(2, name, "out.xyz", "--mode", "random", "--min-distance", 0.1)
    t.fails(2, name, "out.xyz", "--neighborhood", "radius", "--neighbors", 8)
    t.fails(2, name, "out.xyz", "--target", 100, "--target", 200)
    t.fails(2, name, "out.xyz", "--surface", "out.xyz")
    t.fails(2, name, "out.xyz", "--feature-angle", 40)
    t.fails(2, name, "out.xyz", "--feature-method", "planes")
    t.fails(2, name, "out.xyz", "--feature-aware", "on", "--feature-method", "edges")
    t.fails(2, name, "out.xyz", "--feature-aware", "on", "--mode", "random")
    t.fails(2, name, "out.xyz", "--feature-aware", "on", "--relax", 3)
    t.fails(2, name, "out.xyz", "--mode", "random", "--refine", 3)
    t.fails(2, name, "out.xyz", "--mode", "farthest", "--refine", 3)
    t.fails(2, name, "out.xyz", "--min-distance", 0.1, "--refine", 3)
    t.fails(2, name, "out.xyz", "--volume", "off", "--volume-resolution", 32)
    line = t.fails(2, name, "out.xyz", "--categorical", "Classification,Intensity",
                   "--continuous", "Intensity")
    check("Intensity" in line, "the message names the array in both lists")
    t.fails(2, name)


@case
def error_unwritable_output(t):
    name = sphere_ply(t)
    t.fails(1, name, "no-such-dir/out.xyz", "--surface", "solt.vtp", "--metrics", "m.json",
            "--coverage-samples", 100)
    check(not os.path.exists(t.path("solt.vtp")) and not os.path.exists(t.path("m.json")),
          "no output may be written when one of them fails")
    os.mkdir(t.path("adir.xyz"))
    t.fails(1, name, "adir.xyz", "--surface", "solt.vtp")
    check(not os.path.exists(t.path("solt.vtp")), "no surface written when the cloud fails")


@case
def error_target_beyond_memory(t):
    """10^8 blue-noise points need ~130 GB: refused up front instead of an OOM kill."""
    total_kb = int(next(l for l in open("/proc/meminfo") if l.startswith("MemTotal")).split()[1])
    if total_kb > 100 * 1024 * 1024:
        print("SKIP: this machine has more than 100 GB; the request could really run")
        return
    line = t.fails(1, sphere_ply(t), "out.xyz", "--target", 100000000)
    check("memory" in line, "the message must say memory is the problem")
    # A minimum distance implying ~6e7 points on the unit sphere (below the filter's cap).
    line = t.fails(1, "in.ply", "out.xyz", "--min-distance", "5e-4")
    check("memory" in line and "--min-distance" in line, "the message must say what to change")


@case
def error_picture_without_display(t):
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    before = set(os.listdir(t.work))
    name = sphere_ply(t)
    proc = subprocess.run([t.tool, name, "out.xyz", "--picture", "p.png"], cwd=t.work, env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    print(proc.stderr)
    check(proc.returncode == 1 and len(proc.stderr.splitlines()) == 1, "exit 1, one line")
    check(set(os.listdir(t.work)) <= before | {name}, "nothing written")


@case
def interrupt_leaves_nothing(t):
    """SIGINT during a long resampling: exit 1, one line, no output, no temporary file."""
    import signal
    import time
    name = sphere_ply(t)
    before = set(os.listdir(t.work))
    proc = subprocess.Popen([t.tool, name, "out.xyz", "--ratio", "2500", "--relax", "20",
                             "--surface", "solt.vtp"], cwd=t.work,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    print("exit %d\nstdout:\n%sstderr:\n%s" % (proc.returncode, out, err))
    check(proc.returncode == 1, "an interrupted run exits 1, got %d" % proc.returncode)
    check(len(err.splitlines()) == 1 and "interrupted" in err, "one line saying it was interrupted")
    check(set(os.listdir(t.work)) <= before, "nothing may be written by an interrupted run")


@case
def picture_png(t):
    """Registered under xvfb-run by Testing/Cli/CMakeLists.txt (needs an X display)."""
    if not os.environ.get("DISPLAY"):
        print("SKIP: no X display (ctest runs this case under xvfb-run)")
        return
    t.ok(sphere_ply(t), "out.xyz", "--target", TARGET, "--picture", "p.png")
    data = open(t.path("p.png"), "rb").read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "--picture must write a PNG")
    width, height = struct.unpack(">II", data[16:24])
    check((width, height) == (800, 800), "the picture is 800 x 800, got %d x %d" % (width, height))
    t.expect_count("out.xyz", TARGET)


def labelled_sphere_vtp(t, name="labelled.vtp"):
    """The sphere cloud with LAS-like arrays: Classification 2 (ground) below z = 0 and
    9 (water) above, Intensity (UInt16) rising with z, Colors (UInt16 x3) pure red."""
    p, n = sphere_cloud()
    classes = np.where(p[:, 2] < 0.0, 2, 9)
    intensity = np.round((p[:, 2] + 1.0) * 30000.0)
    colors = np.tile([65535, 0, 0], (len(p), 1))
    write_vtp_arrays(t.path(name), p, {"Normals": ("Float32", n),
                                       "Classification": ("UInt8", classes),
                                       "Intensity": ("UInt16", intensity),
                                       "Colors": ("UInt16", colors)})
    return name


def needs_display():
    if not os.environ.get("DISPLAY"):
        print("SKIP: no X display (ctest runs this case under xvfb-run)")
        return True
    return False


@case
def picture_shaded_and_framed(t):
    """The object is shaded (a spread of luminance, not one flat colour) and fills the frame."""
    if needs_display():
        return
    t.ok(sphere_ply(t), "out.xyz", "--target", 2000, "--picture", "p.png")
    pixels, (wide, high) = object_pixels(read_png_rgb(t.path("p.png")))
    luminance = 255.0 * (pixels @ np.array([0.2126, 0.7152, 0.0722]))
    print("object pixels %d, luminance sd %.1f, box %.2f x %.2f of the frame"
          % (len(pixels), luminance.std(), wide, high))
    check(luminance.std() > 15.0, "the sphere must be shaded: luminance sd %.1f <= 15"
          % luminance.std())
    check(max(wide, high) > 0.8, "the sphere must fill the frame (box %.2f x %.2f)" % (wide, high))
    disc = np.pi / 4.0 * wide * high * 800 * 800
    check(len(pixels) > 0.97 * disc, "the sphere must cover its disc (%d of %d pixels), not "
          "scattered dots" % (len(pixels), disc))


@case
def picture_color_by_arrays(t):
    """--color-by Classification gives two hues; Colors (16-bit) red; Intensity grey."""
    if needs_display():
        return
    name = labelled_sphere_vtp(t)
    hues = {}
    for by in ("Classification", "Colors", "Intensity", "none"):
        t.ok(name, "out.vtp", "--target", TARGET, "--picture", by + ".png", "--color-by", by)
        hue, sat = hue_saturation(object_pixels(read_png_rgb(t.path(by + ".png")))[0])
        hues[by] = (hue, sat)
        print("%s: median saturation %.2f" % (by, np.median(sat)))
    hue, sat = hues["Classification"]
    coloured = hue[sat > 0.3]
    brown = np.mean((coloured > 15) & (coloured < 50))   # class 2, ground
    blue = np.mean((coloured > 195) & (coloured < 245))  # class 9, water
    print("Classification: %.2f brown, %.2f blue of %d coloured pixels"
          % (brown, blue, len(coloured)))
    check(len(coloured) > 0.5 * len(hue), "the classes must be coloured")
    check(brown > 0.2 and blue > 0.2, "two classes must give two hues (%.2f brown, %.2f blue)"
          % (brown, blue))
    hue, sat = hues["Colors"]
    check(np.mean(((hue < 10) | (hue > 350)) & (sat > 0.8)) > 0.8,
          "16-bit Colors (65535, 0, 0) must be drawn red")
    check(np.median(hues["Intensity"][1]) < 0.05, "Intensity is a grey ramp")
    check(np.median(hues["none"][1]) < 0.25, "none is one neutral colour")


@case
def picture_flat_scene_elevation(t):
    """A terrain-like cloud (4 x 2 rising 0.4 along x, a hill 0.2 high, z up) is a flat
    scene: by default coloured by elevation (viridis: purple-blue low, green-yellow high)
    and framed."""
    if needs_display():
        return
    g = np.linspace(0.0, 1.0, 60)
    x, y = np.meshgrid(4.0 * g, 2.0 * g[:30] / g[29])
    z = 0.1 * x + 0.2 * np.exp(-((x - 2.5) ** 2 + (y - 1.0) ** 2) / 0.3)
    write_ply(t.path("terrain.ply"), np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1))
    t.ok("terrain.ply", "out.xyz", "--target", 3000, "--picture", "p.png")
    pixels, (wide, high) = object_pixels(read_png_rgb(t.path("p.png")))
    hue, sat = hue_saturation(pixels)
    low = np.mean((hue > 200) & (hue < 290) & (sat > 0.3))
    high_ = np.mean((hue > 50) & (hue < 160) & (sat > 0.3))
    print("box %.2f x %.2f; %.2f blue-purple, %.2f green-yellow" % (wide, high, low, high_))
    check(max(wide, high) > 0.8, "the terrain must fill the frame's width or height")
    check(low > 0.1 and high_ > 0.1, "elevation colours must span low and high")


@case
def picture_las_object_stands_up(t):
    """A tower in a LAS file (z up: a cylinder of radius 1, 4 high) is drawn standing: its
    picture is much taller than wide (with +y up it would be seen from above, about round)."""
    if needs_display():
        return
    rng = np.random.default_rng(3)
    a, z = rng.random(6000) * 2.0 * np.pi, rng.random(6000) * 4.0
    tower = np.column_stack([np.cos(a), np.sin(a), z]) + UTM
    with open(t.path("tower.las"), "wb") as out:
        out.write(las_bytes(tower, [0.001] * 3, UTM, 3, 2))
    t.ok("tower.las", "out.las", "--target", 3000, "--picture", "p.png")
    _, (wide, high) = object_pixels(read_png_rgb(t.path("p.png")))
    print("tower: box %.2f x %.2f of the frame" % (wide, high))
    check(high > 1.5 * wide, "the tower must stand up (box %.2f x %.2f)" % (wide, high))


@case
def picture_color_by_unknown_array(t):
    """An unknown name is an error naming the arrays there are, found before the SOLT."""
    if needs_display():
        return
    name = labelled_sphere_vtp(t)
    line = t.fails(2, name, "out.vtp", "--picture", "p.png", "--color-by", "Reflectance")
    check("Reflectance" in line and "Classification" in line and "Intensity" in line
          and "none" in line, "the message must name the missing array and the ones there are")


@case
def picture_solt_picture_raw_clouds(t):
    """solt-picture draws an input as it is: lit by its normals, by PCA normals without
    them, shaded by eye-dome lighting when a NaN point leaves no normals to estimate (the
    silhouette's dark rim: a flat disc has sd 0); a bad name or extension is exit 2."""
    if needs_display():
        return
    tool = os.path.join(os.path.dirname(t.tool), "solt-picture")
    p, n = sphere_cloud(5000)
    write_ply(t.path("bare.ply"), p)
    write_ply(t.path("normals.ply"), p, n)
    write_ply(t.path("nan.ply"), np.vstack([p, [[np.nan, 0.0, 0.0]]]))
    for name, least in (("bare", 15.0), ("normals", 15.0), ("nan", 8.0)):
        proc = subprocess.run([tool, name + ".ply", name + ".png"], cwd=t.work,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        print(proc.stderr)
        check(proc.returncode == 0 and proc.stderr == "", "solt-picture must succeed silently")
        pixels, (wide, high) = object_pixels(read_png_rgb(t.path(name + ".png")))
        luminance = 255.0 * (pixels @ np.array([0.2126, 0.7152, 0.0722]))
        print("%s: luminance sd %.1f, box %.2f x %.2f" % (name, luminance.std(), wide, high))
        check(luminance.std() > least, "%s: the sphere must be shaded" % name)
        check(max(wide, high) > 0.8, "%s: the sphere must fill the frame" % name)
    before = set(os.listdir(t.work))
    for args in (["bare.ply", "x.png", "--color-by", "Normals"], ["bare.ply", "x.jpg"]):
        proc = subprocess.run([tool] + args, cwd=t.work, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
        print(proc.stderr)
        check(proc.returncode == 2 and len(proc.stderr.splitlines()) == 1, "exit 2, one line")
    check("Normals" in proc.stderr or "usage" in proc.stderr, "the message says why")
    check(set(os.listdir(t.work)) == before, "nothing written on a usage error")


@case
def error_color_by_without_picture(t):
    line = t.fails(2, sphere_ply(t), "out.xyz", "--color-by", "Elevation")
    check("--picture" in line, "the message must say --color-by needs --picture")
    t.fails(2, "in.ply", "out.xyz", "--picture", "p.png", "--color-by=")


# LAS -------------------------------------------------------------------------
SKIP = 77  # ctest SKIP_RETURN_CODE: the shared data is absent
UTM = np.array([640000.0, 5100000.0, 0.0])


def utm_plane(n=2000, seed=3):
    """A tilted 100 m x 100 m plane at UTM coordinates: every point of any triangulation
    of its points lies on it, so only rounding can move a resampled point off it."""
    xy = np.random.default_rng(seed).random((n, 2)) * 100.0
    return np.column_stack([xy, 100.0 + 0.3 * xy[:, 0] + 0.2 * xy[:, 1]]) + UTM


def off_plane(xyz):
    local = xyz - UTM
    return np.abs(local[:, 2] - (100.0 + 0.3 * local[:, 0] + 0.2 * local[:, 1]))


def read_ply_vertices(path):
    """x y z of a binary little-endian PLY (any scalar vertex properties)."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    types = {"double": "<f8", "float": "<f4", "uchar": "u1", "int": "<i4", "uint": "<u4"}
    fields, count, in_vertex = [], 0, False
    for line in data[:end].decode().splitlines():
        words = line.split()
        if words[:2] == ["element", "vertex"]:
            count, in_vertex = int(words[2]), True
        elif words[:1] == ["element"]:
            in_vertex = False
        elif words[:1] == ["property"] and in_vertex:
            fields.append((words[2], types[words[1]]))
    rows = np.frombuffer(data, np.dtype(fields), count, end)
    return np.column_stack([rows["x"], rows["y"], rows["z"]]).astype(float)


def write_utm_las(t, name, scale, offset, fmt, minor, n=2000):
    xyz = utm_plane(n)
    classes = np.random.default_rng(5).choice([2, 5, 6], n)
    with open(t.path(name), "wb") as out:
        out.write(las_bytes(xyz, [scale] * 3, offset, fmt, minor, classes=classes))
    return read_las(t.path(name))


@case
def las_shared_autzen_quarter(t):
    source = os.path.join(os.environ.get("SOLT_SHARED_DATA_DIR", ""), "clouds/las/autzen-thin.las")
    if not os.path.isfile(source):
        print("SKIPPED: %s is absent (set SOLT_SHARED_DATA_DIR)" % source)
        raise SystemExit(SKIP)
    src = read_las(source)
    proc = t.ok(source, "out.las", "--ratio", 0.25)
    out = read_las(t.path("out.las"))  # checks count x record length = the file's size
    print("autzen-thin.las %d -> %d points; %s" % (src["count"], out["count"],
          [l.strip() for l in proc.stdout.splitlines() if "timings" in l]))
    check(out["count"] == round(0.25 * src["count"]), "a quarter of the points")
    check(out["format"] == src["format"] and np.array_equal(out["scale"], src["scale"]) and
          np.array_equal(out["offset"], src["offset"]), "the input's format, scale, offset")
    check(set(np.unique(out["classification"])) <= set(np.unique(src["classification"])),
          "classes are the input's")
    lo, hi = src["xyz"].min(0) - src["scale"], src["xyz"].max(0) + src["scale"]
    check(np.all((out["xyz"] >= lo) & (out["xyz"] <= hi)), "points inside the input's box")
    check(np.allclose(out["bounds_min"], out["xyz"].min(0)) and
          np.allclose(out["bounds_max"], out["xyz"].max(0)), "header bounds are the points'")


@case
def las_to_ply_and_ply_to_las(t):
    write_utm_las(t, "in.las", 0.001, UTM, 3, 2)
    t.ok("in.las", "out.ply", "--target", TARGET)
    ply = read_ply_vertices(t.path("out.ply"))
    check(len(ply) == TARGET, "expected %d points" % TARGET)
    print("LAS -> PLY: off the plane by at most %.3g m" % off_plane(ply).max())
    check(off_plane(ply).max() < 1e-3, "PLY points are absolute and on the plane")
    t.ok("out.ply", "back.las", "--target", 200)
    back = read_las(t.path("back.las"))
    print("PLY -> LAS: format %d, scale %s, offset %s, off the plane %.3g m" % (
        back["format"], back["scale"], back["offset"], off_plane(back["xyz"]).max()))
    check(back["count"] == 200 and back["version"] == (1, 4) and back["format"] == 6,
          "LAS 1.4, automatic point format 6")
    check(np.all(back["scale"] <= 1e-4) and off_plane(back["xyz"]).max() < 1e-3,
          "automatic scale keeps the coordinates")


@case
def las_utm_keeps_precision(t):
    for scale, offset, fmt, minor in ((0.001, UTM, 6, 4), (0.01, np.zeros(3), 3, 2)):
        src = write_utm_las(t, "in.las", scale, offset, fmt, minor)
        t.ok("in.las", "out.las", "--target", 500, "--surface", "solt.vtp")
        out = read_las(t.path("out.las"))
        worst = off_plane(out["xyz"]).max()
        print("scale %g offset %s: off the plane by at most %.3g m" % (scale, offset, worst))
        check(out["count"] == 500 and out["format"] == fmt and
              np.array_equal(out["scale"], src["scale"]) and
              np.array_equal(out["offset"], src["offset"]), "the input's frame and format")
        # The input's integers are within s/2 per axis of the plane, the output's again: a
        # point is off z = 0.3 x + 0.2 y by at most 2 x s/2 x (1 + 0.3 + 0.2) = 1.5 s (float
        # coordinates at y ~ 5.1e6 would be off by up to 0.25 m).
        check(worst <= 1.5 * scale + 1e-9,
              "resampled UTM points within 1.5 x the scale (%g) of the plane" % scale)
        check(set(np.unique(out["classification"])) <= {2, 5, 6}, "the input's classes")
        os.remove(t.path("out.las"))


@case
def las_keeps_coordinate_system(t):
    wkt = b'PROJCS["NAD83 / UTM zone 10N",GEOGCS["NAD83"]]\0'
    keys = struct.pack("<8H", 1, 1, 0, 1, 3072, 0, 1, 26910)
    for fmt, records in ((6, [("LASF_Projection", 2112, wkt)]),
                         (3, [("LASF_Projection", 34735, keys)])):
        with open(t.path("in.las"), "wb") as out:
            out.write(las_bytes(utm_plane(2000), [0.001] * 3, UTM, fmt, 4, vlrs=records))
        t.ok("in.las", "out.las", "--target", 300)
        out = read_las(t.path("out.las"))
        print("format %d: records %s" % (fmt, [(u, r, len(d)) for u, r, d in out["records"]]))
        kept = [r for r in out["records"] if r[0] == "LASF_Projection"]
        check(kept == records, "the coordinate-system records reach the output")
        check(bool(out["global_encoding"] & 16) == (fmt >= 6), "the WKT bit")
        os.remove(t.path("out.las"))


@case
def error_laz_and_las_usage(t):
    write_text(t.path("in.laz"), "LASF")
    line = t.fails(2, "in.laz", "out.xyz")
    check("in.laz" in line and "laszip" in line, "LAZ refused with the fix")
    sphere_ply(t)
    check("laszip" in t.fails(2, "in.ply", "out.laz"), "LAZ output refused with the fix")
    t.fails(2, "in.ply", "out.xyz", "--surface", "solt.las")
    with open(t.path("packed.las"), "wb") as out:
        out.write(las_bytes(utm_plane(50), [0.01] * 3, UTM, 3, 2, format_byte=3 | 0x80))
    check("laszip" in t.fails(1, "packed.las", "out.xyz"), "compressed records refused")


# --------------------------------------------------------------------------- main
def main():
    if len(sys.argv) == 2 and sys.argv[1] == "--list":
        print(";".join(CASES))
        return 0
    if len(sys.argv) != 4 or sys.argv[3] not in CASES:
        print("usage: cli_test.py --list | TOOL WORK_DIR CASE", file=sys.stderr)
        return 2
    tool, work, name = os.path.abspath(sys.argv[1]), sys.argv[2], sys.argv[3]
    work = os.path.join(work, name)
    if os.path.isdir(work):
        for root, dirs, files in os.walk(work, topdown=False):
            for f in files:
                os.remove(os.path.join(root, f))
            for d in dirs:
                os.rmdir(os.path.join(root, d))
    os.makedirs(work, exist_ok=True)
    try:
        CASES[name](Runner(tool, work))
    except Failure as failure:
        print("FAILED: %s" % failure)
        return 1
    print("PASSED: %s" % name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
