"""Blue-noise quality on one shape (issue 4's figures): SOLT of a cloud, then Blue Noise
Resampler at a target count for several (CandidateFactor, RelaxationIterations) pairs, each
measured by Resampling Metrics against a reference (the same file, or --reference MESH.ply).
Run with pvpython and the plugin (ParaView mode):

    VTK_SMP_BACKEND_IN_USE=STDThread pvpython Testing/Benchmarks/bluenoise_quality.py \\
        PLUGIN.so CLOUD.ply TARGET [--reference MESH.ply] FACTOR:RELAX [FACTOR:RELAX ...]

e.g. `... SOLTPlugin.so ../shared/data/meshes/bunny.ply 20000 4:0 10:0 4:20 4:50`.
Prints one line per pair: count, uniformity (%), relative radius, Chamfer, point-to-surface
mean and coverage (% of the reference diagonal), seconds of the resampler.
"""
import sys
import time

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403 (the plugin adds its filters here)

args = sys.argv[1:]
reference_path = None
if "--reference" in args:
    i = args.index("--reference")
    reference_path = args[i + 1]
    del args[i:i + 2]
plugin, cloud_path, target, specs = args[0], args[1], int(args[2]), args[3:]
LoadPlugin(plugin, remote=False, ns=globals())
cloud = PLYReader(FileNames=[cloud_path])
reference = PLYReader(FileNames=[reference_path]) if reference_path else cloud
surface = SOLTSurface(Input=cloud)
for spec in specs:
    factor, relax = spec.split(":")
    resampler = BlueNoiseResampler(Input=surface, TargetNumberOfPoints=target,
                                   CandidateFactor=float(factor), RelaxationIterations=int(relax), Seed=1)
    t0 = time.time()
    resampler.UpdatePipeline()
    seconds = time.time() - t0
    metrics = ResamplingMetrics(Reference=reference, Result=resampler, ComputeVolume=0)
    table = sm.Fetch(metrics)
    c = {table.GetColumnName(i): table.GetColumn(i).GetValue(0) for i in range(table.GetNumberOfColumns())}
    print("factor %s relax %s: points %d uniformity %.2f rho %.3f chamfer%% %.4f p2s%% %.5f coverage%% %.3f seconds %.2f"
          % (factor, relax, int(c["ResultPoints"]), c["Uniformity"], c["RelativeRadius"],
             c["ChamferDistancePercent"], c["PointToSurfaceMeanPercent"], c["CoveragePercent"], seconds),
          flush=True)
    Delete(metrics)
    Delete(resampler)
