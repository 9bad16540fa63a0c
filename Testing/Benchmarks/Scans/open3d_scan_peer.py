# SPDX-License-Identifier: BSD-3-Clause
"""Open3D's scan pipeline as the scan benchmark's peer (Debian python3-open3d 0.16.1, run
with /usr/bin/python3): remove_statistical_outlier(nb_neighbors, std_ratio) on the
unoriented points, then the suite's normal estimation + orientation (kNN 16) and screened
Poisson (depth 9, vertices below the 1% density quantile removed: Open3D's documented
clean-up of the closing sheets), then sample_points_poisson_disk(target) of that mesh.
The Open3D steps after the outlier removal are Suite/open3d_peers.py's, so every benchmark
times the same calls.

    /usr/bin/python3 open3d_scan_peer.py JOB.json
      job: input, output (PLY of the samples), inliers (JSON: ids kept by the outlier
      removal), target, nb_neighbors (20), std_ratio (2.0), knn (16), depth (9),
      density_quantile (0.01)

Prints one `ROW {json}` line (Suite/worker_protocol.py): stages `outlier_removal`,
`normals`, `orientation`, `poisson`, `sample` in seconds, n_out, params.
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Suite"))
from open3d_peers import (estimate_oriented_normals, load_unoriented_cloud,  # noqa: E402
                          poisson_mesh, write_points)
from worker_protocol import RowEmitter, read_job  # noqa: E402


def main():
    import open3d as o3d
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    job = read_job()
    emitter = RowEmitter()
    pcd = load_unoriented_cloud(job["input"])
    nb, ratio = int(job.get("nb_neighbors", 20)), float(job.get("std_ratio", 2.0))
    knn, depth = int(job.get("knn", 16)), int(job.get("depth", 9))
    quantile = float(job.get("density_quantile", 0.01))
    scope = emitter.begin_row()
    t0 = time.perf_counter()
    pcd, inliers = pcd.remove_statistical_outlier(nb_neighbors=nb, std_ratio=ratio)
    stages = {"outlier_removal": time.perf_counter() - t0}
    with open(job["inliers"], "w") as f:
        json.dump([int(i) for i in inliers], f)
    stages.update(estimate_oriented_normals(pcd, knn))
    mesh, stages["poisson"] = poisson_mesh(pcd, depth, density_quantile=quantile)
    params = {"nb_neighbors": nb, "std_ratio": ratio, "knn": knn, "depth": depth,
              "density_quantile": quantile, "mesh_triangles": len(mesh.triangles)}
    if len(mesh.triangles) == 0:
        emitter.emit("open3d", job["target"], stages, status="failed: empty mesh", params=params)
        return
    t0 = time.perf_counter()
    samples = mesh.sample_points_poisson_disk(number_of_points=int(job["target"]))
    stages["sample"] = time.perf_counter() - t0
    write_points(samples, job["output"])
    emitter.emit("open3d", job["target"], stages, output=job["output"],
                 n_out=len(samples.points), params=params, needs_normals=True,
                 peak_scope=scope)


if __name__ == "__main__":
    main()
