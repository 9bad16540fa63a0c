"""Peer for the blue-noise benchmark: Open3D's sample_points_poisson_disk
(Debian python3-open3d 0.16.1; Yuksel's sample elimination from an init_factor 5 uniform
sampling) on the ground-truth mesh of the same shape. Open3D's blue noise needs a mesh; it
gets the real one here (no reconstruction time counted), SOLT gets only the vertices.
Run with /usr/bin/python3.

    /usr/bin/python3 open3d_poisson_disk.py MESH.ply N [N ...]

Prints one line per N: `open3d_poisson_disk MESH N seconds points`.
"""
import os
import sys
import time

import open3d as o3d

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
path = sys.argv[1]
mesh = o3d.io.read_triangle_mesh(path)
if len(mesh.triangles) == 0:
    sys.exit("open3d_poisson_disk: %s has no triangles" % path)
for n in (int(a) for a in sys.argv[2:]):
    t0 = time.perf_counter()
    points = mesh.sample_points_poisson_disk(number_of_points=n)
    seconds = time.perf_counter() - t0
    print("open3d_poisson_disk %s %d %.3f %d" % (os.path.basename(path), n, seconds, len(points.points)), flush=True)
