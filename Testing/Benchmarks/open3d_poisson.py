"""Peer for the SOLT benchmark: Open3D (Debian python3-open3d 0.16.1) Poisson surface
reconstruction from the same unoriented cloud, including the normal estimation and
orientation it needs (SOLT needs neither). Run with /usr/bin/python3.

    /usr/bin/python3 open3d_poisson.py FILE.ply [--depth 9] [--threads N]

Prints: `open3d_poisson FILE points normals_s orient_s poisson_s total_s triangles`.
"""
import os
import sys
import time

args = sys.argv[1:]
depth = 9
if "--depth" in args:
    depth = int(args[args.index("--depth") + 1])
path = args[0]

import open3d as o3d  # noqa: E402

mesh = o3d.io.read_triangle_mesh(path)
pcd = o3d.geometry.PointCloud(mesh.vertices)
if len(pcd.points) == 0:
    pcd = o3d.io.read_point_cloud(path)
pcd.normals = o3d.utility.Vector3dVector()
t0 = time.perf_counter()
pcd.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(knn=16))
t1 = time.perf_counter()
pcd.orient_normals_consistent_tangent_plane(16)
t2 = time.perf_counter()
out, _ = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(pcd, depth=depth)
t3 = time.perf_counter()
print("open3d_poisson %s %d %.3f %.3f %.3f %.3f %d" % (
    os.path.basename(path), len(pcd.points), t1 - t0, t2 - t1, t3 - t2, t3 - t0,
    len(out.triangles)))
