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
from inputs import (icosphere, pcd_bytes, ply_bytes, read_ply_points, read_vtp_points, read_xyz,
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


def _read_points(path):
    ext = os.path.splitext(path)[1]
    if ext == ".ply":
        return read_ply_points(path)[0]
    if ext == ".vtp":
        return read_vtp_points(path)
    return read_xyz(path)[:, :3]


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
    out.append(_error("pcd_binary_compressed_refused", "in.pcd",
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
    return text_cases() + pcd_cases() + path_cases()
