"""Resample every point cloud or mesh in a folder with SOLT (pvpython, pvbatch, mpirun pvbatch).

For each file (.ply .vtp .obj .stl .csv, sorted by name): the surface to resample is the
file's own triangles when it has some (Triangulate: polygons and triangle strips, a mesh
has triangles when their area is above zero) on one rank, else the SOLT Surface of its
points (a cloud, or any file on several ranks); --surface-from input|solt forces one (input on a cloud fails that file). Blue
Noise Resampler then resamples it to a target count (or a ratio of the input count, or a
minimum spacing); the new cloud is written as PLY and/or VTP next to a CSV of metrics
(Resampling Metrics of the new cloud against the input: Chamfer, Hausdorff, coverage,
uniformity, ...), one row per file (`surface_from` says which surface), with one progress
line per file on stdout.

    pvpython batch_resample.py IN_DIR OUT_DIR [--target N | --ratio R | --spacing D[%]]
                               [--surface-from input|solt]
    mpirun -np 2 pvbatch batch_resample.py IN_DIR OUT_DIR ...

The SOLT plugin is found by --plugin, or as SOLTPlugin.so under $PV_PLUGIN_PATH.

Distributed runs (pvbatch on several MPI ranks): readers of single files load the whole
cloud on rank 0, so each cloud is split into spatial pieces (vertex cells, then ParaView's
D3 filter); SOLT Surface and Blue Noise Resampler are piece-aware: the ranks compute one
surface and one blue noise together (a halo across the piece borders), and a --target
count is the whole cloud's, split by surface area (docs/design/distributed.md). The
pieces are gathered on rank 0, which writes the files; Resampling Metrics runs over all
ranks against the whole input (the same values as one process).
"""
import argparse
import csv
import glob
import math
import os
import sys
import time

from paraview import servermanager
from paraview import simple

EXTENSIONS = (".ply", ".vtp", ".obj", ".stl", ".csv")
# Arrays that only describe the distribution; they are dropped from the written clouds.
DISTRIBUTION_ARRAYS = ("___D3___GlobalNodeIds", "vtkGhostType", "vtkOriginalPointIds")


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("input_dir")
    parser.add_argument("output_dir")
    size = parser.add_mutually_exclusive_group()
    size.add_argument("--target", type=int, help="output points per cloud")
    size.add_argument("--ratio", type=float, help="output points = RATIO x input points (default 1)")
    size.add_argument("--spacing", help="minimum distance between output points, in data units, "
                      "or in percent of the cloud's bounding-box diagonal with a %% suffix")
    parser.add_argument("--format", default="ply,vtp", help="ply, vtp or ply,vtp (default)")
    parser.add_argument("--csv", help="metrics CSV (default OUT_DIR/metrics.csv)")
    parser.add_argument("--surface-from", choices=("input", "solt"),
                        help="resample the file's own triangles (input) or the SOLT of its "
                        "points (solt); default: input for a mesh on one rank, solt otherwise")
    parser.add_argument("--neighbors", type=int, default=16, help="SOLT k nearest (default 16)")
    parser.add_argument("--relaxation", type=int, default=5, help="relaxation iterations (default 5)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--no-metrics", action="store_true", help="skip Resampling Metrics")
    parser.add_argument("--plugin", help="path of SOLTPlugin.so")
    args = parser.parse_args()
    args.formats = [f for f in args.format.split(",") if f]
    if not args.formats or any(f not in ("ply", "vtp") for f in args.formats):
        parser.error("--format takes ply, vtp or ply,vtp")
    if args.target is not None and args.target < 1:
        parser.error("--target must be positive")
    if args.ratio is not None and not args.ratio > 0:
        parser.error("--ratio must be positive")
    if args.spacing is not None:
        try:
            value = float(args.spacing.rstrip("%"))
        except ValueError:
            parser.error("--spacing takes a number, optionally followed by %")
        if not value > 0:
            parser.error("--spacing must be positive")
    if args.target is None and args.ratio is None and args.spacing is None:
        args.ratio = 1.0
    return args


def find_plugin(explicit):
    if explicit:
        return explicit
    for folder in filter(None, os.environ.get("PV_PLUGIN_PATH", "").split(os.pathsep)):
        for candidate in (os.path.join(folder, "SOLTPlugin.so"),
                          os.path.join(folder, "SOLTPlugin", "SOLTPlugin.so")):
            if os.path.isfile(candidate):
                return candidate
    return None


def open_cloud(path):
    """A proxy producing the file's points (a CSV goes through Table To Points)."""
    if path.lower().endswith(".csv"):
        table = simple.CSVReader(FileName=[path])
        table.UpdatePipeline()
        rows = table.GetDataInformation().DataInformation.GetAttributeInformation(
            6)  # vtkDataObject::FIELD_ASSOCIATION_ROWS
        columns = [rows.GetArrayInformation(i).GetName() for i in range(rows.GetNumberOfArrays())]
        lower = {c.lower(): c for c in columns}
        xyz = [lower.get(c) for c in ("x", "y", "z")]
        if None in xyz:
            xyz = columns[:3]
        if len(xyz) < 3:
            raise RuntimeError("needs x, y, z columns (got %s)" % columns)
        return simple.TableToPoints(Input=table, XColumn=xyz[0], YColumn=xyz[1], ZColumn=xyz[2])
    reader = simple.OpenDataFile(path)
    if reader is None:
        raise RuntimeError("ParaView has no reader for it")
    return reader


def has_triangles(proxy):
    """Whether the proxy's polygons and strips have a nonzero total area (Integrate
    Variables sums the unsigned areas of its 2D cells over every rank)."""
    integrate = simple.IntegrateVariables(Input=proxy)
    try:
        integrate.UpdatePipeline()
        area = integrate.GetCellDataInformation().GetArray("Area")
        return area is not None and area.GetRange(0)[1] > 0.0
    finally:
        simple.Delete(integrate)


def surface_source(source, choice, ranks):
    """"input" or "solt" for the file (--surface-from, else by its triangles; on several
    ranks a mesh defaults to solt: D3 balances the pieces by cells, and triangles of mixed
    sizes give pieces of unequal area, so the even split of the target by rank would give
    each piece its own density, measured 69.7% uniformity on the fandisk's two pieces)."""
    if choice == "solt":
        return "solt"
    if has_triangles(source):
        return "input" if choice == "input" or ranks == 1 else "solt"
    if choice == "input":
        raise RuntimeError("--surface-from input: the file has no triangle of nonzero area")
    return "solt"


def write_cloud(cloud, path):
    from vtkmodules.vtkIOPLY import vtkPLYWriter
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    if path.endswith(".ply"):
        writer = vtkPLYWriter()
        writer.SetFileTypeToBinary()
    else:
        writer = vtkXMLPolyDataWriter()
        # Inline binary: Debian 12's expat (with 2.6's reparse deferral) breaks VTK's
        # XML readers on appended data, so appended .vtp files would not load there.
        writer.SetDataModeToBinary()
    writer.SetInputData(cloud)
    writer.SetFileName(path)
    if writer.Write() != 1:
        raise RuntimeError("cannot write " + path)


def resample(path, name, args, ranks, metrics_columns):
    """Runs one file; returns (output points, row dict, written paths)."""
    created = []

    def make(proxy):
        created.append(proxy)
        return proxy

    try:
        source = make(open_cloud(path))
        source.UpdatePipeline()
        info = source.GetDataInformation()
        n_in = info.GetNumberOfPoints()
        if n_in < 3:
            raise RuntimeError("%d points: at least 3 are needed" % n_in)
        bounds = info.GetBounds()
        diagonal = math.sqrt(sum((bounds[2 * i + 1] - bounds[2 * i]) ** 2 for i in range(3)))

        surface_from = surface_source(source, args.surface_from, ranks)
        cloud = source
        if ranks > 1 and surface_from == "input":
            # One spatial piece of the triangles per rank (D3 gives an unstructured grid).
            cloud = make(simple.D3(Input=cloud, BoundaryMode="Assign cells uniquely"))
            cloud = make(simple.ExtractSurface(Input=cloud))
        elif ranks > 1:
            # Vertex cells (D3 distributes cells), then one spatial piece per rank.
            cloud = make(simple.MaskPoints(Input=cloud, OnRatio=1, MaximumNumberofPoints=2 ** 31 - 1,
                                           ProportionallyDistributeMaximumNumberOfPoints=0,
                                           GenerateVertices=1, SingleVertexPerCell=1))
            cloud = make(simple.D3(Input=cloud, BoundaryMode="Assign cells uniquely"))
        if surface_from == "input":
            surface = make(simple.Triangulate(Input=cloud))
        else:
            surface = make(simple.SOLTSurface(Input=cloud, NumberOfNeighbors=args.neighbors))
        resampler = make(simple.BlueNoiseResampler(Input=surface, Seed=args.seed,
                                                   RelaxationIterations=args.relaxation))
        if args.spacing is not None:
            spacing = float(args.spacing.rstrip("%"))
            if args.spacing.endswith("%"):
                spacing *= diagonal / 100.0
            resampler.SamplingMode = "Blue Noise (Minimum Distance)"
            resampler.MinimumDistance = spacing
        else:
            target = args.target if args.target is not None else max(1, round(args.ratio * n_in))
            resampler.SamplingMode = "Blue Noise (Target Count)"
            resampler.TargetNumberOfPoints = target  # the whole cloud's: the ranks share it
        start = time.time()
        resampler.UpdatePipeline()
        seconds = time.time() - start
        triangles = surface.GetDataInformation().GetNumberOfCells()

        result = servermanager.Fetch(resampler)  # every rank's piece, gathered on rank 0
        for array in DISTRIBUTION_ARRAYS:
            result.GetPointData().RemoveArray(array)
        n_out = result.GetNumberOfPoints()
        if n_out == 0:
            raise RuntimeError("no output points")
        written = []
        for fmt in args.formats:
            out = os.path.join(args.output_dir, "%s-resampled.%s" % (name, fmt))
            write_cloud(result, out)
            written.append(out)

        row = {"file": os.path.basename(path), "input_points": n_in, "output_points": n_out,
               "ranks": ranks, "surface_from": surface_from, "surface_triangles": triangles,
               "seconds": round(seconds, 3)}
        if not args.no_metrics:
            # Over every rank (the metrics are piece-aware: the whole cloud's values by
            # reductions), against the whole input as read, polygons included.
            metrics = make(simple.ResamplingMetrics(Reference=source, Result=resampler))
            table = servermanager.Fetch(metrics)
            for i in range(table.GetNumberOfColumns()):
                column = table.GetColumn(i)
                if column.GetName() not in metrics_columns:
                    metrics_columns.append(column.GetName())
                row[column.GetName()] = column.GetValue(0) if table.GetNumberOfRows() else ""
        return n_out, row, written
    finally:
        for proxy in reversed(created):
            simple.Delete(proxy)


def main():
    args = parse_args()
    plugin = find_plugin(args.plugin)
    if not plugin or not os.path.isfile(plugin):
        print("error: SOLTPlugin.so not found (give --plugin PATH or set PV_PLUGIN_PATH)")
        return 2
    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    if not hasattr(simple, "SOLTSurface"):
        print("error: %s did not provide the SOLT filters" % plugin)
        return 2
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()

    files = sorted(f for f in glob.glob(os.path.join(args.input_dir, "*"))
                   if f.lower().endswith(EXTENSIONS) and os.path.isfile(f))
    if not files:
        print("error: no %s file in %s" % ("/".join(EXTENSIONS), args.input_dir))
        return 2
    os.makedirs(args.output_dir, exist_ok=True)
    csv_path = args.csv or os.path.join(args.output_dir, "metrics.csv")

    # Output names: the input's stem, plus its extension when two inputs share a stem.
    stems = [os.path.splitext(os.path.basename(f))[0] for f in files]
    names = [stem if stems.count(stem) == 1 else "%s-%s" % (stem, f.rsplit(".", 1)[-1].lower())
             for stem, f in zip(stems, files)]

    rows, columns, failed = [], [], 0
    for index, (path, name) in enumerate(zip(files, names), 1):
        label = "[%d/%d] %s" % (index, len(files), os.path.basename(path))
        try:
            n_out, row, written = resample(path, name, args, ranks, columns)
        except Exception as error:  # one bad file does not stop the batch
            failed += 1
            print("%s: FAILED: %s" % (label, error), flush=True)
            continue
        rows.append(row)
        quality = ""
        if "ChamferDistancePercent" in row:
            quality = "; Chamfer %.3f%% of the diagonal, uniformity %.1f%%" % (
                row["ChamferDistancePercent"], row["Uniformity"])
        print("%s: %d -> %d points (%s surface) on %d rank(s) in %.2f s%s -> %s" % (
            label, row["input_points"], n_out, row["surface_from"], ranks, row["seconds"], quality,
            ", ".join(written)), flush=True)

    fields = ["file", "input_points", "output_points", "ranks", "surface_from",
              "surface_triangles", "seconds"]
    fields += [c for c in columns if c not in fields]
    with open(csv_path, "w", newline="") as out:
        writer = csv.DictWriter(out, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)
    print("%d of %d file(s) resampled; metrics in %s" % (len(rows), len(files), csv_path),
          flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    status = main()
    # Returning normally lets pvbatch shut its MPI satellites down; sys.exit(0) from rank 0
    # would leave them waiting and mpirun would report an abnormal termination.
    if status:
        sys.exit(status)
