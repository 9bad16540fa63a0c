# SPDX-License-Identifier: BSD-3-Clause
"""A small ASPRS LAS writer and header/record parser (struct + numpy, no LAS library), for
the CLI tests and the bad-input catalogue. Offsets follow the LAS 1.4 R15 specification:
the 1.2 header is 227 bytes, 1.4 adds the waveform start (235), the EVLR start and count
and the 64-bit point counts (375).

    las_bytes(xyz, scale, offset, fmt=3, minor=2, classes=None, ...) -> bytes
    read_las(path or bytes) -> dict(header fields, "xyz" absolute, "classification", ...)
"""
import struct

import numpy as np

RECORD = {0: 20, 1: 28, 2: 26, 3: 34, 6: 30, 7: 36}


def las_bytes(xyz, scale, offset, fmt=3, minor=2, classes=None, intensity=None, gps=None,
              point_count=None, format_byte=None, scale_override=None, vlrs=()):
    """LAS 1.`minor` (2 or 4) of format `fmt` (0-3, 6, 7). xyz: (n, 3) absolute coordinates,
    stored as round((xyz - offset) / scale). vlrs: (user id, record id, payload bytes)
    written after the header. point_count / format_byte / scale_override write a header
    that lies (for the bad-input cases); the records are the true ones."""
    xyz = np.asarray(xyz, float)
    n = len(xyz)
    scale, offset = np.asarray(scale, float), np.asarray(offset, float)
    rounded = np.round((xyz - offset) / scale)
    if np.any(np.abs(rounded) > 2 ** 31 - 1):
        raise ValueError("coordinates do not fit int32 with this scale and offset")
    ints = rounded.astype("<i4")
    stored = ints * scale + offset
    classes = np.zeros(n, np.uint8) if classes is None else np.asarray(classes, np.uint8)
    intensity = np.zeros(n, np.uint16) if intensity is None else np.asarray(intensity, np.uint16)
    gps = np.zeros(n) if gps is None else np.asarray(gps, float)
    header_size = 227 if minor == 2 else 375
    length = RECORD[fmt]
    counts = [int(np.sum(np.ones(n)))] + [0] * 4  # every point: return 1 of 1
    legacy = n if fmt <= 5 else 0
    h = bytearray(header_size)
    h[0:4] = b"LASF"
    struct.pack_into("<BB", h, 24, 1, minor)
    h[26:58] = b"solt cli test".ljust(32, b"\0")
    h[58:90] = b"las_bytes.py".ljust(32, b"\0")
    records = b"".join(struct.pack("<H16sHH32s", 0, user.encode(), rid, len(data), b"")
                       + data for user, rid, data in vlrs)
    struct.pack_into("<HIIBH", h, 94, header_size, header_size + len(records), len(vlrs),
                     fmt if format_byte is None else format_byte, length)
    struct.pack_into("<I5I", h, 107, legacy if point_count is None else point_count,
                     *(counts if fmt <= 5 else [0] * 5))
    struct.pack_into("<3d", h, 131, *(scale if scale_override is None else scale_override))
    struct.pack_into("<3d", h, 155, *offset)
    lo, hi = stored.min(0), stored.max(0)
    struct.pack_into("<6d", h, 179, hi[0], lo[0], hi[1], lo[1], hi[2], lo[2])
    if minor == 4:
        struct.pack_into("<QQIQ", h, 227, 0, 0, 0, n if point_count is None else point_count)
        struct.pack_into("<15Q", h, 255, n, *([0] * 14))
    rec = np.zeros((n, length), np.uint8)
    rec[:, 0:12] = ints.view(np.uint8).reshape(n, 12)
    rec[:, 12:14] = intensity.astype("<u2").view(np.uint8).reshape(n, 2)
    if fmt <= 5:
        rec[:, 14] = 1 | (1 << 3)  # return 1 of 1
        rec[:, 15] = classes & 31
        if fmt in (1, 3):
            rec[:, 20:28] = gps.astype("<f8").view(np.uint8).reshape(n, 8)
    else:
        rec[:, 14] = 1 | (1 << 4)
        rec[:, 16] = classes
        rec[:, 22:30] = gps.astype("<f8").view(np.uint8).reshape(n, 8)
    return bytes(h) + records + rec.tobytes()


def read_las(source):
    """The header fields, the VLRs (user id, record id, payload), and per point the absolute
    coordinates and the classification;
    raises ValueError when the point count disagrees with the file size."""
    data = source if isinstance(source, (bytes, bytearray)) else open(source, "rb").read()
    if data[:4] != b"LASF":
        raise ValueError("no LASF signature")
    major, minor = struct.unpack_from("<BB", data, 24)
    header_size, offset_points, vlrs, fmt, length = struct.unpack_from("<HIIBH", data, 94)
    count = struct.unpack_from("<I", data, 107)[0]
    if minor >= 4:
        count = struct.unpack_from("<Q", data, 247)[0] or count
    scale = np.array(struct.unpack_from("<3d", data, 131))
    offset = np.array(struct.unpack_from("<3d", data, 155))
    maxx, minx, maxy, miny, maxz, minz = struct.unpack_from("<6d", data, 179)
    evlr_start = struct.unpack_from("<Q", data, 235)[0] if minor >= 4 else 0
    end = offset_points + count * length
    if end > len(data) or (evlr_start == 0 and end != len(data)):
        raise ValueError("%d points of %d bytes from %d: %d bytes, the file has %d"
                         % (count, length, offset_points, end, len(data)))
    rec = np.frombuffer(data, np.uint8, count * length, offset_points).reshape(count, length)
    ints = rec[:, 0:12].copy().view("<i4").reshape(count, 3)
    base = fmt & 0x3F
    records, at = [], header_size
    for _ in range(vlrs):
        user, rid, size = struct.unpack_from("<16sHH", data, at + 2)
        records.append((user.split(b"\0")[0].decode(), rid, data[at + 54:at + 54 + size]))
        at += 54 + size
    return {"records": records, "global_encoding": struct.unpack_from("<H", data, 6)[0],"version": (major, minor), "format": base, "record_length": length,
            "count": count, "scale": scale, "offset": offset, "vlrs": vlrs,
            "bounds_min": np.array([minx, miny, minz]), "bounds_max": np.array([maxx, maxy, maxz]),
            "xyz": ints * scale + offset, "ints": ints,
            "classification": rec[:, 16] if base >= 6 else rec[:, 15] & 31}
