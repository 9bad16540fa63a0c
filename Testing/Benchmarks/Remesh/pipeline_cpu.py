# SPDX-License-Identifier: BSD-3-Clause
"""CPU seconds of vtkSOLTRemesher against Open3D's whole meshing pipeline on the same
points, measured in the same minute. Run with /usr/bin/python3 (Open3D 0.16) and the
build's Python package on PYTHONPATH.

For each POINTS.ply (blue-noise points with their Normals, as `BenchmarkRemesh --save DIR`
writes them: DIR/NAME-points.ply), alternately, --repeat times each:
  - ours: vtkSOLTRemesher (default parameters) on the points and their Normals;
  - Open3D: estimate_normals (16 nearest), orient_normals_consistent_tangent_plane(16),
    create_from_point_cloud_ball_pivoting with radii 1.5 and 3 mean nearest distances
    (compute_nearest_neighbor_distance, inside the timed part), on the points alone.
CPU seconds are the process's (getrusage: user + system, all threads) around each call;
the fastest run of each is reported, and the ratio Open3D / ours. Prints a Markdown table.

    PYTHONPATH=build/vtk/lib/python3.11/site-packages /usr/bin/python3 \\
        Testing/Benchmarks/Remesh/pipeline_cpu.py [--repeat 3] DIR/NAME-points.ply...
"""
import argparse
import os
import resource

import numpy as np
import open3d as o3d
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import solt


def cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def read_points(path):
    reader = vtk.vtkPLYReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def ours(cloud):
    remesher = solt.vtkSOLTRemesher()
    remesher.SetInputData(cloud)
    start = cpu_seconds()
    remesher.Update()
    seconds = cpu_seconds() - start
    return seconds, remesher.GetOutput().GetNumberOfCells(), remesher.GetGenus()


def open3d_pipeline(xyz):
    pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(xyz))
    start = cpu_seconds()
    pcd.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(16))
    pcd.orient_normals_consistent_tangent_plane(16)
    spacing = float(np.mean(pcd.compute_nearest_neighbor_distance()))
    mesh = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(
        pcd, o3d.utility.DoubleVector([1.5 * spacing, 3.0 * spacing]))
    seconds = cpu_seconds() - start
    return seconds, len(mesh.triangles)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("points", nargs="+")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print("| points | ours: vtkSOLTRemesher, CPU s (min of %d) | triangles | "
          "Open3D normals + orientation + BPA, CPU s (min of %d) | triangles | ratio |"
          % (args.repeat, args.repeat))
    print("|---|---:|---:|---:|---:|---:|")
    for path in args.points:
        cloud = read_points(path)
        xyz = vtk_to_numpy(cloud.GetPoints().GetData()).astype(np.float64)
        mine, theirs = [], []
        for _ in range(args.repeat):
            mine.append(ours(cloud))
            theirs.append(open3d_pipeline(xyz))
        best = min(mine)
        peer = min(theirs)
        name = os.path.basename(path).replace("-points.ply", "")
        print("| %s (%d) | %.3f | %d | %.3f | %d | %.1f |" % (
            name, cloud.GetNumberOfPoints(), best[0], best[1], peer[0], peer[1],
            peer[0] / best[0]))


if __name__ == "__main__":
    main()
