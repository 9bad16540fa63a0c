"""Benchmark worker for our pipeline on one data set: the SOLT of the input cloud (once,
its time counted in every row), then blue-noise resampling (target-count mode) at each
target count, without relaxation (method `solt`) and with `relaxation` iterations
(method `solt+relax`). Output PLYs hold the resampled points. See worker_protocol.py for
the protocol and the peak-memory rule.

    pvpython solt_worker.py JOB.json          (ParaView mode: job backend "paraview")
    /usr/bin/python3 solt_worker.py JOB.json  (VTK mode: job backend "vtk", solt on PYTHONPATH)
"""
import gc
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from solt_backend import make_backend, write_points_ply  # noqa: E402
from worker_protocol import RowEmitter, read_job  # noqa: E402

job = read_job()
backend = make_backend(job["backend"], job.get("plugin"))
emitter = RowEmitter()
handle, stages = backend.solt_surface(job["input"])
emitter.add_shared(stages)
variants = [("solt", 0)]
if job.get("relaxation", 0) > 0:
    variants.append(("solt+relax", int(job["relaxation"])))
for target in job["targets"]:
    for method, iterations in variants:
        params = {"mode": "blue noise (target count)", "relaxation_iterations": iterations,
                  "seed": job.get("seed", 1), "neighbors": 16, "backend": backend.name}
        scope = emitter.begin_row()
        points, row_stages = backend.resample(handle, target, iterations, job.get("seed", 1))
        path = os.path.join(job["out_dir"], "%s-%d.ply" % (method.replace("+", "-"), target))
        n_out = points.GetNumberOfPoints()
        write_points_ply(points, path)
        del points
        gc.collect()
        emitter.emit(method, target, row_stages, output=path, n_out=n_out, params=params,
                     peak_scope=scope)
