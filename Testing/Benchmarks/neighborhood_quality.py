"""SOLT neighbourhoods on thin walls and on clouds of uneven density (VTK mode, python3 and
the `solt` package):

    PYTHONPATH=build/vtk/lib/python3.11/site-packages /usr/bin/python3 \\
        Testing/Benchmarks/neighborhood_quality.py sheets [--off]
    ... neighborhood_quality.py density-cloud MESH.ply CLOUD.ply [--points 30000] [--ratio 20]
    ... neighborhood_quality.py holes MESH.ply SOLT.vtp RESAMPLED.ply

`sheets`: analytic thin-walled clouds (two parallel planes, a thin box, a thin-walled
tube; jittered grids of pitch s, fixed seed) at thickness 0.5, 1, 2, 4 x s. Per shape and
ratio it prints the share of SOLT triangles that bridge the wall (vertices on both sides,
away from the rims where the sides legitimately meet), and the point-to-surface distance
(mean, max; % of the bounding-box diagonal, exact analytic distance) of a blue-noise
resampling to the input count. `--off` runs with SheetSeparation off.

`density-cloud`: samples a mesh's triangles, area weighted, with a density that grows
exponentially by `--ratio` along the mesh's x axis (fixed seed), and writes a PLY cloud.

`holes`: against the clean MESH, `Holes` is the share of 200,000 uniform samples of the
mesh (seed 0) farther than 0.5% of the mesh's diagonal from every SOLT triangle (the
surface solt-resample writes with --surface), with the largest such distance; then
vtkResamplingMetrics (reference = the mesh, result = RESAMPLED) gives the coverage and
point-to-surface columns.
"""
import sys

import numpy as np


def polydata_from(xyz):
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float64), deep=True))
    pd = vtkPolyData()
    pd.SetPoints(pts)
    return pd


def points_of(pd):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)


def triangles_of(pd):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    polys = pd.GetPolys()
    if polys.GetNumberOfCells() == 0:
        return np.zeros((0, 3), dtype=np.int64)
    conn = vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64)
    return conn.reshape(-1, 3)


def jittered_grid(nu, nv, rng):
    """nu x nv points of pitch 1 in [0, nu) x [0, nv), each jittered by up to 0.3."""
    u, v = np.meshgrid(np.arange(nu) + 0.5, np.arange(nv) + 0.5, indexing="ij")
    uv = np.stack([u.ravel(), v.ravel()], axis=1)
    return uv + rng.uniform(-0.3, 0.3, uv.shape)


def two_planes(t, rng, n=40):
    """Squares z = 0 and z = t of side n (pitch 1). Labels 0, 1; no rim."""
    a, b = jittered_grid(n, n, rng), jittered_grid(n, n, rng)
    xyz = np.vstack([np.c_[a, np.zeros(len(a))], np.c_[b, np.full(len(b), t)]])
    labels = np.r_[np.zeros(len(a), int), np.ones(len(b), int)]

    def distance(p):
        return np.minimum(np.abs(p[:, 2]), np.abs(p[:, 2] - t))

    def away_from_rim(c):
        return np.ones(len(c), bool)
    return xyz, labels, distance, away_from_rim


def thin_box(t, rng, n=40):
    """The closed box [0, n]^2 x [0, t]: faces z = 0 (label 0), z = t (label 1), rim (2)."""
    a, b = jittered_grid(n, n, rng), jittered_grid(n, n, rng)
    rows = max(0, int(round(t)) - 1)
    rim = []
    for j in range(rows):
        z = t * (j + 1) / (rows + 1)
        s = np.arange(n) + 0.5 + rng.uniform(-0.3, 0.3, n)
        zero, full = np.zeros(n), np.full(n, float(n))
        for x, y in ((s, zero), (s, full), (zero, s), (full, s)):
            rim.append(np.c_[x, y, np.full(n, z)])
    rim = np.vstack(rim) if rim else np.zeros((0, 3))
    xyz = np.vstack([np.c_[a, np.zeros(len(a))], np.c_[b, np.full(len(b), t)], rim])
    labels = np.r_[np.zeros(len(a), int), np.ones(len(b), int), np.full(len(rim), 2)]
    half = np.array([n / 2.0, n / 2.0, t / 2.0])

    def distance(p):
        q = np.abs(p - half) - half
        outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
        inside = np.minimum(q.max(axis=1), 0.0)
        return np.abs(outside + inside)

    def away_from_rim(c):
        return (np.minimum(c[:, 0], n - c[:, 0]) > 1.5) & (np.minimum(c[:, 1], n - c[:, 1]) > 1.5)
    return xyz, labels, distance, away_from_rim


def thin_tube(t, rng, radius=10.0, height=40):
    """Tube of inner radius R and outer radius R + t, height H, with its two annular rims:
    inner wall label 0, outer wall 1, rims 2."""
    walls = []
    for r in (radius, radius + t):
        nu = int(round(2 * np.pi * r))
        g = jittered_grid(nu, height, rng)
        phi = g[:, 0] * 2 * np.pi / nu
        walls.append(np.c_[r * np.cos(phi), r * np.sin(phi), g[:, 1]])
    rims = []
    rows = max(0, int(round(t)) - 1)
    for j in range(rows):
        r = radius + t * (j + 1) / (rows + 1)
        nu = int(round(2 * np.pi * r))
        phi = (np.arange(nu) + rng.uniform(-0.3, 0.3, nu)) * 2 * np.pi / nu
        for z in (0.0, float(height)):
            rims.append(np.c_[r * np.cos(phi), r * np.sin(phi), np.full(nu, z)])
    rims = np.vstack(rims) if rims else np.zeros((0, 3))
    xyz = np.vstack(walls + [rims])
    labels = np.r_[np.zeros(len(walls[0]), int), np.ones(len(walls[1]), int),
                   np.full(len(rims), 2)]

    def distance(p):
        r = np.hypot(p[:, 0], p[:, 1])
        q = np.c_[np.abs(r - (radius + t / 2.0)) - t / 2.0, np.abs(p[:, 2] - height / 2.0) - height / 2.0]
        outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
        inside = np.minimum(q.max(axis=1), 0.0)
        return np.abs(outside + inside)

    def away_from_rim(c):
        return np.minimum(c[:, 2], height - c[:, 2]) > 1.5
    return xyz, labels, distance, away_from_rim


def sheets(separation):
    import solt
    shapes = (("two planes", two_planes), ("thin box", thin_box), ("thin tube", thin_tube))
    print("shape        t/s   points  triangles  bridging%  p2s_mean%  p2s_max%")
    for name, make in shapes:
        for ratio in (0.5, 1.0, 2.0, 4.0):
            rng = np.random.default_rng(7)
            xyz, labels, distance, away = make(ratio, rng)
            cloud = polydata_from(xyz)
            surface = solt.vtkSOLTSurface()
            if hasattr(surface, "SetSheetSeparation"):  # absent before the option existed
                surface.SetSheetSeparation(separation)
            surface.SetInputData(cloud)
            surface.Update()
            tris = triangles_of(surface.GetOutput())
            lab = labels[tris]
            both = ((lab == 0).any(axis=1) & (lab == 1).any(axis=1))
            bridging = both & away(xyz[tris].mean(axis=1))
            resampler = solt.vtkBlueNoiseResampler()
            resampler.SetInputConnection(surface.GetOutputPort())
            resampler.SetTargetNumberOfPoints(len(xyz))
            resampler.SetSeed(1)
            resampler.Update()
            d = distance(points_of(resampler.GetOutput()))
            diag = np.linalg.norm(xyz.max(axis=0) - xyz.min(axis=0))
            print("%-11s %4.1f %8d %10d %10.2f %10.4f %9.3f" % (
                name, ratio, len(xyz), len(tris), 100.0 * bridging.sum() / max(1, len(tris)),
                100.0 * d.mean() / diag, 100.0 * d.max() / diag))


def read_ply(path):
    from vtkmodules.vtkIOPLY import vtkPLYReader
    reader = vtkPLYReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def density_cloud(mesh_path, out_path, points, ratio):
    from vtkmodules.vtkIOPLY import vtkPLYWriter
    mesh = read_ply(mesh_path)
    xyz, tris = points_of(mesh), triangles_of(mesh)
    a, b, c = xyz[tris[:, 0]], xyz[tris[:, 1]], xyz[tris[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    x = (a[:, 0] + b[:, 0] + c[:, 0]) / 3.0
    s = (x - xyz[:, 0].min()) / (xyz[:, 0].max() - xyz[:, 0].min())
    weight = area * ratio ** s  # density 1 at min x, `ratio` at max x, smooth
    rng = np.random.default_rng(20)
    pick = rng.choice(len(tris), size=points, p=weight / weight.sum())
    r1, r2 = np.sqrt(rng.random(points)), rng.random(points)
    p = ((1 - r1)[:, None] * a[pick] + (r1 * (1 - r2))[:, None] * b[pick] +
         (r1 * r2)[:, None] * c[pick])
    writer = vtkPLYWriter()
    writer.SetFileName(out_path)
    writer.SetInputData(polydata_from(p))
    writer.SetFileTypeToBinary()
    writer.Write()
    print("wrote %d points to %s (density ratio %g along x)" % (points, out_path, ratio))


def surface_samples(mesh, n, seed):
    xyz, tris = points_of(mesh), triangles_of(mesh)
    a, b, c = xyz[tris[:, 0]], xyz[tris[:, 1]], xyz[tris[:, 2]]
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(tris), size=n, p=area / area.sum())
    r1, r2 = np.sqrt(rng.random(n)), rng.random(n)
    return ((1 - r1)[:, None] * a[pick] + (r1 * (1 - r2))[:, None] * b[pick] +
            (r1 * r2)[:, None] * c[pick])


def holes(mesh_path, solt_path, resampled_path):
    import solt
    from vtkmodules.vtkCommonDataModel import vtkStaticCellLocator, vtkGenericCell
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.vtkCommonCore import reference
    mesh = read_ply(mesh_path)
    r = vtkXMLPolyDataReader()
    r.SetFileName(solt_path)
    r.Update()
    surface = r.GetOutput()
    xyz = points_of(mesh)
    diag = np.linalg.norm(xyz.max(axis=0) - xyz.min(axis=0))
    loc = vtkStaticCellLocator()
    loc.SetDataSet(surface)
    loc.BuildLocator()
    cell, closest = vtkGenericCell(), [0.0, 0.0, 0.0]
    cid, sub, d2 = reference(0), reference(0), reference(0.0)
    samples = surface_samples(mesh, 200000, 0)
    dist = np.empty(len(samples))
    for i, x in enumerate(samples):
        loc.FindClosestPoint(x.tolist(), closest, cell, cid, sub, d2)
        dist[i] = np.sqrt(d2.get())
    far = dist > 0.005 * diag
    print("SOLT triangles %d; holes: %.3f%% of the surface farther than 0.5%% of the diagonal "
          "from the SOLT (max %.3f%% of the diagonal)" % (
              surface.GetNumberOfCells(), 100.0 * far.mean(), 100.0 * dist.max() / diag))
    metrics = solt.vtkResamplingMetrics()
    metrics.SetInputData(0, mesh)
    metrics.SetInputData(1, read_ply(resampled_path))
    metrics.SetComputeVolume(False)
    metrics.Update()
    table = metrics.GetOutput()
    for column in ("CoveragePercent", "PointToSurfaceMeanPercent", "PointToSurfaceMaxPercent",
                   "HausdorffDistancePercent"):
        print("%s %.4f" % (column, table.GetColumnByName(column).GetValue(0)))


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[0] == "sheets":
        sheets("--off" not in args)
    elif args[0] == "density-cloud":
        opts = dict(zip(args[3::2], args[4::2]))
        density_cloud(args[1], args[2], int(opts.get("--points", 30000)),
                      float(opts.get("--ratio", 20)))
    elif args[0] == "holes":
        holes(args[1], args[2], args[3])
