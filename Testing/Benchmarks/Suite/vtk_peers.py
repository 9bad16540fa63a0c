"""Benchmark worker for VTK's own point-cloud subsamplers on one data set (the VTK that
runs the suite: ParaView's under pvpython, Debian's python3-vtk9 under python3):

- `vtk-poisson-disk`: vtkPoissonDiskSampler (keeps a subset of the input points, no two
  closer than Radius);
- `vtk-voxel-grid`: vtkVoxelGrid (one averaged point per occupied voxel, leaf size style).

Both take a size, not a count, and only remove points: upsampling targets are reported as
"not applicable". The size is searched (worker_protocol.search_size: counts within 5%
of the target) and every trial is part of the method's time (`search` = the trials
before the final one, `sample` = the final run). Neither needs normals.

    INTERPRETER vtk_peers.py JOB.json   (job: method, input, out_dir, targets)
"""
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from solt_backend import write_points_ply  # noqa: E402
from worker_protocol import RowEmitter, not_applicable, read_job, search_size  # noqa: E402

from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402
from vtkmodules.vtkFiltersPoints import vtkPoissonDiskSampler, vtkVoxelGrid  # noqa: E402
from vtkmodules.vtkIOPLY import vtkPLYReader  # noqa: E402

job = read_job()
method = job["method"]
emitter = RowEmitter()
reader = vtkPLYReader()
reader.SetFileName(job["input"])
reader.Update()
cloud = vtkPolyData()
cloud.SetPoints(reader.GetOutput().GetPoints())  # points only: no faces, no file normals
n_in = cloud.GetNumberOfPoints()
bounds = cloud.GetBounds()
diagonal = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))


def poisson_disk(radius):
    f = vtkPoissonDiskSampler()
    f.SetInputData(cloud)
    f.SetRadius(radius)
    f.Update()
    out = f.GetOutput()
    return out, out.GetNumberOfPoints()


def voxel_grid(leaf):
    f = vtkVoxelGrid()
    f.SetInputData(cloud)
    f.SetConfigurationStyleToLeafSize()
    f.SetLeafSize(leaf, leaf, leaf)
    f.Update()
    out = f.GetOutput()
    return out, out.GetNumberOfPoints()


run, size_name = {"vtk-poisson-disk": (poisson_disk, "radius"),
                  "vtk-voxel-grid": (voxel_grid, "leaf_size")}[method]
for target in job["targets"]:
    if target >= n_in:
        not_applicable(emitter, method, target, "downsampling only")
        continue
    scope = emitter.begin_row()
    trial_times = []

    def timed(size):
        t0 = time.perf_counter()
        result = run(size)
        trial_times.append(time.perf_counter() - t0)
        return result

    size, out, count, trials = search_size(timed, target, diagonal / math.sqrt(target))
    path = os.path.join(job["out_dir"], "%s-%d.ply" % (method, target))
    write_points_ply(out, path)
    stages = {"search": sum(trial_times[:-1]), "sample": trial_times[-1]}
    emitter.emit(method, target, stages, output=path, n_out=count, peak_scope=scope,
                 params={size_name: size, "trials": trials, "tolerance": 0.05})
