"""NumPy in, NumPy out: resample an (N, 3) point array with SOLT.

A seeded random point cloud on a torus (or the vertices of a PLY file) goes through
vtkSOLTSurface (local Delaunay fans, PCA normals) and vtkBlueNoiseResampler (an exact
number of blue-noise points on that surface); the new points and their normals come back
as NumPy arrays, and vtkResamplingMetrics measures them against the input.

VTK mode (Debian's python3-vtk9 and SOLT's Python package `solt`)::

    PYTHONPATH=build/vtk/lib/python3.11/site-packages /usr/bin/python3 \
        Examples/Python/numpy_resample.py [--points N] [--target M] [--ply FILE]

It also runs under pvpython (ParaView mode: the same filters come from the SOLT plugin,
``--plugin build/paraview/lib/paraview-5.11/plugins/SOLTPlugin/SOLTPlugin.so``).
Exit status 1 when the result is not what the filters promise (an exact count, points on
the torus), so the example doubles as a test.
"""
import argparse
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

TORUS_R, TORUS_r = 1.0, 0.35


def solt_filters(plugin):
    """The three SOLT algorithms as plain VTK objects.

    VTK mode: the wrapped classes of the `solt` package. pvpython: the plugin's proxies'
    VTK objects (the builtin session runs them in this process); their properties are
    then set through the proxy, so both paths share one `configure` call below.
    """
    try:
        import solt  # VTK mode
    except ImportError:
        solt = None
    if solt is not None:
        surface, resampler, metrics = (solt.vtkSOLTSurface(), solt.vtkBlueNoiseResampler(),
                                       solt.vtkResamplingMetrics())

        def configure(target, seed):
            surface.SetNumberOfNeighbors(16)
            resampler.SetSamplingModeToBlueNoiseCount()
            resampler.SetTargetNumberOfPoints(target)
            resampler.SetRelaxationIterations(5)
            resampler.SetSeed(seed)
        return surface, resampler, metrics, configure

    if not plugin:
        sys.exit("error: no `solt` module (VTK mode) and no --plugin SOLTPlugin.so (pvpython)")
    from paraview import simple
    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    # Proxies are created connected (to an empty producer) so that ParaView does not
    # report unconnected inputs; the VTK objects' inputs are replaced below.
    producer = simple.PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(vtkPolyData())
    surface = simple.SOLTSurface(Input=producer)
    resampler = simple.BlueNoiseResampler(Input=surface)
    proxies = (surface, resampler, simple.ResamplingMetrics(Reference=producer, Result=resampler))

    def configure(target, seed):
        proxies[0].NumberOfNeighbors = 16
        proxies[1].SamplingMode = "Blue Noise (Target Count)"
        proxies[1].TargetNumberOfPoints = target
        proxies[1].RelaxationIterations = 5
        proxies[1].Seed = seed
        for p in proxies:
            p.UpdateVTKObjects()
    return tuple(p.GetClientSideObject() for p in proxies) + (configure,)


def torus_cloud(n, seed):
    """n points uniformly distributed by area on a torus (rejection sampling)."""
    rng = np.random.default_rng(seed)
    out = np.empty((0, 3))
    while len(out) < n:
        u, v, w = rng.random((3, 2 * n))
        u, v = 2 * np.pi * u, 2 * np.pi * v
        keep = w < (TORUS_R + TORUS_r * np.cos(v)) / (TORUS_R + TORUS_r)  # area density
        u, v = u[keep], v[keep]
        ring = TORUS_R + TORUS_r * np.cos(v)
        out = np.vstack([out, np.column_stack([ring * np.cos(u), ring * np.sin(u),
                                               TORUS_r * np.sin(v)])])
    return out[:n]


def to_polydata(xyz):
    """(N, 3) array -> vtkPolyData with those points (no cells: SOLT ignores them)."""
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float64), deep=True))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    return cloud


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--points", type=int, default=4000, help="input cloud size (torus)")
    parser.add_argument("--target", type=int, default=2500, help="output point count")
    parser.add_argument("--ply", help="use this PLY file's vertices instead of the torus")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--plugin", help="SOLTPlugin.so (pvpython only)")
    args = parser.parse_args()

    if args.ply:
        from vtkmodules.vtkIOPLY import vtkPLYReader
        reader = vtkPLYReader()
        reader.SetFileName(args.ply)
        reader.Update()
        if not reader.GetOutput().GetNumberOfPoints():
            sys.exit("error: no points read from %s" % args.ply)
        xyz = vtk_to_numpy(reader.GetOutput().GetPoints().GetData()).astype(np.float64)
    else:
        xyz = torus_cloud(args.points, args.seed)

    surface, resampler, metrics, configure = solt_filters(args.plugin)
    configure(args.target, args.seed)
    cloud = to_polydata(xyz)
    surface.SetInputData(cloud)
    resampler.SetInputConnection(surface.GetOutputPort())
    resampler.Update()
    result = resampler.GetOutput()
    if result.GetNumberOfPoints() == 0:
        sys.exit("error: the resampler produced no points")
    new_xyz = vtk_to_numpy(result.GetPoints().GetData())            # (M, 3)
    normals = vtk_to_numpy(result.GetPointData().GetArray("Normals"))  # (M, 3)

    metrics.SetInputData(0, cloud)
    metrics.SetInputConnection(1, resampler.GetOutputPort())
    metrics.Update()
    table = metrics.GetOutputDataObject(0)
    metric = lambda name: table.GetColumnByName(name).GetValue(0)

    print("input  %s %d points" % (xyz.shape, len(xyz)))
    print("SOLT   %d triangles" % surface.GetOutput().GetNumberOfCells())
    print("output %s points, normals %s" % (new_xyz.shape, normals.shape))
    print("Chamfer distance %.3g%% of the diagonal, uniformity %.1f%%"
          % (metric("ChamferDistancePercent"), metric("Uniformity")))

    ok = new_xyz.shape == (args.target, 3) and normals.shape == (args.target, 3)
    if not args.ply:
        # Distance of each new point to the exact torus, relative to the tube radius.
        ring = np.hypot(new_xyz[:, 0], new_xyz[:, 1]) - TORUS_R
        off = np.abs(np.hypot(ring, new_xyz[:, 2]) - TORUS_r) / TORUS_r
        unit = np.abs(np.linalg.norm(normals, axis=1) - 1.0).max()
        print("distance to the torus: mean %.2f%%, max %.2f%% of the tube radius; "
              "normals unit to %.1e" % (100 * off.mean(), 100 * off.max(), unit))
        ok = ok and off.mean() < 0.02 and off.max() < 0.15 and unit < 1e-3
    print("ok" if ok else "FAILED: expected %d points on the surface" % args.target)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
