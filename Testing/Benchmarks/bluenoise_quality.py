"""Blue-noise quality on one shape: SOLT of a cloud, then Blue Noise
Resampler at a target count for several (CandidateFactor, RelaxationIterations
[, RefinementIterations]) settings, each
measured by Resampling Metrics against a reference (the same file, or --reference MESH.ply).
Run with pvpython and the plugin (ParaView mode):

    VTK_SMP_BACKEND_IN_USE=STDThread pvpython Testing/Benchmarks/bluenoise_quality.py \\
        PLUGIN.so CLOUD.ply TARGET [--reference MESH.ply] FACTOR:RELAX[:REFINE] ...

or with python3 and the `solt` package (VTK mode; PLUGIN is then `vtk`):

    PYTHONPATH=build/vtk/lib/python3.11/site-packages VTK_SMP_BACKEND_IN_USE=STDThread \\
        /usr/bin/python3 Testing/Benchmarks/bluenoise_quality.py vtk CLOUD.ply TARGET ...

e.g. `... SOLTPlugin.so ../shared/data/meshes/bunny.ply 20000 4:0 4:0:0 10:0:0 4:20:0`
(REFINE omitted: the filter's default spacing refinement; 0: the elimination's points).
Prints one line per setting: count, uniformity (%), relative radius, Chamfer (against the
reference's vertices and against its surface), point-to-surface
mean and coverage (% of the reference diagonal), seconds of the resampler.
"""
import sys
import time

args = sys.argv[1:]
reference_path = None
if "--reference" in args:
    i = args.index("--reference")
    reference_path = args[i + 1]
    del args[i:i + 2]
plugin, cloud_path, target, specs = args[0], args[1], int(args[2]), args[3:]


def parse(spec):
    """FACTOR:RELAX[:REFINE] -> (factor, relax, refine or None for the default)."""
    fields = spec.split(":")
    return fields[0], fields[1], int(fields[2]) if len(fields) > 2 else None


def vtk_mode():
    """The same pipeline with the wrapped classes (python3, VTK mode)."""
    import solt
    from vtkmodules.vtkIOPLY import vtkPLYReader

    def reader(path):
        r = vtkPLYReader()
        r.SetFileName(path)
        return r

    cloud = reader(cloud_path)
    reference = reader(reference_path) if reference_path else cloud
    surface = solt.vtkSOLTSurface()
    surface.SetInputConnection(cloud.GetOutputPort())
    surface.Update()
    for spec in specs:
        factor, relax, refine = parse(spec)
        resampler = solt.vtkBlueNoiseResampler()
        resampler.SetInputConnection(surface.GetOutputPort())
        resampler.SetTargetNumberOfPoints(target)
        resampler.SetCandidateFactor(float(factor))
        resampler.SetRelaxationIterations(int(relax))
        if refine is not None:
            resampler.SetRefinementIterations(refine)
        resampler.SetSeed(1)
        t0 = time.time()
        resampler.Update()
        seconds = time.time() - t0
        metrics = solt.vtkResamplingMetrics()
        metrics.SetInputConnection(0, reference.GetOutputPort())
        metrics.SetInputConnection(1, resampler.GetOutputPort())
        metrics.SetComputeVolume(False)
        metrics.Update()
        yield spec, seconds, metrics.GetOutput()


def paraview_mode():
    """The plugin's proxies (pvpython, ParaView mode)."""
    from paraview import servermanager as sm
    from paraview import simple

    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    cloud = simple.PLYReader(FileNames=[cloud_path])
    reference = simple.PLYReader(FileNames=[reference_path]) if reference_path else cloud
    surface = simple.SOLTSurface(Input=cloud)
    for spec in specs:
        factor, relax, refine = parse(spec)
        resampler = simple.BlueNoiseResampler(Input=surface, TargetNumberOfPoints=target,
                                              CandidateFactor=float(factor),
                                              RelaxationIterations=int(relax), Seed=1)
        if refine is not None:
            resampler.RefinementIterations = refine
        t0 = time.time()
        resampler.UpdatePipeline()
        seconds = time.time() - t0
        metrics = simple.ResamplingMetrics(Reference=reference, Result=resampler, ComputeVolume=0)
        yield spec, seconds, sm.Fetch(metrics)
        simple.Delete(metrics)
        simple.Delete(resampler)


for spec, seconds, table in (vtk_mode() if plugin == "vtk" else paraview_mode()):
    factor, relax, refine = parse(spec)
    c = {table.GetColumnName(i): table.GetColumn(i).GetValue(0) for i in range(table.GetNumberOfColumns())}
    print("factor %s relax %s refine %s: points %d uniformity %.2f rho %.3f chamfer%% %.4f surface-chamfer%% %.4f p2s%% %.5f coverage%% %.3f seconds %.2f"
          % (factor, relax, "default" if refine is None else refine, int(c["ResultPoints"]), c["Uniformity"], c["RelativeRadius"],
             c["ChamferDistancePercent"], c["SurfaceChamferDistancePercent"], c["PointToSurfaceMeanPercent"], c["CoveragePercent"], seconds),
          flush=True)
