"""Peer for the SOLT benchmark: Open3D (Debian python3-open3d 0.16.1) Poisson surface
reconstruction from the same unoriented cloud, including the normal estimation and
orientation it needs (SOLT needs neither). Run with /usr/bin/python3.

    /usr/bin/python3 open3d_poisson.py FILE.ply [--depth 9] [--threads N]

Prints: `open3d_poisson FILE points normals_s orient_s poisson_s total_s triangles`.
The Open3D steps are the benchmark suite's (Suite/open3d_peers.py), so both benchmarks
time the same calls.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "Suite"))
from open3d_peers import estimate_oriented_normals, load_unoriented_cloud, poisson_mesh  # noqa: E402

args = sys.argv[1:]
depth = 9
if "--depth" in args:
    depth = int(args[args.index("--depth") + 1])
path = args[0]

pcd = load_unoriented_cloud(path)
stages = estimate_oriented_normals(pcd, 16)
out, poisson_s = poisson_mesh(pcd, depth)
print("open3d_poisson %s %d %.3f %.3f %.3f %.3f %d" % (
    os.path.basename(path), len(pcd.points), stages["normals"], stages["orientation"],
    poisson_s, stages["normals"] + stages["orientation"] + poisson_s, len(out.triangles)))
