# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases of the readers (.ply .vtp .obj .stl .xyz .pts .pcd) and of the
coordinates' precision through every output format.

The promises (docs/design/readers.md):
- a file that cannot be used fails with exit 1 and one line naming it and saying why
  (the first bad index, the declared count, the token and its line);
- nothing is guessed: decimal commas, counts beyond the bytes present, cells naming
  missing vertices, data after the declared elements are refused, never read partially;
- a UTF-8 byte-order mark is skipped in the formats solt-resample parses itself;
- double coordinates stay double: read back from .ply, .vtp and .xyz outputs they equal
  the input (the --surface holds the input points) and the resampled points lie on the
  input's sphere even 1e9 units from the origin.
"""
import json
import os

import numpy as np

from catalogue import Case
from inputs import (icosphere, lzf_compress, mesh_area, obj_text, pcd_bytes,
                    pcd_compressed_bytes, ply_bytes, read_ply_points, read_vtp_points, read_xyz,
                    sphere, stl_bytes, vtp_text, write_bytes)

HUGE = 2 ** 60 + 5  # overflows 64 bits once multiplied by a row size
OUT = "out.xyz"


def _file(name, make):
    """setup: writes `name` from make() (bytes or str) and runs `name -> out.xyz`."""
    def setup(work):
        write_bytes(os.path.join(work, name), make())
        return [name, OUT, "--target", "100"]
    return setup


def _checked(check):
    """A check whose unexpected exceptions (an unreadable output) fail the case."""
    if check is None:
        return None

    def run(work, stderr):
        try:
            check(work, stderr)
        except AssertionError:
            raise
        except Exception as e:
            raise AssertionError("the output could not be checked: %r; stderr: %s"
                                 % (e, stderr.strip()))
    return run


def _error(name, file, make, says=None):
    """An error case: exit 1, one line naming `file` (and containing `says`)."""
    def check(work, stderr, says=says):
        if says and says not in stderr:
            raise AssertionError("the error line must say %r: %s" % (says, stderr.strip()))
    return Case(name, _file(file, make), code=1, outputs=[OUT], protect=[file], names=file,
                check=check)


def _ok(name, file, make, args=(), check=None, expect="ok", outputs=(OUT,)):
    def setup(work):
        write_bytes(os.path.join(work, file), make())
        return [file] + list(args)
    return Case(name, setup, expect=expect, outputs=list(outputs), protect=[file],
                check=_checked(check))


def _metrics(work):
    return json.load(open(os.path.join(work, "m.json")))


METRICS = ["--metrics", "m.json", "--volume", "off", "--coverage-samples", "1000"]


def _reads_points(n):
    """check: the metrics JSON says all n input points were read."""
    def check(work, stderr):
        got = _metrics(work)["input"]["points"]
        if got != n:
            raise AssertionError("read %d points, expected %d" % (got, n))
    return check


def _on_sphere(points, centre, tolerance=0.05, what="output"):
    r = np.linalg.norm(points - centre, axis=1)
    if not np.all(np.abs(r - 1.0) < tolerance):
        raise AssertionError("%s points leave the unit sphere around %s (max deviation %.3g)"
                             % (what, centre, np.max(np.abs(r - 1.0))))


def _exact(points, expected, what):
    if points.shape != expected.shape or not np.array_equal(points, expected):
        err = np.max(np.abs(points - expected)) if points.shape == expected.shape else "shape"
        raise AssertionError("%s does not hold the input coordinates exactly (max error %s)"
                             % (what, err))


def _with_rows(data, rows, marker=b"end_header\n"):
    """An ASCII file whose data rows (after `marker`) are `rows`."""
    return data[: data.index(marker) + len(marker)] + "".join(r + "\n" for r in rows).encode()


def _with_row(data, row, index=0, marker=b"end_header\n"):
    """An ASCII file with data row `index` (after `marker`) replaced by `row`."""
    at = data.index(marker) + len(marker)
    rows = data[at:].decode().split("\n")
    rows[index] = row
    return data[:at] + "\n".join(rows).encode()


def _commas(xyz):
    return [" ".join(("%.6f" % c).replace(".", ",") for c in x) for x in xyz]


def _surface_is(cloud, surface):
    """check: the --surface (the input's points) holds `cloud` exactly (as float32)."""
    def check(work, stderr):
        _exact(_read_points(os.path.join(work, surface)),
               np.asarray(cloud).astype(np.float32).astype(float), "the --surface " + surface)
    return check


def _read_points(path):
    ext = os.path.splitext(path)[1]
    if ext == ".ply":
        return read_ply_points(path)[0]
    if ext == ".vtp":
        return read_vtp_points(path)
    return read_xyz(path)[:, :3]


# ------------------------------------------------------------------------------- PLY
def ply_cases():
    v, f = icosphere(2)
    p = sphere()
    out = []
    # Cell indices: out of range, negative, fractional; every encoding.
    bad_index = [list(t) for t in f]
    bad_index[5] = [0, 1, 99999]
    negative = [list(t) for t in f]
    negative[7] = [0, -7, 2]
    for fmt, short in (("ascii", "ascii"), ("binary_little_endian", "le"),
                       ("binary_big_endian", "be")):
        out.append(_error("ply_%s_face_index_out_of_range" % short, "in.ply",
                          lambda fmt=fmt: ply_bytes(v, fmt, faces=bad_index),
                          "refers to vertex 99999"))
        out.append(_error("ply_%s_face_index_negative" % short, "in.ply",
                          lambda fmt=fmt: ply_bytes(v, fmt, faces=negative),
                          "refers to vertex -7"))
    fractional = [list(t) for t in f]
    fractional[3] = [0, 1.5, 2]
    out.append(_error("ply_float_face_index_fractional", "in.ply",
                      lambda: ply_bytes(v, "binary_little_endian", faces=fractional,
                                        ftype="float"), "refers to vertex 1.5"))
    out.append(_error("ply_uint_face_index_beyond_int32", "in.ply",
                      lambda: ply_bytes(v, "binary_big_endian", faces=[[0, 1, 2 ** 32 - 1]],
                                        ftype="uint"), "refers to vertex 4294967295"))
    # Counts: lying headers, overflowing counts, truncation, trailing data.
    for fmt, short in (("ascii", "ascii"), ("binary_little_endian", "le")):
        out.append(_error("ply_%s_vertex_count_2_60_plus_5" % short, "in.ply",
                          lambda fmt=fmt: ply_bytes(p, fmt, vertex_count=HUGE),
                          "declares %d 'vertex'" % HUGE))
        out.append(_error("ply_%s_face_count_2_60_plus_5" % short, "in.ply",
                          lambda fmt=fmt: ply_bytes(v, fmt, faces=f, face_count=HUGE),
                          "declares %d 'face'" % HUGE))
        out.append(_error("ply_%s_vertex_count_above_data" % short, "in.ply",
                          lambda fmt=fmt: ply_bytes(p, fmt, vertex_count=len(p) + 7),
                          "PLY"))
        out.append(_error("ply_%s_vertex_count_below_data" % short, "in.ply",
                          lambda fmt=fmt: ply_bytes(p, fmt, vertex_count=len(p) - 7),
                          "counts do not match"))
        out.append(_error("ply_%s_truncated_in_faces" % short, "in.ply",
                          lambda fmt=fmt: ply_bytes(v, fmt, faces=f)[:-15], "truncated"))
    out.append(_error("ply_be_double_truncated_in_vertices", "in.ply",
                      lambda: ply_bytes(p, "binary_big_endian", "double")[:-100], "truncated"))
    full = ply_bytes(v, "binary_little_endian", faces=f)
    body = full.index(b"end_header\n") + len(b"end_header\n") + 12 * len(v)
    out.append(_error("ply_le_list_length_past_end", "in.ply",
                      lambda: full[:body] + b"\xfa" + full[body + 1:], "PLY"))
    one = ply_bytes(v, "binary_little_endian", faces=[[0, 1, 2]], ctype="char")
    count = one.index(b"end_header\n") + len(b"end_header\n") + 12 * len(v)
    out.append(_error("ply_char_list_length_negative", "in.ply",
                      lambda: one[:count] + b"\xff" + one[count + 1:], "negative length"))
    # Tokens: long, out of range, decimal commas, wrong type, extra values.
    out.append(_error("ply_ascii_4mb_token", "in.ply",
                      lambda: _with_row(ply_bytes(p, "ascii"), "1" * (4 << 20) + " 0 0"),
                      "(4194304 characters) is out of range for a double"))
    out.append(_error("ply_ascii_1e309", "in.ply",
                      lambda: _with_row(ply_bytes(p, "ascii"), "1e309 0 0", 17),
                      "'1e309' is out of range for a double"))
    out.append(_error("ply_ascii_decimal_commas", "in.ply",
                      lambda: _with_rows(ply_bytes(p, "ascii"), _commas(p)),
                      "decimal commas are not supported; use '.'"))
    out.append(_error("ply_ascii_uchar_colour_300", "in.ply",
                      lambda: b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                      b"property float y\nproperty float z\nproperty uchar red\nend_header\n"
                      b"0 0 0 10\n1 0 0 300\n0 1 0 20\n", "not an integer in 0..255"))
    out.append(_error("ply_ascii_extra_values", "in.ply",
                      lambda: _with_row(ply_bytes(p, "ascii"), "0 0 1 7", 3),
                      "more than the properties"))
    # Headers: long (accepted), too long, broken.
    out.append(_ok("ply_header_over_64kib_accepted", "in.ply",
                   lambda: ply_bytes(p, "binary_little_endian", extra_header=(
                       "comment %s\n" % ("x" * 70)) * 1500), ["out.xyz", "--target", "100"]
                   + METRICS, check=_reads_points(len(p))))
    out.append(_error("ply_header_over_16mib_refused", "in.ply",
                      lambda: ply_bytes(p, "ascii", extra_header=(
                          "comment %s\n" % ("x" * 1000)) * (17 * 1024)), "16 MiB"))
    out.append(_error("ply_no_end_header", "in.ply",
                      lambda: b"ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n",
                      "end_header"))
    out.append(_error("ply_unknown_property_type", "in.ply",
                      lambda: ply_bytes(p, "ascii").replace(b"property float x",
                                                            b"property float128 x"),
                      "unknown PLY property type"))
    out.append(_error("ply_x_declared_as_list", "in.ply",
                      lambda: ply_bytes(p, "ascii").replace(b"property float x",
                                                            b"property list uchar float x"),
                      "lacks the scalar properties x, y and z"))
    out.append(_error("ply_no_format_line", "in.ply",
                      lambda: ply_bytes(p, "ascii").replace(b"format ascii 1.0\n", b""),
                      "format"))
    out.append(_error("ply_garbage_after_magic", "in.ply",
                      lambda: b"ply\n" + bytes(np.random.RandomState(3).randint(0, 256, 4096)
                                               .astype(np.uint8)), None))
    out.append(_error("ply_utf16_refused", "in.ply",
                      lambda: "\ufeff".encode("utf-16-le") + ply_bytes(p, "ascii").decode()
                      .encode("utf-16-le"), "UTF-16"))
    out.append(_ok("ply_bom_accepted", "in.ply",
                   lambda: b"\xef\xbb\xbf" + ply_bytes(p, "ascii"),
                   ["out.xyz", "--target", "100"] + METRICS, check=_reads_points(len(p))))
    # Degenerate faces, NaN vertices: warnings, not failures.
    two = [list(t) for t in f] + [[0, 1]]
    out.append(_ok("ply_two_corner_face_warned", "in.ply",
                   lambda: ply_bytes(v, "ascii", faces=two), ["out.xyz", "--target", "100"],
                   expect="warning",
                   check=lambda w, e: None if "1 faces with fewer than 3 corners" in e else
                   (_ for _ in ()).throw(AssertionError("no warning about the face: " + e))))
    q = p.copy()
    q[[4, 9]] = np.nan
    out.append(_ok("ply_nan_vertices_skipped_with_warning", "in.ply",
                   lambda: ply_bytes(q, "binary_little_endian", "double"),
                   ["out.xyz", "--target", "100"], expect="warning",
                   check=lambda w, e: _on_sphere(read_xyz(os.path.join(w, OUT))[:, :3], 0.0)))
    return out


# ---------------------------------------------------------- precision of coordinates
def precision_cases():
    """Double clouds far from the origin through every reader that holds doubles, and
    through every output format: exact --surface, resampled points on the sphere."""
    out = []
    far = sphere(offset=1e9)
    utm = sphere(offset=np.array([500000.25, 5000000.75, 100.5]))
    v, f = icosphere(2)
    inputs = {
        "xyz": lambda c: "".join("%.17g %.17g %.17g\n" % tuple(x) for x in c),
        "ply_ascii": lambda c: ply_bytes(c, "ascii", "float"),  # more digits than float
        "ply_double_le": lambda c: ply_bytes(c, "binary_little_endian", "double"),
        "ply_double_be": lambda c: ply_bytes(c, "binary_big_endian", "double"),
        "vtp_float64": lambda c: vtp_text(c),
        "obj": lambda c: obj_text(c),
        "pcd_binary_f8": lambda c: pcd_bytes(c, "binary", size=8),
        "pcd_ascii": lambda c: pcd_bytes(c, "ascii"),
        "pcd_compressed_f8": lambda c: pcd_compressed_bytes(c, size=8),
        "pts": lambda c: "%d\n" % len(c) + "".join("%.17g %.17g %.17g\n" % tuple(x) for x in c),
    }
    ext = {"xyz": "xyz", "pts": "pts", "obj": "obj"}

    def roundtrip(cloud, output, surface):
        def check(work, stderr):
            src = np.asarray(cloud, float)
            if surface:
                _exact(_read_points(os.path.join(work, surface)), src, "the --surface " + surface)
            _on_sphere(_read_points(os.path.join(work, output)), src.mean(axis=0))
        return check

    for name, make in inputs.items():
        suffix = ext.get(name, name.split("_")[0])
        file = "in." + suffix
        for output in ("ply", "vtp", "xyz"):
            surface = "s.ply" if output == "xyz" else "s." + output
            out.append(_ok("precision_%s_1e9_offset_to_%s" % (name, output), file,
                           lambda make=make: make(far),
                           ["out." + output, "--target", "300", "--surface", surface],
                           check=roundtrip(far, "out." + output, surface),
                           outputs=["out." + output, surface]))
    for output in ("ply", "vtp", "xyz"):
        surface = "s.vtp" if output == "xyz" else "s." + output
        out.append(_ok("precision_utm_xyz_to_%s" % output, "in.xyz",
                       lambda: inputs["xyz"](utm),
                       ["out." + output, "--target", "300", "--surface", surface],
                       check=roundtrip(utm, "out." + output, surface),
                       outputs=["out." + output, surface]))
    # A float input keeps its float coordinates exactly (and a float PLY output).
    flo = sphere(offset=1000.0).astype(np.float32)

    def float_kept(work, stderr):
        pts, header = read_ply_points(os.path.join(work, "s.ply"))
        _exact(pts, flo.astype(float), "the float --surface")
        if "property float x" not in header:
            raise AssertionError("a float cloud is written with float x y z: %s" % header)
    out.append(_ok("precision_float_ply_stays_float", "in.ply",
                   lambda: ply_bytes(flo, "binary_little_endian", "float"),
                   ["out.ply", "--target", "300", "--surface", "s.ply"], check=float_kept,
                   outputs=["out.ply", "s.ply"]))
    # Integer and short properties are coordinates too.
    mm = np.round(sphere(offset=1e6) * 1000.0)  # millimetres, 1e9 from the origin

    def int_kept(work, stderr):
        pts = read_ply_points(os.path.join(work, "s.ply"))[0]
        _exact(pts, mm, "the int32 --surface")
    out.append(_ok("precision_int32_ply_read_exactly", "in.ply",
                   lambda: ply_bytes(mm, "binary_big_endian", "int"),
                   ["out.xyz", "--target", "300", "--surface", "s.ply"], check=int_kept,
                   outputs=["out.xyz", "s.ply"]))
    small = np.round(sphere() * 1000.0)
    out.append(_ok("precision_short_ply_read", "in.ply",
                   lambda: ply_bytes(small, "binary_little_endian", "short"),
                   ["out.xyz", "--target", "300", "--surface", "s.ply"],
                   check=lambda w, e: _exact(read_ply_points(os.path.join(w, "s.ply"))[0],
                                             small, "the int16 --surface"),
                   outputs=["out.xyz", "s.ply"]))
    return out


# ------------------------------------------------------------------------------- VTP
def vtp_cases():
    p = sphere()
    tris = [[i, i + 1, i + 2] for i in range(0, 597, 3)]
    out = []
    out.append(_error("vtp_polygon_index_999999", "in.vtp",
                      lambda: vtp_text(p, polys=tris[:5] + [[0, 1, 999999]]),
                      "polygon 5 refers to point 999999"))
    out.append(_error("vtp_polygon_index_negative", "in.vtp",
                      lambda: vtp_text(p, polys=tris[:5] + [[0, -3, 2]]),
                      "refers to point -3"))
    out.append(_error("vtp_line_index_out_of_range", "in.vtp",
                      lambda: vtp_text(p, lines=[[0, 1], [1, 600]]), "line 1 refers to point 600"))
    out.append(_error("vtp_offsets_decreasing", "in.vtp",
                      lambda: vtp_text(p, polys=[[0, 1, 2], [1, 2, 3]], offsets=[3, 2]), None))
    out.append(_error("vtp_offsets_beyond_connectivity", "in.vtp",
                      lambda: vtp_text(p, polys=[[0, 1, 2], [1, 2, 3]], offsets=[3, 999]), None))
    out.append(_error("vtp_number_of_points_2_60_plus_5", "in.vtp",
                      lambda: vtp_text(p, number_of_points=HUGE), "bytes can hold"))
    out.append(_error("vtp_number_of_points_1e7_above_data", "in.vtp",
                      lambda: vtp_text(p, number_of_points=10 ** 7), None))
    out.append(_error("vtp_number_of_polys_2_60_plus_5", "in.vtp",
                      lambda: vtp_text(p, polys=tris).replace(
                          'NumberOfPolys="%d"' % len(tris), 'NumberOfPolys="%d"' % HUGE),
                      "NumberOfPolys"))
    out.append(_error("vtp_number_of_points_above_data", "in.vtp",
                      lambda: vtp_text(p, number_of_points=len(p) + 10), None))
    text = vtp_text(p)
    out.append(_error("vtp_truncated", "in.vtp", lambda: text[: len(text) // 2], None))
    out.append(_error("vtp_garbage", "in.vtp", lambda: bytes(range(256)) * 8, None))
    out.append(_error("vtp_unstructured_grid", "in.vtp",
                      lambda: text.replace('type="PolyData"', 'type="UnstructuredGrid"')
                      .replace("PolyData>", "UnstructuredGrid>"), None))
    out.append(_ok("vtp_bom_accepted", "in.vtp", lambda: b"\xef\xbb\xbf" + text.encode(),
                   ["out.xyz", "--target", "100"] + METRICS, check=_reads_points(len(p))))
    q = p.copy()
    q[[3, 30]] = [np.nan, np.inf, 0.0]
    out.append(_ok("vtp_nan_points_skipped_with_warning", "in.vtp", lambda: vtp_text(q),
                   ["out.xyz", "--target", "100"], expect="warning"))
    return out


# ------------------------------------------------------------------------------- OBJ
def obj_cases():
    v, f = icosphere(2)
    out = []

    def area_is(expected):
        def check(work, stderr):
            m = _metrics(work)
            if m["input"]["cells"] != len(f):
                raise AssertionError("read %d faces, expected %d" % (m["input"]["cells"], len(f)))
            area = m["metrics"]["SurfaceArea"]
            if abs(area - expected) > 1e-9 * expected:
                raise AssertionError("the faces' area is %r, the mesh's %r: relative indices "
                                     "resolved wrongly" % (area, expected))
        return check
    out.append(_ok("obj_relative_indices_resolved", "in.obj",
                   lambda: obj_text(v, f, relative=True), ["out.xyz", "--target", "100"] + METRICS,
                   check=area_is(mesh_area(v, f))))
    out.append(_error("obj_relative_index_before_first_vertex", "in.obj",
                      lambda: obj_text(v, f) + "f -1 -2 -%d\n" % (len(v) + 1),
                      "reaches before the first vertex"))
    out.append(_error("obj_index_zero", "in.obj", lambda: obj_text(v, f) + "f 0 1 2\n",
                      "vertex index 0"))
    out.append(_error("obj_index_beyond_vertices", "in.obj",
                      lambda: obj_text(v, f) + "f 1 2 999999\n", "refers to vertex 999999"))
    out.append(_error("obj_index_beyond_64_bits", "in.obj",
                      lambda: obj_text(v, f) + "f 1 2 99999999999999999999\n", "out of range"))
    out.append(_error("obj_face_corner_not_a_number", "in.obj",
                      lambda: obj_text(v, f) + "f 1 two 3\n", "'two' is not a face corner"))
    out.append(_error("obj_decimal_commas", "in.obj",
                      lambda: obj_text(v, f).replace("v 0.", "v 0,", 1),
                      "decimal commas are not supported; use '.'"))
    out.append(_error("obj_vertex_1e309", "in.obj", lambda: "v 1e309 0 0\n" + obj_text(v, f),
                      "out of range for a double"))
    out.append(_error("obj_vertex_two_values", "in.obj", lambda: "v 1 2\n" + obj_text(v, f),
                      "needs x y z"))
    out.append(_error("obj_garbage", "in.obj",
                      lambda: bytes(np.random.RandomState(5).randint(0, 256, 8192)
                                    .astype(np.uint8)), None))
    out.append(_ok("obj_bom_accepted", "in.obj", lambda: b"\xef\xbb\xbf" + obj_text(v, f).encode(),
                   ["out.xyz", "--target", "100"] + METRICS, check=_reads_points(len(v))))
    return out


# ------------------------------------------------------------------------------- STL
def stl_cases():
    v, f = icosphere(2)
    binary, text = stl_bytes(v, f, True), stl_bytes(v, f, False)
    out = []
    out.append(_error("stl_binary_truncated", "in.stl", lambda: binary[:-75], "truncated"))
    out.append(_error("stl_binary_count_2_32_minus_1", "in.stl",
                      lambda: stl_bytes(v, f, True, count=2 ** 32 - 1), None))
    out.append(_error("stl_ascii_truncated", "in.stl", lambda: text[: len(text) // 2 - 7], None))
    out.append(_error("stl_ascii_bom_refused", "in.stl", lambda: b"\xef\xbb\xbf" + text,
                      "UTF-8 byte-order mark"))
    out.append(_error("stl_ascii_word_for_number", "in.stl",
                      lambda: text.replace(b"vertex ", b"vertex x", 1), None))
    out.append(_error("stl_too_short", "in.stl", lambda: b"\x00" * 40, None))
    tris = bytearray(binary)
    tris[84 + 12: 84 + 16] = np.float32(np.nan).tobytes()
    out.append(_ok("stl_binary_nan_vertex_skipped_with_warning", "in.stl", lambda: bytes(tris),
                   ["out.xyz", "--target", "100"], expect="warning"))
    return out


# ------------------------------------------------------------------------- XYZ, PTS
def text_cases():
    p = sphere()
    rows = "".join("%.9g %.9g %.9g\n" % tuple(x) for x in p)
    out = []
    out.append(_error("xyz_decimal_commas", "in.xyz",
                      lambda: "".join("%s %s %s\n" % tuple(("%.6f" % c).replace(".", ",")
                                                           for c in x) for x in p),
                      "decimal commas are not supported; use '.'"))
    out.append(_error("xyz_decimal_commas_semicolons", "in.xyz",
                      lambda: "".join("%s;%s;%s\n" % tuple(("%.6f" % c).replace(".", ",")
                                                          for c in x) for x in p),
                      "decimal commas are not supported; use '.'"))
    out.append(_error("xyz_1e309", "in.xyz", lambda: rows + "1e309 0 0\n",
                      "'1e309' is out of range for a double"))
    out.append(_ok("xyz_1e_minus_400_reads_as_zero", "in.xyz", lambda: rows + "1e-400 0 0\n",
                   ["out.xyz", "--target", "100"] + METRICS, check=_reads_points(len(p) + 1)))
    out.append(_error("xyz_4mb_token", "in.xyz", lambda: rows + "x" * (4 << 20) + " 0 0\n",
                      "(4194304 characters) is not a number"))
    out.append(_error("xyz_4mb_line", "in.xyz", lambda: rows + "1 " * (2 << 20) + "\n",
                      "columns"))
    out.append(_error("xyz_utf16", "in.xyz",
                      lambda: "\ufeff".encode("utf-16-le") + rows.encode("utf-16-le"), "UTF-16"))
    out.append(_ok("xyz_bom_accepted", "in.xyz", lambda: b"\xef\xbb\xbf" + rows.encode(),
                   ["out.xyz", "--target", "100"] + METRICS, check=_reads_points(len(p))))
    out.append(_ok("xyz_nan_inf_rows_dropped_with_warning", "in.xyz",
                   lambda: "nan 0 0\n0 inf 0\n" + rows, ["out.xyz", "--target", "100"],
                   expect="warning",
                   check=lambda w, e: None if "2 points with NaN/Inf" in e else
                   (_ for _ in ()).throw(AssertionError("no count of the dropped rows: " + e))))
    out.append(_error("xyz_garbage_bytes", "in.xyz",
                      lambda: bytes(np.random.RandomState(7).randint(0, 256, 4096)
                                    .astype(np.uint8)), None))
    out.append(_error("pts_count_2_60_plus_5", "in.pts", lambda: "%d\n" % HUGE + rows,
                      "declares %d" % HUGE))
    out.append(_error("pts_count_beyond_64_bits", "in.pts",
                      lambda: "99999999999999999999\n" + rows, "out of range"))
    out.append(_error("pts_decimal_commas", "in.pts",
                      lambda: rows.replace(".", ",", 1), "decimal commas are not supported"))
    out.append(_error("pts_block_truncated", "in.pts",
                      lambda: "%d\n" % len(p) + rows[: len(rows) // 2].rsplit("\n", 1)[0] + "\n",
                      "rows follow"))
    out.append(_ok("pts_bom_accepted", "in.pts",
                   lambda: b"\xef\xbb\xbf" + ("%d\n" % len(p) + rows).encode(),
                   ["out.xyz", "--target", "100"] + METRICS, check=_reads_points(len(p))))
    return out


# ----------------------------------------------------------------- extents (CLI)
def extent_cases():
    """Extents SOLT cannot work in are refused by the reader with the reason."""
    p = sphere()
    rows = "".join("%.9g %.9g %.9g\n" % tuple(x) for x in p)
    out = []
    for scale, name in ((1e155, "1e155"), (1e100, "1e100")):
        out.append(_error("xyz_extent_%s_beyond_double_range" % name, "in.xyz",
                          lambda s=scale: "".join("%.17g %.17g %.17g\n" % tuple(x * s)
                                                  for x in p),
                          "coordinates span more than the double range"))
    out.append(_error("xyz_extent_overflows", "in.xyz",
                      lambda: rows + "1e308 -1e308 0\n-1e308 1e308 0\n",
                      "coordinates span more than the double range"))
    out.append(_error("xyz_extent_1e_minus_100", "in.xyz",
                      lambda: "".join("%.17g %.17g %.17g\n" % tuple(x * 1e-100) for x in p),
                      "coordinates span less than the double range"))
    return out


# ------------------------------------------------------------------------------- PCD
def pcd_cases():
    p = sphere()
    out = []
    out.append(_error("pcd_ascii_truncated", "in.pcd", lambda: pcd_bytes(p)[:-200], "truncated"))
    out.append(_error("pcd_binary_truncated", "in.pcd", lambda: pcd_bytes(p, "binary")[:-10],
                      "truncated"))
    out.append(_error("pcd_binary_points_2_60_plus_5", "in.pcd",
                      lambda: pcd_bytes(p, "binary", points=HUGE), "can hold"))
    out.append(_error("pcd_width_height_overflow", "in.pcd",
                      lambda: pcd_bytes(p, "binary", points=0, width=2 ** 62, height=4),
                      "WIDTH x HEIGHT"))
    # binary_compressed (LZF): read, with and without back references and padding fields.
    coarse = np.round(p, 2)  # repeated bytes: the compressor finds back references
    for name, make in (("literal_runs", lambda: pcd_compressed_bytes(
                            p, lzf=lambda d: lzf_compress(d, references=False))),
                       ("back_references", lambda: pcd_compressed_bytes(coarse)),
                       ("padding_field", lambda: pcd_compressed_bytes(coarse, padding=4))):
        out.append(_ok("pcd_binary_compressed_%s_read" % name, "in.pcd", make,
                       ["out.xyz", "--target", "100", "--surface", "s.vtp"] + METRICS,
                       check=_surface_is(coarse if name != "literal_runs" else p, "s.vtp"),
                       outputs=[OUT, "s.vtp"]))
    whole = pcd_compressed_bytes(coarse)
    out.append(_error("pcd_binary_compressed_truncated", "in.pcd", lambda: whole[:-40],
                      "truncated or corrupt binary_compressed data"))
    out.append(_error("pcd_binary_compressed_size_lies", "in.pcd",
                      lambda: pcd_compressed_bytes(coarse, sizes=(len(lzf_compress(
                          coarse.astype("<f4").T.tobytes())), 12 * len(p) - 12)),
                      "binary_compressed"))
    out.append(_error("pcd_binary_compressed_reference_before_start", "in.pcd",
                      lambda: pcd_compressed_bytes(coarse, lzf=lambda d: b"\x1f" + d[:32] +
                                                   b"\x3f\xff" + lzf_compress(d[32:])),
                      "corrupt binary_compressed data"))
    out.append(_error("pcd_binary_compressed_not_lzf", "in.pcd",
                      lambda: pcd_bytes(p, "binary_compressed"), "binary_compressed"))
    out.append(_error("pcd_ascii_decimal_commas", "in.pcd",
                      lambda: _with_rows(pcd_bytes(p), _commas(p), b"DATA ascii\n"),
                      "decimal commas are not supported"))
    out.append(_error("pcd_ascii_1e309", "in.pcd",
                      lambda: _with_row(pcd_bytes(p), "0 1e309 0", 4, b"DATA ascii\n"),
                      "'1e309' is out of range for a double"))
    out.append(_error("pcd_size_2_float", "in.pcd",
                      lambda: pcd_bytes(p).replace(b"SIZE 4 4 4", b"SIZE 2 4 4"), "SIZE 2"))
    out.append(_error("pcd_garbage", "in.pcd",
                      lambda: bytes(np.random.RandomState(9).randint(0, 256, 4096)
                                    .astype(np.uint8)), None))
    out.append(_ok("pcd_bom_accepted", "in.pcd", lambda: b"\xef\xbb\xbf" + pcd_bytes(p),
                   ["out.xyz", "--target", "100"] + METRICS, check=_reads_points(len(p))))
    q = p.copy()
    q[[2, 5, 8]] = np.nan
    out.append(_ok("pcd_binary_nan_rows_dropped_with_warning", "in.pcd",
                   lambda: pcd_bytes(q, "binary"), ["out.xyz", "--target", "100"],
                   expect="warning",
                   check=lambda w, e: None if "3 points with NaN/Inf" in e else
                   (_ for _ in ()).throw(AssertionError("no count of the dropped rows: " + e))))
    return out


# ------------------------------------------------------------- paths: dirs, unreadable
def path_cases():
    out = []
    for ext in ("ply", "vtp", "obj", "stl", "xyz", "pts", "pcd"):
        def directory(work, ext=ext):
            os.mkdir(os.path.join(work, "in." + ext))
            return ["in." + ext, OUT]
        out.append(Case("directory_as_%s_input" % ext, directory, code=1, outputs=[OUT],
                        names="in." + ext,
                        check=lambda w, e: None if "is a directory" in e else
                        (_ for _ in ()).throw(AssertionError("must say it is a directory"))))

        def empty(work, ext=ext):
            open(os.path.join(work, "empty." + ext), "w").close()
            return ["empty." + ext, OUT]
        if ext != "xyz":  # cases_basic has empty_xyz
            out.append(Case("empty_%s" % ext, empty, code=1, outputs=[OUT], names="empty." + ext))
    if os.geteuid() != 0:  # root reads a chmod 000 file: the case could not fail
        for ext, make in (("ply", lambda: ply_bytes(sphere(), "ascii")),
                          ("xyz", lambda: "0 0 0\n1 0 0\n0 1 0\n"),
                          ("vtp", lambda: vtp_text(sphere())),
                          ("stl", lambda: stl_bytes(*icosphere(1)))):
            def unreadable(work, ext=ext, make=make):
                path = os.path.join(work, "in." + ext)
                write_bytes(path, make())
                os.chmod(path, 0)
                return ["in." + ext, OUT]
            out.append(Case("unreadable_%s" % ext, unreadable, code=1, outputs=[OUT],
                            names="in." + ext))
    return out


def cases():
    return (ply_cases() + precision_cases() + vtp_cases() + obj_cases() + stl_cases() +
            text_cases() + extent_cases() + pcd_cases() + path_cases())
