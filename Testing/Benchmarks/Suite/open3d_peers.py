"""Open3D peers (Debian python3-open3d 0.16.1, run with /usr/bin/python3) on one data set,
and the Open3D steps the project's other benchmark scripts share (open3d_poisson.py).

Every peer starts, like SOLT, from the unoriented points (file normals and faces are
dropped). Families (one worker process each; `job["method"]`):

- `open3d-poisson`: estimate_normals (kNN 16) + orient_normals_consistent_tangent_plane(16)
  + create_from_point_cloud_poisson(depth) + removal of the vertices whose density is below
  the 1% quantile (Open3D's documented clean-up of Poisson's closing sheets); these stages
  are shared, then per target two rows:
  - `open3d-poisson`: sample_points_uniformly(target) of that mesh (the reconstruction is
    measured through an area-uniform sampling at our count, not through its marching-cubes
    vertices, whose count depends on the depth only);
  - `open3d-poisson-disk`: sample_points_poisson_disk(target) of the same mesh (Open3D's
    blue noise needs a mesh; from a cloud, this Poisson mesh is the one it gets).
- `open3d-ball-pivoting`: the same normals + orientation, compute_nearest_neighbor_distance,
  create_from_point_cloud_ball_pivoting(radii = [3, 6] x mean neighbour distance), then per
  target sample_points_uniformly(target) of its mesh (its vertices are the input points).
- `open3d-voxel`: voxel_down_sample, voxel size searched for the target count (within 5%,
  every trial timed); downsampling only, no normals.

    /usr/bin/python3 open3d_peers.py JOB.json   (job: method, input, out_dir, targets, depth)
"""
import os
import sys
import time


def load_unoriented_cloud(path):
    """The points of a PLY mesh or cloud as an open3d PointCloud without normals."""
    import open3d as o3d
    mesh = o3d.io.read_triangle_mesh(path)
    pcd = o3d.geometry.PointCloud(mesh.vertices)
    if len(pcd.points) == 0:
        pcd = o3d.geometry.PointCloud(o3d.io.read_point_cloud(path).points)
    return pcd


def estimate_oriented_normals(pcd, knn=16):
    """Normals as Open3D needs them for reconstruction. Returns {stage: seconds}."""
    import open3d as o3d
    t0 = time.perf_counter()
    pcd.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(knn=knn))
    t1 = time.perf_counter()
    pcd.orient_normals_consistent_tangent_plane(knn)
    t2 = time.perf_counter()
    return {"normals": t1 - t0, "orientation": t2 - t1}


def poisson_mesh(pcd, depth=9, density_quantile=None):
    """Screened Poisson; optionally drops vertices below a density quantile.
    Returns (mesh, seconds)."""
    import numpy as np
    import open3d as o3d
    t0 = time.perf_counter()
    mesh, densities = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(pcd, depth=depth)
    if density_quantile is not None and len(mesh.vertices) > 0:
        densities = np.asarray(densities)
        mesh.remove_vertices_by_mask(densities < np.quantile(densities, density_quantile))
    return mesh, time.perf_counter() - t0


def write_points(pcd, path):
    import open3d as o3d
    bare = o3d.geometry.PointCloud(pcd.points)
    if not o3d.io.write_point_cloud(path, bare, write_ascii=False):
        raise RuntimeError("could not write %s" % path)


def main():
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from worker_protocol import RowEmitter, not_applicable, read_job, search_size
    import numpy as np
    import open3d as o3d

    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    job = read_job()
    family = job["method"]
    emitter = RowEmitter()
    pcd = load_unoriented_cloud(job["input"])
    n_in = len(pcd.points)

    def out_path(method, target):
        return os.path.join(job["out_dir"], "%s-%d.ply" % (method, target))

    def sample_rows(mesh, rows, common):
        for target in job["targets"]:
            for method, sampler in rows:
                if len(mesh.triangles) == 0:
                    emitter.emit(method, target, {}, status="failed: empty mesh",
                                 params=common, needs_normals=True)
                    continue
                scope = emitter.begin_row()
                t0 = time.perf_counter()
                points = sampler(mesh, target)
                seconds = time.perf_counter() - t0
                write_points(points, out_path(method, target))
                emitter.emit(method, target, {"sample": seconds}, output=out_path(method, target),
                             n_out=len(points.points), params=common, needs_normals=True,
                             peak_scope=scope)

    uniform = lambda mesh, n: mesh.sample_points_uniformly(number_of_points=int(n))  # noqa: E731
    disk = lambda mesh, n: mesh.sample_points_poisson_disk(number_of_points=int(n))  # noqa: E731
    if family == "open3d-poisson":
        depth = int(job.get("depth", 9))
        shared = estimate_oriented_normals(pcd, 16)
        mesh, shared["poisson"] = poisson_mesh(pcd, depth, density_quantile=0.01)
        emitter.add_shared(shared)
        common = {"knn": 16, "depth": depth, "density_quantile": 0.01,
                  "mesh_vertices": len(mesh.vertices), "mesh_triangles": len(mesh.triangles)}
        sample_rows(mesh, [("open3d-poisson", uniform), ("open3d-poisson-disk", disk)], common)
    elif family == "open3d-ball-pivoting":
        shared = estimate_oriented_normals(pcd, 16)
        t0 = time.perf_counter()
        spacing = float(np.mean(pcd.compute_nearest_neighbor_distance()))
        radii = [3.0 * spacing, 6.0 * spacing]
        mesh = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(
            pcd, o3d.utility.DoubleVector(radii))
        shared["ball_pivoting"] = time.perf_counter() - t0
        emitter.add_shared(shared)
        common = {"knn": 16, "radii": radii, "mesh_triangles": len(mesh.triangles)}
        sample_rows(mesh, [("open3d-ball-pivoting", uniform)], common)
    elif family == "open3d-voxel":
        extent = np.asarray(pcd.get_max_bound()) - np.asarray(pcd.get_min_bound())
        diagonal = float(np.linalg.norm(extent))
        for target in job["targets"]:
            if target >= n_in:
                not_applicable(emitter, family, target, "downsampling only")
                continue
            scope = emitter.begin_row()
            times = []

            def run(size):
                t0 = time.perf_counter()
                out = pcd.voxel_down_sample(size)
                times.append(time.perf_counter() - t0)
                return out, len(out.points)

            size, out, count, trials = search_size(run, target, diagonal / np.sqrt(target))
            write_points(out, out_path(family, target))
            emitter.emit(family, target, {"search": sum(times[:-1]), "sample": times[-1]},
                         output=out_path(family, target), n_out=count, peak_scope=scope,
                         params={"voxel_size": float(size), "trials": trials, "tolerance": 0.05})
    else:
        raise SystemExit("open3d_peers.py: unknown method %r" % family)


if __name__ == "__main__":
    main()
