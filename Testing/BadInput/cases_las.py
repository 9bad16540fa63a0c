# SPDX-License-Identifier: BSD-3-Clause
"""Catalogue cases of .las inputs (vtkSOLTLASReader through solt-resample, docs/las.md):
each malformed file fails with exit 1 and one line naming it and saying why, nothing
written (NaN/Inf GPS times included)."""
import os
import sys

import numpy as np

from catalogue import Case
from cases_readers import _error

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Cli"))
from las_bytes import las_bytes  # noqa: E402

UTM = np.array([640000.0, 5100000.0, 0.0])


def _plane(n=400):
    xy = np.random.default_rng(11).random((n, 2)) * 50.0
    return np.column_stack([xy, 10.0 + 0.1 * xy[:, 0]]) + UTM


def _las(**lie):
    return lambda: las_bytes(_plane(), [0.01] * 3, UTM, 3, 2, **lie)


def cases():
    good = _las()()
    gps_nan = np.full(400, np.nan)

    return [
        _error("las_truncated", "cut.las", lambda: good[:len(good) - 17],
               says="but the file has"),
        _error("las_truncated_header", "short.las", lambda: good[:200], says="too short"),
        _error("las_count_beyond_size", "count.las", _las(point_count=401),
               says="401 points"),
        _error("las_unknown_point_format", "fmt42.las", _las(format_byte=42),
               says="point format 42"),
        _error("las_compressed_bit", "packed.las", _las(format_byte=3 | 0x80), says="laszip"),
        _error("las_zero_scale", "scale0.las", _las(scale_override=[0.01, 0.0, 0.01]),
               says="scale"),
        _error("las_nan_gps_times", "gps.las",
               lambda: las_bytes(_plane(), [0.01] * 3, UTM, 3, 2, gps=gps_nan),
               says="400 NaN/Inf GPS times"),
        Case("las_laz_extension", _laz, code=2, outputs=["out.xyz"], protect=["in.laz"],
             names="in.laz"),
    ]


def _laz(work):
    with open(os.path.join(work, "in.laz"), "wb") as out:
        out.write(las_bytes(_plane(), [0.01] * 3, UTM, 3, 2, format_byte=3 | 0x80))
    return ["in.laz", "out.xyz"]
